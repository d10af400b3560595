import '../styles/site.css';
import '../styles/report.css';
import { getStore } from '../state/store.js';
import { t } from '../i18n/i18n.js';
import { loadPageStrings } from '../i18n/strings.js';
import { applyDocumentLanguage, currentLanguage } from '../app/language.js';
import { mountSiteHeader, renderSiteFooter } from '../app/site-header.js';
import { escapeHtml as esc } from '../lib/html.js';
import { classReport, validateGrades } from './class-report.js';
import { explainMisconception } from './explanations.js';
import { say } from '../grader/messages.js';

/**
 * The instructor's class report: opens the grader's details.json from the instructor's disk (a file
 * input; the file never leaves the machine) and draws the score distribution, each exercise's success
 * rate and its most frequent misconceptions with their explanation in the page's language.
 */

const store = getStore();
const main = document.getElementById('main');
let lang = currentLanguage(store);
let report = null;
let message = '';

// The page's words come with it, not with every page (web/i18n/strings.js).
await loadPageStrings('report');
const header = mountSiteHeader(document.getElementById('site-header'), {
  lang,
  onLanguage: (next) => {
    store.setLanguage(next);
    lang = next;
    header.setLanguage(next);
    render();
  },
});

const number = (x, digits = 2) =>
  new Intl.NumberFormat(lang === 'fr' ? 'fr-FR' : 'en-GB', { maximumFractionDigits: digits }).format(x);

function bar(fraction, label) {
  const pct = Math.round(Math.max(0, Math.min(1, fraction)) * 100);
  return `<span class="bar" role="img" aria-label="${esc(label)}"><span class="bar-fill" style="width:${pct}%"></span></span>`;
}

function distribution(r) {
  const most = Math.max(1, ...r.histogram.map((h) => h.count));
  const rows = r.histogram
    .map((h) => {
      const range = `${number(h.from, 1)}–${number(h.to, 1)}`;
      return `<tr><th scope="row">${range}</th><td>${bar(h.count / most, `${range}: ${h.count}`)}</td><td class="num">${h.count}</td></tr>`;
    })
    .join('');
  return `<section aria-labelledby="dist"><h2 id="dist">${t('report.distribution', lang)}</h2>
    <table class="report-table"><thead><tr><th scope="col">${t('report.scoreRange', lang)}</th><th scope="col"></th>
    <th scope="col" class="num">${t('report.count', lang)}</th></tr></thead><tbody>${rows}</tbody></table></section>`;
}

function successRates(r) {
  const rows = r.perExercise
    .map(
      (
        e,
      ) => `<tr><th scope="row"><code>${esc(e.key)}</code></th><td>${bar(e.successRate, `${e.key}: ${Math.round(100 * e.successRate)}%`)}</td>
        <td class="num">${Math.round(100 * e.successRate)} %<br><small>${t('report.correctOf', lang, { correct: e.correct, students: r.students })}</small></td></tr>`,
    )
    .join('');
  return `<section aria-labelledby="succ"><h2 id="succ">${t('report.success', lang)}</h2>
    <table class="report-table"><thead><tr><th scope="col">${t('report.exercise', lang)}</th><th scope="col"></th>
    <th scope="col" class="num">${t('report.rate', lang)}</th></tr></thead><tbody>${rows}</tbody></table></section>`;
}

function misconceptions(r) {
  const items = r.perExercise
    .map((e) => {
      const top = e.misconceptions.slice(0, 3);
      const most = Math.max(1, ...top.map((m) => m.count));
      const list = top.length
        ? `<ul class="misconception-list">${top
            .map(
              (
                m,
              ) => `<li><p><strong><code>${esc(m.code)}</code></strong> — ${t('report.times', lang, { count: m.count })}
                ${bar(m.count / most, `${m.code}: ${m.count}`)}</p>
                <p class="explanation">${esc(explainMisconception(m.code, lang) ?? t('report.unknownCode', lang, { code: m.code }))}</p></li>`,
            )
            .join('')}</ul>`
        : `<p class="muted">${t('report.noMisconception', lang)}</p>`;
      return `<article class="exercise-misconceptions"><h3><code>${esc(e.key)}</code></h3>${list}</article>`;
    })
    .join('');
  return `<section aria-labelledby="misc"><h2 id="misc">${t('report.misconceptions', lang)}</h2>${items}</section>`;
}

/** The records to look at: each student whose own file says progress was erased, attempts are missing, or attempts
 * came after the worked solution (those were not counted). */
function records(r) {
  if (!r.records.length) return '';
  const items = r.records
    .map((x) => {
      const notes = [];
      if (x.resets) notes.push(t('report.recordResets', lang, { count: x.resets }));
      if (x.attemptsMissing) notes.push(t('report.recordMissing', lang, { count: x.attemptsMissing }));
      for (const a of x.afterSolution)
        notes.push(t('report.recordAfterSolution', lang, { exercise: a.key, count: a.count }));
      return `<li><strong>${esc(x.name ? `${x.name} (${x.studentId})` : x.studentId)}</strong> — ${esc(notes.join(lang === 'fr' ? ' ; ' : '; '))}</li>`;
    })
    .join('');
  return `<section aria-labelledby="recs"><h2 id="recs">${t('report.records', lang)}</h2>
    <p class="muted">${t('report.recordsIntro', lang)}</p><ul class="report-records">${items}</ul></section>`;
}

/** The files the grader did not grade, each with its reason in the page's language. */
function rejectedFiles(r) {
  if (r.rejectedFiles.length === 0) return '';
  const items = r.rejectedFiles
    .map((x) => `<li><code>${esc(x.file)}</code> — ${esc(x.code ? say(x, lang) : x.words)}</li>`)
    .join('');
  return `<section aria-labelledby="rejected"><h2 id="rejected">${t('report.rejected', lang)}</h2>
    <ul class="report-records">${items}</ul></section>`;
}

function render() {
  applyDocumentLanguage(lang);
  document.title = t('report.title', lang);
  renderSiteFooter(document.getElementById('site-footer'), lang);
  const body = report
    ? `<p class="report-summary">${t('report.summary', lang, {
        students: report.students,
        max: number(report.max),
        mean: number(report.mean),
        median: number(report.median),
        missing: report.missing,
        rejected: report.rejected,
      })}</p>${distribution(report)}${successRates(report)}${misconceptions(report)}${records(report)}${rejectedFiles(report)}`
    : '';
  main.innerHTML = `<h1>${t('report.title', lang)}</h1>
    <p>${t('report.intro', lang)} <a href="./grade.html">${t('report.gradeLink', lang)}</a></p>
    <p><label class="file-button">${t('report.open', lang)}
      <input type="file" accept=".json,application/json" id="grades-file"></label></p>
    <p class="report-message" role="alert">${esc(message)}</p>
    <div id="report-body">${body}</div>`;
  main.querySelector('#grades-file').addEventListener('change', (event) => open(event.target.files?.[0]));
}

async function open(file) {
  if (!file) return;
  let value;
  try {
    value = JSON.parse(await file.text());
  } catch {
    report = null;
    message = t('report.notJson', lang);
    return render();
  }
  const checked = validateGrades(value);
  if (!checked.ok) {
    report = null;
    message = t(`report.error.${checked.reason}`, lang);
  } else {
    report = classReport(checked.grades);
    message = '';
  }
  render();
}

render();
