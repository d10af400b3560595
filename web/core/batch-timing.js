/**
 * Timing the core's batch kernels in the reader's browser (lesson 5, "costs"): n items of one batch function, run in
 * chunks through a workspace (no copy per chunk), with a pause after each chunk so that a page, or the worker that
 * runs this (batch-timing-worker.js), stays responsive and can report progress. Only the kernel runs are timed, not
 * the pauses nor the filling of the inputs.
 *
 * The inputs are valid data drawn from the core's own seeded sampler (unit quaternions, their rotation matrices,
 * vectors), filled once per workspace and reused by every chunk, and the runs are unchecked (`runUnchecked`): what is
 * timed is the arithmetic the cost table counts (`core.operationCounts()`), not the checks.
 */
import { BATCH_API } from './core-api-table.js';

/** The batch functions the cost table's rows name (the `batch` of each row of `core.operationCounts()`). */
export const TIMED_BATCHES = Object.freeze(['matMul', 'quatMultiply', 'matApply', 'quatRotate']);

const MAX_ITEMS = 10_000_000;

/** Fills the workspace's inputs with `count` valid items each: quaternions, matrices or vectors by stride. */
function fillInputs(core, ws, entry, count, seed) {
  entry.inputs.forEach(([name, stride], k) => {
    const quats = core.batch.randomQuatsUniform(count, seed + k);
    let data;
    if (stride === 4) data = quats;
    else if (stride === 9) data = core.batch.matrixFromQuat(quats);
    else if (stride === 3) {
      data = new Float64Array(3 * count);
      for (let i = 0; i < count; i++) for (let c = 0; c < 3; c++) data[3 * i + c] = 2 * quats[4 * i + c + 1];
    } else throw new Error(`timeBatch: no test data for ${entry.name}'s input ${name} (${stride} numbers)`);
    // Read the view after the sampler ran: a call that grows the module's memory detaches older views.
    ws.inputs[name].set(data);
  });
}

/**
 * Times `n` items of the batch function `name` (one of TIMED_BATCHES) in chunks of `chunk` items.
 * @param {import('./rotation-core').RotationCore} core
 * @param {string} name
 * @param {number} n whole number of items, 1 to 10⁷
 * @param {{ chunk?: number, seed?: number, onProgress?: (p: { done: number, n: number }) => void,
 *   now?: () => number, pause?: () => Promise<void> }} [options]
 * @returns {Promise<{ name: string, n: number, milliseconds: number, nanosecondsPerItem: number }>}
 */
export async function timeBatch(core, name, n, options = {}) {
  const {
    chunk = 1 << 14,
    seed = 1,
    onProgress,
    now = () => performance.now(),
    pause = () => new Promise((resolve) => setTimeout(resolve, 0)),
  } = options;
  if (!TIMED_BATCHES.includes(name))
    throw new Error(`timeBatch: unknown batch ${JSON.stringify(name)}: use ${TIMED_BATCHES.join(', ')}`);
  if (!Number.isInteger(n) || n < 1 || n > MAX_ITEMS)
    throw new Error(`timeBatch: n must be a whole number from 1 to ${MAX_ITEMS}, got ${n}`);
  if (!Number.isInteger(chunk) || chunk < 1)
    throw new Error(`timeBatch: chunk must be a whole number of items, got ${chunk}`);
  const entry = BATCH_API.find((e) => e.name === name);
  const capacity = Math.min(chunk, n);
  const ws = core.batch.workspace(name, capacity);
  try {
    fillInputs(core, ws, entry, capacity, seed);
    let done = 0;
    let elapsed = 0;
    while (done < n) {
      const count = Math.min(capacity, n - done);
      const start = now();
      ws.runUnchecked(count);
      elapsed += now() - start;
      done += count;
      onProgress?.({ done, n });
      if (done < n) await pause();
    }
    return { name, n, milliseconds: elapsed, nanosecondsPerItem: (elapsed * 1e6) / n };
  } finally {
    ws.free();
  }
}
