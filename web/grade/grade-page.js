import '../styles/site.css';
import './grade.css';
import { getStore } from '../state/store.js';
import { t } from '../i18n/i18n.js';
import { loadPageStrings } from '../i18n/strings.js';
import { applyDocumentLanguage, currentLanguage } from '../app/language.js';
import { mountSiteHeader, renderSiteFooter } from '../app/site-header.js';
import { courseConfig } from '../app/course-config.js';
import { loadLesson } from '../app/course-data.js';
import { getExerciseEngine } from '../exercises/engine.js';
import { escapeHtml as esc } from '../lib/html.js';
import { gradeRun } from '../grader/grade-run.js';
import { say } from '../grader/messages.js';

/**
 * Grading in the browser (README "Running a course"): the instructor drops the LMS's zip of submissions and the
 * roster; the page grades them with the course's exercise engine by the command line's own code
 * (web/grader/grade-run.js) and offers the same files to download. Nothing leaves the machine: the files are read
 * with the File API and the results are blob: links.
 */

const store = getStore();
const main = document.getElementById('main');
let lang = currentLanguage(store);
let submissions = [];
let roster = null;
let run = null; // the last run's inputs and outcome, re-worded on a language switch
let message = '';
let busy = false;
let links = [];

// The page's words come with it, not with every page (web/i18n/strings.js).
await loadPageStrings('grade');
const header = mountSiteHeader(document.getElementById('site-header'), {
  lang,
  onLanguage: async (next) => {
    store.setLanguage(next);
    lang = next;
    header.setLanguage(next);
    if (run?.outcome?.ok)
      await grade(run.options); // the same inputs, the words in the new language
    else render();
  },
});

// The engine and the lessons are fetched as the page opens, so grading needs no network afterwards (offline).
const ready = Promise.all([
  getExerciseEngine(),
  Promise.all(courseConfig.lessons.map(async (id) => [id, await loadLesson(id)])).then(Object.fromEntries),
]);
ready.catch(() => {}); // reported when the instructor grades

/** Lets the page draw (the progress bar) between batches of files. */
const pause = () => new Promise((resolve) => setTimeout(resolve, 0));

function downloads(files) {
  for (const url of links) URL.revokeObjectURL(url);
  links = [];
  return Object.entries(files)
    .map(([name, text]) => {
      const type = name.endsWith('.json') ? 'application/json' : 'text/csv';
      const url = URL.createObjectURL(new Blob([text], { type }));
      links.push(url);
      return `<li><a href="${url}" download="${esc(name)}">${esc(name)}</a></li>`;
    })
    .join('');
}

/** The files chosen (a re-drawn form's file inputs are empty, the choice is kept here). */
const chosen = (files) =>
  files.length
    ? `${t('grade.chosen', lang)} ${files.map((f) => `<code>${esc(f.name)}</code>`).join(', ')}`
    : '';

