import { loadRotationCore } from '../core/rotation-core.js';

let corePromise = null;

/**
 * The rotation core (C++ compiled to WebAssembly), loaded once per page. Every number a widget shows comes from it.
 * @returns {Promise<object>} the core's API (docs/core-api.md)
 */
export function getCore() {
  corePromise ??= loadRotationCore();
  return corePromise;
}
