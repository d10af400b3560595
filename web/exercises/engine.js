let enginePromise = null;

/**
 * The exercise engine (its own WebAssembly module), fetched once per page, the first time an exercise opens: the
 * dynamic import keeps it and its .wasm out of what a lesson page loads up front (vite makes them a separate chunk).
 * @returns {Promise<import('../core/exercise-engine').ExerciseEngine>}
 */
export function getExerciseEngine() {
  enginePromise ??= import('../core/exercise-engine.js').then((m) => m.loadExerciseEngine());
  return enginePromise;
}
