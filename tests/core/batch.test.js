// The batch API gives, item for item, exactly what the single calls give.
import { beforeAll, expect, test } from 'vitest';
import { core } from './load.js';
import * as ref from './reference.js';

let c;
beforeAll(async () => {
  c = await core();
});

const rng = ref.random(99);
const N = 200;
const qa = Array.from({ length: N }, () => rng.quaternion());
const qb = Array.from({ length: N }, () => rng.quaternion());
const flat = (xs) => new Float64Array(xs.flat());
const item = (arr, k, i) => Array.from(arr.slice(k * i, k * i + k));

test('batch results equal the single calls, bit for bit', () => {
  const prod = c.batch.quatMultiply(flat(qa), flat(qb));
  const mats = c.batch.matrixFromQuat(flat(qa));
  const back = c.batch.quatFromMatrix(mats);
  const angles = qa.map((q) => c.eulerFromQuat('ZYX', 'intrinsic', q).angles);
  const eul = c.batch.matrixFromEuler('ZYX', 'intrinsic', flat(angles));
  const ts = new Float64Array(N).map((_, i) => i / N);
  const sl = c.batch.slerp(flat(qa), flat(qb), ts);
  const vs = qa.map((_, i) => [i, -i / 2, 1]);
  const rot = c.batch.quatRotate(flat(qa), flat(vs));
  for (let i = 0; i < N; i++) {
    expect(item(prod, 4, i)).toEqual(c.quatMultiply(qa[i], qb[i]));
    expect(item(mats, 9, i)).toEqual(c.matrixFromQuat(qa[i]));
    expect(item(back, 4, i)).toEqual(c.quatFromMatrix(item(mats, 9, i)));
    expect(item(eul, 9, i)).toEqual(c.matrixFromEuler('ZYX', 'intrinsic', angles[i]));
    expect(item(sl, 4, i)).toEqual(c.slerp(qa[i], qb[i], ts[i]));
    expect(item(rot, 3, i)).toEqual(c.quatRotate(qa[i], vs[i]));
  }
});

