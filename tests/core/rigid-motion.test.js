import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import {
  PI,
  apply,
  diffUpToSign,
  matrixOfQuat,
  maxDiff,
  qaxis,
  qconj,
  qmul,
  qrotate,
  random,
} from './reference.js';

// Lesson 7's core through the facade, on the wasm build, against the reference maths of reference.js (matrices of
// quaternions, Hamilton products, Rodrigues' rotation written here from its vector form).

let core;
beforeAll(async () => {
  core = await loadCore();
});

const add = (a, b) => a.map((x, i) => x + b[i]);
const sub = (a, b) => a.map((x, i) => x - b[i]);
const scale = (a, s) => a.map((x) => x * s);
const dot = (a, b) => a.reduce((sum, x, i) => sum + x * b[i], 0);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** Rotation of v about the unit u by θ: v cos θ + (u × v) sin θ + u (u·v)(1 − cos θ). */
const rodrigues = (u, th, v) =>
  add(
    add(scale(v, Math.cos(th)), scale(cross(u, v), Math.sin(th))),
    scale(u, dot(u, v) * (1 - Math.cos(th))),
  );
/** p ↦ R p + t with the reference matrix of q. */
const move = (q, t, p) => add(apply(matrixOfQuat(q), p), t);
/** [R t; 0 0 0 1], row-major. */
function homogeneous(q, t) {
  const r = matrixOfQuat(q);
  return [...r.slice(0, 3), t[0], ...r.slice(3, 6), t[1], ...r.slice(6, 9), t[2], 0, 0, 0, 1];
}
function mul4(a, b) {
  const out = new Array(16).fill(0);
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) out[4 * i + j] += a[4 * i + k] * b[4 * k + j];
  return out;
}
const rng = random(2026);
const vector = (size) => [0, 0, 0].map(() => rng.uniform(-size, size));
const dualQuat = (q, t) => ({ real: q, dual: scale(qmul([0, ...t], q), 0.5) });
const dqDiff = (a, b) =>
  Math.min(
    Math.max(maxDiff(a.real, b.real), maxDiff(a.dual, b.dual)),
    Math.max(maxDiff(a.real, scale(b.real, -1)), maxDiff(a.dual, scale(b.dual, -1))),
  );

describe('rigid motions and their 4×4 matrices', () => {
  it('the matrix is [R t; 0 0 0 1], and reads back', () => {
    for (let n = 0; n < 50; n++) {
      const q = rng.quaternion(),
        t = vector(3);
      const m = core.rigidMotionMatrix(q, t);
      expect(maxDiff(m, homogeneous(q, t))).toBeLessThan(1e-14);
      const back = core.rigidMotionFromMatrix(m);
      expect(diffUpToSign(back.q, q)).toBeLessThan(1e-13);
      expect(maxDiff(back.t, t)).toBeLessThan(1e-15);
      expect(maxDiff(core.dualQuatToMatrix(dualQuat(q, t)), homogeneous(q, t))).toBeLessThan(1e-14);
      expect(dqDiff(core.dualQuatFromMatrix(m), dualQuat(q, t))).toBeLessThan(1e-13);
    }
  });

  it('refuses a matrix that is not a rigid motion, with a message', () => {
    const m = core.rigidMotionMatrix([1, 0, 0, 0], [1, 2, 3]);
    expect(() => core.rigidMotionFromMatrix(m.map((x, i) => (i === 14 ? 0.5 : x)))).toThrow(
      /rigidMotionFromMatrix: .*last row is 0 0 0\.5 1, not 0 0 0 1/,
    );
    expect(() => core.dualQuatFromMatrix(m.map((x, i) => (i === 0 ? 2 : x)))).toThrow(/not a rotation/);
    expect(() => core.rigidMotionFromMatrix(m.slice(0, 9))).toThrow(
      'rigidMotionFromMatrix: m must be a 4×4 matrix (16 numbers, row-major), got an array of 9',
    );
  });

  it('compose is the product of the matrices, b first', () => {
    for (let n = 0; n < 50; n++) {
      const a = { q: rng.quaternion(), t: vector(3) },
        b = { q: rng.quaternion(), t: vector(3) };
      const ab = core.rigidMotionCompose(a, b);
      expect(
        maxDiff(homogeneous(ab.q, ab.t), mul4(homogeneous(a.q, a.t), homogeneous(b.q, b.t))),
      ).toBeLessThan(1e-13);
    }
    expect(() => core.rigidMotionCompose({ q: [1, 0, 0, 0] }, { q: [1, 0, 0, 0], t: [0, 0, 0] })).toThrow(
      'rigidMotionCompose: a.t must be a vector [x, y, z]',
    );
  });

  it('a rotation about a point keeps the point and turns the rest about it', () => {
    const q = qaxis([0, 0.6, 0.8], 1.1),
      c = [1, -2, 0.5],
      p = [0.3, 0.7, -1.2];
    const m = core.rotationAboutPoint(q, c);
    expect(maxDiff(move(m.q, m.t, c), c)).toBeLessThan(1e-14);
    expect(maxDiff(move(m.q, m.t, p), add(qrotate(q, sub(p, c)), c))).toBeLessThan(1e-14);
  });

  it('the linear blend of two rotations is not a rotation (det and orthogonality say so)', () => {
    const a = { q: qaxis([0, 0, 1], PI / 3), t: [1, 0, 0] },
      b = { q: qaxis([0, 0, 1], -PI / 3), t: [0, 2, 0] };
    const blend = core.linearBlendRigid([a, b], [0.5, 0.5]);
    expect(maxDiff(blend.matrix, [0.5, 0, 0, 0.5, 0, 0.5, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1])).toBeLessThan(1e-15);
    expect(blend.determinant).toBeCloseTo(0.25, 14);
    expect(blend.orthogonalityError).toBeCloseTo(Math.sqrt(2) * 0.75, 14);
    expect(() => core.linearBlendRigid([a, b], [1])).toThrow(
      'linearBlendRigid: linearBlendRigid needs one weight',
    );
    expect(() => core.linearBlendRigid([a, { q: [1, 0, 0] }], [1, 0])).toThrow(
      'linearBlendRigid: motions[1].q must be a quaternion',
    );
  });
});

