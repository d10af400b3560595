import { STATE_FORMAT } from './schema.js';

/**
 * Why an imported file was refused, as a message key and its parameters (web/i18n/strings/state.js words them in
 * French and English): the store's problems are sentences for developers, in English; the student reads this.
 * Pure, so node tests can check every case.
 * @param {string} text the file's content
 * @param {string[]} problems what Store.importText returned (not empty)
 * @returns {{ key: string, params: Record<string, string|number> }}
 */
export function importRefusal(text, problems) {
  let raw;
  try {
    raw = JSON.parse(text);
  } catch {
    return { key: 'state.import.notJson', params: {} };
  }
  const format = raw && typeof raw === 'object' ? raw.format : undefined;
  if (format === 'mouvements-3d/submission') return { key: 'state.import.submission', params: {} };
  if (format === 'mouvements-3d/grades') return { key: 'state.import.grades', params: {} };
  if (format !== STATE_FORMAT) return { key: 'state.import.otherFile', params: {} };
  const newer = problems.find((p) => p.startsWith('it was saved by a newer version'));
  if (newer) return { key: 'state.import.newer', params: {} };
  // The content is damaged or was edited: how many problems, and the first as it is (a path in the file).
  return { key: 'state.import.broken', params: { count: problems.length, first: problems[0] ?? '' } };
}
