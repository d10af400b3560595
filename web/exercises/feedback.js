/**
 * The words of a grade. The core returns codes only (docs/exercises.md); what they mean, in French and English, is
 * lesson data: lessons/misconceptions.json for every code, and an exercise's own "feedback" in its lesson.json where
 * the general words would not fit it. This module puts the two together, for the exercise panel and for the
 * instructor's grader alike, so it touches no DOM: the caller hands it the table (the page through vite's JSON
 * import, node with `JSON.parse(readFileSync('lessons/misconceptions.json'))`). A box the number reader refused is
 * worded by the reader's own table (web/controls/number-reader/refusals.js): what it read and why.
 */
import { isReaderRefusal, refusalText } from '../controls/number-reader/refusals.js';

/**
 * @typedef {{ fr: string, en: string }} Words
 * @typedef {Words & { noField?: Words }} Entry
 * @typedef {{ misconceptions: Record<string, Entry>, invalid: Record<string, Entry> }} FeedbackTable
 * @typedef {Record<string, Words>} ExerciseFeedback an exercise's own wording of codes (lesson.json "feedback")
 * @typedef {{ status: 'invalid', code: string, field: number, fragment?: string, at?: number }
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
 * The explanation of one code: the exercise's own words where its lesson data has them ("feedback" in lesson.json,
 * for a misconception the general text would not fit), else the table's.
 * @param {FeedbackTable} table
 * @param {'misconceptions'|'invalid'} section
 * @param {string} code
 * @param {{ feedback?: ExerciseFeedback, field?: number }} [context]
 * @returns {Words | null} null when neither knows the code
 */
export function wordsFor(table, section, code, { feedback, field } = {}) {
  if (section === 'misconceptions' && feedback && Object.hasOwn(feedback, code))
    return { fr: feedback[code].fr, en: feedback[code].en };
  const entry = Object.hasOwn(table[section] ?? {}, code) ? table[section][code] : null;
  if (!entry) return null;
  const words = field !== undefined && field < 0 && entry.noField ? entry.noField : entry;
  return { fr: words.fr, en: words.en };
}

/**
 * A grade result with its words attached: `verdict` and `explanation` ({fr, en}, or null for a right answer or a
 * wrong one the core has no name for). The result's own fields are kept as they are.
 * @param {FeedbackTable} table
 * @param {GradeResult} result from the exercise engine's grade
 * @param {{ feedback?: ExerciseFeedback }} [exercise] the exercise (its lesson data may word some codes itself)
 * @param {{ fields?: unknown[] }} [submission] what was handed in: a refusal's words quote the box's text
 * @returns {GradeResult & { verdict: string, explanation: Words | null }}
 */
export function attachFeedback(table, result, exercise, submission) {
  const verdict = verdictOf(result);
  let explanation = null;
  // An empty box keeps the table's words (they have a variant for a choice left empty).
  if (verdict === 'invalid' && isReaderRefusal(result.code) && result.code !== 'empty') {
    const text = String(submission?.fields?.[result.field] ?? '').trim();
    explanation = refusalText({ code: result.code, fragment: result.fragment, text });
  } else if (verdict === 'invalid')
    explanation = wordsFor(table, 'invalid', result.code, { field: result.field });
  else if (result.misconception)
    explanation = wordsFor(table, 'misconceptions', result.misconception, { feedback: exercise?.feedback });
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
