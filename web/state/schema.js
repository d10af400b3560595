/**
 * The shape of everything the course saves in the browser, its version, and how older versions are brought up to
 * date. Pure functions (no localStorage here) so node tests can run them.
 *
 * Version 2 (version 1 had no `student`, and `answers` was an empty placeholder):
 * {
 *   format: 'mouvements-3d-state', schema: 2,
 *   settings: { lang: 'fr' | 'en' | null },          // null: follow the browser
 *   student: {                                        // who the exercise variants are made for
 *     id: string | null, name: string | null,         //   what the student typed once (null: not yet)
 *     localId: string | null                          //   an anonymous id of this browser until then
 *   },
 *   lastLesson: string | null,                        // the lesson to resume from the home page
 *   lessons: { [lessonId]: {
 *     lastStep: string | null,                        // the step last read (resume point)
 *     understood: string[],                           // step ids the student marked as understood
 *     widgets: { [stepId/index]: object },            // each widget's own saved controls (angles in degrees)
 *     answers: { [exerciseId]: ExerciseRecord },      // the graded record of each exercise
 *     practice?: { [exerciseId]: ExerciseRecord[] },  // work kept as practice: answers given under the anonymous
 *                                                     //   id to another variant than the student's (docs/site.md)
 *     others?: { [exerciseId]: ExerciseRecord[] },    // the graded records of the other student ids entered in this
 *                                                     //   browser, one per id, kept while another id works (and
 *                                                     //   back in `answers` when that id is entered again)
 *     updatedAt: number                               // ms since the epoch
 *   } },
 *   ledger?: { [studentId]: {                         // what "Erase everything" and an import never remove:
 *     attempts: number[],                             //   the time of every graded attempt made under that id
 *     resets: number[]                                //   when the progress was erased or replaced by an import
 *   } }
 * }
 * ExerciseRecord (the raw text typed, never a trusted score: the grader regrades from it):
 * {
 *   studentId: string,                                // the id the variant (attempt 0) was derived from
 *   draft: { fields: string[], choice?: string, order?: string[] },   // what the inputs hold now
 *   attempts: [{ at: number, fields: string[], choice?: string, order?: string[],
 *                correct: boolean, score: number, misconception: string | null }],  // graded ones only
 *   hintsShown: number, solutionShown: boolean,
 *   solutionShownAt?: number | null,                  // when the worked solution was first shown (ms)
 *   carriedFrom?: string                              // the anonymous id its answers were given under, if any
 * }
 * The optional parts came after version 2 without changing its shape for older files: a file without them reads
 * as before (no ledger yet, no practice, solution time unknown).
 */

export const STATE_FORMAT = 'mouvements-3d-state';
export const STATE_SCHEMA_VERSION = 2;

/**
 * Upgrades, keyed by the version they upgrade FROM: MIGRATIONS[n](state of version n) → state of version n + 1.
 * Add one here (and bump STATE_SCHEMA_VERSION) whenever the shape changes.
 * @type {Record<number, (state: any) => any>}
 */
export const MIGRATIONS = {
  // 1 → 2: the student's identity appears; `answers` gets its shape. Version 1 never wrote an answer, so any entry
  // that does not already have the new shape is dropped rather than guessed at.
  1: (state) => ({
    ...state,
    student: { id: null, name: null, localId: null },
    lessons: Object.fromEntries(
      Object.entries(state.lessons ?? {}).map(([id, lesson]) => [
        id,
        isPlainObject(lesson) && isPlainObject(lesson.answers)
          ? {
              ...lesson,
              answers: Object.fromEntries(
                Object.entries(lesson.answers).filter(([, record]) => recordProblems(record).length === 0),
              ),
            }
          : lesson,
      ]),
    ),
  }),
};

/** @returns {object} the state of a student who has done nothing yet */
export function emptyState() {
  return {
    format: STATE_FORMAT,
    schema: STATE_SCHEMA_VERSION,
    settings: { lang: null },
    student: { id: null, name: null, localId: null },
    lastLesson: null,
    lessons: {},
  };
}

/** @returns {object} the saved record of one lesson before any visit */
export function emptyLessonState() {
  return { lastStep: null, understood: [], widgets: {}, answers: {}, updatedAt: 0 };
}

const isPlainObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const isId = (v) => typeof v === 'string' && /^[a-z0-9]+(-[a-z0-9]+)*$/.test(v);
const isStringList = (v) => Array.isArray(v) && v.every((x) => typeof x === 'string');
const isTime = (v) => typeof v === 'number' && Number.isFinite(v);
const isNullableText = (v) => v === null || (typeof v === 'string' && v.length <= 200);

/** What a submission's raw parts must be: text fields, and a choice or an order where the answer has one. */
function submissionProblems(s) {
  const problems = [];
  if (!isStringList(s.fields)) problems.push('fields is not a list of texts');
  if (s.choice !== undefined && typeof s.choice !== 'string') problems.push('choice is not a text');
  if (s.order !== undefined && !isStringList(s.order)) problems.push('order is not a list of texts');
  return problems;
}

/**
 * What is wrong with one exercise record (see ExerciseRecord above).
 * @param {unknown} record
 * @returns {string[]}
 */
export function recordProblems(record) {
  if (!isPlainObject(record)) return ['is not an object'];
  const problems = [];
  if (typeof record.studentId !== 'string' || record.studentId.length === 0)
    problems.push('studentId is not a text');
  if (!isPlainObject(record.draft)) problems.push('draft is not an object');
  else problems.push(...submissionProblems(record.draft).map((p) => `draft.${p}`));
  if (!Array.isArray(record.attempts)) problems.push('attempts is not a list');
  else
    record.attempts.forEach((a, i) => {
      if (!isPlainObject(a)) return problems.push(`attempts[${i}] is not an object`);
      problems.push(...submissionProblems(a).map((p) => `attempts[${i}].${p}`));
      if (!isTime(a.at)) problems.push(`attempts[${i}].at is not a time`);
      if (typeof a.correct !== 'boolean') problems.push(`attempts[${i}].correct is not true or false`);
      if (typeof a.score !== 'number' || !(a.score >= 0 && a.score <= 1))
        problems.push(`attempts[${i}].score is not in [0, 1]`);
      if (a.misconception !== null && typeof a.misconception !== 'string')
        problems.push(`attempts[${i}].misconception is not a code`);
    });
  if (!Number.isInteger(record.hintsShown) || record.hintsShown < 0)
    problems.push('hintsShown is not a count');
  if (typeof record.solutionShown !== 'boolean') problems.push('solutionShown is not true or false');
  if (
    record.solutionShownAt !== undefined &&
    record.solutionShownAt !== null &&
    !isTime(record.solutionShownAt)
  )
    problems.push('solutionShownAt is not a time');
  if (record.carriedFrom !== undefined && !isNullableText(record.carriedFrom))
    problems.push('carriedFrom is not a text');
  return problems;
}

/** What is wrong with the ledger of graded attempts and resets (see above). */
function ledgerProblems(ledger) {
  if (!isPlainObject(ledger)) return ['ledger is not an object'];
  const problems = [];
  for (const [id, entry] of Object.entries(ledger)) {
    if (!isPlainObject(entry)) {
      problems.push(`ledger.${id} is not an object`);
      continue;
    }
    for (const list of ['attempts', 'resets'])
      if (!Array.isArray(entry[list]) || !entry[list].every(isTime))
        problems.push(`ledger.${id}.${list} is not a list of times`);
  }
  return problems;
}

/**
 * What is wrong with a state of the CURRENT version (empty list: nothing).
 * @param {unknown} state
 * @returns {string[]} one English sentence per problem (shown to the student on a refused import)
 */
