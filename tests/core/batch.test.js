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
