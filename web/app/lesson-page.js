import '../styles/site.css';
import { getStore } from '../state/store.js';
import { applyStrings, pick, t } from '../i18n/i18n.js';
import { applyDocumentLanguage, currentLanguage } from './language.js';
import { mountSiteHeader, renderSiteFooter } from './site-header.js';
import { hasCode, isReady, loadCode, loadLessonOutline, loadProse, manifest } from './course-data.js';
import { lessonIdFromLocation, lessonUrl } from './urls.js';
import { neighbours } from './lesson-nav.js';
import { highlightCpp } from '../content/cpp-highlight.js';
import { escapeHtml as esc } from '../lib/html.js';
import { typeset } from '../content/french-typography.js';
import { markStepTask } from './step-task.js';
import { notePlace, restorePlace, visibleTop } from './reading-place.js';
import { WidgetHost } from './widget-host.js';
import { WIDGETS, hasWidget } from '../widgets/registry.js';
import { getCore } from './core.js';
import { mountLessonExercises } from '../exercises/lesson-exercises.js';

/**
 * A lesson page, `lesson.html?id=<lesson>#<step>`: the lesson's steps in order, each with its prose (Markdown with
 * KaTeX, rendered to HTML at build time), its widgets beside it, its code view and an "understood" check; a table of contents; the previous and next
 * lessons. Switching language re-renders the text in place and leaves the widgets (and their state) as they are.
 */

/** The longest the text waits for the scenes of the step it opens on (ms). */
const SETTLE_TIMEOUT_MS = 2500;
/**
 * How far below (or above) the screen a step's widgets mount: about one screen ahead of the reader, as the exercises
 * open (web/exercises/lesson-exercises.js). A page first loads only the widgets near where it opens (issue 11).
 */
const MOUNT_MARGIN = '100% 0px';

const store = getStore();
const main = document.getElementById('main');
const lessonId = lessonIdFromLocation(window.location);
let lang = currentLanguage(store);
const proseCache = new Map();

const header = mountSiteHeader(document.getElementById('site-header'), {
  lang,
  onLanguage: (next) => setLanguage(next),
});

let page = null; // { lesson, steps, widgets, exercises, prev, next } once built

async function prose(language) {
  if (!proseCache.has(language)) proseCache.set(language, await loadProse(lessonId, language));
  return proseCache.get(language);
}

function sourceText(source) {
  if (typeof source === 'string') return source;
  if (Array.isArray(source)) return source.join(' · ');
  if (source && typeof source === 'object') {
    if (source.from && source.to) return `« ${source.from} » → « ${source.to} »`;
    return Object.values(source)
      .filter((v) => typeof v === 'string')
      .join(' · ');
  }
  return '';
}

function renderNotFound() {
  applyDocumentLanguage(lang);
  document.title = `${manifest.course.title[lang]}`;
  main.innerHTML = `<section class="not-found"><h1 data-i18n="lesson.notFound"></h1>
    <p><a href="./index.html" data-i18n="lesson.backHome"></a></p></section>`;
  applyStrings(main, lang);
}