describe('dual numbers', () => {
  it('ε² = 0, and f(a + εb) = f(a) + ε f′(a) b', () => {
    expect(core.dualNumberProduct([0, 1], [0, 1])).toEqual([0, 0]);
    expect(core.dualNumberProduct([2, 3], [5, 7])).toEqual([10, 29]);
    const derivative = {
      sin: Math.cos,
      cos: (a) => -Math.sin(a),
      exp: Math.exp,
      sqrt: (a) => 1 / (2 * Math.sqrt(a)),
      square: (a) => 2 * a,
      inverse: (a) => -1 / (a * a),
    };
    const value = { sin: Math.sin, cos: Math.cos, exp: Math.exp, sqrt: Math.sqrt, square: (a) => a * a };
    value.inverse = (a) => 1 / a;
    for (const name of Object.keys(derivative)) {
      const [re, du] = core.dualNumberApply(name, [1.3, 0.6]);
      expect(re).toBeCloseTo(value[name](1.3), 14);
      expect(du).toBeCloseTo(derivative[name](1.3) * 0.6, 14);
    }
    expect(() => core.dualNumberApply('tan', [1, 0])).toThrow(/sin, cos, exp, sqrt, square, inverse/);
    expect(() => core.dualNumberApply('inverse', [0, 1])).toThrow(/no inverse/);
    expect(() => core.dualNumberProduct([1], [0, 1])).toThrow('x must be a dual number [a, b]');
  });
});

