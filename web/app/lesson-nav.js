import { courseLessons, isReady } from './course-data.js';

/**
 * The lessons before and after `lessonId` in the course order. A neighbour that is not ready is returned as
 * `coming` (named, not linked: no placeholder pages).
 * @param {string} lessonId
 * @returns {{ index: number, prev: object|null, next: object|null }} index from 0; prev/next are manifest entries
 *   with `ready: boolean`
 */
export function neighbours(lessonId) {
  const lessons = courseLessons();
  const index = lessons.findIndex((l) => l.id === lessonId);
  const around = (i) => (lessons[i] ? { ...lessons[i], ready: isReady(lessons[i].id) } : null);
  let prev = null;
  for (let i = index - 1; i >= 0 && !prev; i--) if (isReady(lessons[i].id)) prev = around(i);
  return { index, prev, next: around(index + 1) };
}
