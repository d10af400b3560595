import { loadRotationCore } from '../core/rotation-core.js';
import { useNumberReader } from '../controls/number-reader/number-reader.js';

let corePromise = null;

/**
 * The rotation core (C++ compiled to WebAssembly), loaded once per page. Every number a widget shows comes from it,
 * and every number typed in a widget's field is read by it (web/controls/number-reader).
 * @returns {Promise<object>} the core's API (docs/core-api.md)
 */
export function getCore() {
  corePromise ??= loadRotationCore().then((core) => {
    useNumberReader(core);
    return core;
  });
  return corePromise;
}