export function stateProblems(state) {
  const problems = [];
  if (!isPlainObject(state)) return ['the content is not an object'];
  if (state.format !== STATE_FORMAT) problems.push(`format is not "${STATE_FORMAT}"`);
  if (state.schema !== STATE_SCHEMA_VERSION) problems.push(`schema version is not ${STATE_SCHEMA_VERSION}`);
  if (!isPlainObject(state.settings)) problems.push('settings is missing');
  else if (![null, 'fr', 'en'].includes(state.settings.lang))
    problems.push('settings.lang is not fr, en or null');
  if (!isPlainObject(state.student)) problems.push('student is missing');
  else if (!['id', 'name', 'localId'].every((key) => isNullableText(state.student[key])))
    problems.push('student.id, name and localId are not texts or null');
  if (state.lastLesson !== null && !isId(state.lastLesson)) problems.push('lastLesson is not a lesson id');
  if (!isPlainObject(state.lessons)) return [...problems, 'lessons is missing'];
  for (const [id, lesson] of Object.entries(state.lessons)) {
    const where = `lessons.${id}`;
    if (!isId(id)) problems.push(`${where}: not a lesson id`);
    if (!isPlainObject(lesson)) {
      problems.push(`${where} is not an object`);
      continue;
    }
    if (lesson.lastStep !== null && !isId(lesson.lastStep))
      problems.push(`${where}.lastStep is not a step id`);
    if (!Array.isArray(lesson.understood) || !lesson.understood.every(isId))
      problems.push(`${where}.understood is not a list of step ids`);
    if (!isPlainObject(lesson.widgets) || !Object.values(lesson.widgets).every(isPlainObject))
      problems.push(`${where}.widgets is not a map of objects`);
    if (!isPlainObject(lesson.answers)) problems.push(`${where}.answers is not an object`);
    else
      for (const [exerciseId, record] of Object.entries(lesson.answers)) {
        if (!isId(exerciseId)) problems.push(`${where}.answers.${exerciseId}: not an exercise id`);
        problems.push(...recordProblems(record).map((p) => `${where}.answers.${exerciseId} ${p}`));
      }
    if (lesson.practice !== undefined) {
      if (!isPlainObject(lesson.practice)) problems.push(`${where}.practice is not an object`);
      else
        for (const [exerciseId, kept] of Object.entries(lesson.practice)) {
          if (!Array.isArray(kept)) problems.push(`${where}.practice.${exerciseId} is not a list`);
          else
            kept.forEach((record, i) =>
              problems.push(
                ...recordProblems(record).map((p) => `${where}.practice.${exerciseId}[${i}] ${p}`),
              ),
            );
        }
    }
    if (lesson.others !== undefined) {
      if (!isPlainObject(lesson.others)) problems.push(`${where}.others is not an object`);
      else
        for (const [exerciseId, kept] of Object.entries(lesson.others)) {
          if (!Array.isArray(kept)) problems.push(`${where}.others.${exerciseId} is not a list`);
          else
            kept.forEach((record, i) =>
              problems.push(...recordProblems(record).map((p) => `${where}.others.${exerciseId}[${i}] ${p}`)),
            );
        }
    }
    if (typeof lesson.updatedAt !== 'number' || !Number.isFinite(lesson.updatedAt))
      problems.push(`${where}.updatedAt is not a number`);
  }
  if (state.ledger !== undefined) problems.push(...ledgerProblems(state.ledger));
  return problems;
}

/**
 * Brings a saved state of any known version up to the current one.
 * @param {unknown} raw the parsed JSON
 * @param {Record<number, (s: any) => any>} [migrations] the upgrade table (tests pass their own)
 * @param {number} [currentVersion]
 * @returns {{ state: object, problems: string[] }} problems is empty when the state can be used as is
 */
export function migrateState(raw, migrations = MIGRATIONS, currentVersion = STATE_SCHEMA_VERSION) {
  if (!isPlainObject(raw)) return { state: emptyState(), problems: ['the content is not an object'] };
  if (raw.format !== STATE_FORMAT)
    return { state: emptyState(), problems: [`format is not "${STATE_FORMAT}"`] };
  let state = structuredClone(raw);
  if (!Number.isInteger(state.schema) || state.schema < 1)
    return { state: emptyState(), problems: ['the schema version is missing'] };
  if (state.schema > currentVersion)
    return {
      state: emptyState(),
      problems: [
        `it was saved by a newer version of the course (schema ${state.schema} > ${currentVersion})`,
      ],
    };
  while (state.schema < currentVersion) {
    const upgrade = migrations[state.schema];
    if (!upgrade) return { state: emptyState(), problems: [`no migration from schema ${state.schema}`] };
    state = { ...upgrade(state), schema: state.schema + 1 };
  }
  const problems = currentVersion === STATE_SCHEMA_VERSION ? stateProblems(state) : [];
  return problems.length ? { state: emptyState(), problems } : { state, problems };
}