test('batch results are copies that survive the next call', () => {
  const first = c.batch.matrixFromQuat(flat([[1, 0, 0, 0]]));
  c.batch.matrixFromQuat(flat([ref.qaxis([0, 0, 1], 1)]));
  expect(Array.from(first)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
});

// The inputs of each batch entry, flat, for the workspace tests.
const INPUTS = () => {
  const angles = flat(qa.map((q) => c.eulerFromQuat('ZYX', 'intrinsic', q).angles));
  return {
    quatMultiply: { leading: [], arrays: [flat(qa), flat(qb)] },
    matrixFromQuat: { leading: [], arrays: [flat(qa)] },
    quatFromMatrix: { leading: [], arrays: [c.batch.matrixFromQuat(flat(qa))] },
    matrixFromEuler: { leading: ['ZYX', 'extrinsic'], arrays: [angles] },
    slerp: { leading: [], arrays: [flat(qa), flat(qb), new Float64Array(N).map((_, i) => i / N)] },
    quatRotate: { leading: [], arrays: [flat(qa), flat(qa.map((_, i) => [i, -i / 2, 1]))] },
  };
};

test('a workspace filled in place gives the copying API’s bits, checked and unchecked', () => {
  for (const [name, { leading, arrays }] of Object.entries(INPUTS())) {
    const want = c.batch[name](...leading, ...arrays);
    const ws = c.batch.workspace(name, N, ...leading);
    Object.values(ws.inputs).forEach((view, k) => view.set(arrays[k]));
    expect(Array.from(ws.run()), name).toEqual(Array.from(want));
    ws.out.fill(0);
    expect(Array.from(ws.runUnchecked()), name).toEqual(Array.from(want));
    expect(ws.out.length).toBe(want.length);
    ws.free();
  }
});

test('run(count) computes the first count items and leaves the rest', () => {
  const ws = c.batch.workspace('quatRotate', 4);
  ws.inputs.q.set([1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  ws.inputs.v.set([1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0]);
  ws.out.fill(7);
  const out = ws.run(2);
  expect(Array.from(out.subarray(0, 3))).toEqual([1, 0, 0]);
  expect(Array.from(out.subarray(3, 6)).map((x) => Math.round(x * 1e12) / 1e12)).toEqual([-1, 0, 0]);
  expect(Array.from(out.subarray(6))).toEqual([7, 7, 7, 7, 7, 7]);
  expect(() => ws.run(5)).toThrow('count must be a whole number from 0 to 4, got number 5');
  expect(() => ws.run(1.5)).toThrow('count must be a whole number from 0 to 4');
  ws.free();
  expect(() => ws.run()).toThrow('batch.workspace(quatRotate): this workspace was freed');
});

test('the views follow the module’s memory when it grows, and keep what was written', () => {
  const ws = c.batch.workspace('matrixFromQuat', 2);
  const q = ws.inputs.q;
  q.set([1, 0, 0, 0, 0, 0, 0, 1]);
  const before = q.buffer.byteLength;
  // A batch bigger than the whole memory so far: the module must grow it.
  const big = new Float64Array(before / 8 + 4096).map((_, i) => (i % 4 === 0 ? 1 : 0));
  expect(c.batch.quatMultiply(big, big)).toHaveLength(big.length);
  expect(ws.inputs.q.buffer.byteLength).toBeGreaterThan(before);
  expect(q.length).toBe(0); // the old view is detached, as every view of the old memory is
  expect(Array.from(ws.inputs.q)).toEqual([1, 0, 0, 0, 0, 0, 0, 1]);
  const out = ws.run();
  expect(out.buffer).toBe(ws.out.buffer);
  expect(Array.from(out.subarray(9)).map((x) => Math.round(x))).toEqual([-1, 0, 0, 0, -1, 0, 0, 0, 1]);
  ws.free();
});

test('checked runs name the bad item; unchecked runs of bad data do not throw', () => {
  const ws = c.batch.workspace('slerp', 3);
  ws.inputs.q0.set([1, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]);
  ws.inputs.q1.set([0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0]);
  ws.inputs.t.set([0.5, NaN, 0.5]);
  expect(() => ws.run()).toThrow('batch.slerp: q0, item 2: must be a unit quaternion (its norm is 2)');
  expect(() => ws.run(2)).toThrow('batch.slerp: t, item 1: must hold finite numbers, got NaN');
  expect(() => ws.runUnchecked()).not.toThrow();
  expect(ws.run(1)[0]).toBeCloseTo(Math.SQRT1_2, 15);
  ws.free();
});

test('a workspace says what is wrong with its arguments', () => {
  expect(() => c.batch.workspace('slurp', 3)).toThrow(
    'batch.workspace: unknown batch "slurp": use quatMultiply, matrixFromQuat',
  );
  expect(() => c.batch.workspace('slerp', -1)).toThrow(
    'capacity must be a whole number of items, got number -1',
  );
  expect(() => c.batch.workspace('matrixFromEuler', 3, 'ZYX')).toThrow(
    'batch.workspace(matrixFromEuler): kind must be a string',
  );
  expect(() => c.batch.workspace('matrixFromEuler', 3, 'ZZX', 'intrinsic')).toThrow(
    /batch.matrixFromEuler: .*ZZX/,
  );
  expect(() => c.batch.matrixFromQuat(flat(qa), new Float64Array(3))).toThrow(
    `batch.matrixFromQuat: out must be a Float64Array of ${9 * N} numbers`,
  );
});

test('the per-frame paths allocate nothing on the JS heap', () => {
  // A frame's work: the copying API into a given `out`, and a workspace run. Heap growth over chunks
  // of 1000 calls: a chunk with a collection in it shrinks the heap, so only the chunks that grew
  // count, and the median of those is the steady rate. Any per-call object (an array, a subarray
  // view, a built string) is ≥ 16 bytes.
  const a = new Float64Array([1, 0, 0, 0]);
  const b = new Float64Array([0, 0.6, 0.8, 0]);
  const into = new Float64Array(4);
  const ws = c.batch.workspace('quatMultiply', 1);
  ws.inputs.a.set(a);
  ws.inputs.b.set(b);
  const bytesPerCall = (call) => {
    for (let i = 0; i < 20000; i++) call(); // optimized first
    const grew = [];
    for (let chunk = 0; chunk < 61; chunk++) {
      const h0 = process.memoryUsage().heapUsed;
      for (let i = 0; i < 1000; i++) call();
      const delta = (process.memoryUsage().heapUsed - h0) / 1000;
      if (delta >= 0) grew.push(delta);
    }
    return grew.sort((x, y) => x - y)[grew.length >> 1];
  };
  // A real per-call allocation shows in every measure; the JIT or a collector's bookkeeping only in
  // some: the least of three.
  const leastOfThree = (call) => Math.min(bytesPerCall(call), bytesPerCall(call), bytesPerCall(call));
  expect(leastOfThree(() => c.batch.quatMultiply(a, b, into))).toBeLessThan(4);
  expect(leastOfThree(() => ws.run())).toBeLessThan(4);
  expect(leastOfThree(() => ws.runUnchecked())).toBeLessThan(4);
  // The measure sees an allocation: a fresh result array per call.
  expect(leastOfThree(() => c.batch.quatMultiply(a, b))).toBeGreaterThan(16);
  expect(Array.from(into)).toEqual([0, 0.6, 0.8, 0]);
  ws.free();
});
