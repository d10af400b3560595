/**
 * The words of a grade. The core returns codes only (docs/exercises.md); what they mean, in French and English, is
 * lesson data: lessons/misconceptions.json. This module puts the two together, for the exercise panel and for the
 * instructor's grader alike, so it touches no DOM and imports no file: the caller hands it the table
 * (the page through vite's JSON import, node with `JSON.parse(readFileSync('lessons/misconceptions.json'))`).
 */

/**
 * @typedef {{ fr: string, en: string }} Words
 * @typedef {Words & { byKind?: Record<string, Words>, noField?: Words }} Entry
 * @typedef {{ misconceptions: Record<string, Entry>, invalid: Record<string, Entry> }} FeedbackTable
 * @typedef {{ status: 'invalid', code: string, field: number }
 *   | { status: 'graded', correct: boolean, score: number, misconception: string | null }} GradeResult
 */

/**
 * What a result is, for the student: right, partly right (a misconception the lesson gives credit for), wrong,
 * or not an answer at all.
 * @param {GradeResult} result
 * @returns {'correct'|'partial'|'wrong'|'invalid'}
 */
export function verdictOf(result) {
  if (result.status === 'invalid') return 'invalid';
  if (result.correct) return 'correct';
  return result.score > 0 ? 'partial' : 'wrong';
}

/**
 * The explanation of one code, worded for the kind where the table has a special wording.
 * @param {FeedbackTable} table
 * @param {'misconceptions'|'invalid'} section
 * @param {string} code
 * @param {{ kind?: string, field?: number }} [context]
 * @returns {Words | null} null when the table does not know the code
 */
export function wordsFor(table, section, code, { kind, field } = {}) {
  const entry = Object.hasOwn(table[section] ?? {}, code) ? table[section][code] : null;
  if (!entry) return null;
  let words = entry;
  if (kind && entry.byKind && Object.hasOwn(entry.byKind, kind)) words = entry.byKind[kind];
  else if (field !== undefined && field < 0 && entry.noField) words = entry.noField;
  return { fr: words.fr, en: words.en };
}

/**
 * A grade result with its words attached: `verdict` and `explanation` ({fr, en}, or null for a right answer or a
 * wrong one the core has no name for). The result's own fields are kept as they are.
 * @param {FeedbackTable} table
 * @param {GradeResult} result from core.exercises.grade
 * @param {string} [kind] the exercise kind (some codes are worded per kind)
 * @returns {GradeResult & { verdict: string, explanation: Words | null }}
 */
export function attachFeedback(table, result, kind) {
  const verdict = verdictOf(result);
  let explanation = null;
  if (verdict === 'invalid') explanation = wordsFor(table, 'invalid', result.code, { field: result.field });
  else if (result.misconception)
    explanation = wordsFor(table, 'misconceptions', result.misconception, { kind });
  return { ...result, verdict, explanation };
}

/**
 * Every code the table words, per section (for checks and for the instructor's report).
 * @param {FeedbackTable} table
 * @returns {{ misconceptions: string[], invalid: string[] }}
 */
export function knownCodes(table) {
  return { misconceptions: Object.keys(table.misconceptions), invalid: Object.keys(table.invalid) };
}
