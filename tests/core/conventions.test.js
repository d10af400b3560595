// The claims of docs/conventions.md, checked through the WebAssembly build.
import { beforeAll, describe, expect, test } from 'vitest';
import { core } from './load.js';
import * as ref from './reference.js';

let c;
beforeAll(async () => {
  c = await core();
});

describe('conventions through the JS API', () => {
  test('right-handed, column vectors, counter-clockwise radians', () => {
    expect(ref.maxDiff(c.matApply(c.rotationZ(Math.PI / 2), [1, 0, 0]), [0, 1, 0])).toBeLessThan(1e-15);
    expect(ref.maxDiff(c.matApply(c.rotationX(Math.PI / 2), [0, 1, 0]), [0, 0, 1])).toBeLessThan(1e-15);
    expect(ref.maxDiff(c.matApply(c.rotationY(Math.PI / 2), [0, 0, 1]), [1, 0, 0])).toBeLessThan(1e-15);
  });

  test('matrices are 9 numbers in row-major order', () => {
    const m = c.rotationZ(0.4);
    expect(m).toHaveLength(9);
    expect(m[1]).toBeCloseTo(-Math.sin(0.4), 15); // row 0, column 1
    expect(m[3]).toBeCloseTo(Math.sin(0.4), 15); // row 1, column 0
    expect(ref.maxDiff(m, ref.Rz(0.4))).toBeLessThan(1e-16);
  });

  test('quaternions are Hamilton, scalar first, p′ = q p q*', () => {
    expect(c.quatMultiply([0, 1, 0, 0], [0, 0, 1, 0])).toEqual([0, 0, 0, 1]); // i j = k
    expect(c.quatMultiply([0, 0, 1, 0], [0, 1, 0, 0])).toEqual([0, 0, 0, -1]); // j i = −k
    const q = c.quatFromAxisAngle([0, 0, 1], Math.PI / 3);
    expect(q[0]).toBeCloseTo(Math.cos(Math.PI / 6), 15);
    expect(ref.maxDiff(c.quatRotate(q, [1, 2, 3]), ref.qrotate(q, [1, 2, 3]))).toBeLessThan(1e-15);
    expect(ref.maxDiff(c.matrixFromQuat(q), c.matrixFromQuat(q.map((x) => -x)))).toBeLessThan(1e-16);
  });

  test('composition q2 q1 is q1 first, then q2, as R2 R1', () => {
    const q1 = c.quatFromAxisAngle([1, 0, 0], Math.PI / 2);
    const q2 = c.quatFromAxisAngle([0, 1, 0], Math.PI / 2);
    const p = [0.3, -1.2, 2];
    expect(
      ref.maxDiff(c.quatRotate(c.quatMultiply(q2, q1), p), c.quatRotate(q2, c.quatRotate(q1, p))),
    ).toBeLessThan(1e-14);
    expect(
      ref.maxDiff(
        c.matrixFromQuat(c.quatMultiply(q2, q1)),
        ref.mul(ref.Ry(Math.PI / 2), ref.Rx(Math.PI / 2)),
      ),
    ).toBeLessThan(1e-15);
  });

  test('the columns of ⁰R₁ are frame 1’s axes in frame 0, and p⁰ = ⁰R₁ p¹', () => {
    const R01 = ref.matrixOfQuat(ref.random(3).quaternion());
    const [i1, j1, k1] = [0, 1, 2].map((col) => [R01[col], R01[3 + col], R01[6 + col]]);
    const m = c.matrixFromFrameAxes(i1, j1, k1);
    expect(ref.maxDiff(m, R01)).toBeLessThan(1e-16);
    const p1 = [0.5, -2, 1.25];
    const p0 = [0, 1, 2].map((r) => p1[0] * i1[r] + p1[1] * j1[r] + p1[2] * k1[r]);
    expect(ref.maxDiff(c.matApply(m, p1), p0)).toBeLessThan(1e-14);
    expect(ref.maxDiff(c.matTranspose(m), ref.transpose(R01))).toBe(0);
  });

  test('intrinsic ABC (a, b, c) = R_A R_B R_C = extrinsic CBA (c, b, a); roll–pitch–yaw', () => {
    const a = [0.3, -0.7, 1.1];
    for (const seq of ref.SEQUENCES) {
      expect(
        ref.maxDiff(c.matrixFromEuler(seq, 'intrinsic', a), ref.eulerMatrix(seq, 'intrinsic', a)),
      ).toBeLessThan(1e-15);
      expect(
        ref.maxDiff(c.matrixFromEuler(seq, 'extrinsic', a), ref.eulerMatrix(seq, 'extrinsic', a)),
      ).toBeLessThan(1e-15);
      const rev = [...seq].reverse().join('');
      expect(
        ref.maxDiff(
          c.matrixFromEuler(seq, 'intrinsic', a),
          c.matrixFromEuler(rev, 'extrinsic', [...a].reverse()),
        ),
      ).toBeLessThan(1e-15);
    }
    const [Phi, Theta, Psi] = [0.4, -0.2, 1.3];
    const rpy = ref.mul(ref.mul(ref.Rz(Phi), ref.Ry(Theta)), ref.Rx(Psi));
    expect(ref.maxDiff(c.matrixFromEuler('XYZ', 'extrinsic', [Psi, Theta, Phi]), rpy)).toBeLessThan(1e-15);
    expect(ref.maxDiff(c.matrixFromEuler('ZYX', 'intrinsic', [Phi, Theta, Psi]), rpy)).toBeLessThan(1e-15);
  });

  test('at gimbal lock the last intrinsic angle is 0 and the first carries the sum', () => {
    const e = c.eulerFromMatrix('ZYZ', 'intrinsic', ref.Rz(0.75));
    expect(e.gimbalLock).toBe(true);
    expect(e.angles[0]).toBeCloseTo(0.75, 15);
    expect(e.angles.slice(1)).toEqual([0, 0]);
  });
});
