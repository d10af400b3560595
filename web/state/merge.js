/**
 * Merging two copies of one exercise record (schema.js, ExerciseRecord) made in two tabs of the same browser. Pure,
 * and idempotent: merge(merge(a, b), b) = merge(a, b), which the store relies on when it replays its queue.
 */

/** One attempt's identity: when it was made and what was handed in (two tabs never share a millisecond and text). */
const attemptKey = (attempt) =>
  JSON.stringify([attempt.at, attempt.fields, attempt.choice ?? null, attempt.order ?? null]);

/**
 * @param {object|undefined} stored the record as another tab may have left it
 * @param {object} ours this tab's record
 * @returns {object} ours, with every attempt of both (in time order), the most hints either showed, and the solution
 *   marked shown if either showed it. A record for another student id is replaced, not merged: its variant differs.
 */
export function mergeExerciseRecords(stored, ours) {
  if (!stored || stored.studentId !== ours.studentId) return ours;
  const attempts = new Map();
  for (const attempt of [...stored.attempts, ...ours.attempts]) attempts.set(attemptKey(attempt), attempt);
  return {
    ...stored,
    ...ours,
    attempts: [...attempts.values()].sort((a, b) => a.at - b.at),
    hintsShown: Math.max(stored.hintsShown, ours.hintsShown),
    solutionShown: stored.solutionShown || ours.solutionShown,
    // the first time either tab showed it (absent: not shown, or shown before times were kept)
    ...earliest(stored.solutionShownAt, ours.solutionShownAt),
  };
}

/** `{ solutionShownAt }`: the earlier of two optional times, or nothing when neither record has one. */
function earliest(a, b) {
  const times = [a, b].filter((x) => typeof x === 'number');
  return times.length ? { solutionShownAt: Math.min(...times) } : {};
}
