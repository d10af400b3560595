import manifest from '../../lessons/manifest.json';
import { splitSections } from '../content/sections.js';

/**
 * The course's data as the pages see it: the manifest (lesson order and status) and, loaded on demand, each ready
 * lesson's lesson.json, prose (fr.md, en.md) and code views. Vite bundles them from lessons/ as JSON and raw text, so
 * adding a lesson is adding a folder and a manifest entry.
 */

const lessonFiles = import.meta.glob('../../lessons/*/lesson.json', { import: 'default' });
const proseFiles = import.meta.glob('../../lessons/*/{fr,en}.md', { query: '?raw', import: 'default' });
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

/**
 * @param {string} id
 * @param {'fr'|'en'} lang
 * @returns {Promise<{ intro: string, sections: { id: string, title: string, body: string }[] }>}
 */
export async function loadProse(id, lang) {
  const load = proseFiles[`../../lessons/${id}/${lang}.md`];
  return splitSections(load ? await load() : '');
}

/**
 * The code view of a step, if it has one.
 * @param {string} id lesson id
 * @param {{ id: string, code?: boolean|string }} step
 * @returns {Promise<string|null>} the C++ source
 */
export async function loadCode(id, step) {
  if (step.code === false) return null;
  const file = typeof step.code === 'string' ? step.code : `${step.id}.cpp`;
  const load = codeFiles[`../../lessons/${id}/code/${file}`];
  return load ? load() : null;
}
