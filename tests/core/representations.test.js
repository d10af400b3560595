// Round trips through every representation, through the WebAssembly build, over the tricky
// rotations and seeded random ones, against the reference maths.
import { beforeAll, describe, expect, test } from 'vitest';
import { core } from './load.js';
import * as ref from './reference.js';

let c;
beforeAll(async () => {
  c = await core();
});

const rng = ref.random(2026);
const ROTATIONS = [
  ...ref.TRICKY,
  ...Array.from({ length: 300 }, (_, n) => [`random #${n}`, rng.quaternion()]),
];

describe.each(ROTATIONS)('%s', (_name, q) => {
  const R = ref.matrixOfQuat(q);

  test('quaternion ↔ matrix', () => {
    expect(ref.maxDiff(c.matrixFromQuat(q), R)).toBeLessThan(1e-15);
    expect(ref.diffUpToSign(c.quatFromMatrix(R), q)).toBeLessThan(1e-14);
    const d = c.rotationDefect(c.matrixFromQuat(q), 1e-14);
    expect(d.isRotation).toBe(true);
  });

  test('axis–angle, rotation vector, Gibbs and MRP', () => {
    const { axis, angle } = c.axisAngleFromMatrix(R);
    expect(angle).toBeGreaterThanOrEqual(0);
    expect(angle).toBeLessThanOrEqual(Math.PI);
    expect(ref.diffUpToSign(c.quatFromAxisAngle(axis, angle), q)).toBeLessThan(1e-13);
    expect(ref.maxDiff(c.matrixFromAxisAngle(axis, angle), R)).toBeLessThan(1e-13);
    expect(ref.maxDiff(c.matrixFromRotationVector(c.rotationVectorFromQuat(q)), R)).toBeLessThan(1e-14);
    expect(ref.diffUpToSign(c.quatFromMrp(c.mrpFromQuat(q)), q)).toBeLessThan(1e-14);
    if (angle < Math.PI - 1e-6)
      expect(ref.diffUpToSign(c.quatFromGibbsVector(c.gibbsVectorFromQuat(q)), q)).toBeLessThan(1e-14);
  });

  test('Euler angles, all 24 sequence/kind pairs', () => {
    for (const seq of ref.SEQUENCES) {
      for (const kind of ['intrinsic', 'extrinsic']) {
        const e = c.eulerFromMatrix(seq, kind, R);
        expect(ref.maxDiff(ref.eulerMatrix(seq, kind, e.angles), R)).toBeLessThan(1e-13);
        if (!e.gimbalLock)
          expect(ref.maxDiff(ref.eulerMatrix(seq, kind, e.alternative), R)).toBeLessThan(1e-13);
        expect(ref.diffUpToSign(c.quatFromEuler(seq, kind, e.angles), q)).toBeLessThan(1e-13);
        expect(ref.maxDiff(ref.eulerMatrix(seq, kind, c.eulerFromQuat(seq, kind, q).angles), R)).toBeLessThan(
          1e-13,
        );
      }
    }
  });

  test('rotation of a vector, exp/log, geodesic angle', () => {
    const p = [0.7, -1.5, 2.25];
    expect(ref.maxDiff(c.quatRotate(q, p), ref.qrotate(q, p))).toBeLessThan(1e-14);
    expect(ref.diffUpToSign(c.quatExp(c.quatLog(q)), q)).toBeLessThan(1e-14);
    expect(ref.diffUpToSign(c.quatPow(q, 2), ref.qmul(q, q))).toBeLessThan(1e-13);
    expect(
      c.geodesicAngle(
        q,
        q.map((x) => -x),
      ),
    ).toBeLessThan(1e-7);
    expect(c.geodesicAngle([1, 0, 0, 0], q)).toBeCloseTo(c.axisAngleFromQuat(q).angle, 12);
  });
});

