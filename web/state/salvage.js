import {
  MIGRATIONS,
  STATE_FORMAT,
  STATE_SCHEMA_VERSION,
  emptyLessonState,
  emptyState,
  migrateState,
  recordProblems,
  stateProblems,
} from './schema.js';

/**
 * What a page makes of the text it finds in localStorage: as much of the student's progress as can be trusted.
 * An import is all or nothing (schema.js refuses a broken file and changes nothing); a page that opens cannot refuse,
 * so here a damaged state is repaired part by part: a lesson, an exercise record, a widget's value or a setting that
 * does not pass the schema's checks is dropped (or set to its empty value), and everything else is kept. The page
 * says what it kept and what it set aside (storage-notice.js); the store keeps the original text aside.
 *
 * @typedef {{
 *   status: 'empty' | 'ok' | 'repaired' | 'unreadable' | 'newer',
 *   state: object,
 *   dropped: string[],
 *   kept: { lessons: number, answers: number }
 * }} Salvage
 * empty: nothing saved yet; ok: read as saved; repaired: read, some parts dropped (listed); unreadable: nothing could
 * be used (not JSON, not a state of this course, no schema version); newer: saved by a newer version of the course,
 * which this page must neither read nor overwrite.
 */

const isPlainObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
/** The problems of one lesson record, checked by the schema itself on a state that holds only it. */
const lessonProblems = (id, lesson) => stateProblems({ ...emptyState(), lessons: { [id]: lesson } });

/**
 * @param {string|null} text what localStorage holds (null: nothing)
 * @returns {Salvage}
 */
export function salvageState(text) {
  const none = { lessons: 0, answers: 0 };
  const unreadable = (dropped) => ({ status: 'unreadable', state: emptyState(), dropped, kept: none });
  if (text === null) return { status: 'empty', state: emptyState(), dropped: [], kept: none };
  let raw;
  try {
    raw = JSON.parse(text);
  } catch {
    return unreadable(['the saved text is not JSON']);
  }
  if (
    isPlainObject(raw) &&
    raw.format === STATE_FORMAT &&
    Number.isInteger(raw.schema) &&
    raw.schema > STATE_SCHEMA_VERSION
  )
    return { status: 'newer', state: emptyState(), dropped: [], kept: none };
  let migrated;
  try {
    migrated = migrateState(raw);
  } catch (error) {
    // An upgrade met a shape it never expected: nothing of it can be trusted.
    return unreadable([`the upgrade of the saved state failed (${error?.message ?? error})`]);
  }
  const { state, problems } = migrated;
  if (!problems.length) return { status: 'ok', state, dropped: [], kept: counts(state) };
  const current = upgraded(raw);
  // Not a state of this course at a version this page knows: nothing to repair from.
  if (!current) return unreadable(problems);
  const repaired = repair(current);
  const left = stateProblems(repaired);
  if (left.length) return unreadable([...problems, ...left]);
  return { status: 'repaired', state: repaired, dropped: problems, kept: counts(repaired) };
}

/**
 * The raw state brought up to the current schema by the upgrades, its parts unchecked; null when its top level is not
 * a state of this course (not an object, another format, no version) or an upgrade fails on it.
 */
function upgraded(raw) {
  if (!isPlainObject(raw) || raw.format !== STATE_FORMAT) return null;
  if (!Number.isInteger(raw.schema) || raw.schema < 1 || raw.schema > STATE_SCHEMA_VERSION) return null;
  try {
    let state = structuredClone(raw);
    while (state.schema < STATE_SCHEMA_VERSION)
      state = { ...MIGRATIONS[state.schema](state), schema: state.schema + 1 };
    return isPlainObject(state) ? state : null;
  } catch {
    return null;
  }
}

/** Every part of a state that passes the schema, the rest at its empty value. */
function repair(raw) {
  const state = emptyState();
  if (isPlainObject(raw.settings) && ['fr', 'en', null].includes(raw.settings.lang))
    state.settings.lang = raw.settings.lang;
  if (isPlainObject(raw.student))
    for (const key of ['id', 'name', 'localId']) {
      const value = raw.student[key];
      if (value === null || (typeof value === 'string' && value.length <= 200)) state.student[key] = value;
    }
  if (isPlainObject(raw.lessons))
    for (const [id, lesson] of Object.entries(raw.lessons)) {
      const kept = repairLesson(id, lesson);
      if (kept) state.lessons[id] = kept;
    }
  if (typeof raw.lastLesson === 'string' && !stateProblems({ ...state, lastLesson: raw.lastLesson }).length)
    state.lastLesson = raw.lastLesson;
  if (isPlainObject(raw.ledger)) {
    const ledger = {};
    for (const [id, entry] of Object.entries(raw.ledger)) {
      if (!isPlainObject(entry)) continue;
      const times = (list) =>
        Array.isArray(list) ? list.filter((x) => typeof x === 'number' && Number.isFinite(x)) : [];
      ledger[id] = { attempts: times(entry.attempts), resets: times(entry.resets) };
    }
    if (Object.keys(ledger).length) state.ledger = ledger;
  }
  return state;
}

/** One lesson's record with its bad parts dropped, or null when it is not a lesson record at all. */
function repairLesson(id, lesson) {
  if (!isPlainObject(lesson) || lessonProblems(id, emptyLessonState()).length) return null;
  if (!lessonProblems(id, lesson).length) return lesson;
  const out = emptyLessonState();
  const check = (part) => !lessonProblems(id, { ...out, ...part }).length;
  if (check({ lastStep: lesson.lastStep })) out.lastStep = lesson.lastStep;
  if (Array.isArray(lesson.understood))
    out.understood = lesson.understood.filter((step) => check({ understood: [step] }));
  if (isPlainObject(lesson.widgets))
    for (const [key, value] of Object.entries(lesson.widgets))
      if (isPlainObject(value)) out.widgets[key] = value;
  if (isPlainObject(lesson.answers))
    for (const [exerciseId, record] of Object.entries(lesson.answers))
      if (check({ answers: { [exerciseId]: record } }) && !recordProblems(record).length)
        out.answers[exerciseId] = record;
  if (isPlainObject(lesson.practice)) {
    const practice = {};
    for (const [exerciseId, kept] of Object.entries(lesson.practice)) {
      const good = Array.isArray(kept) ? kept.filter((record) => !recordProblems(record).length) : [];
      if (good.length) practice[exerciseId] = good;
    }
    if (Object.keys(practice).length) out.practice = practice;
  }
  if (check({ updatedAt: lesson.updatedAt })) out.updatedAt = lesson.updatedAt;
  return out;
}

/** How much of the student's work a state holds: lessons with a record, exercise records. */
function counts(state) {
  const lessons = Object.values(state.lessons);
  return {
    lessons: lessons.length,
    answers: lessons.reduce((n, lesson) => n + Object.keys(lesson.answers).length, 0),
  };
}