async function build() {
  // The first scene waits on the lesson's data, its prose, the widgets' code and the core's WebAssembly: fetch them
  // side by side rather than one after the other (first draw, issue 11).
  // The prose is awaited before the page's frame goes in: empty steps drawn first, then pushed down by the
  // introduction, were the page's whole layout shift (CLS 0.68).
  getCore();
  const [lesson] = await Promise.all([loadLessonOutline(lessonId), prose(lang)]);
  // The step the page opens on, and those above it (a deep link lands below them), have their widgets' code fetched
  // at once; the steps below get theirs as the reader nears them.
  const landing = Math.max(
    0,
    lesson.steps.findIndex((step) => `#${step.id}` === decodeURIComponent(window.location.hash)),
  );
  for (const step of lesson.steps.slice(0, landing + 1)) {
    for (const { widget } of step.widgets ?? []) if (hasWidget(widget)) WIDGETS[widget].load();
  }
  const { index, prev, next } = neighbours(lessonId);
  main.innerHTML = `
    <div class="lesson-layout">
      <nav class="toc" aria-labelledby="toc-title">
        <details class="toc-details"><summary id="toc-title" data-i18n="lesson.toc"></summary><ol></ol></details>
      </nav>
      <article class="lesson" data-lesson="${esc(lessonId)}">
        <header class="lesson-head">
          <p class="lesson-number" data-i18n="home.lessonNumber" data-i18n-params='{"n":${index + 1}}'></p>
          <h1></h1>
          <p class="summary"></p>
          <p class="source"></p>
        </header>
        <div class="lesson-intro prose"></div>
        <div class="steps"></div>
        <nav class="lesson-nav" aria-label="prev-next"></nav>
      </article>
    </div>`;
  const tocDetails = main.querySelector('.toc-details');
  tocDetails.open = window.matchMedia('(min-width: 900px)').matches;

  const widgets = new WidgetHost({ store, lessonId, lang });
  const steps = lesson.steps.map((step, i) => buildStep(step, i));
  main.querySelector('.steps').append(...steps.map((s) => s.section));
  main.querySelector('.lesson-nav').innerHTML = [
    prev
      ? `<a class="prev" rel="prev" href="${lessonUrl(prev.id)}"><span data-i18n="lesson.prev"></span></a>`
      : '',
    next?.ready
      ? `<a class="next" rel="next" href="${lessonUrl(next.id)}"><span data-i18n="lesson.next"></span></a>`
      : next
        ? '<p class="next coming"></p>'
        : '',
  ].join('');
  // Each step's exercises (web/exercises/) go after its text; they word themselves and follow setLanguage.
  const exercises = mountLessonExercises({ lesson, steps, store, lang });
  page = { lesson, steps, widgets, exercises, prev, next };
  // The page holds still (issue 12): the text is laid out but not shown until the scenes of the step the reader
  // lands on are mounted (on a phone they sit inside the step's text, web/app/step-task.js), so nothing on the
  // first screen moves once it is seen. The others mount when they come within a screen, out of sight, where the
  // browser's scroll anchoring keeps the reader's view still. A scene that takes too long does not hold the text back.
  main.classList.add('settling');
  await renderText();
  trackCurrentStep(steps);
  scrollToHash();
  const readerMoved = watchReaderMoves();
  const mounting = mountWidgetsNear(steps, widgets, landing);
  await Promise.race([mounting[landing], new Promise((resolve) => setTimeout(resolve, SETTLE_TIMEOUT_MS))]);
  main.classList.remove('settling');
  if (!readerMoved()) scrollToHash();
  widgets.setLanguage(lang); // in case the language changed while the lesson loaded
  exercises.setLanguage(lang);
  await Promise.all([...mounting.slice(0, landing + 1), exercises.ready]);
  // Mounted widgets change the heights above a deep-linked step: go back to it, unless the reader has moved.
  // (Not judged by scrollY: the browser's scroll anchoring moves it too while the widgets grow.)
  if (!readerMoved()) scrollToHash();
  exercises.watch(); // the exercise engine loads when the reader comes near an exercise
  main.dataset.ready = 'true';
}

function buildStep(step, i) {
  const section = document.createElement('section');
  section.className = 'step';
  section.id = step.id;
  section.setAttribute('aria-labelledby', `${step.id}-title`);
  const hasWidgets = (step.widgets ?? []).length > 0;
  section.classList.toggle('with-widgets', hasWidgets);
  section.innerHTML = `
    <div class="step-text">
      <h2 id="${esc(step.id)}-title"><span class="step-number">${i + 1}</span> <span class="step-title"></span></h2>
      <div class="prose"></div>
    </div>
    ${hasWidgets ? '<div class="step-aside"></div>' : ''}
    <div class="step-foot">
      <label class="understood"><input type="checkbox"> <span data-i18n="lesson.understood"></span></label>
    </div>`;
  const checkbox = section.querySelector('.understood input');
  checkbox.checked = store.lesson(lessonId).understood.includes(step.id);
  checkbox.addEventListener('change', () => store.setUnderstood(lessonId, step.id, checkbox.checked));
  if (hasCode(lessonId, step)) {
    // In place from the start (nothing moves when it comes), its C++ fetched only when the reader opens it.
    const details = document.createElement('details');
    details.className = 'code-view';
    details.innerHTML = `<summary data-i18n="lesson.code"></summary><pre><code class="language-cpp"></code></pre>`;
    let fetched = false;
    details.addEventListener('toggle', () => {
      if (!details.open || fetched) return;
      fetched = true;
      loadCode(lessonId, step).then((code) => {
        details.querySelector('code').innerHTML = highlightCpp(code ?? '');
      });
    });
    applyStrings(details, lang);
    section.querySelector('.step-foot').prepend(details);
  }
  return { step, section, aside: section.querySelector('.step-aside') };
}

