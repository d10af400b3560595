import { courseLessons, isReady } from '../../app/course-data.js';
import { lessonUrl } from '../../app/urls.js';
import { pick, t } from '../../i18n/i18n.js';
import './lesson-pointer.css';

/**
 * A pointer from a widget to another lesson of the course (or to a step of this one): a link when that lesson is
 * ready, its title marked "coming soon" while it is not (coming lessons have no page yet). Titles come from
 * lessons/manifest.json, so a renamed lesson needs no change here.
 * @param {string} lessonId
 * @param {'fr'|'en'} lang
 * @param {string} [stepId]
 * @returns {HTMLElement} an <a> or a <span>
 */
export function lessonPointer(lessonId, lang, stepId) {
  const entry = courseLessons().find((l) => l.id === lessonId);
  const title = entry ? pick(entry.title, lang) : lessonId;
  if (entry && isReady(lessonId)) {
    const link = document.createElement('a');
    link.href = lessonUrl(lessonId, stepId);
    link.textContent = title;
    link.className = 'lesson-pointer';
    return link;
  }
  const span = document.createElement('span');
  span.className = 'lesson-pointer coming';
  span.textContent = `${title} (${t('home.coming', lang).toLowerCase()})`;
  return span;
}

/**
 * A link to a step of the page the widget is on.
 * @param {string} stepId
 * @param {string} text
 */
export function stepPointer(stepId, text) {
  const link = document.createElement('a');
  link.href = `#${stepId}`;
  link.textContent = text;
  link.className = 'lesson-pointer';
  return link;
}

/**
 * The element of one pointer as lesson.json gives it (web/widgets/prop-types.js, `pointer`): `{ lesson, step? }` to
 * another lesson (or a step of it), `{ step, text }` to a step of this page.
 * @param {{ lesson?: string, step?: string, text?: { fr: string, en: string } }} target
 * @param {'fr'|'en'} lang
 * @returns {HTMLElement}
 */
export function pointerTo(target, lang) {
  if (target.lesson) return lessonPointer(target.lesson, lang, target.step);
  return stepPointer(target.step ?? '', pick(target.text, lang) || target.step || '');
}

/**
 * Fills `element` with `lead`, then the pointers separated by commas; empties it when there are none.
 * @param {HTMLElement} element
 * @param {string} lead text before the pointers (already in `lang`)
 * @param {readonly object[]} targets pointers, as pointerTo takes them
 * @param {'fr'|'en'} lang
 */
export function showPointers(element, lead, targets, lang) {
  element.textContent = '';
  if (!targets?.length) return;
  element.append(`${lead} `);
  targets.forEach((target, i) => element.append(...(i ? [', '] : []), pointerTo(target, lang)));
}
