/**
 * The shape of everything the course saves in the browser, its version, and how older versions are brought up to
 * date. Pure functions (no localStorage here) so node tests can run them.
 *
 * Version 1:
 * {
 *   format: 'mouvements-3d-state', schema: 1,
 *   settings: { lang: 'fr' | 'en' | null },          // null: follow the browser
 *   lastLesson: string | null,                        // the lesson to resume from the home page
 *   lessons: { [lessonId]: {
 *     lastStep: string | null,                        // the step last read (resume point)
 *     understood: string[],                           // step ids the student marked as understood
 *     widgets: { [stepId/index]: object },            // each widget's own saved controls (angles in degrees)
 *     answers: { [exerciseId]: unknown },             // for the exercise engine
 *     updatedAt: number                               // ms since the epoch
 *   } }
 * }
 */

export const STATE_FORMAT = 'mouvements-3d-state';
export const STATE_SCHEMA_VERSION = 1;

/**
 * Upgrades, keyed by the version they upgrade FROM: MIGRATIONS[n](state of version n) → state of version n + 1.
 * Version 1 is the first: none yet. Add one here (and bump STATE_SCHEMA_VERSION) whenever the shape changes.
 * @type {Record<number, (state: any) => any>}
 */
export const MIGRATIONS = {};

/** @returns {object} the state of a student who has done nothing yet */
export function emptyState() {
  return {
    format: STATE_FORMAT,
    schema: STATE_SCHEMA_VERSION,
    settings: { lang: null },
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
    if (typeof lesson.updatedAt !== 'number' || !Number.isFinite(lesson.updatedAt))
      problems.push(`${where}.updatedAt is not a number`);
  }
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
