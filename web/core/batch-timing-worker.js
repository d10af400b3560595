/**
 * A module worker that times the core's batch kernels off the page's main thread (lesson 5, "costs"). It loads its own
 * copy of the rotation core, then answers each message { id, name, n, chunk? } with progress messages
 * { id, type: 'progress', done, n } and one { id, type: 'result', name, n, milliseconds, nanosecondsPerItem }, or
 * { id, type: 'error', message }. Start it with
 *   new Worker(new URL('../core/batch-timing-worker.js', import.meta.url), { type: 'module' })
 * (a path relative to the importing file): a file of the site itself, which the Content-Security-Policy's
 * `script-src 'self' 'wasm-unsafe-eval'` allows (docs/security.md), like the wasm it compiles.
 */
import { loadRotationCore } from './rotation-core.js';
import { timeBatch } from './batch-timing.js';

const ready = loadRotationCore();

self.addEventListener('message', async ({ data }) => {
  const { id, name, n, chunk } = data ?? {};
  try {
    const core = await ready;
    const result = await timeBatch(core, name, n, {
      chunk,
      onProgress: ({ done }) => self.postMessage({ id, type: 'progress', done, n }),
    });
    self.postMessage({ id, type: 'result', ...result });
  } catch (err) {
    self.postMessage({ id, type: 'error', message: err instanceof Error ? err.message : String(err) });
  }
});
