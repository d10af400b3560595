import '../styles/site.css';
import { getStore } from '../state/store.js';
import { pick, t } from '../i18n/i18n.js';
import { applyDocumentLanguage, currentLanguage } from './language.js';
import { mountSiteHeader, renderSiteFooter } from './site-header.js';
import { courseLessons, isReady, loadCard, loadLessonOutline, manifest } from './course-data.js';
import { lessonUrl } from './urls.js';
import { renderStatePanel } from './state-panel.js';
import { escapeHtml as esc } from '../lib/html.js';

/**
 * The home page: the course map in the lecture's order, each ready lesson with its progress and where to resume;
 * lessons still being written are listed, not linked. Then the saved-state panel (export, import, erase).
 */

const store = getStore();
const main = document.getElementById('main');
let lang = currentLanguage(store);

const header = mountSiteHeader(document.getElementById('site-header'), {
  lang,
  onLanguage: (next) => {
    store.setLanguage(next);
    lang = next;
    header.setLanguage(next);
    render();
  },
});

/** @returns {Promise<Map<string, object>>} lesson.json of every ready lesson */
async function readyLessons() {
  const ready = courseLessons().filter((l) => isReady(l.id));
  return new Map(await Promise.all(ready.map(async (l) => [l.id, await loadLessonOutline(l.id)])));
}
const lessonsPromise = readyLessons();

async function render(message) {
  applyDocumentLanguage(lang);
  document.title = `${manifest.course.title[lang]} — ${t('home.map', lang)}`;
  const lessons = await lessonsPromise;

  const items = await Promise.all(
    courseLessons().map(async (entry, index) => {
      const data = lessons.get(entry.id);
      // Rendered at build time: the home page carries no Markdown or TeX renderer.
      const card = data && (await loadCard(entry.id, lang));
      const number = t('home.lessonNumber', lang, { n: index + 1 });
      if (!data) {
        return `<li class="lesson-card coming" data-lesson="${entry.id}">
          <p class="lesson-number">${number}</p>
          <h3>${esc(pick(entry.title, lang))}</h3>
          <p class="badge">${t('home.coming', lang)}</p></li>`;
      }
      const saved = store.lesson(entry.id);
      const stepIds = data.steps.map((s) => s.id);
      const done = saved.understood.filter((id) => stepIds.includes(id)).length;
      const resumeStep = stepIds.includes(saved.lastStep) ? saved.lastStep : null;
      const action = resumeStep
        ? `<a class="button" href="${lessonUrl(entry.id, resumeStep)}">${esc(
            t('home.resumeAt', lang, { step: card.stepTitles[resumeStep] ?? resumeStep }),
          )}</a>`
        : `<a class="button" href="${lessonUrl(entry.id)}">${t('home.start', lang)}</a>`;
      const progressText = t('home.progress', lang, { done, total: stepIds.length });
      return `<li class="lesson-card ready" data-lesson="${entry.id}">
        <p class="lesson-number">${number}</p>
        <h3><a href="${lessonUrl(entry.id)}">${esc(pick(data.title ?? entry.title, lang))}</a></h3>
        <p class="summary">${card.summaryHtml}</p>
        <div class="progress"><progress max="${stepIds.length}" value="${done}" aria-label="${esc(progressText)}"></progress>
          <span class="progress-text">${esc(progressText)}</span></div>
        ${action}</li>`;
    }),
  );

  const last = store.state.lastLesson;
  const lastData = last && lessons.get(last);
  const lastStep = lastData && store.lesson(last).lastStep;
  const resume = lastData
    ? `<p class="resume-banner"><a class="button primary" href="${lessonUrl(last, lastStep)}">${esc(
        t('home.continue', lang, { title: pick(lastData.title, lang) }),
      )}</a></p>`
    : '';

  main.innerHTML = `
    <section class="hero">
      <h1>${esc(manifest.course.title[lang])}</h1>
      <p class="subtitle">${esc(manifest.course.subtitle[lang])}</p>
      <p class="after">${esc(manifest.course.after[lang])}</p>
      ${resume}
    </section>
    <section class="course-map" aria-labelledby="map-title">
      <h2 id="map-title">${t('home.map', lang)}</h2>
      <ol class="lesson-list">${items.join('')}</ol>
    </section>
    <p class="converter-promo"><a href="./converter.html">${esc(t('converter.homeLink', lang))}</a></p>
    <section id="state-panel"></section>`;
  // After the page's content: a footer drawn first would be pushed down by it (a layout shift).
  renderSiteFooter(document.getElementById('site-footer'), lang);
  const panel = renderStatePanel(main.querySelector('#state-panel'), {
    store,
    lang,
    onChanged: async (text) => {
      lang = currentLanguage(store);
      header.setLanguage(lang);
      (await render()).say(text);
    },
  });
  if (message) panel.say(message);
  return panel;
}

render();
