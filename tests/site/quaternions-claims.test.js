// What lesson 5 (quaternions) states, recomputed: every number and identity of fr.md / en.md is checked against
// independent computations (the textbook products of tests/core/reference.js, Rodrigues' formula, complex
// multiplication, a Jacobi eigen-decomposition, operation counts made by hand here), never the core's code alone;
// where the prose speaks of what the core does (the slide's formulas, the cost table), against the core loaded as
// the site loads it too. Each claim is also found, word for word, in both texts.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { readLesson, readLessonFile } from './course-files.js';
import { matrixOfQuat, maxDiff, mul, qaxis, qconj, qmul, random, transpose } from '../core/reference.js';

const deg = Math.PI / 180;
const fr = readLessonFile('quaternions', 'fr.md');
const en = readLessonFile('quaternions', 'en.md');
const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const X = [1, 0, 0];
const Y = [0, 1, 0];
const Z = [0, 0, 1];

const unit = (v) => v.map((c) => c / Math.hypot(...v));
const dot = (a, b) => a.reduce((s, c, i) => s + c * b[i], 0);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const neg = (q) => q.map((c) => -c);
const trace = (m) => m[0] + m[4] + m[8];
/** Rodrigues: v cos θ + (u × v) sin θ + u (u·v)(1 − cos θ), u unit */
const rodrigues = (u, theta, v) => {
  const uxv = cross(u, v);
  return v.map(
    (x, i) => x * Math.cos(theta) + uxv[i] * Math.sin(theta) + u[i] * dot(u, v) * (1 - Math.cos(theta)),
  );
};
/** the rotation matrix of (θ, u) by Rodrigues, column by column */
const rodriguesMatrix = (u, theta) => {
  const cols = [X, Y, Z].map((e) => rodrigues(u, theta, e));
  return [0, 1, 2].flatMap((r) => cols.map((c) => c[r]));
};
/** (θ, u) of a rotation matrix from its trace and skew part (θ in [0, π]) */
const axisAngleOfMatrix = (m) => {
  const a = [m[7] - m[5], m[2] - m[6], m[3] - m[1]];
  return { angle: Math.atan2(Math.hypot(...a) / 2, (trace(m) - 1) / 2), axis: unit(a) };
};
/** equal up to rounding (and to the sign of zero) */
const expectSame = (a, b) => expect(maxDiff(a, b)).toBeLessThan(1e-15);
const sameRotation = (p, q) => maxDiff(matrixOfQuat(p), matrixOfQuat(q)) < 1e-12;
/** the same claim in both texts: 0{,}7071 in French, 0.7071 in English */
const both = (frText, enText = frText.replaceAll('{,}', '.').replaceAll('\\ ;\\ ', ', ')) => {
  expect(fr).toContain(frText);
  expect(en).toContain(enText);
};
const fixed = (x, digits) => x.toFixed(digits);

/** complex numbers: a + b i as [a, b] */
const cmul = ([a, b], [c, d]) => [a * c - b * d, a * d + b * c];

/** eigen-decomposition of a symmetric 3×3 matrix by Jacobi rotations: { values, vectors (columns) } */
function symmetricEigen(m) {
  let a = [...m];
  let v = [...I];
  for (let sweep = 0; sweep < 50; sweep++)
    for (const [p, q] of [
      [0, 1],
      [0, 2],
      [1, 2],
    ]) {
      const apq = a[3 * p + q];
      if (Math.abs(apq) < 1e-300) continue;
      const theta = (a[3 * q + q] - a[3 * p + p]) / (2 * apq);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      const J = [...I];
      J[3 * p + p] = c;
      J[3 * q + q] = c;
      J[3 * p + q] = s;
      J[3 * q + p] = -s;
      a = mul(transpose(J), mul(a, J));
      v = mul(v, J);
    }
  return { values: [a[0], a[4], a[8]], vectors: v };
}
/** S^e for a symmetric positive definite S */
function symmetricPower(s, e) {
  const { values, vectors } = symmetricEigen(s);
  const D = [values[0] ** e, 0, 0, 0, values[1] ** e, 0, 0, 0, values[2] ** e];
  return mul(vectors, mul(D, transpose(vectors)));
}
const orthogonalityDefect = (m) => Math.hypot(...mul(transpose(m), m).map((c, i) => c - I[i]));

let core;
beforeAll(async () => {
  core = await loadCore();
});

