/**
 * The attempts of one exercise as the grader takes them, so that editing a file cannot buy attempts:
 * - an exercise listed more than once in a file is one exercise: its attempts are merged, the limit holds over
 *   all of them, and the earliest `solutionShownAt` of the copies is the one that counts;
 * - attempts are taken in time order (dates parsed, never compared as text); an attempt whose date is missing or
 *   unreadable keeps its place in the file (it takes the time of the attempt before it) and is flagged;
 * - a date after the grading time (beyond a few minutes of clock drift) is flagged;
 * - an attempt after the solution was shown scores nothing, and neither does an undated one once the solution
 *   was shown (nothing says it came before).
 * Pure: the file's exercise entries in, the ordered attempts and what to flag out.
 */

/** Clocks of students' machines drift: a date up to this far ahead of the grader's is not called future. */
export const CLOCK_DRIFT_MS = 5 * 60 * 1000;

/** @param {unknown} text @returns {number} milliseconds, or NaN when it is not a readable date */
export function parseDate(text) {
  if (typeof text !== 'string' || text.length > 64) return Number.NaN;
  // ISO 8601 with a date at least (what the site writes); Date.parse alone also reads "1" or "Tuesday 3".
  if (!/^\d{4}-\d{2}-\d{2}([T ][\d:.]+(Z|[+-]\d{2}:?\d{2})?)?$/.test(text.trim())) return Number.NaN;
  return Date.parse(text.trim());
}

/**
 * @param {{ attempts: { submission: object, at?: string }[], solutionShownAt?: string }[]} entries every entry
 *   of the file for one exercise (usually one)
 * @param {number} now the grading time, ms
 * @returns {{ attempts: { submission: object, time: number, afterSolution: boolean }[], solutionShownAt: string|null,
 *   copies: number, undated: number, future: number }}
 */
export function orderedAttempts(entries, now) {
  let solutionShownAt = null;
  let shownAt = Infinity;
  for (const entry of entries) {
    const t = parseDate(entry.solutionShownAt);
    if (!Number.isNaN(t) && t < shownAt) ((shownAt = t), (solutionShownAt = entry.solutionShownAt));
  }
  let undated = 0;
  let future = 0;
  const all = [];
  for (const entry of entries) {
    let previous = -Infinity;
    for (const attempt of entry.attempts) {
      const parsed = parseDate(attempt.at);
      const dated = !Number.isNaN(parsed);
      if (!dated) undated += 1;
      else if (parsed > now + CLOCK_DRIFT_MS) future += 1;
      const time = dated ? parsed : previous;
      previous = time;
      all.push({
        submission: attempt.submission,
        time,
        afterSolution: shownAt !== Infinity && (!dated || parsed > shownAt),
        index: all.length,
      });
    }
  }
  // Stable: equal times keep the file's order.
  all.sort((a, b) => a.time - b.time || a.index - b.index);
  return {
    attempts: all.map(({ index: _i, ...a }) => a),
    solutionShownAt,
    copies: entries.length,
    undated,
    future,
  };
}
