import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/** The course data as the e2e tests need it: which lessons are ready, and where each widget is used. */

const lessonsDir = fileURLToPath(new URL('../../lessons/', import.meta.url));
export const manifest = JSON.parse(readFileSync(`${lessonsDir}manifest.json`, 'utf8'));

/** @returns {{ id: string, lesson: object }[]} the ready lessons that have their lesson.json */
export function readyLessons() {
  return manifest.lessons
    .filter((l) => l.status === 'ready' && existsSync(`${lessonsDir}${l.id}/lesson.json`))
    .map((l) => ({ id: l.id, lesson: JSON.parse(readFileSync(`${lessonsDir}${l.id}/lesson.json`, 'utf8')) }));
}

/**
 * The first place a lesson uses `widget`.
 * @param {string} widget
 * @returns {{ lessonId: string, stepId: string, index: number } | null}
 */
export function findWidget(widget) {
  for (const { id, lesson } of readyLessons()) {
    for (const step of lesson.steps) {
      const index = (step.widgets ?? []).findIndex((w) => w.widget === widget);
      if (index >= 0) return { lessonId: id, stepId: step.id, index };
    }
  }
  return null;
}

/** @param {string} baseUrl @param {string} lessonId @param {string} [stepId] */
export const lessonAddress = (baseUrl, lessonId, stepId) =>
  `${baseUrl}lesson.html?id=${lessonId}${stepId ? `#${stepId}` : ''}`;
