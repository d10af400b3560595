// One core instance per test file, loaded through the public facade exactly as the site and the
// grader load it.
import { loadRotationCore } from '../../web/core/rotation-core.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';

let pending;
export function core() {
  pending ??= loadRotationCore();
  return pending;
}

// One exercise engine instance per test file, loaded through its facade as the page and the grader load it.
let pendingEngine;
export function engine() {
  pendingEngine ??= loadExerciseEngine();
  return pendingEngine;
}
