/**
 * The submission file a student exports from the site and hands in through the LMS
 * (docs/submissions.md). It carries answers, never trusted scores: the grader regrades every
 * attempt from the raw answer and the student's seed with the same core.
 */

export const SUBMISSION_FORMAT = 'mouvements-3d/submission';
export const SUBMISSION_VERSION = 1;

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const isText = (v, max = 200) => typeof v === 'string' && v.length > 0 && v.length <= max;
const isDate = (v) => typeof v === 'string' && !Number.isNaN(Date.parse(v));

/**
 * Checks a parsed submission's shape.
 * @returns {{ ok: true, submission: object } | { ok: false, reason: string }}
 */
export function validateSubmission(value) {
  const fail = (reason) => ({ ok: false, reason });
  if (!isObject(value)) return fail('not a submission (expected a JSON object)');
  if (value.format !== SUBMISSION_FORMAT)
    return fail(`not a submission file (format is not "${SUBMISSION_FORMAT}")`);
  if (value.version !== SUBMISSION_VERSION)
    return fail(
      `unsupported submission version ${JSON.stringify(value.version)} (this grader reads ${SUBMISSION_VERSION})`,
    );
  if (!isText(value.courseId)) return fail('missing course id');
  if (!isObject(value.student) || !isText(value.student.id)) return fail('missing student id');
  if (value.student.name !== undefined && typeof value.student.name !== 'string')
    return fail('student name is not text');
  if (value.student.anonymous !== undefined && typeof value.student.anonymous !== 'boolean')
    return fail('student.anonymous is not true or false');
  if (!isDate(value.exportedAt)) return fail('missing or invalid exportedAt date');
  if (!Array.isArray(value.exercises)) return fail('missing exercises list');
  for (const [i, ex] of value.exercises.entries()) {
    const where = `exercises[${i}]`;
    if (!isObject(ex) || !isText(ex.lessonId) || !isText(ex.exerciseId))
      return fail(`${where}: missing lesson or exercise id`);
    if (!Array.isArray(ex.attempts)) return fail(`${where}: attempts is not a list`);
    if (ex.attempts.length > 1000) return fail(`${where}: too many attempts (${ex.attempts.length})`);
    for (const [j, at] of ex.attempts.entries()) {
      if (!isObject(at) || !isObject(at.submission))
        return fail(`${where}.attempts[${j}]: missing the answer`);
      if (at.at !== undefined && !isDate(at.at)) return fail(`${where}.attempts[${j}]: invalid date`);
    }
    if (ex.solutionShownAt !== undefined && !isDate(ex.solutionShownAt))
      return fail(`${where}: invalid solutionShownAt date`);
  }
  if (value.practice !== undefined && !Array.isArray(value.practice)) return fail('practice is not a list');
  if (value.history !== undefined) {
    const h = value.history;
    if (!isObject(h) || !Number.isInteger(h.gradedAttempts) || h.gradedAttempts < 0)
      return fail('history.gradedAttempts is not a count');
    if (!Array.isArray(h.resets) || !h.resets.every(isDate))
      return fail('history.resets is not a list of dates');
  }
  return { ok: true, submission: value };
}

/**
 * Builds a submission from what the site saved (used by the site's export and by the tests).
 * @param {{ courseId: string, student: { id: string, name?: string, email?: string, anonymous?: boolean },
 *   appVersion: string, coreVersion: string, exercises: { lessonId: string, exerciseId: string,
 *   attempts: { submission: object, at: string }[], solutionShownAt?: string }[],
 *   practice?: object[], history?: { gradedAttempts: number, resets: string[] }, now?: Date }} data
 */
export function makeSubmission({
  courseId,
  student,
  appVersion,
  coreVersion,
  exercises,
  practice,
  history,
  now = new Date(),
}) {
  return {
    format: SUBMISSION_FORMAT,
    version: SUBMISSION_VERSION,
    courseId,
    student: {
      id: student.id,
      ...(student.name ? { name: student.name } : {}),
      ...(student.email ? { email: student.email } : {}),
      ...(student.anonymous ? { anonymous: true } : {}),
    },
    app: { version: appVersion },
    core: { version: coreVersion },
    exportedAt: now.toISOString(),
    exercises,
    ...(practice?.length ? { practice } : {}),
    ...(history ? { history } : {}),
  };
}
