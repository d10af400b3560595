// The WebAssembly modules never die: after any thrown error (bad input of every kind, out of memory on a huge
// batch) both the rotation core and the exercise engine keep answering, with the same numbers as before. A loop of
// hostile calls, then good calls, through the facades (what the site calls) and straight into the modules' bindings
// (what a facade bug would send).
import { beforeAll, describe, expect, test } from 'vitest';
import { readFile } from 'node:fs/promises';
import createRotationCore from '../../web/core/gen/rotcore.mjs';
import createExerciseEngine from '../../web/core/gen/exercise-engine.mjs';
import { CORE_API } from '../../web/core/core-api-table.js';
import { core, engine } from './load.js';
import { matrixOfQuat } from './reference.js';

let c;
let e;
let raw;
let rawEngine;
beforeAll(async () => {
  c = await core();
  e = await engine();
  raw = await createRotationCore({
    wasmBinary: await readFile(new URL('../../web/core/gen/rotcore.wasm', import.meta.url)),
  });
  rawEngine = await createExerciseEngine({
    wasmBinary: await readFile(new URL('../../web/core/gen/exercise-engine.wasm', import.meta.url)),
  });
});

// Values no argument of the API takes as they are.
const HOSTILE = [
  NaN,
  Infinity,
  -Infinity,
  1e308,
  -1e308,
  5e-324,
  -0,
  undefined,
  null,
  '',
  'x'.repeat(10_000),
  '\u0000\uFFFF\uD800',
  [],
  [NaN, NaN, NaN],
  [1, 2],
  new Array(10).fill(1),
  [1e308, 1e308, 1e308, 1e308],
  { w: 1 },
  { real: [1, 0, 0, 0] },
  () => 1,
  Symbol('s'),
  2n,
  true,
];

/** A deterministic stream of picks (the loop is the same on every run). */
function picker(seed) {
  let s = seed >>> 0;
  return (n) => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s % n;
  };
}

/** Calls fn, and returns what it threw; the throw must be an Error with a message, never a number or a trap. */
function outcome(call) {
  try {
    call();
    return null;
  } catch (error) {
    return error;
  }
}

// What good calls give before any hostile call, compared after them.
function goodCore(core) {
  const q = core.quatFromAxisAngle([1, 2, 2], 0.7);
  return {
    q,
    m: core.matrixFromQuat(q),
    euler: core.eulerFromMatrix('ZYX', 'intrinsic', core.matrixFromQuat(q)).angles,
    reading: core.readNumber('√3/2', 'plain'),
    batch: Array.from(
      core.batch.quatMultiply(new Float64Array([...q, ...q]), new Float64Array([...q, ...q])),
    ),
  };
}

