import manifest from '../../lessons/manifest.json';

/**
 * The course's data as the pages see it: the manifest (lesson order and status) and, loaded on demand, each ready
 * lesson's lesson.json, prose (fr.md, en.md, rendered to HTML at build time: web/content/prose-build.js) and code
 * views. Vite bundles them from lessons/, so adding a lesson is adding a folder and a manifest entry.
 */

const lessonFiles = import.meta.glob('../../lessons/*/lesson.json', { import: 'default' });
const proseFiles = import.meta.glob('../../lessons/*/{fr,en}.md', { query: '?prose', import: 'default' });
const cardFiles = import.meta.glob('../../lessons/*/{fr,en}.md', { query: '?card', import: 'default' });
const codeFiles = import.meta.glob('../../lessons/*/code/*.{cpp,hpp,h}', {
  query: '?raw',
  import: 'default',
});

export { manifest };

/** @returns {{ id: string, status: 'ready'|'coming', title?: {fr: string, en: string} }[]} in course order */
export function courseLessons() {
  return manifest.lessons;
}

/** @param {string} id @returns {boolean} whether the lesson is ready and its data is in the build */
export function isReady(id) {
  return (
    manifest.lessons.some((l) => l.id === id && l.status === 'ready') &&
    `../../lessons/${id}/lesson.json` in lessonFiles
  );
}

/** @param {string} id @returns {Promise<object>} the lesson's lesson.json */
export function loadLesson(id) {
  return lessonFiles[`../../lessons/${id}/lesson.json`]();
}

const outlineFiles = import.meta.glob('../../lessons/*/lesson.json', {
  query: '?outline',
  import: 'default',
});
/**
 * @param {string} id
 * @returns {Promise<object>} the lesson's lesson.json without its exercises' contents, each exercise only its id and
 *   step (web/content/prose-build.js, lessonOutline): what the lesson and home pages need before an exercise opens
 */
export function loadLessonOutline(id) {
  return outlineFiles[`../../lessons/${id}/lesson.json`]();
}

/**
 * A lesson's prose in one language, as HTML.
 * @param {string} id
 * @param {'fr'|'en'} lang
 * @returns {Promise<{ summaryHtml: string, introHtml: string,
 *   sections: { id: string, title: string, titleHtml: string, html: string }[] }>}
 */
export async function loadProse(id, lang) {
  const load = proseFiles[`../../lessons/${id}/${lang}.md`];
  return load ? load() : { summaryHtml: '', introHtml: '', sections: [] };
}

/**
 * What the home page shows of a lesson in one language: its summary as HTML and its steps' titles (as written).
 * @param {string} id
 * @param {'fr'|'en'} lang
 * @returns {Promise<{ summaryHtml: string, stepTitles: Record<string, string> }>}
 */
export async function loadCard(id, lang) {
  const load = cardFiles[`../../lessons/${id}/${lang}.md`];
  return load ? load() : { summaryHtml: '', stepTitles: {} };
}

/**
 * The code view of a step, if it has one.
 * @param {string} id lesson id
 * @param {{ id: string, code?: boolean|string }} step
 * @returns {Promise<string|null>} the C++ source
 */
export async function loadCode(id, step) {
  const load = hasCode(id, step) ? codeFiles[codePath(id, step)] : null;
  return load ? load() : null;
}

const codePath = (id, step) =>
  `../../lessons/${id}/code/${typeof step.code === 'string' ? step.code : `${step.id}.cpp`}`;

/**
 * Whether a step has a code view, known without loading it (the page fetches the code when the view opens).
 * @param {string} id lesson id
 * @param {{ id: string, code?: boolean|string }} step
 * @returns {boolean}
 */
export function hasCode(id, step) {
  return step.code !== false && Object.hasOwn(codeFiles, codePath(id, step));
}
