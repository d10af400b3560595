/**
 * The exercises part of a student's submission file (docs/submissions.md), read from their saved state: every
 * graded attempt's raw answer (what the panel sent to the core) and its time, when the solution was shown, the work
 * kept as practice and the ledger's count of graded attempts and resets. Scores and misconception codes stay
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
    for (const exerciseId of new Set([
      ...Object.keys(lesson.answers ?? {}),
      ...Object.keys(lesson.others ?? {}),
    ])) {
      // the current record, or the one kept for this id while another id worked in this browser
      const current = lesson.answers?.[exerciseId];
      const record =
        current?.studentId === studentId
          ? current
          : lesson.others?.[exerciseId]?.find((r) => r.studentId === studentId);
      if (!record || record.attempts.length === 0) continue;
      exercises.push({
        lessonId,
        exerciseId,
        attempts: attemptsOf(record),
        // when the worked solution was first shown: the grader does not count an attempt made after it
        ...(typeof record.solutionShownAt === 'number'
          ? { solutionShownAt: new Date(record.solutionShownAt).toISOString() }
          : {}),
      });
    }
  return exercises;
}

const attemptsOf = (record) =>
  record.attempts.map((a) => ({ submission: submissionOf(a), at: new Date(a.at).toISOString() }));

/**
 * The work kept as practice (answers given under the anonymous id to another variant, docs/site.md): exported so
 * that the file shows it, never graded.
 * @param {object} state
 * @returns {{ lessonId: string, exerciseId: string, answeredAs: string, attempts: object[] }[]}
 */
export function practiceExercises(state) {
  const kept = [];
  for (const [lessonId, lesson] of Object.entries(state.lessons ?? {}))
    for (const [exerciseId, records] of Object.entries(lesson.practice ?? {}))
      for (const record of records)
        if (record.attempts.length)
          kept.push({ lessonId, exerciseId, answeredAs: record.studentId, attempts: attemptsOf(record) });
  return kept;
}

/**
 * What the ledger of this browser knows of a student id (web/state/schema.js): how many graded attempts were made
 * under it, and when the progress was erased or replaced. The grader compares it with the attempts in the file.
 * @param {object} state
 * @param {string} studentId
 * @returns {{ gradedAttempts: number, resets: string[] }}
 */
export function historyOf(state, studentId) {
  const entry = state.ledger?.[studentId] ?? { attempts: [], resets: [] };
  return {
    gradedAttempts: entry.attempts.length,
    resets: entry.resets.map((at) => new Date(at).toISOString()),
  };
}
