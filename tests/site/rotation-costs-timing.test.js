import { describe, expect, it } from 'vitest';
import { loadRotationCore } from '../../web/core/rotation-core.js';
import { CHUNK, KERNELS, MIN_MS, SLICE_MS, timeKernels } from '../../web/widgets/rotation-costs/timing.js';

// The rotation-costs widget's timing loop (web/widgets/rotation-costs/timing.js) on the real core in node, with a
// clock that moves 1 ms at each reading: the slices, the hand given back, the progress and the sums are then exact.

const core = await loadRotationCore();

/** a clock that ticks 1 ms each time it is read, and a pause that counts */
function fakeTime() {
  let t = 0;
  const fake = { pauses: 0, now: () => ++t, pause: async () => void fake.pauses++ };
  return fake;
}

describe('timeKernels', () => {
  it('runs each kernel in slices of at most SLICE_MS, gives the hand back after each, and reports exact sums', async () => {
    const time = fakeTime();
    const progress = [];
    const n = 3 * CHUNK;
    const run = await timeKernels(core, {
      n,
      now: time.now,
      pause: time.pause,
      onProgress: (p) => progress.push(p),
    });
    expect(run.longestSliceMs).toBeLessThanOrEqual(SLICE_MS);
    expect(time.pauses).toBe(run.slices);
    expect(progress).toHaveLength(run.slices);
    for (let i = 1; i < progress.length; i++) expect(progress[i]).toBeGreaterThanOrEqual(progress[i - 1]);
    expect(progress.at(-1)).toBe(1);
    for (const { id } of KERNELS) {
      const r = run.results[id];
      // each chunk reads the clock once: 1 ms per chunk of CHUNK items, so n items and MIN_MS both reached
      expect(r.items, id).toBeGreaterThanOrEqual(n);
      expect(r.ms, id).toBeGreaterThanOrEqual(MIN_MS);
      expect(r.ms, id).toBe(r.items / CHUNK);
      expect(r.nsPerItem, id).toBeCloseTo((1e6 * r.ms) / r.items, 12);
    }
  });

  it('stops at once when cancelled; every kernel it times is a batch function of the core', async () => {
    const time = fakeTime();
    let calls = 0;
    const run = await timeKernels(core, {
      n: CHUNK,
      now: time.now,
      pause: time.pause,
      onProgress: () => {},
      cancelled: () => ++calls > 2,
    });
    expect(run).toBeNull();
    expect(KERNELS.map((k) => typeof core.batch[k.batch])).toEqual(KERNELS.map(() => 'function'));
  });
});