describe('the rotation core', () => {
  test('keeps answering, with the same numbers, after a thousand hostile calls through the facade', () => {
    const before = goodCore(c);
    expect(before.m).toEqual(expect.any(Array));
    const reference = matrixOfQuat(before.q);
    before.m.forEach((x, i) => expect(x).toBeCloseTo(reference[i], 12));
    const pick = picker(20);
    const functions = CORE_API.flatMap((g) => g.functions).filter(
      (f) => !f.custom && typeof c[f.name] === 'function',
    );
    expect(functions.length).toBeGreaterThan(40);
    let thrown = 0;
    for (let k = 0; k < 1000; k++) {
      const f = functions[pick(functions.length)];
      const args = f.args.map(() => HOSTILE[pick(HOSTILE.length)]);
      const error = outcome(() => c[f.name](...args));
      if (error) {
        thrown++;
        expect(error, `${f.name} threw a non-Error`).toBeInstanceOf(Error);
        expect(error.message.length, f.name).toBeGreaterThan(0);
        expect(error).not.toBeInstanceOf(WebAssembly.RuntimeError);
      }
    }
    expect(thrown).toBeGreaterThan(900);
    expect(goodCore(c)).toEqual(before);
  });

  test('keeps answering after hostile calls straight into the bindings, past the facade’s checks', () => {
    const before = goodCore(c);
    const pick = picker(7);
    const names = CORE_API.flatMap((g) => g.functions)
      .filter((f) => typeof raw[f.name] === 'function')
      .map((f) => f.name);
    for (let k = 0; k < 1000; k++) {
      const name = names[pick(names.length)];
      const args = Array.from({ length: pick(5) }, () => HOSTILE[pick(HOSTILE.length)]);
      const error = outcome(() => raw[name](...args));
      // embind refuses a wrong type or count with its own errors; the core's checks with an Error
      if (error) expect(error, name).toBeInstanceOf(Error);
    }
    const q = raw.quatFromAxisAngle([1, 2, 2], 0.7);
    expect(q).toEqual(before.q);
    expect(raw.matrixFromQuat(q)).toEqual(before.m);
    expect(goodCore(c)).toEqual(before);
  });

  test('refuses a batch too big for its memory with a message, then runs the next batch', () => {
    const before = goodCore(c);
    for (const capacity of [2 ** 28, 2 ** 30, Number.MAX_SAFE_INTEGER]) {
      const error = outcome(() => c.batch.workspace('quatMultiply', capacity));
      expect(error, String(capacity)).toBeInstanceOf(Error);
      expect(error.message).toMatch(/out of memory|capacity/);
    }
    const ws = c.batch.workspace('quatRotate', 1000);
    ws.inputs.q.fill(0);
    for (let i = 0; i < 1000; i++) ws.inputs.q[4 * i] = 1;
    ws.inputs.v.fill(2);
    expect(Array.from(ws.run().subarray(0, 3))).toEqual([2, 2, 2]);
    ws.inputs.v[5] = NaN;
    expect(outcome(() => ws.run())?.message).toMatch(/item 1/);
    ws.free();
    expect(goodCore(c)).toEqual(before);
  });
});

describe('the exercise engine', () => {
  let kindNames;
  const kinds = () => (kindNames ??= e.kinds().map((k) => k.kind));
  const goodEngine = () => {
    const seed = e.deriveSeed('course', 'student', 'exercise', 0);
    const kind = kinds()[0];
    const variant = e.generate(kind, {}, seed);
    return { seed, variant, grade: e.grade(kind, {}, seed, variant.expected, {}) };
  };

  test('keeps answering after hostile kinds, parameters, seeds, submissions and partial credits', () => {
    const before = goodEngine();
    expect(before.grade).toMatchObject({ status: 'graded', correct: true });
    const pick = picker(3);
    const strings = [
      ...HOSTILE,
      ...kinds(),
      before.seed,
      '{',
      '{"fields":[',
      JSON.stringify({ fields: ['1e308'] }),
    ];
    for (let k = 0; k < 300; k++) {
      const kind = kinds()[pick(kinds().length)];
      const args = [
        pick(3) ? kind : strings[pick(strings.length)],
        ...[0, 0, 0, 0].map(() => strings[pick(strings.length)]),
      ];
      const which = pick(3);
      const error = outcome(() =>
        which === 0 ? e.grade(...args) : which === 1 ? e.generate(...args) : e.readBox(args[1], args[2]),
      );
      if (error) {
        expect(error).toBeInstanceOf(Error);
        expect(error).not.toBeInstanceOf(WebAssembly.RuntimeError);
      }
    }
    // straight into the module: text that is not JSON, huge texts, wrong types
    for (let k = 0; k < 150; k++) {
      const args = Array.from({ length: 5 }, () => strings[pick(strings.length)]);
      const error = outcome(() => rawEngine.exerciseGrade(...args));
      if (error) expect(error).toBeInstanceOf(Error);
    }
    expect(
      JSON.parse(rawEngine.exerciseGrade(kinds()[0], '{}', before.seed, '{not json', '{}')),
    ).toMatchObject({
      status: 'invalid',
      code: 'malformed',
    });
    expect(goodEngine()).toEqual(before);
  }, 60_000);
});
