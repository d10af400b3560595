// Rodrigues' formula piece by piece and the two recipes back from a matrix, through the WebAssembly build,
// against reference.js: the rotation of a vector by q p q*, and the (θ, u) each matrix was built from.
import { beforeAll, describe, expect, test } from 'vitest';
import { core } from './load.js';
import * as ref from './reference.js';

let c;
beforeAll(async () => {
  c = await core();
});

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.sqrt(dot(a, a));
const unit = (a) => a.map((x) => x / norm(a));
/** The matrix of R(θ, u) column by column: the images of the basis vectors by the quaternion's q e q*. */
const matrixOf = (u, t) => ref.matrixOfQuat(ref.qaxis(u, t));

const rng = ref.random(1415);
const CASES = Array.from({ length: 200 }, () => {
  const axis = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)];
  return { axis, u: unit(axis), angle: rng.uniform(-7, 7), v: [rng.uniform(-2, 2), rng.uniform(-2, 2), 1.5] };
});

describe('rodriguesParts', () => {
  test('along, across, turned and image are the pieces of R v = P v + cos θ (I − P) v + sin θ u × v', () => {
    for (const { axis, u, angle, v } of CASES) {
      const p = c.rodriguesParts(axis, angle, v);
      expect(
        ref.maxDiff(
          p.along,
          u.map((x) => x * dot(u, v)),
        ),
      ).toBeLessThan(1e-14);
      expect(
        ref.maxDiff(
          p.across,
          [0, 1, 2].map((i) => v[i] - p.along[i]),
        ),
      ).toBeLessThan(1e-15);
      expect(Math.abs(dot(p.across, u))).toBeLessThan(1e-14);
      expect(ref.maxDiff(p.turned, cross(u, v))).toBeLessThan(1e-14);
      expect(Math.abs(norm(p.turned) - norm(p.across))).toBeLessThan(1e-13);
      expect(ref.maxDiff(p.image, ref.qrotate(ref.qaxis(u, angle), v))).toBeLessThan(1e-13);
    }
  });

  test('bad input gets a message', () => {
    expect(() => c.rodriguesParts([0, 0, 0], 1, [1, 0, 0])).toThrow(/axis/);
    expect(() => c.rodriguesParts([1, 2, 2], Number.NaN, [1, 0, 0])).toThrow(/angle/);
  });
});

describe('rodriguesTerms', () => {
  test('U, U² = uuᵀ − I, sin θ U, (1 − cos θ) U² and their sum R(θ, u)', () => {
    for (const { axis, u, angle } of CASES) {
      const t = c.rodriguesTerms(axis, angle);
      const U = [0, -u[2], u[1], u[2], 0, -u[0], -u[1], u[0], 0];
      const uuT = [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => u[i] * u[j] - (i === j ? 1 : 0)));
      expect(ref.maxDiff(t.cross, U)).toBeLessThan(1e-15);
      expect(ref.maxDiff(t.crossSquared, uuT)).toBeLessThan(1e-15);
      expect(
        ref.maxDiff(
          t.sinTerm,
          U.map((x) => Math.sin(angle) * x),
        ),
      ).toBeLessThan(1e-15);
      expect(
        ref.maxDiff(
          t.cosTerm,
          uuT.map((x) => (1 - Math.cos(angle)) * x),
        ),
      ).toBeLessThan(1e-15);
      expect(ref.maxDiff(t.matrix, matrixOf(u, angle))).toBeLessThan(1e-14);
      expect(ref.maxDiff(t.matrix, c.matrixFromAxisAngle(axis, angle))).toBeLessThan(1e-15);
    }
  });

  test('bad input gets a message', () => {
    expect(() => c.rodriguesTerms([0, 0, 0], 1)).toThrow(/axis/);
  });
});

const u = [2 / 7, 3 / 7, 6 / 7];

describe('axisAngleByAtan2, the robust recipe', () => {
  test('gives back the (θ, u) a matrix was built from, for θ in (0, π)', () => {
    const r = ref.random(7);
    for (let n = 0; n < 300; n++) {
      const axis = unit([r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
      const t = r.uniform(1e-3, Math.PI - 1e-3);
      const aa = c.axisAngleByAtan2(matrixOf(axis, t));
      expect(Math.abs(aa.angle - t)).toBeLessThan(1e-14);
      expect(ref.maxDiff(aa.axis, axis)).toBeLessThan(1e-12);
    }
  });

  test.each(ref.TRICKY)('agrees with the quaternion route (axisAngleFromMatrix): %s', (_name, q) => {
    const R = ref.matrixOfQuat(q);
    const robust = c.axisAngleByAtan2(R);
    const viaQuat = c.axisAngleFromMatrix(R);
    expect(Math.abs(robust.angle - viaQuat.angle)).toBeLessThan(1e-14);
    expect(ref.maxDiff(matrixOf(robust.axis, robust.angle), R)).toBeLessThan(1e-14);
  });

  test('keeps its digits near 0 and near π; the identity has axis [1, 0, 0]', () => {
    expect(Math.abs(c.axisAngleByAtan2(matrixOf(u, 1e-8)).angle - 1e-8)).toBeLessThan(1e-22);
    const nearHalf = c.axisAngleByAtan2(matrixOf(u, Math.PI - 1e-9));
    expect(Math.abs(nearHalf.angle - (Math.PI - 1e-9))).toBeLessThan(1e-15);
    expect(ref.maxDiff(nearHalf.axis, u)).toBeLessThan(1e-15);
    expect(c.axisAngleByAtan2([1, 0, 0, 0, 1, 0, 0, 0, 1])).toEqual({ axis: [1, 0, 0], angle: 0 });
  });
});

describe('axisAngleByTrace, the naive recipe', () => {
  test('is right away from 0 and π', () => {
    const aa = c.axisAngleByTrace(matrixOf(u, 2.1));
    expect(aa.axisDefined).toBe(true);
    expect(Math.abs(aa.angle - 2.1)).toBeLessThan(1e-13);
    expect(ref.maxDiff(aa.axis, u)).toBeLessThan(1e-13);
  });

  test('near 0 it reads the identity and no axis, where atan2 reads θ = 1e-8', () => {
    expect(c.axisAngleByTrace(matrixOf(u, 1e-8))).toEqual({ angle: 0, axis: [0, 0, 0], axisDefined: false });
  });

  test('near π it loses the length of the axis, and at π − 1e-9 the axis itself', () => {
    let worst = 0;
    for (let k = 0; k < 50; k++) {
      const aa = c.axisAngleByTrace(matrixOf(u, Math.PI - 1e-6 * (1 + 0.01 * k)));
      worst = Math.max(worst, Math.abs(norm(aa.axis) - 1));
    }
    expect(worst).toBeGreaterThan(1e-6);
    const lost = c.axisAngleByTrace(matrixOf(u, Math.PI - 1e-9));
    expect(lost.axisDefined).toBe(false);
    expect(lost.angle).toBe(Math.PI);
  });

  test('bad input gets a message', () => {
    expect(() => c.axisAngleByTrace([2, 0, 0, 0, 2, 0, 0, 0, 2])).toThrow(/rotation/);
    expect(() => c.axisAngleByAtan2([-1, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/rotation/);
  });
});
