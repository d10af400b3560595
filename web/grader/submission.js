/**
 * The submission file a student exports from the site and hands in through the LMS
 * (docs/submissions.md). It carries answers, never trusted scores: the grader regrades every
 * attempt from the raw answer and the student's seed with the same core.
 */

import { reason } from './messages.js';

export const SUBMISSION_FORMAT = 'mouvements-3d/submission';
export const SUBMISSION_VERSION = 1;

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/** What a value is, as a reason's word (web/grader/messages.js, grader.type.*). */
function typeOf(v) {
  if (v === null) return reason('type.null');
  if (Array.isArray(v)) return reason('type.list');
  if (typeof v === 'string')
    return v.length === 0 ? reason('type.empty-text') : reason('type.long-text', { length: v.length });
  if (typeof v === 'number') return reason('type.number');
  if (typeof v === 'boolean') return reason('type.boolean');
  return reason('type.object');
}

/**
 * Checks a parsed submission's shape, strictly: a field of the wrong type (an email that is a number, an id that
 * is a list) rejects the file with a reason that names the field, what it should be and what it is. Dates must be
 * text; whether they can be read is the grader's question (attempts.js flags an unreadable or future date), except
 * `solutionShownAt`, which decides what counts and is refused when unreadable.
 * @returns {{ ok: true, submission: object } | { ok: false, reason: { code: string, params: object } }}
 */
export function validateSubmission(value) {
  const fail = (code, params) => ({ ok: false, reason: reason(code, params) });
  const wrong = (field, expected, v) => fail('sub.wrong-type', { field, expected, actual: typeOf(v) });
  /** a required text field; its reason, or null when it is fine */
  const text = (field, v, max = 200) => {
    if (v === undefined) return fail('sub.missing', { field });
    if (typeof v !== 'string' || v.length === 0 || v.length > max)
      return wrong(field, reason('type.text', { max }), v);
    return null;
  };
  const optionalText = (field, v, max = 200) => (v === undefined ? null : text(field, v, max));

  if (!isObject(value)) return fail('sub.not-object');
  if (value.format !== SUBMISSION_FORMAT) return fail('sub.format', { format: SUBMISSION_FORMAT });
  if (value.version !== SUBMISSION_VERSION)
    return fail('sub.version', {
      version: JSON.stringify(value.version) ?? 'none',
      supported: SUBMISSION_VERSION,
    });
  const student = value.student;
  const problem =
    text('courseId', value.courseId) ??
    (student === undefined ? fail('sub.missing', { field: 'student' }) : null) ??
    (!isObject(student) ? wrong('student', reason('type.object'), student) : null) ??
    text('student.id', student.id, 200) ??
    (student.name !== undefined && (typeof student.name !== 'string' || student.name.length > 200)
      ? wrong('student.name', reason('type.optional-text'), student.name)
      : null) ??
    optionalText('student.email', student.email) ??
    optionalText('student.username', student.username) ??
    (student.anonymous !== undefined && typeof student.anonymous !== 'boolean'
      ? wrong('student.anonymous', reason('type.boolean'), student.anonymous)
      : null) ??
    text('exportedAt', value.exportedAt, 64);
  if (problem) return problem;
  if (!Array.isArray(value.exercises))
    return value.exercises === undefined
      ? fail('sub.missing', { field: 'exercises' })
      : wrong('exercises', reason('type.list'), value.exercises);
  for (const [i, ex] of value.exercises.entries()) {
    const where = `exercises[${i}]`;
    if (!isObject(ex)) return wrong(where, reason('type.object'), ex);
    const idProblem = text(`${where}.lessonId`, ex.lessonId) ?? text(`${where}.exerciseId`, ex.exerciseId);
    if (idProblem) return idProblem;
    if (!Array.isArray(ex.attempts)) return wrong(`${where}.attempts`, reason('type.list'), ex.attempts);
    if (ex.attempts.length > 1000) return fail('sub.too-many-attempts', { where, count: ex.attempts.length });
    for (const [j, at] of ex.attempts.entries()) {
      const here = `${where}.attempts[${j}]`;
      if (!isObject(at)) return wrong(here, reason('type.object'), at);
      if (!isObject(at.submission)) return wrong(`${here}.submission`, reason('type.object'), at.submission);
      if (at.at !== undefined && typeof at.at !== 'string')
        return wrong(`${here}.at`, reason('type.string'), at.at);
    }
    if (ex.solutionShownAt !== undefined) {
      if (typeof ex.solutionShownAt !== 'string')
        return wrong(`${where}.solutionShownAt`, reason('type.string'), ex.solutionShownAt);
      if (Number.isNaN(Date.parse(ex.solutionShownAt)))
        return fail('sub.bad-date', {
          field: `${where}.solutionShownAt`,
          value: ex.solutionShownAt.slice(0, 40),
        });
    }
  }
  if (value.practice !== undefined && !Array.isArray(value.practice))
    return wrong('practice', reason('type.list'), value.practice);
  if (value.history !== undefined) {
    const h = value.history;
    if (!isObject(h)) return wrong('history', reason('type.object'), h);
    if (!Number.isInteger(h.gradedAttempts) || h.gradedAttempts < 0)
      return wrong('history.gradedAttempts', reason('type.count'), h.gradedAttempts);
    if (
      !Array.isArray(h.resets) ||
      !h.resets.every((d) => typeof d === 'string' && !Number.isNaN(Date.parse(d)))
    )
      return wrong('history.resets', reason('type.date-list'), h.resets);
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