describe('the lesson file', () => {
  it('has the nine steps, each opening on its goal', () => {
    const ids = readLesson('quaternions').steps.map((s) => s.id);
    expect(ids).toEqual([
      'complex-to-quaternions',
      'non-commutative',
      'operations',
      'rotating-with-q',
      'composition',
      'conversions',
      'drift',
      'costs',
      'glm-code',
    ]);
    for (const [text, label] of [
      [fr, '**Objectif.**'],
      [en, '**Goal.**'],
    ]) {
      const sections = text.split(/^## /m).slice(1);
      expect(sections).toHaveLength(ids.length);
      for (const section of sections) expect(section.split('\n\n')[1].startsWith(label)).toBe(true);
    }
  });

  it('shows the five errata of the slides, in both languages', () => {
    expect(fr.match(/^::: erratum$/gm)).toHaveLength(5);
    expect(en.match(/^::: erratum$/gm)).toHaveLength(5);
  });
});

describe('step complex-to-quaternions', () => {
  it('e^(i 30°)(2 + i) = 1.2321 + 1.8660 i: the length √5 kept, the argument grown by 30°', () => {
    const z = [2, 1];
    const image = cmul([Math.cos(30 * deg), Math.sin(30 * deg)], z);
    expect(fixed(image[0], 4)).toBe('1.2321');
    expect(fixed(image[1], 4)).toBe('1.8660');
    expect(Math.hypot(...image)).toBeCloseTo(Math.sqrt(5), 14);
    expect(Math.atan2(image[1], image[0]) - Math.atan2(z[1], z[0])).toBeCloseTo(30 * deg, 14);
    both('$e^{i\\,30°}(2 + i) = 1{,}2321 + 1{,}8660\\,i$');
  });

  it('e^(ia) e^(ib) = e^(i(a + b)), in either order; the complex numbers are the quaternions w + x i', () => {
    const e = (t) => [Math.cos(t), Math.sin(t)];
    expect(maxDiff(cmul(e(0.3), e(1.1)), e(1.4))).toBeLessThan(1e-15);
    expect(maxDiff(cmul(e(1.1), e(0.3)), e(1.4))).toBeLessThan(1e-15);
    const rng = random(5);
    for (let n = 0; n < 50; n++) {
      const [a, b, c, d] = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      const product = qmul([a, b, 0, 0], [c, d, 0, 0]);
      expect(maxDiff(product, [...cmul([a, b], [c, d]), 0, 0])).toBeLessThan(1e-14);
      expect(maxDiff(core.quatMultiply([a, b, 0, 0], [c, d, 0, 0]), product)).toBeLessThan(1e-14);
    }
    both('$w + x\\,i$');
  });

  it('i² = j² = k² = ijk = −1, and the whole table follows: ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j', () => {
    const [one, i, j, k] = [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ];
    for (const u of [i, j, k]) expectSame(qmul(u, u), neg(one));
    expectSame(qmul(qmul(i, j), k), neg(one));
    expectSame(qmul(i, j), k);
    expectSame(qmul(j, k), i);
    expectSame(qmul(k, i), j);
    expectSame(qmul(j, i), neg(k));
    expectSame(qmul(k, j), neg(i));
    expectSame(qmul(i, k), neg(j));
    expectSame(qmul(one, i), i);
    expectSame(qmul(i, one), i);
    // the derivation: from ijk = −1, ij k² = −k, so ij = k
    expectSame(qmul(qmul(i, j), qmul(k, k)), neg(k));
    both('$i^2 = j^2 = k^2 = ijk = -1.$');
    both('$ji = -k$, $kj = -i$, $ik = -j$');
  });

  it('i = [0, (1, 0, 0)] is the half turn about x, j about y, k about z; −1 is the identity, like 1', () => {
    expect(maxDiff(qaxis(X, 180 * deg), [0, 1, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(matrixOfQuat([0, 1, 0, 0]), rodriguesMatrix(X, Math.PI))).toBeLessThan(1e-15);
    expect(maxDiff(matrixOfQuat([0, 0, 1, 0]), rodriguesMatrix(Y, Math.PI))).toBeLessThan(1e-15);
    expect(maxDiff(matrixOfQuat([0, 0, 0, 1]), rodriguesMatrix(Z, Math.PI))).toBeLessThan(1e-15);
    expect(matrixOfQuat([-1, 0, 0, 0])).toEqual(I);
    both('$i = [0, (1, 0, 0)]$');
  });
});

describe('step non-commutative', () => {
  it('the product formula [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂] is Hamilton’s product, and q₁q₂ − q₂q₁ = [0, 2 v₁ × v₂]', () => {
    const rng = random(12);
    for (let n = 0; n < 100; n++) {
      const a = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      const b = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      const [w1, v1, w2, v2] = [a[0], a.slice(1), b[0], b.slice(1)];
      const c = cross(v1, v2);
      const formula = [w1 * w2 - dot(v1, v2), ...v2.map((x, i) => w1 * x + w2 * v1[i] + c[i])];
      expect(maxDiff(qmul(a, b), formula)).toBeLessThan(1e-13);
      const commutator = qmul(a, b).map((x, i) => x - qmul(b, a)[i]);
      expect(maxDiff(commutator, [0, ...c.map((x) => 2 * x)])).toBeLessThan(1e-13);
      const parts = core.quatProductParts(a, b);
      expect(parts.scalar).toBeCloseTo(formula[0], 12);
      expect(maxDiff(parts.cross, c)).toBeLessThan(1e-13);
    }
    both('$$q_1 q_2 - q_2 q_1 = [\\,0,\\ 2\\,\\mathbf{v}_1 \\times \\mathbf{v}_2\\,],$$');
  });

  it('two rotations about one axis commute', () => {
    const u = unit([1, 2, 2]);
    const a = qaxis(u, 0.7);
    const b = qaxis(u, -2.1);
    expect(maxDiff(qmul(a, b), qmul(b, a))).toBeLessThan(1e-15);
  });

  it('quarter turns about x and y: q₁q₂ = [½, (½, ½, ½)], q₂q₁ = [½, (½, ½, −½)], 120° about (1, 1, ±1), 120° apart', () => {
    const q1 = qaxis(X, 90 * deg);
    const q2 = qaxis(Y, 90 * deg);
    const q12 = qmul(q1, q2);
    const q21 = qmul(q2, q1);
    expect(maxDiff(q12, [0.5, 0.5, 0.5, 0.5])).toBeLessThan(1e-15);
    expect(maxDiff(q21, [0.5, 0.5, 0.5, -0.5])).toBeLessThan(1e-15);
    for (const [q, axis] of [
      [q12, [1, 1, 1]],
      [q21, [1, 1, -1]],
    ]) {
      const { angle, axis: found } = axisAngleOfMatrix(matrixOfQuat(q));
      expect(angle).toBeCloseTo(120 * deg, 14);
      expect(maxDiff(found, unit(axis))).toBeLessThan(1e-14);
    }
    expect(Math.abs(dot(q12, q21))).toBeCloseTo(0.5, 15);
    expect(2 * Math.acos(0.5)).toBeCloseTo(120 * deg, 14);
    // the angle that takes one to the other, from the matrices
    expect(axisAngleOfMatrix(mul(transpose(matrixOfQuat(q12)), matrixOfQuat(q21))).angle).toBeCloseTo(
      120 * deg,
      14,
    );
    expect(core.quatCommutatorAngle(q1, q2)).toBeCloseTo(120 * deg, 12);
    both(
      '$q_1 q_2 = [\\frac12, (\\frac12, \\frac12, \\frac12)]$ et $q_2 q_1 = [\\frac12, (\\frac12, \\frac12, -\\frac12)]$',
      '$q_1 q_2 = [\\frac12, (\\frac12, \\frac12, \\frac12)]$ and $q_2 q_1 = [\\frac12, (\\frac12, \\frac12, -\\frac12)]$',
    );
    both('$2\\arccos\\frac12 = 120°$');
  });

  it('ij = k and ji = −k are opposite quaternions but one rotation: half turns about x and y commute as rotations', () => {
    const i = [0, 1, 0, 0];
    const j = [0, 0, 1, 0];
    expectSame(qmul(i, j), neg(qmul(j, i)));
    expect(sameRotation(qmul(i, j), qmul(j, i))).toBe(true);
    expect(
      maxDiff(mul(rodriguesMatrix(Y, Math.PI), rodriguesMatrix(X, Math.PI)), rodriguesMatrix(Z, Math.PI)),
    ).toBeLessThan(1e-15);
    expect(
      maxDiff(mul(rodriguesMatrix(X, Math.PI), rodriguesMatrix(Y, Math.PI)), rodriguesMatrix(Z, Math.PI)),
    ).toBeLessThan(1e-15);
  });
});

describe('step operations', () => {
  it('q = [1, (2, −2, 4)]: q* = [1, (−2, 2, −4)], ‖q‖ = 5, q⁻¹ = [0.04, (−0.08, 0.08, −0.16)], q/‖q‖ = [0.2, (0.4, −0.4, 0.8)]', () => {
    const q = [1, 2, -2, 4];
    expect(qconj(q)).toEqual([1, -2, 2, -4]);
    const norm2 = qmul(q, qconj(q))[0];
    expect(norm2).toBe(25);
    expect(qmul(q, qconj(q)).slice(1)).toEqual([0, 0, 0]);
    const inverse = qconj(q).map((c) => c / norm2);
    expect(maxDiff(inverse, [0.04, -0.08, 0.08, -0.16])).toBeLessThan(1e-16);
    expect(maxDiff(qmul(q, inverse), [1, 0, 0, 0])).toBeLessThan(1e-15);
    expect(
      maxDiff(
        q.map((c) => c / Math.sqrt(norm2)),
        [0.2, 0.4, -0.4, 0.8],
      ),
    ).toBeLessThan(1e-16);
    expect(maxDiff(core.quatInverse(q), inverse)).toBeLessThan(1e-15);
    both('$\\lVert q \\rVert = \\sqrt{1 + 4 + 4 + 16} = 5$');
    both('$q^{-1} = [0{,}04\\ ;\\ (-0{,}08\\ ;\\ 0{,}08\\ ;\\ -0{,}16)]$');
    both('$q / \\lVert q \\rVert = [0{,}2\\ ;\\ (0{,}4\\ ;\\ -0{,}4\\ ;\\ 0{,}8)]$');
    both('$\\lVert q \\rVert^2 = 25$');
  });

  it('(q₁q₂)* = q₂* q₁*, ‖q₁q₂‖ = ‖q₁‖ ‖q₂‖; for a unit q, q⁻¹ = q*', () => {
    const rng = random(3);
    for (let n = 0; n < 100; n++) {
      const a = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      const b = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      expect(maxDiff(qconj(qmul(a, b)), qmul(qconj(b), qconj(a)))).toBeLessThan(1e-13);
      expect(Math.hypot(...qmul(a, b))).toBeCloseTo(Math.hypot(...a) * Math.hypot(...b), 12);
      const u = rng.quaternion();
      expect(maxDiff(qmul(u, qconj(u)), [1, 0, 0, 0])).toBeLessThan(1e-15);
    }
    both('$(q_1 q_2)^* = q_2^*\\,q_1^*$');
  });
});

describe('step rotating-with-q', () => {
  it('p′ = q p q* is pure, as long as p, and p turned by θ about u (Rodrigues), for q = [cos θ/2, sin θ/2 u]', () => {
    const rng = random(21);
    for (let n = 0; n < 100; n++) {
      const u = unit([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]);
      const theta = rng.uniform(-2 * Math.PI, 2 * Math.PI);
      const p = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)];
      const q = qaxis(u, theta);
      const image = qmul(qmul(q, [0, ...p]), qconj(q));
      expect(image[0]).toBeCloseTo(0, 14);
      expect(Math.hypot(...image.slice(1))).toBeCloseTo(Math.hypot(...p), 13);
      expect(maxDiff(image.slice(1), rodrigues(u, theta, p))).toBeLessThan(1e-13);
      // −q gives the same point; the scalar part of q p is −sin(θ/2) u·p
      const minus = qmul(qmul(neg(q), [0, ...p]), qconj(neg(q)));
      expect(maxDiff(minus, image)).toBeLessThan(1e-14);
      expect(qmul(q, [0, ...p])[0]).toBeCloseTo(-Math.sin(theta / 2) * dot(u, p), 13);
      // −q is the angle θ + 360° about u
      expect(maxDiff(qaxis(u, theta + 2 * Math.PI), neg(q))).toBeLessThan(1e-14);
    }
  });

  it('the quarter turn about z is q = [0.7071, (0, 0, 0.7071)] and sends (1, 0, 0) to (0, 1, 0); q p alone turns by 45°', () => {
    const q = qaxis(Z, 90 * deg);
    expect(fixed(q[0], 4)).toBe('0.7071');
    expect(fixed(q[3], 4)).toBe('0.7071');
    expect(maxDiff(qmul(qmul(q, [0, 1, 0, 0]), qconj(q)), [0, 0, 1, 0])).toBeLessThan(1e-15);
    const half = qmul(q, [0, 1, 0, 0]);
    expect(maxDiff(half, [0, Math.SQRT1_2, Math.SQRT1_2, 0])).toBeLessThan(1e-15);
    expect(Math.atan2(half[2], half[1])).toBeCloseTo(45 * deg, 15);
    both('$q = [0{,}7071\\ ;\\ (0\\ ;\\ 0\\ ;\\ 0{,}7071)]$');
    both('$q\\,[0, (1, 0, 0)] = [0, (0{,}7071\\ ;\\ 0{,}7071\\ ;\\ 0)]$');
  });

  it('with p = (1, 0, 1): q p = [−0.7071, (0.7071, 0.7071, 0.7071)], and q p q* = [0, (0, 1, 1)]', () => {
    const q = qaxis(Z, 90 * deg);
    const qp = qmul(q, [0, 1, 0, 1]);
    expect(maxDiff(qp, [-Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2])).toBeLessThan(1e-15);
    expect(qp[0]).toBeCloseTo(-Math.sin(45 * deg) * dot(Z, [1, 0, 1]), 15);
    expect(maxDiff(qmul(qp, qconj(q)), [0, 0, 1, 1])).toBeLessThan(1e-15);
    both(
      '$q\\,p = [-0{,}7071\\ ;\\ (0{,}7071\\ ;\\ 0{,}7071\\ ;\\ 0{,}7071)]$',
      '$q\\,p = [-0.7071, (0.7071, 0.7071, 0.7071)]$',
    );
    both('$q\\,p\\,q^* = [0, (0, 1, 1)]$');
  });

  it('about c = (1, 0, 0), the quarter turn about z sends (2, 0, 0) to (1, 1, 0) and leaves c in place', () => {
    const c = [1, 0, 0];
    const about = (p) =>
      rodrigues(
        Z,
        90 * deg,
        p.map((x, i) => x - c[i]),
      ).map((x, i) => x + c[i]);
    expect(maxDiff(about([2, 0, 0]), [1, 1, 0])).toBeLessThan(1e-15);
    expect(maxDiff(about(c), c)).toBeLessThan(1e-15);
    expect(maxDiff(core.rotateAboutPoint(qaxis(Z, 90 * deg), c, [2, 0, 0]), [1, 1, 0])).toBeLessThan(1e-15);
    both('$$R(p) = c + q\\,(p - c)\\,q^*.$$');
    both('$p = (2, 0, 0)$');
    both('$(1, 1, 0)$');
  });
});

describe('step composition', () => {
  it('(q₂q₁) p (q₂q₁)* is q₁ then q₂, and R(q₂q₁) = R(q₂) R(q₁)', () => {
    const rng = random(8);
    for (let n = 0; n < 100; n++) {
      const q1 = rng.quaternion();
      const q2 = rng.quaternion();
      const p = [0, rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)];
      const twice = qmul(qmul(q2, qmul(qmul(q1, p), qconj(q1))), qconj(q2));
      const r = qmul(q2, q1);
      expect(maxDiff(qmul(qmul(r, p), qconj(r)), twice)).toBeLessThan(1e-14);
      expect(maxDiff(qconj(r), qmul(qconj(q1), qconj(q2)))).toBeLessThan(1e-15);
      expect(maxDiff(matrixOfQuat(r), mul(matrixOfQuat(q2), matrixOfQuat(q1)))).toBeLessThan(1e-14);
    }
    both('$R(q_2 q_1) = R(q_2)\\,R(q_1)$');
  });

  it('the quarter turn about x then about y is q₂q₁ = [½, (½, ½, −½)], 120° about (1, 1, −1)/√3', () => {
    const r = qmul(qaxis(Y, 90 * deg), qaxis(X, 90 * deg));
    expect(maxDiff(r, [0.5, 0.5, 0.5, -0.5])).toBeLessThan(1e-15);
    // x first: Ry(90°) Rx(90°) by Rodrigues
    const R = mul(rodriguesMatrix(Y, 90 * deg), rodriguesMatrix(X, 90 * deg));
    const { angle, axis } = axisAngleOfMatrix(R);
    expect(angle).toBeCloseTo(120 * deg, 14);
    expect(maxDiff(axis, unit([1, 1, -1]))).toBeLessThan(1e-14);
    both('$q_2 q_1 = [\\frac12, (\\frac12, \\frac12, -\\frac12)]$');
    both('$(1, 1, -1)/\\sqrt3$');
  });
  it('the step’s quick check: the quarter turn about x then about y, Ry(90°) Rx(90°), sends x to −z, as q₂q₁ does', () => {
    const check = readLesson('quaternions')
      .steps.find((s) => s.id === 'composition')
      .widgets.find((w) => w.widget === 'quick-check').props;
    expect(check.factors).toEqual([
      { axis: 'y', angleDeg: 90 },
      { axis: 'x', angleDeg: 90 },
    ]);
    const R = mul(rodriguesMatrix(Y, 90 * deg), rodriguesMatrix(X, 90 * deg));
    const image = [R[0], R[3], R[6]];
    expect(maxDiff(image, [0, 0, -1])).toBeLessThan(1e-15);
    const r = qmul(qaxis(Y, 90 * deg), qaxis(X, 90 * deg));
    expect(maxDiff(qmul(qmul(r, [0, ...X]), qconj(r)).slice(1), image)).toBeLessThan(1e-15);
    const C = core.matMul(core.rotationY(90 * deg), core.rotationX(90 * deg));
    expect(maxDiff(core.matApply(C, X), image)).toBeLessThan(1e-15);
  });
});

