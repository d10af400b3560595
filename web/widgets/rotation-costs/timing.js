/**
 * Times the core's batch kernels in the student's own browser, without freezing the page: the work is cut into
 * slices of about SLICE_MS, each slice a few calls of `ws.runUnchecked(chunk)` over buffers inside the module's
 * memory (batch.workspace: nothing is copied, and the inputs, rotations the core drew itself, need no checks), and
 * the page gets the hand back between slices (a task of its own: input, painting and the progress bar go on).
 * Only the time inside the calls is counted.
 */

/** the longest a slice keeps the main thread, milliseconds (a frame at 60 Hz is 16 ms) */
export const SLICE_MS = 12;
/**
 * the least time counted per kernel, milliseconds: the browser's clock may tick by 0.1 ms, so a small n is run
 * again in further passes until its time reads to about 1 %
 */
export const MIN_MS = 40;
/** items per call: enough that a call's fixed cost (~0.3 µs) does not count, few enough for short slices */
export const CHUNK = 20_000;

/** gives the hand back to the page: a new task, after any pending input and painting */
const yieldToPage = () => new Promise((resolve) => setTimeout(resolve, 0));
const clock = () => performance.now();

/**
 * The kernels timed, each with how its inputs are filled from `source`, unit quaternions the core drew
 * (batch.randomQuatsUniform) and the matrices of the same rotations (batch.matrixFromQuat), 2 × CHUNK of each.
 * @type {{ id: string, batch: string, fill: (inputs: Record<string, Float64Array>, source: any) => void }[]}
 */
export const KERNELS = [
  {
    id: 'composeQuat',
    batch: 'quatMultiply',
    fill: (inputs, s) => {
      inputs.a.set(s.quats.subarray(0, 4 * CHUNK));
      inputs.b.set(s.quats.subarray(4 * CHUNK));
    },
  },
  {
    id: 'composeMatrix',
    batch: 'matMul',
    fill: (inputs, s) => {
      inputs.a.set(s.matrices.subarray(0, 9 * CHUNK));
      inputs.b.set(s.matrices.subarray(9 * CHUNK));
    },
  },
  {
    id: 'rotateQuat',
    batch: 'quatRotate',
    fill: (inputs, s) => {
      inputs.q.set(s.quats.subarray(0, 4 * CHUNK));
      inputs.v.set(s.vectors);
    },
  },
  {
    id: 'rotateMatrix',
    batch: 'matApply',
    fill: (inputs, s) => {
      inputs.m.set(s.matrices.subarray(0, 9 * CHUNK));
      inputs.v.set(s.vectors);
    },
  },
];

/** the inputs every kernel reads: 2 × CHUNK rotations as quaternions and as matrices, CHUNK vectors */
function makeSource(core, seed) {
  const quats = core.batch.randomQuatsUniform(2 * CHUNK, seed);
  const matrices = core.batch.matrixFromQuat(quats);
  // vectors: the vector parts of other rotations drawn by the core (any vectors will do)
  const others = core.batch.randomQuatsUniform(CHUNK, seed + 1);
  const vectors = new Float64Array(3 * CHUNK);
  for (let k = 0; k < CHUNK; k++) vectors.set(others.subarray(4 * k + 1, 4 * k + 4), 3 * k);
  return { quats, matrices, vectors };
}

/**
 * Runs every kernel over at least `n` items and at least MIN_MS, in slices.
 * @param {any} core
 * @param {{ n: number, seed?: number, onProgress: (fraction: number) => void,
 *   cancelled?: () => boolean, now?: () => number, pause?: () => Promise<void> }} options now and pause: the
 *   clock (milliseconds) and the hand given back to the page, performance.now and a new task unless a test gives
 *   its own
 * @returns {Promise<{ n: number, results: Record<string, { ms: number, items: number, nsPerItem: number }>, slices: number,
 *   longestSliceMs: number } | null>} the time in each kernel, how many slices the run took and the longest one
 *   (the longest the page waited); null when cancelled (the widget was destroyed or started again)
 */
export async function timeKernels(
  core,
  { n, seed = 1, onProgress, cancelled = () => false, now: readClock = clock, pause = yieldToPage },
) {
  const source = makeSource(core, seed);
  const results = {};
  let slices = 0;
  let longestSliceMs = 0;
  for (const [k, kernel] of KERNELS.entries()) {
    const ws = core.batch.workspace(kernel.batch, CHUNK);
    try {
      kernel.fill(ws.inputs, source);
      ws.runUnchecked(Math.min(CHUNK, n)); // once untimed: the first call compiles and warms the caches
      let ms = 0;
      let items = 0;
      // the kernel's share of the work done: its n items and its MIN_MS, whichever comes last
      const share = () => Math.min(1, items / n, ms / MIN_MS);
      while (items < n || ms < MIN_MS) {
        if (cancelled()) return null;
        const sliceStart = readClock();
        let now = sliceStart;
        while ((items < n || ms + (now - sliceStart) < MIN_MS) && now - sliceStart < SLICE_MS) {
          const count = Math.min(CHUNK, n);
          ws.runUnchecked(count);
          items += count;
          now = readClock();
        }
        ms += now - sliceStart;
        slices += 1;
        longestSliceMs = Math.max(longestSliceMs, now - sliceStart);
        onProgress((k + share()) / KERNELS.length);
        await pause();
      }
      results[kernel.id] = { ms, items, nsPerItem: (1e6 * ms) / items };
    } finally {
      ws.free();
    }
  }
  return { n, results, slices, longestSliceMs };
}
