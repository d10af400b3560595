/**
 * The exercise engine's JS API (docs/exercises.md): the C++ engine compiled to its own WebAssembly module, apart from
 * the rotation core, so a lesson page fetches it only when an exercise opens and the core every page needs stays
 * small. The browser's instant feedback, the instructor's grader (web/grader, bin/grade-submissions.js) and the class
 * report all grade through this one door, on the same JSON text, so they cannot disagree.
 *
 * Errors of the lesson data (unknown kind, bad params, bad seed) throw an Error whose message starts with the
 * function's name ("exercises.generate: …"); whatever a student or a file hands in is graded or reported invalid,
 * never thrown.
 */
import createExerciseEngine from './gen/exercise-engine.mjs';
import { moduleOptions } from './module-options.js';

/** @param {unknown} value @returns {string} what the value is, for a message */
function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (typeof value === 'string') return `the string ${JSON.stringify(value.slice(0, 40))}`;
  return typeof value === 'object' ? 'an object' : `${typeof value} ${String(value)}`;
}

/**
 * The facade over the module's five functions (JSON text in and out).
 * @param {Record<string, Function>} module
 * @returns {import('./exercise-engine').ExerciseEngine}
 */
function makeEngine(module) {
  const raw = (fn, ...args) => {
    try {
      return module[fn](...args);
    } catch (err) {
      const message = err instanceof Error ? err.message : String(err);
      throw new Error(`exercises.${fn.replace(/^exercise/, '').toLowerCase()}: ${message}`, { cause: err });
    }
  };
  const call = (fn, ...args) => JSON.parse(raw(fn, ...args));
  const json = (value, name) => {
    if (value !== undefined && (value === null || typeof value !== 'object'))
      throw new Error(`exercises: ${name} must be an object`);
    return JSON.stringify(value ?? {});
  };
  const text = (value, name) => {
    if (typeof value !== 'string')
      throw new Error(`exercises: ${name} must be a string, got ${describe(value)}`);
    return value;
  };
  return Object.freeze({
    /** The version of the core C++ the engine is built from (the rotation core's `version`). */
    version: module.version(),
    /** Every kind with its answer type and its parameters' defaults. */
    kinds: () => call('exerciseKinds'),
    /** The seed (16 hex digits) of a student's variant; attempt 0 is graded, 1, 2, … practice. */
    deriveSeed: (courseId, studentId, exerciseId, attempt = 0) => {
      if (!Number.isInteger(attempt) || attempt < 0)
        throw new Error(`exercises.deriveSeed: attempt must be a whole number ≥ 0, got ${describe(attempt)}`);
      return raw(
        'exerciseSeed',
        text(courseId, 'courseId'),
        text(studentId, 'studentId'),
        text(exerciseId, 'exerciseId'),
        attempt,
      );
    },
    /** { values, answer, expected } of the variant. */
    generate: (kind, params, seed) =>
      call('exerciseGenerate', text(kind, 'kind'), json(params, 'params'), text(seed, 'seed')),
    /** { status: 'invalid', code, field } or { status: 'graded', correct, score, misconception }. */
    grade: (kind, params, seed, submission, partialCredit) => {
      let submissionText;
      try {
        submissionText = JSON.stringify(submission ?? null);
      } catch {
        return { status: 'invalid', code: 'malformed', field: -1 };
      }
      return call(
        'exerciseGrade',
        text(kind, 'kind'),
        json(params, 'params'),
        text(seed, 'seed'),
        submissionText,
        json(partialCredit, 'partialCredit'),
      );
    },
    /** { ok: true, value } or { ok: false, code, fragment, at }: one box read as grade reads it. */
    readBox: (box, unit) => call('exerciseReadBox', text(box, 'text'), text(unit, 'unit')),
  });
}

/**
 * Loads the engine. In the browser no option is needed (vite serves and bundles the .wasm, and only a dynamic
 * `import()` of this file brings it into a page); in node the facade reads the .wasm next to the glue itself, unless
 * `wasmBinary` is given.
 * @param {{ wasmBinary?: ArrayBuffer | Uint8Array }} [options]
 * @returns {Promise<import('./exercise-engine').ExerciseEngine>}
 */
export async function loadExerciseEngine(options = {}) {
  return makeEngine(
    await createExerciseEngine(
      await moduleOptions(options, new URL('./gen/exercise-engine.wasm', import.meta.url)),
    ),
  );
}