describe('step conversions', () => {
  it('the matrix as the prose writes it is the matrix of q p q*, and its trace is 4w² − 1', () => {
    const rng = random(17);
    for (let n = 0; n < 100; n++) {
      const [w, x, y, z] = rng.quaternion();
      const R = [
        w * w + x * x - y * y - z * z,
        2 * x * y - 2 * w * z,
        2 * x * z + 2 * w * y,
        2 * x * y + 2 * w * z,
        w * w - x * x + y * y - z * z,
        2 * y * z - 2 * w * x,
        2 * x * z - 2 * w * y,
        2 * y * z + 2 * w * x,
        w * w - x * x - y * y + z * z,
      ];
      const q = [w, x, y, z];
      const cols = [X, Y, Z].map((e) => qmul(qmul(q, [0, ...e]), qconj(q)).slice(1));
      expect(
        maxDiff(
          R,
          [0, 1, 2].flatMap((r) => cols.map((c) => c[r])),
        ),
      ).toBeLessThan(1e-14);
      expect(trace(R)).toBeCloseTo(4 * w * w - 1, 13);
      expect(3 * w * w - x * x - y * y - z * z).toBeCloseTo(4 * w * w - 1, 13);
      // back: w = √(1 + tr)/2, x = (m32 − m23)/4w …, for w > 0; Shepperd's 4x² = 1 + m11 − m22 − m33
      if (w > 0.1) {
        const wb = Math.sqrt(1 + trace(R)) / 2;
        const back = [wb, (R[7] - R[5]) / (4 * wb), (R[2] - R[6]) / (4 * wb), (R[3] - R[1]) / (4 * wb)];
        expect(maxDiff(back, q)).toBeLessThan(1e-12);
      }
      expect(1 + R[0] - R[4] - R[8]).toBeCloseTo(4 * x * x, 13);
      expect(Math.max(...q.map(Math.abs))).toBeGreaterThanOrEqual(0.5 - 1e-15);
    }
    both('$4x^2 = 1 + m_{11} - m_{22} - m_{33}$');
    both('$\\frac12$');
  });

  it('erratum: for q = (0.8, 0.2, 0.4, 0.4) the slide’s w is 0.68, the right one 0.8 (the core shows both)', () => {
    const q = [0.8, 0.2, 0.4, 0.4];
    expect(Math.hypot(...q)).toBeCloseTo(1, 15);
    const m = matrixOfQuat(q);
    const slide = Math.sqrt((1 + m[0] ** 2 + m[4] ** 2 + m[8] ** 2) / 4);
    expect(slide).toBeCloseTo(0.68, 14);
    expect(Math.sqrt(1 + trace(m)) / 2).toBeCloseTo(0.8, 14);
    expect(core.quatFromMatrixBySlide(m)[0]).toBeCloseTo(0.68, 12);
    expect(core.quatFromMatrixByTrace(m)[0]).toBeCloseTo(0.8, 12);
    expect(maxDiff(core.quatFromMatrix(m), q)).toBeLessThan(1e-14);
    both('$q = (0{,}8\\ ;\\ 0{,}2\\ ;\\ 0{,}4\\ ;\\ 0{,}4)$');
    both('$w = 0{,}68$');
  });

  it('near the half turn the trace formula divides by a small 4w and loses digits; Shepperd’s branch does not', () => {
    const u = unit([1, 2, 2]);
    const theta = Math.PI - 1e-7;
    const q = qaxis(u, theta);
    const m = rodriguesMatrix(u, theta);
    const byTrace = core.quatFromMatrixByTrace(m);
    const robust = core.quatFromMatrix(m);
    const errorOf = (p) => Math.min(maxDiff(p, q), maxDiff(p, neg(q)));
    expect(errorOf(robust)).toBeLessThan(1e-14);
    expect(errorOf(byTrace)).toBeGreaterThan(1e3 * errorOf(robust) + 1e-12);
    expect(core.quatFromMatrixBranch(m)).not.toBe('w');
  });

  it('erratum: acos(w² − ‖v‖²) reads the turn by 270° about z as 90° about z; 2 atan2(‖v‖, w) reads 270°', () => {
    const q = qaxis(Z, 270 * deg);
    expect(maxDiff(q, [-Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(1e-15);
    const v = Math.hypot(...q.slice(1));
    expect(q[0] ** 2 - v ** 2).toBeCloseTo(Math.cos(270 * deg), 15);
    const slide = Math.acos(q[0] ** 2 - v ** 2);
    expect(slide / deg).toBeCloseTo(90, 12);
    expect(core.angleFromQuatBySlide(q) / deg).toBeCloseTo(90, 12);
    // 90° about +z is not this rotation; 90° about −z is
    expect(sameRotation(qaxis(Z, slide), q)).toBe(false);
    expect(sameRotation(qaxis([0, 0, -1], 90 * deg), q)).toBe(true);
    const right = 2 * Math.atan2(v, q[0]);
    expect(right / deg).toBeCloseTo(270, 12);
    expect(sameRotation(qaxis(unit(q.slice(1)), right), q)).toBe(true);
    both('$(-0{,}7071\\ ;\\ 0\\ ;\\ 0\\ ;\\ 0{,}7071)$');
    both('$\\theta = 2\\,\\mathrm{atan2}(\\lVert \\mathbf{v} \\rVert, w)$');
  });

  it('acos is imprecise near 0 where 2 atan2(‖v‖, w) is not', () => {
    const q = qaxis(unit([1, 2, 2]), 1e-9);
    const v = Math.hypot(...q.slice(1));
    expect(Math.abs(2 * Math.atan2(v, q[0]) - 1e-9)).toBeLessThan(1e-22);
    expect(Math.abs(Math.acos(q[0] ** 2 - v ** 2) - 1e-9)).toBeGreaterThan(1e-10);
  });
});

describe('step drift', () => {
  it('R(RᵀR)^(−1/2) is the orthogonal factor Q of R = QS; the slide’s R(RᵀR)^(1/2) is QS², further from a rotation', () => {
    const rng = random(31);
    for (let n = 0; n < 20; n++) {
      const Q = matrixOfQuat(rng.quaternion());
      const R = Q.map((c) => c + rng.uniform(-1e-2, 1e-2));
      const RtR = mul(transpose(R), R);
      const right = mul(R, symmetricPower(RtR, -0.5));
      const slide = mul(R, symmetricPower(RtR, 0.5));
      expect(orthogonalityDefect(right)).toBeLessThan(1e-13);
      expect(orthogonalityDefect(slide)).toBeGreaterThan(orthogonalityDefect(R));
      const S = symmetricPower(RtR, 0.5);
      expect(maxDiff(mul(right, S), R)).toBeLessThan(1e-13);
      expect(maxDiff(slide, mul(right, mul(S, S)))).toBeLessThan(1e-13);
      expect(maxDiff(core.nearestRotation(R), right)).toBeLessThan(1e-12);
    }
  });

  it('for R = diag(1.01, 1, 0.99) the correct form gives I, the slide’s diag(1.0201, 1, 0.9801)', () => {
    const R = [1.01, 0, 0, 0, 1, 0, 0, 0, 0.99];
    const RtR = mul(transpose(R), R);
    expect(maxDiff(mul(R, symmetricPower(RtR, -0.5)), I)).toBeLessThan(1e-14);
    expect(maxDiff(mul(R, symmetricPower(RtR, 0.5)), [1.0201, 0, 0, 0, 1, 0, 0, 0, 0.9801])).toBeLessThan(
      1e-14,
    );
    both('$R = \\mathrm{diag}(1{,}01\\ ;\\ 1\\ ;\\ 0{,}99)$');
    both('$\\mathrm{diag}(1{,}0201\\ ;\\ 1\\ ;\\ 0{,}9801)$');
    both("$$R' = R\\,(R^\\top R)^{-1/2}.$$");
  });
});

describe('step costs', () => {
  /** operations counted by hand from the formulas */
  const COUNTS = {
    composeMatrix: { M: 9 * 3, A: 9 * 2 }, // nine entries, each a dot product of 3
    composeQuaternion: { M: 4 * 4, A: 4 * 3 }, // four components, each a sum of four products
    rotateMatrix: { M: 3 * 3, A: 3 * 2 },
    // t = 2 v × p: a cross product (6M 3A) doubled by additions (3A); w t (3M); v × t (6M 3A); p + w t + v × t (6A)
    rotateCrossForm: { M: 6 + 3 + 6, A: 3 + 3 + 3 + 6 },
    rotateHamilton: { M: 2 * 16, A: 2 * 12 },
  };

  it('counts 27M 18A, 16M 12A, 9M 6A, 15M 15A and 32M 24A, as the core’s own kernels do', () => {
    expect(COUNTS.composeMatrix).toEqual({ M: 27, A: 18 });
    expect(COUNTS.composeQuaternion).toEqual({ M: 16, A: 12 });
    expect(COUNTS.rotateMatrix).toEqual({ M: 9, A: 6 });
    expect(COUNTS.rotateCrossForm).toEqual({ M: 15, A: 15 });
    expect(COUNTS.rotateHamilton).toEqual({ M: 32, A: 24 });
    const rows = core.operationCounts();
    const row = (operation, form) => rows.find((r) => r.operation === operation && r.form === form);
    const expectRow = (r, { M, A }) => expect([r.multiplications, r.additions]).toEqual([M, A]);
    expectRow(row('compose', 'matrix'), COUNTS.composeMatrix);
    expectRow(row('compose', 'quaternion'), COUNTS.composeQuaternion);
    expectRow(row('rotate', 'matrix'), COUNTS.rotateMatrix);
    expectRow(row('rotate', 'cross-form'), COUNTS.rotateCrossForm);
    expectRow(row('rotate', 'hamilton-products'), COUNTS.rotateHamilton);
    for (const text of ['$27M\\,18A$', '$16M\\,12A$', '$9M\\,6A$', '$32M\\,24A$', '$15M\\,15A$']) both(text);
  });

  it('the t = 2 v × p form is q p q*', () => {
    const rng = random(2);
    for (let n = 0; n < 100; n++) {
      const q = rng.quaternion();
      const [w, v] = [q[0], q.slice(1)];
      const p = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)];
      const t = cross(v, p).map((c) => 2 * c);
      const vt = cross(v, t);
      const image = p.map((c, i) => c + w * t[i] + vt[i]);
      expect(maxDiff(image, qmul(qmul(q, [0, ...p]), qconj(q)).slice(1))).toBeLessThan(1e-14);
    }
    both(
      "$$\\mathbf{t} = 2\\,\\mathbf{v} \\times \\mathbf{p}, \\qquad \\mathbf{p}' = \\mathbf{p} + w\\,\\mathbf{t} + \\mathbf{v} \\times \\mathbf{t}$$",
    );
  });
});

describe('step glm-code', () => {
  it('angleAxis with the axis (1, 1, 0) as typed: a quaternion of norm √1.5 ≈ 1.2247', () => {
    // GLM's angleAxis: [cos(θ/2), sin(θ/2) axis], the axis used as given
    const theta = 90 * deg;
    const q = [Math.cos(theta / 2), ...[1, 1, 0].map((c) => c * Math.sin(theta / 2))];
    expect(Math.hypot(...q)).toBeCloseTo(Math.sqrt(1.5), 15);
    expect(fixed(Math.sqrt(1.5), 4)).toBe('1.2247');
    // and q p q* scales every length by ‖q‖² = 1.5
    const rng = random(9);
    for (let n = 0; n < 20; n++) {
      const p = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)];
      const image = qmul(qmul(q, [0, ...p]), qconj(q));
      expect(Math.hypot(...image)).toBeCloseTo(1.5 * Math.hypot(...p), 13);
    }
    both('$\\lVert q \\rVert^2 = 1{,}5$');
    both('$\\sqrt{1{,}5} \\approx 1{,}2247$');
  });

  it('the code view normalises the axis and names quat and glMultMatrixf, the slide’s typos only in comments', () => {
    const code = readLessonFile('quaternions', 'code/glm-code.cpp');
    expect(code).toContain('angleAxis(radians(90.0f), normalize(vec3(1.0f, 1.0f, 0.0f)))');
    expect(code).toContain('const quat q = q0 * q1;');
    const lines = code.split('\n').map((line) => line.replace(/\/\/.*$/, ''));
    expect(lines.some((line) => /\bquad\b|glmMultMatrixf/.test(line))).toBe(false);
    expect(code).toContain('glMultMatrixf(&rotation[0][0])');
    both('`glMultMatrixf(...)`');
  });
});
