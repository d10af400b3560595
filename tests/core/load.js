// One core instance per test file, loaded through the public facade exactly as the site and the
// grader load it.
import { loadRotationCore } from '../../web/core/rotation-core.js';

let pending;
export function core() {
  pending ??= loadRotationCore();
  return pending;
}