describe('dual quaternions: conjugates, norm, screw, ScLERP', () => {
  it('σ σ* = 1, and σ (1 + εp) σ̄* = 1 + ε(Rp + t)', () => {
    const q = rng.quaternion(),
      t = vector(3),
      p = vector(2);
    const s = dualQuat(q, t);
    const inv = core.dualQuatConjugate(s);
    const one = core.dualQuatMultiply(s, inv);
    expect(dqDiff(one, { real: [1, 0, 0, 0], dual: [0, 0, 0, 0] })).toBeLessThan(1e-14);
    const c = core.dualQuatConjugateCombined(s);
    expect(c.real).toEqual(qconj(s.real));
    expect(maxDiff(c.dual, scale(qconj(s.dual), -1))).toBe(0);
    const dual = add(add(qmul(qmul(s.real, [0, ...p]), c.real), qmul(s.real, c.dual)), qmul(s.dual, c.real));
    expect(maxDiff(dual, [0, ...move(q, t, p)])).toBeLessThan(1e-13);
  });

  it('the norm is a dual number; normalising makes |r| = 1 and r·d = 0', () => {
    const s = dualQuat(rng.quaternion(), vector(3));
    expect(core.dualQuatNorm(s).real).toBeCloseTo(1, 14);
    expect(core.dualQuatNorm(s).dual).toBeCloseTo(0, 14);
    const blown = { real: scale(s.real, 2.5), dual: add(scale(s.dual, 2.5), scale(s.real, 0.7)) };
    const n = core.dualQuatNorm(blown);
    expect(n.real).toBeCloseTo(2.5, 13);
    expect(n.dual).toBeCloseTo(0.7, 13);
    expect(dqDiff(core.dualQuatNormalize(blown), s)).toBeLessThan(1e-14);
    expect(() => core.dualQuatNormalize({ real: [0, 0, 0, 0], dual: [1, 0, 0, 0] })).toThrow(/real part/);
  });

  it('Chasles: rotating about the screw axis and sliding along it is the motion; the screw reads back', () => {
    for (let k = 0; k < 30; k++) {
      const q = rng.quaternion(),
        t = vector(3),
        p = vector(2);
      const screw = core.dualQuatScrew(dualQuat(q, t));
      expect(screw.pureTranslation).toBe(false);
      expect(dot(screw.point, screw.direction)).toBeCloseTo(0, 10);
      expect(maxDiff(screw.moment, cross(screw.point, screw.direction))).toBeLessThan(1e-14);
      const expected = add(
        add(rodrigues(screw.direction, screw.angle, sub(p, screw.point)), screw.point),
        scale(screw.direction, screw.slide),
      );
      expect(maxDiff(expected, move(q, t, p))).toBeLessThan(1e-9);
      expect(dqDiff(core.dualQuatFromScrew(screw), dualQuat(q, t))).toBeLessThan(1e-12);
    }
    const slide = core.dualQuatScrew(dualQuat([1, 0, 0, 0], [0, 3, 4]));
    expect(slide).toMatchObject({ angle: 0, pureTranslation: true, pitch: Infinity });
    expect(maxDiff(slide.direction, [0, 0.6, 0.8])).toBeLessThan(1e-15);
    expect(() =>
      core.dualQuatFromScrew({ angle: 1, slide: 0, direction: [0, 0, 0], point: [0, 0, 0] }),
    ).toThrow(/direction/);
  });

  it('ScLERP at t is the relative screw with θt and dt; the separate path is a straight segment', () => {
    const a = dualQuat(qaxis([0.36, 0.48, 0.8], 0.4), [1, -2, 0.5]);
    const b = dualQuat(qaxis([-0.6, 0, 0.8], 2.2), [-1, 3, 2]);
    const rel = core.dualQuatScrew(core.dualQuatMultiply(core.dualQuatConjugate(a), b));
    const p = [0.2, -0.4, 0.9];
    const n = 5;
    const path = core.rigidInterpolationPath('sclerp', a, b, n);
    const separate = core.rigidInterpolationPath('separate', a, b, n);
    const dlb = core.rigidInterpolationPath('dlb', a, b, n);
    expect(path.quats).toBeInstanceOf(Float64Array);
    expect(path.quats.length).toBe(4 * n);
    expect(path.translations.length).toBe(3 * n);
    for (let k = 0; k < n; k++) {
      const t = k / (n - 1);
      const x = add(
        add(rodrigues(rel.direction, rel.angle * t, sub(p, rel.point)), rel.point),
        scale(rel.direction, rel.slide * t),
      );
      const expected = move(a.real, [1, -2, 0.5], x);
      const s = core.sclerp(a, b, t);
      expect(maxDiff(core.dualQuatTransformPoint(s, p), expected)).toBeLessThan(1e-9);
      const qk = Array.from(path.quats.slice(4 * k, 4 * k + 4)),
        tk = Array.from(path.translations.slice(3 * k, 3 * k + 3));
      expect(maxDiff(move(qk, tk, p), expected)).toBeLessThan(1e-9);
      const lerp = add(scale([1, -2, 0.5], 1 - t), scale([-1, 3, 2], t));
      expect(maxDiff(Array.from(separate.translations.slice(3 * k, 3 * k + 3)), lerp)).toBeLessThan(1e-14);
      expect(Math.hypot(...dlb.quats.slice(4 * k, 4 * k + 4))).toBeCloseTo(1, 14);
    }
    const minusB = { real: scale(b.real, -1), dual: scale(b.dual, -1) };
    expect(dqDiff(core.sclerp(a, minusB, 0.3), core.sclerp(a, b, 0.3))).toBeLessThan(1e-12);
    expect(() => core.rigidInterpolationPath('lerp', a, b, 3)).toThrow(/sclerp, separate or dlb/);
    expect(() => core.rigidInterpolationPath('dlb', a, b, 1)).toThrow(/2 to 100000 samples/);
  });
});
