/**
 * The exercises part of a student's submission file (docs/submissions.md), read from their saved state: every
 * graded attempt's raw answer (what the panel sent to the core) and its time. Scores and misconception codes stay
 * behind: the grader regrades every attempt itself. Pure, no DOM, so the site's export and node alike can use it.
 */

/** The raw answer of an attempt, as the core took it: fields, and a choice or an order where there was one. */
function submissionOf(attempt) {
  const submission = { fields: [...attempt.fields] };
  if (attempt.choice !== undefined) submission.choice = attempt.choice;
  if (attempt.order !== undefined) submission.order = [...attempt.order];
  return submission;
}

/**
 * @param {object} state the saved state (web/state/schema.js, schema 2)
 * @param {string} studentId the id the submission is for: records made under another id (an anonymous one, before
 *   the student gave theirs) answered other variants and are left out
 * @returns {{ lessonId: string, exerciseId: string, attempts: { submission: object, at: string }[] }[]}
 */
export function submittedExercises(state, studentId) {
  const exercises = [];
  for (const [lessonId, lesson] of Object.entries(state.lessons ?? {}))
    for (const [exerciseId, record] of Object.entries(lesson.answers ?? {})) {
      if (record.studentId !== studentId || record.attempts.length === 0) continue;
      exercises.push({
        lessonId,
        exerciseId,
        attempts: record.attempts.map((a) => ({
          submission: submissionOf(a),
          at: new Date(a.at).toISOString(),
        })),
      });
    }
  return exercises;
}
