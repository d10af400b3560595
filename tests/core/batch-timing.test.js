// The cost step's timing (web/core/batch-timing.js) on the WebAssembly build: it runs n items in chunks, reports
// progress after each, times only the kernel runs (a clock the test controls), computes with valid data, frees its
// workspace, and refuses what it cannot time.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import { TIMED_BATCHES, timeBatch } from '../../web/core/batch-timing.js';

let core;
beforeAll(async () => {
  core = await loadCore();
});

describe('timeBatch', () => {
  it('times every batch the cost table names, in chunks, with progress and pauses between chunks', async () => {
    expect(
      core
        .operationCounts()
        .map((r) => r.batch)
        .filter(Boolean)
        .sort(),
    ).toEqual([...TIMED_BATCHES].sort());
    for (const name of TIMED_BATCHES) {
      const progress = [];
      let pauses = 0;
      let clock = 0;
      // Each reading of the clock advances it by 1 ms: two readings per chunk, 1 ms per chunk.
      const r = await timeBatch(core, name, 2500, {
        chunk: 1000,
        now: () => clock++,
        pause: async () => {
          pauses++;
        },
        onProgress: (p) => progress.push(p.done),
      });
      expect(progress).toEqual([1000, 2000, 2500]);
      expect(pauses).toBe(2);
      expect(r).toEqual({ name, n: 2500, milliseconds: 3, nanosecondsPerItem: 1200 });
    }
  });

  it('measures real time with the default clock, and leaves the core working', async () => {
    const r = await timeBatch(core, 'quatRotate', 200_000, { chunk: 50_000 });
    expect(r.milliseconds).toBeGreaterThan(0);
    expect(r.nanosecondsPerItem).toBeLessThan(10_000);
    expect(core.quatRotate([1, 0, 0, 0], [1, 2, 3])).toEqual([1, 2, 3]);
  });

  it('refuses an unknown batch, a bad n or chunk, with the reason', async () => {
    await expect(timeBatch(core, 'slerp', 10)).rejects.toThrow(/^timeBatch: unknown batch "slerp"/);
    await expect(timeBatch(core, 'matMul', 0)).rejects.toThrow('timeBatch: n must be a whole number');
    await expect(timeBatch(core, 'matMul', 1.5)).rejects.toThrow('timeBatch: n must be a whole number');
    await expect(timeBatch(core, 'matMul', 10, { chunk: 0 })).rejects.toThrow('timeBatch: chunk must be');
  });
});
