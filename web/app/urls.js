/**
 * Page addresses. A lesson is `lesson.html?id=<lesson-id>`, a step inside it `…#<step-id>`: plain files and a query,
 * so the built site works from any static server without rewrite rules.
 */

/** @param {string} lessonId @param {string|null} [stepId] @returns {string} a relative URL */
export function lessonUrl(lessonId, stepId = null) {
  return `./lesson.html?id=${encodeURIComponent(lessonId)}${stepId ? `#${encodeURIComponent(stepId)}` : ''}`;
}

/** @param {Location} location @returns {string|null} the lesson id of a lesson page's address */
export function lessonIdFromLocation(location) {
  return new URLSearchParams(location.search).get('id');
}
