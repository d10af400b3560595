/**
 * Regrades one submission with the exercise engine (web/core/exercise-engine.js): every attempt from its raw answer and the student's seed
 * for attempt 0 (the graded variant), exactly as the page graded it. An exercise scores the best of
 * its first `attempts` graded attempts; invalid input never counted in the page and does not here.
 * Honest records (docs/submissions.md): an attempt made after the worked solution was shown does not count and is
 * reported; the file's history (the browser's ledger) says how many graded attempts were made under the id and
 * when the progress was erased, and the attempts it holds fewer than that are reported as missing. Which attempts
 * count, in which order, and what is flagged about their dates: attempts.js.
 */

import { CLOCK_DRIFT_MS, orderedAttempts, parseDate } from './attempts.js';

/**
 * @param {import('../core/exercise-engine').ExerciseEngine} engine
 * @param {ReturnType<import('./course.js').courseDefinition>} course
 * @param {object} submission a validated submission
 * @param {{ now?: number }} [options] now: the grading time (ms), for future dates
 */
export function gradeSubmission(engine, course, submission, { now = Date.now() } = {}) {
  // An exercise listed twice is one exercise (attempts.js): its entries are graded together.
  const byKey = new Map();
  for (const ex of submission.exercises) {
    const key = `${ex.lessonId}/${ex.exerciseId}`;
    byKey.set(key, [...(byKey.get(key) ?? []), ex]);
  }
  const studentId = submission.student.id;
  const results = course.exercises.map((ex) => {
    const taken = orderedAttempts(byKey.get(ex.key) ?? [], now);
    const seed = engine.deriveSeed(course.id, studentId, ex.key, 0);
    const graded = [];
    let afterSolution = 0;
    for (const attempt of taken.attempts) {
      if (attempt.afterSolution) {
        afterSolution += 1;
        continue;
      }
      if (graded.length >= ex.attempts) break;
      const r = engine.grade(ex.kind, ex.params, seed, attempt.submission, ex.partialCredit);
      if (r.status === 'graded') graded.push(r);
    }
    const best = graded.reduce((m, r) => Math.max(m, r.score), 0);
    return {
      key: ex.key,
      lessonId: ex.lessonId,
      exerciseId: ex.exerciseId,
      points: ex.points,
      fraction: best,
      earned: best * ex.points,
      attemptsGraded: graded.length,
      correct: graded.some((r) => r.correct),
      misconceptions: graded.map((r) => r.misconception).filter(Boolean),
      solutionShownAt: taken.solutionShownAt,
      attemptsAfterSolution: afterSolution,
      copies: taken.copies,
      undatedAttempts: taken.undated,
      futureAttempts: taken.future,
    };
  });
  const inFile = submission.exercises.reduce((n, ex) => n + ex.attempts.length, 0);
  const history = submission.history ?? null;
  const total = results.reduce((s, r) => s + r.earned, 0);
  const exported = Number.isNaN(parseDate(submission.exportedAt)) ? null : parseDate(submission.exportedAt);
  const max = results.reduce((s, r) => s + r.points, 0);
  return {
    studentId,
    name: submission.student.name ?? '',
    email: submission.student.email ?? '',
    username: submission.student.username ?? '',
    total,
    max,
    results,
    exportedAtTime: exported,
    futureExport: exported !== null && exported > now + CLOCK_DRIFT_MS,
    // null when the file has no history (exported before the ledger existed)
    resets: history ? history.resets : null,
    attemptsMissing: history ? Math.max(0, history.gradedAttempts - inFile) : null,
  };
}
