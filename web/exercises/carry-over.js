/**
 * No lost work (docs/site.md): what becomes of an exercise record made under the browser's anonymous id once the
 * student gives their own. The variant is the seed's (deriveSeed(course, student id, "<lesson>/<exercise>", 0)), so
 * the answers were given to the anonymous variant:
 *   - when the student's own variant is the very same (same values, same expected answer), the record is carried
 *     over: re-keyed to the student, each attempt regraded on the student's seed by the engine;
 *   - otherwise it is kept as practice beside the student's record (shown in the panel, exported as practice), never
 *     graded, never silently dropped.
 * Pure: the engine, the exercise and the record in, the decision out.
 */

/** The raw answer of an attempt, as the engine takes it. */
function submissionOf(attempt) {
  const submission = { fields: [...attempt.fields] };
  if (attempt.choice !== undefined) submission.choice = attempt.choice;
  if (attempt.order !== undefined) submission.order = [...attempt.order];
  return submission;
}

/**
 * @param {import('../core/exercise-engine').ExerciseEngine} engine
 * @param {{ courseId: string, lessonId: string, exercise: { id: string, kind: string, params?: object,
 *   partialCredit?: object }, record: object, toId: string }} options record: made under its own `studentId`
 *   (the anonymous one); toId: the student's id
 * @returns {{ outcome: 'carry', record: object } | { outcome: 'practice' }}
 */
export function settleAnonymousRecord(engine, { courseId, lessonId, exercise, record, toId }) {
  const key = `${lessonId}/${exercise.id}`;
  const params = exercise.params ?? {};
  const theirs = engine.generate(
    exercise.kind,
    params,
    engine.deriveSeed(courseId, record.studentId, key, 0),
  );
  const seed = engine.deriveSeed(courseId, toId, key, 0);
  const mine = engine.generate(exercise.kind, params, seed);
  if (JSON.stringify(theirs) !== JSON.stringify(mine)) return { outcome: 'practice' };
  const attempts = [];
  for (const attempt of record.attempts) {
    const r = engine.grade(exercise.kind, params, seed, submissionOf(attempt), exercise.partialCredit ?? {});
    if (r.status === 'graded')
      attempts.push({ ...attempt, correct: r.correct, score: r.score, misconception: r.misconception });
  }
  return { outcome: 'carry', record: { ...structuredClone(record), studentId: toId, attempts } };
}