function render() {
  applyDocumentLanguage(lang);
  document.title = t('grade.title', lang);
  renderSiteFooter(document.getElementById('site-footer'), lang);
  const outcome = run?.outcome;
  const results = outcome?.ok
    ? `<p>${t('grade.done', lang)}</p><ul class="grade-downloads">${downloads(outcome.files)}</ul>
       <p>${t('grade.report', lang)} <a href="./report.html">${t('grade.reportLink', lang)}</a></p>
       <pre class="grade-summary">${esc(outcome.lines.join('\n'))}</pre>`
    : '';
  const scale = run?.options?.scaleTo ?? '';
  main.innerHTML = `<h1>${t('grade.title', lang)}</h1>
    <p>${t('grade.intro', lang)}</p>
    <form class="grade-form" novalidate>
      <label>${t('grade.submissions', lang)}
        <input type="file" name="submissions" multiple accept=".zip,.json,application/zip,application/json"></label>
      <p class="grade-chosen" data-for="submissions">${chosen(submissions)}</p>
      <label>${t('grade.roster', lang)}
        <input type="file" name="roster" accept=".csv,text/csv"></label>
      <p class="grade-chosen" data-for="roster">${chosen(roster ? [roster] : [])}</p>
      <label>${t('grade.scaleTo', lang)}
        <input type="number" name="scaleTo" min="0" step="any" inputmode="decimal" value="${esc(String(scale))}"></label>
      <label class="grade-check"><input type="checkbox" name="allowMismatch"${run?.options?.allowMismatch ? ' checked' : ''}>
        <span>${t('grade.allowMismatch', lang)}</span></label>
      <p class="muted">${t('grade.drop', lang)}</p>
      <button type="submit" class="grade-go"${busy ? ' disabled' : ''}>${t('grade.go', lang)}</button>
    </form>
    <progress class="grade-progress" hidden></progress>
    <p class="grade-message" role="status" tabindex="-1">${esc(message)}</p>
    <div class="grade-results" tabindex="-1">${results}</div>`;
  const form = main.querySelector('form');
  const showChosen = () => {
    form.querySelector('[data-for="submissions"]').innerHTML = chosen(submissions);
    form.querySelector('[data-for="roster"]').innerHTML = chosen(roster ? [roster] : []);
  };
  form.submissions.addEventListener('change', () => {
    submissions = [...form.submissions.files];
    showChosen();
  });
  form.roster.addEventListener('change', () => {
    roster = form.roster.files[0] ?? null;
    showChosen();
  });
  form.addEventListener('dragover', (event) => {
    event.preventDefault();
    form.classList.add('dragging');
  });
  form.addEventListener('dragleave', () => form.classList.remove('dragging'));
  form.addEventListener('drop', (event) => {
    event.preventDefault();
    form.classList.remove('dragging');
    const dropped = [...(event.dataTransfer?.files ?? [])];
    const csv = dropped.filter((f) => f.name.toLowerCase().endsWith('.csv'));
    if (csv.length) roster = csv[0];
    const rest = dropped.filter((f) => !csv.includes(f));
    if (rest.length) submissions = rest;
    showChosen();
  });
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    const text = form.scaleTo.value.trim().replace(',', '.');
    const scaleTo = text === '' ? undefined : Number(text);
    if (scaleTo !== undefined && !(Number.isFinite(scaleTo) && scaleTo > 0)) return say0('grade.badScale');
    if (submissions.length === 0) return say0('grade.noFiles');
    return grade({ submissions, roster, scaleTo, allowMismatch: form.allowMismatch.checked });
  });
}

function say0(key) {
  message = t(key, lang);
  main.querySelector('.grade-message').textContent = message;
}

async function grade(options) {
  busy = true;
  message = t('grade.reading', lang);
  run = { options, outcome: null };
  render();
  const progress = main.querySelector('.grade-progress');
  const status = main.querySelector('.grade-message');
  let outcome;
  try {
    const [engine, lessons, files, rosterText] = await Promise.all([
      getExerciseEngine(),
      Promise.all(courseConfig.lessons.map(async (id) => [id, await loadLesson(id)])).then(
        Object.fromEntries,
      ),
      Promise.all(
        options.submissions.map(async (f) => ({
          name: f.name,
          bytes: new Uint8Array(await f.arrayBuffer()),
        })),
      ),
      options.roster ? options.roster.text() : null,
    ]);
    progress.hidden = false;
    outcome = await gradeRun({
      engine,
      config: structuredClone(courseConfig),
      lessons,
      files,
      rosterText,
      scaleTo: options.scaleTo,
      allowMismatch: options.allowMismatch,
      lang,
      pause,
      onProgress: (done, total) => {
        progress.max = total;
        progress.value = done;
        status.textContent = t('grade.progress', lang, { done, total });
      },
    });
  } catch (error) {
    outcome = { ok: false, reason: String(error?.message ?? error) };
  }
  busy = false;
  run.outcome = outcome;
  if (outcome.ok) message = '';
  else {
    const words = typeof outcome.reason === 'string' ? outcome.reason : say(outcome.reason, lang);
    message = t(typeof outcome.reason === 'string' ? 'grade.failed' : 'grade.rosterRefused', lang, {
      reason: words,
    });
  }
  render();
  const results = main.querySelector('.grade-results');
  results.setAttribute('data-state', outcome.ok ? 'done' : 'failed');
  // the reader goes on to what the run gave (or why it gave nothing)
  (outcome.ok ? results : main.querySelector('.grade-message')).focus({ preventScroll: false });
}

render();