/** Writes every text of the page in the current language (prose, titles, interface strings). */
async function renderText() {
  const { lesson, steps, next } = page;
  const language = lang;
  const text = await prose(language);
  if (language !== lang) return; // switched again meanwhile: that switch renders
  applyDocumentLanguage(lang);
  document.title = `${pick(lesson.title, lang)} — ${manifest.course.title[lang]}`;
  main.querySelector('.lesson-head h1').textContent = pick(lesson.title, lang);
  main.querySelector('.lesson-head .summary').innerHTML = text.summaryHtml;
  main.querySelector('.lesson-head .source').textContent = t('lesson.source', lang, {
    source: typeset(sourceText(lesson.source), lang),
  });
  main.querySelector('.lesson-intro').innerHTML = text.introHtml;
  const toc = main.querySelector('.toc ol');
  toc.innerHTML = '';
  for (const { step, section } of steps) {
    const part = text.sections.find((s) => s.id === step.id) ?? { titleHtml: esc(step.id), html: '' };
    section.querySelector('.step-title').innerHTML = part.titleHtml;
    section.querySelector('.prose').innerHTML = part.html;
    markStepTask(section.querySelector('.prose'));
    const item = document.createElement('li');
    item.innerHTML = `<a href="#${esc(step.id)}">${part.titleHtml}</a>`;
    toc.append(item);
  }
  const coming = main.querySelector('.lesson-nav .coming');
  if (coming && next) coming.textContent = t('lesson.nextComing', lang, { title: pick(next.title, lang) });
  main
    .querySelector('.lesson-nav')
    .setAttribute('aria-label', `${t('lesson.prev', lang)} / ${t('lesson.next', lang)}`);
  applyStrings(document.body, lang);
  renderSiteFooter(document.getElementById('site-footer'), lang);
  markCurrent(store.lesson(lessonId).lastStep);
}

async function setLanguage(next) {
  // The reader stays on the same paragraph (issue 12): noted before anything changes, since the saved setting
  // already re-words parts of the page (the exercise panels follow the store).
  const place = page ? notePlace(main, visibleTop()) : null;
  store.setLanguage(next);
  lang = next;
  header.setLanguage(next);
  if (!lessonId || !isReady(lessonId)) return renderNotFound();
  if (!page) return; // still loading: build() renders in the language current by then
  await renderText();
  page.widgets.setLanguage(next);
  page.exercises.setLanguage(next);
  if (lang === next) restorePlace(main, place);
}

/**
 * Mounts the widgets of the landing step and of the steps above it at once (their heights are then known before the
 * page scrolls to a deep-linked step), and those of each step below when it comes within MOUNT_MARGIN of the
 * screen; a printout gets them all. Each step's aside says where it is: `data-widgets` is "waiting", "loading" or
 * "ready".
 * @returns {Promise<void>[]} per step, resolved once its widgets are mounted (never, for one not yet near)
 */
function mountWidgetsNear(steps, widgets, landing) {
  const started = new Map(); // step index → its mounting
  const resolvers = [];
  const mounting = steps.map((_, i) => new Promise((resolve) => (resolvers[i] = resolve)));
  const mount = (i) => {
    if (started.has(i) || !steps[i].aside) return;
    started.set(i, widgets.mountStep(steps[i].aside, steps[i].step).then(resolvers[i]));
  };
  steps.forEach(({ aside }, i) => {
    if (aside) aside.dataset.widgets = 'waiting';
    else resolvers[i]();
  });
  for (let i = 0; i <= landing; i++) mount(i);
  if (typeof IntersectionObserver === 'undefined') steps.forEach((_, i) => mount(i));
  else {
    const observer = new IntersectionObserver(
      (entries) => {
        for (const entry of entries) {
          if (!entry.isIntersecting) continue;
          observer.unobserve(entry.target);
          mount(steps.findIndex((s) => s.section === entry.target));
        }
      },
      { rootMargin: MOUNT_MARGIN },
    );
    steps.forEach(({ section, aside }, i) => aside && i > landing && observer.observe(section));
  }
  window.addEventListener('beforeprint', () => steps.forEach((_, i) => mount(i)), { once: true });
  return mounting;
}

/** The step crossing a line 40 % down the window is the one being read: saved as the resume point. */
function trackCurrentStep(steps) {
  const observer = new IntersectionObserver(
    (entries) => {
      for (const entry of entries) {
        if (!entry.isIntersecting) continue;
        store.setLastStep(lessonId, entry.target.id);
        markCurrent(entry.target.id);
      }
    },
    { rootMargin: '-40% 0px -59% 0px' },
  );
  for (const { section } of steps) observer.observe(section);
}

function markCurrent(stepId) {
  for (const link of main.querySelectorAll('.toc a')) {
    if (link.getAttribute('href') === `#${stepId}`) link.setAttribute('aria-current', 'step');
    else link.removeAttribute('aria-current');
  }
}

/** @returns {() => boolean} whether the reader has scrolled, typed or clicked since the call */
function watchReaderMoves() {
  let moved = false;
  const events = ['wheel', 'touchmove', 'keydown', 'pointerdown'];
  const onMove = () => {
    moved = true;
    for (const e of events) window.removeEventListener(e, onMove);
  };
  for (const e of events) window.addEventListener(e, onMove, { passive: true });
  return () => moved;
}

function scrollToHash() {
  const id = decodeURIComponent(window.location.hash.slice(1));
  if (id) document.getElementById(id)?.scrollIntoView({ block: 'start' });
}

if (lessonId && isReady(lessonId)) build();
else renderNotFound();