describe('interpolation', () => {
  const a = c0();
  function c0() {
    return ref.qaxis([0, 0, 1], 0.2);
  }
  test('SLERP: ends, shortest path, constant speed; the lecture’s power form', () => {
    const b = ref.qaxis([0, 0, 1], 1.0);
    const minusB = b.map((x) => -x);
    expect(ref.diffUpToSign(c.slerp(a, b, 0), a)).toBeLessThan(1e-15);
    expect(ref.diffUpToSign(c.slerp(a, b, 1), b)).toBeLessThan(1e-15);
    expect(ref.diffUpToSign(c.slerp(a, minusB, 0.5), ref.qaxis([0, 0, 1], 0.6))).toBeLessThan(1e-15);
    // The long way round passes through the rotation by 0.6 + π about z.
    expect(ref.diffUpToSign(c.slerp(a, b, 0.5, true), ref.qaxis([0, 0, 1], 0.6 + Math.PI))).toBeLessThan(
      1e-14,
    );
    expect(ref.diffUpToSign(c.slerpByPower(a, minusB, 0.5), c.slerp(a, b, 0.5, true))).toBeLessThan(1e-12);
    for (const v of c.angularSpeedAlong('slerp', a, b, 11)) expect(v).toBeCloseTo(0.8, 5);
    const nl = c.angularSpeedAlong('nlerp', [1, 0, 0, 0], ref.qaxis([1, 0, 0], 2.5), 11);
    expect(nl[5] - nl[0]).toBeGreaterThan(0.3);
    expect(c.quatNorm(c.lerp([1, 0, 0, 0], ref.qaxis([0, 1, 0], 2), 0.5))).toBeLessThan(0.99);
    expect(c.quatNorm(c.nlerp([1, 0, 0, 0], ref.qaxis([0, 1, 0], 2), 0.5))).toBeCloseTo(1, 15);
  });
});

describe('normalization, drift, rigid motions', () => {
  test('nearest rotation vs the slide’s form', () => {
    const noisy = ref.Rz(0.3).map((x, i) => x + 0.01 * Math.sin(7 * i + 1));
    expect(c.rotationDefect(c.nearestRotation(noisy), 1e-13).isRotation).toBe(true);
    expect(c.rotationDefect(c.slideNormalization(noisy)).orthogonality).toBeGreaterThan(1e-3);
    const d = c.rotationDefect(noisy);
    expect(d.isRotation).toBe(false);
    expect(d.orthogonality).toBeGreaterThan(1e-3);
  });

  test('float drifts, double does not', () => {
    const d = c.compositionDrift([1, 2, 3], 1e-3, 20000);
    expect(d.floatMatrixDefect).toBeGreaterThan(1000 * d.doubleMatrixDefect);
    expect(d.doubleQuatAngleError).toBeLessThan(1e-10);
  });

  test('rotation about a point and dual quaternions', () => {
    const q = c.quatFromAxisAngle([0, 0, 1], Math.PI / 2);
    expect(ref.maxDiff(c.rotateAboutPoint(q, [1, 1, 0], [2, 1, 3]), [1, 2, 3])).toBeLessThan(1e-15);
    const a = c.dualQuatFromRotationTranslation(q, [1, 2, 3]);
    expect(ref.maxDiff(c.dualQuatTransformPoint(a, [1, 0, 0]), [1, 3, 3])).toBeLessThan(1e-15);
    expect(ref.maxDiff(c.dualQuatTranslation(a), [1, 2, 3])).toBeLessThan(1e-15);
    const b = c.dualQuatFromRotationTranslation([1, 0, 0, 0], [0, 0, 1]);
    // a b: b first, then a.
    expect(
      ref.maxDiff(c.dualQuatTransformPoint(c.dualQuatMultiply(a, b), [1, 0, 0]), [1, 3, 4]),
    ).toBeLessThan(1e-15);
    const neg = { real: a.real.map((x) => -x), dual: a.dual.map((x) => -x) };
    const blend = c.dualQuatBlend([b, a], [0.5, 0.5]);
    const blendNeg = c.dualQuatBlend([b, neg], [0.5, 0.5]);
    expect(ref.diffUpToSign(blend.real, blendNeg.real)).toBeLessThan(1e-15);
    expect(c.geodesicAngle(blend.real, c.quatFromAxisAngle([0, 0, 1], Math.PI / 4))).toBeLessThan(1e-7);
  });
});
