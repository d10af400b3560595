// What lesson 3 (rodrigues) states, recomputed: every number and identity of fr.md / en.md is checked against the
// independent reference maths of tests/core/reference.js (rotations built from quaternions, never from Rodrigues'
// formula) and, where the prose speaks of what the core does, against the core loaded as the site loads it.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { readLessonFile } from './course-files.js';
import {
  Rx,
  Ry,
  Rz,
  apply,
  eulerMatrix,
  matrixOfQuat,
  maxDiff,
  mul,
  qaxis,
  qmul,
  random,
  transpose,
} from '../core/reference.js';

const deg = Math.PI / 180;
const fr = readLessonFile('rodrigues', 'fr.md');
const en = readLessonFile('rodrigues', 'en.md');
const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];

const unit = (v) => v.map((c) => c / Math.hypot(...v));
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const add = (...ms) => ms[0].map((_, i) => ms.reduce((s, m) => s + m[i], 0));
const scale = (k, m) => m.map((c) => k * c);
const outer = (a, b) => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => a[r] * b[c]));
const trace = (m) => m[0] + m[4] + m[8];
/** the rotation by θ about u, from the reference quaternion (independent of Rodrigues' formula) */
const rot = (u, theta) => matrixOfQuat(qaxis(unit(u), theta));
/** U, written from its definition Uv = u × v: its columns are u × x, u × y, u × z */
const crossOf = (u) => {
  const [c1, c2, c3] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((e) => cross(u, e));
  return [c1[0], c2[0], c3[0], c1[1], c2[1], c3[1], c1[2], c2[2], c3[2]];
};
/** (θ, u) read from a rotation by an eigen-decomposition-free route: u ∝ vee(R − Rᵀ), θ from atan2 */
const axisAngleOf = (m) => {
  const a = [m[7] - m[5], m[2] - m[6], m[3] - m[1]];
  return { angle: Math.atan2(Math.hypot(...a) / 2, (trace(m) - 1) / 2), axis: unit(a) };
};
/** a uniform number in [0, 1) from the reference PRNG */
const generator = (seed) => {
  const r = random(seed);
  return () => r.uniform();
};
const randomRotations = (n, seed) => {
  const rng = generator(seed);
  return Array.from({ length: n }, () => {
    const u = unit([rng() * 2 - 1, rng() * 2 - 1, rng() * 2 - 1]);
    return { u, theta: (rng() * 2 - 1) * Math.PI };
  });
};

let core;
beforeAll(async () => {
  core = await loadCore();
});

describe('step axis-angle', () => {
  it('Ry(90°) Rx(90°) is one turn of 120° about (1, 1, −1)/√3', () => {
    const m = mul(Ry(90 * deg), Rx(90 * deg));
    const u = unit([1, 1, -1]);
    expect(maxDiff(apply(m, u), u)).toBeLessThan(1e-15);
    expect(maxDiff(m, rot(u, 120 * deg))).toBeLessThan(1e-15);
    expect(fr).toContain('un seul tour de $120°$ autour de l’axe $(1, 1, -1)/\\sqrt{3}$');
    expect(en).toContain('a single turn of $120°$ about the axis $(1, 1, -1)/\\sqrt{3}$');
  });

  it('intrinsic ZYZ (30°, 45°, 60°) is a turn of about 98.42° about (0.1308, 0.4882, 0.8629), as the core says too', () => {
    const m = eulerMatrix('ZYZ', 'intrinsic', [30 * deg, 45 * deg, 60 * deg]);
    const { angle, axis } = axisAngleOf(m);
    expect(angle / deg).toBeCloseTo(98.42, 2);
    [0.1308, 0.4882, 0.8629].forEach((c, i) => expect(axis[i]).toBeCloseTo(c, 4));
    expect(maxDiff(m, rot(axis, angle))).toBeLessThan(1e-14);
    const read = core.axisAngleFromMatrix(
      core.matrixFromEuler(
        'ZYZ',
        'intrinsic',
        [30, 45, 60].map((a) => a * deg),
      ),
    );
    expect(read.angle).toBeCloseTo(angle, 12);
    expect(maxDiff(read.axis, axis)).toBeLessThan(1e-12);
    expect(fr).toContain(
      '$98{,}42°$ autour de $\\mathbf{u} \\approx (0{,}1308\\ ;\\ 0{,}4882\\ ;\\ 0{,}8629)$',
    );
    expect(en).toContain('$98.42°$ about $\\mathbf{u} \\approx (0.1308, 0.4882, 0.8629)$');
  });

  it('det(R − I) = 0 for rotations (1 is an eigenvalue), as the proof says', () => {
    const det = (m) =>
      m[0] * (m[4] * m[8] - m[5] * m[7]) -
      m[1] * (m[3] * m[8] - m[5] * m[6]) +
      m[2] * (m[3] * m[7] - m[4] * m[6]);
    for (const { u, theta } of randomRotations(200, 3)) {
      const m = rot(u, theta);
      expect(Math.abs(det(add(m, scale(-1, I))))).toBeLessThan(1e-14);
      expect(maxDiff(apply(m, u), u)).toBeLessThan(1e-14);
    }
  });
});

describe('step non-uniqueness', () => {
  it('R(θ + 2kπ, u) = R(θ, u) for every k of ℤ, negative ones included, and R(−θ, −u) = R(θ, u)', () => {
    for (const { u, theta } of randomRotations(100, 5)) {
      const m = rot(u, theta);
      for (let k = -3; k <= 3; k++) expect(maxDiff(rot(u, theta + 2 * k * Math.PI), m)).toBeLessThan(1e-13);
      expect(maxDiff(rot(scale(-1, u), -theta), m)).toBeLessThan(1e-15);
      // but R(θ, −u) = R(−θ, u) is the inverse
      expect(maxDiff(rot(scale(-1, u), theta), transpose(m))).toBeLessThan(1e-15);
      expect(maxDiff(rot(u, -theta), transpose(m))).toBeLessThan(1e-15);
    }
  });

  it('the identity has every axis and the half turn 2uuᵀ − I has two, u and −u', () => {
    for (const { u } of randomRotations(50, 7)) {
      expect(maxDiff(rot(u, 0), I)).toBe(0);
      const half = add(scale(2, outer(u, u)), scale(-1, I));
      expect(maxDiff(rot(u, Math.PI), half)).toBeLessThan(1e-15);
      expect(maxDiff(rot(scale(-1, u), Math.PI), half)).toBeLessThan(1e-15);
    }
  });

  it('shows the slide’s ℕ as an erratum, ℤ as the correction, in both languages', () => {
    for (const text of [fr, en]) {
      const erratum = text.slice(
        text.indexOf('::: erratum'),
        text.indexOf(':::', text.indexOf('::: erratum') + 3),
      );
      expect(erratum).toContain('k \\in \\mathbb{N}');
      expect(erratum).toContain('k \\in \\mathbb{Z}');
      expect(erratum).toContain('R(\\theta - 2\\pi, \\mathbf{u}) = R(\\theta, \\mathbf{u})');
    }
  });
});

describe('step decomposition', () => {
  const u = [1 / 3, 2 / 3, 2 / 3];
  const v = [1, 0, 0];

  it('u = (1, 2, 2)/3, v = (1, 0, 0): the pieces and the image at 90° the prose writes', () => {
    expect(dot(u, v)).toBeCloseTo(1 / 3, 15);
    const along = scale(dot(u, v), u);
    const across = add(v, scale(-1, along));
    const turned = cross(u, v);
    expect(maxDiff(along, [1 / 9, 2 / 9, 2 / 9])).toBeLessThan(1e-15);
    expect(maxDiff(across, [8 / 9, -2 / 9, -2 / 9])).toBeLessThan(1e-15);
    expect(maxDiff(turned, [0, 2 / 3, -2 / 3])).toBeLessThan(1e-15);
    expect(Math.hypot(...across)).toBeCloseTo(Math.sqrt(8) / 3, 15);
    expect(Math.hypot(...turned)).toBeCloseTo(Math.sqrt(8) / 3, 15);
    expect(maxDiff(apply(rot(u, 90 * deg), v), [1 / 9, 8 / 9, -4 / 9])).toBeLessThan(1e-15);
    const parts = core.rodriguesParts(u, 90 * deg, v);
    expect(maxDiff(parts.image, [1 / 9, 8 / 9, -4 / 9])).toBeLessThan(1e-15);
    for (const text of [fr, en]) {
      expect(text).toContain('P\\mathbf{v} = (1, 2, 2)/9');
      expect(text).toContain('(I - P)\\mathbf{v} = (8, -2, -2)/9');
      expect(text).toContain('\\mathbf{u} \\times \\mathbf{v} = (0, 2, -2)/3');
      expect(text).toContain('\\sqrt{8}/3');
      expect(text).toContain('= (1, 8, -4)/9');
    }
  });

  it('R v = P v + cos θ (I − P)v + sin θ u × v, and its expanded form, for any v, u, θ', () => {
    const rng = generator(11);
    for (const { u: w, theta } of randomRotations(200, 13)) {
      const x = [rng() * 4 - 2, rng() * 4 - 2, rng() * 4 - 2];
      const along = scale(dot(w, x), w);
      const formula = add(
        along,
        scale(Math.cos(theta), add(x, scale(-1, along))),
        scale(Math.sin(theta), cross(w, x)),
      );
      const expanded = add(
        scale(Math.cos(theta), x),
        scale((1 - Math.cos(theta)) * dot(w, x), w),
        scale(Math.sin(theta), cross(w, x)),
      );
      const image = apply(rot(w, theta), x);
      expect(maxDiff(formula, image)).toBeLessThan(1e-14);
      expect(maxDiff(expanded, image)).toBeLessThan(1e-14);
      // u × v = u × (I − P)v
      expect(maxDiff(cross(w, x), cross(w, add(x, scale(-1, along))))).toBeLessThan(1e-14);
    }
  });
});

describe('step matrix-form', () => {
  it('U is antisymmetric and U² = uuᵀ − I; I + sin θ U + (1 − cos θ)U² is the rotation, and so is the slide’s form', () => {
    for (const { u, theta } of randomRotations(200, 17)) {
      const U = crossOf(u);
      expect(maxDiff(transpose(U), scale(-1, U))).toBe(0);
      expect(maxDiff(mul(U, U), add(outer(u, u), scale(-1, I)))).toBeLessThan(1e-15);
      const R = add(I, scale(Math.sin(theta), U), scale(1 - Math.cos(theta), mul(U, U)));
      expect(maxDiff(R, rot(u, theta))).toBeLessThan(1e-14);
      const slide = add(
        scale(Math.cos(theta), I),
        scale(1 - Math.cos(theta), outer(u, u)),
        scale(Math.sin(theta), U),
      );
      expect(maxDiff(slide, R)).toBeLessThan(1e-15);
      // the other sign of the U term is the inverse rotation
      const minus = add(I, scale(-Math.sin(theta), U), scale(1 - Math.cos(theta), mul(U, U)));
      expect(maxDiff(minus, transpose(R))).toBeLessThan(1e-14);
      expect(maxDiff(core.rodriguesTerms(u, theta).matrix, R)).toBeLessThan(1e-14);
    }
  });

  it('R((1, 2, 2)/3, 90°) = uuᵀ + U = (1/9)[1 −4 8; 8 4 1; −4 7 4], whose first column is (1, 8, −4)/9', () => {
    const u = [1 / 3, 2 / 3, 2 / 3];
    const expected = [1, -4, 8, 8, 4, 1, -4, 7, 4].map((c) => c / 9);
    expect(maxDiff(rot(u, 90 * deg), expected)).toBeLessThan(1e-15);
    expect(maxDiff(add(outer(u, u), crossOf(u)), expected)).toBeLessThan(1e-15);
    for (const text of [fr, en])
      expect(text).toContain(
        '\\frac{1}{9}\\begin{bmatrix} 1 & -4 & 8 \\\\ 8 & 4 & 1 \\\\ -4 & 7 & 4 \\end{bmatrix}',
      );
  });
});

describe('step back-from-matrix', () => {
  it('tr R = 1 + 2 cos θ, (R − Rᵀ)/2 = sin θ U, (R + Rᵀ)/2 = I + (1 − cos θ)U²; tr U = 0, tr U² = −2', () => {
    for (const { u, theta } of randomRotations(200, 19)) {
      const R = rot(u, theta);
      const U = crossOf(u);
      expect(trace(U)).toBe(0);
      expect(trace(mul(U, U))).toBeCloseTo(-2, 14);
      expect(trace(R)).toBeCloseTo(1 + 2 * Math.cos(theta), 14);
      expect(maxDiff(scale(0.5, add(R, scale(-1, transpose(R)))), scale(Math.sin(theta), U))).toBeLessThan(
        1e-15,
      );
      expect(
        maxDiff(scale(0.5, add(R, transpose(R))), add(I, scale(1 - Math.cos(theta), mul(U, U)))),
      ).toBeLessThan(1e-15);
    }
  });

  it('the naive recipe returns 0 for θ = 1e-8 rad and is off by about 1 % at 1e-7; atan2 stays exact (the core’s two recipes)', () => {
    const u = [1, 2, 2];
    const naive = (theta) => core.axisAngleByTrace(core.matrixFromAxisAngle(u, theta)).angle;
    const robust = (theta) => core.axisAngleByAtan2(core.matrixFromAxisAngle(u, theta)).angle;
    expect(naive(1e-8)).toBe(0);
    const off = Math.abs(naive(1e-7) / 1e-7 - 1);
    expect(off).toBeGreaterThan(0.005);
    expect(off).toBeLessThan(0.02);
    // errors of the order of 1e-8 rad near 0 and π (√(2δ) with δ the rounding of the cosine), 1e-16 relative for atan2
    let worst = 0;
    for (let k = 0; k < 200; k++) {
      const theta = 1e-9 * 1.03 ** k;
      worst = Math.max(
        worst,
        Math.abs(naive(theta) - theta),
        Math.abs(naive(Math.PI - theta) - (Math.PI - theta)),
      );
      expect(Math.abs(robust(theta) - theta) / theta).toBeLessThan(1e-12);
      expect(Math.abs(robust(Math.PI - theta) - (Math.PI - theta))).toBeLessThan(1e-13);
    }
    expect(worst).toBeGreaterThan(1e-9);
    expect(worst).toBeLessThan(1e-7);
    // the acos slope: a rounding δ of the cosine near 1 moves the angle by √(2δ)
    const delta = Number.EPSILON / 2;
    expect(Math.acos(1 - delta)).toBeCloseTo(Math.sqrt(2 * delta), 20);
    for (const text of [fr, en]) {
      expect(text).toContain('\\theta = 10^{-8}');
      expect(text).toContain('\\theta = 10^{-7}');
      expect(text).toContain('\\sqrt{2\\delta}');
    }
  });

  it('at θ = π, (R + I)/2 = uuᵀ: its column of largest norm, normalized, is ±u', () => {
    for (const { u } of randomRotations(100, 23)) {
      const R = rot(u, Math.PI);
      const P = scale(0.5, add(R, I));
      expect(maxDiff(P, outer(u, u))).toBeLessThan(1e-15);
      const columns = [0, 1, 2].map((c) => [P[c], P[3 + c], P[6 + c]]);
      const best = columns.reduce((a, b) => (Math.hypot(...b) > Math.hypot(...a) ? b : a));
      expect(Math.abs(dot(unit(best), u))).toBeCloseTo(1, 14);
    }
  });
});

describe('step composition', () => {
  it('Rx(90°) then Ry(90°) is 120° about (1, 1, −1)/√3: neither axis, and not 180°', () => {
    const { angle, axis } = axisAngleOf(mul(Ry(90 * deg), Rx(90 * deg)));
    expect(angle / deg).toBeCloseTo(120, 12);
    expect(maxDiff(axis, unit([1, 1, -1]))).toBeLessThan(1e-15);
  });

  it('a half turn about a then one about b, at an angle α, is a turn of 2α about a × b/‖a × b‖', () => {
    const rng = generator(29);
    for (let i = 0; i < 200; i++) {
      const a = unit([rng() - 0.5, rng() - 0.5, rng() - 0.5]);
      const b = unit([rng() - 0.5, rng() - 0.5, rng() - 0.5]);
      const alpha = Math.acos(dot(a, b));
      const product = mul(rot(b, Math.PI), rot(a, Math.PI));
      expect(maxDiff(product, rot(cross(a, b), 2 * alpha))).toBeLessThan(1e-13);
    }
  });

  it('the Gibbs vectors compose as g₂₁ = (g₂ + g₁ + g₂ × g₁)/(1 − g₂ · g₁), for R₂R₁ (R₁ first)', () => {
    const gibbs = (q) => q.slice(1).map((c) => c / q[0]);
    const rotations = randomRotations(400, 31);
    for (let i = 0; i < rotations.length; i += 2) {
      const q1 = qaxis(rotations[i].u, rotations[i].theta * 0.9);
      const q2 = qaxis(rotations[i + 1].u, rotations[i + 1].theta * 0.9);
      const q21 = qmul(q2, q1);
      if (Math.abs(q21[0]) < 1e-3) continue; // near a half turn the composite Gibbs vector is huge
      const [g1, g2] = [gibbs(q1), gibbs(q2)];
      const formula = scale(1 / (1 - dot(g2, g1)), add(g2, g1, cross(g2, g1)));
      expect(maxDiff(formula, gibbs(q21))).toBeLessThan(1e-9 * (1 + Math.hypot(...formula)));
    }
    expect(fr).toContain(
      '\\mathbf{g}_{21} = \\frac{\\mathbf{g}_2 + \\mathbf{g}_1 + \\mathbf{g}_2 \\times \\mathbf{g}_1}{1 - \\mathbf{g}_2 \\cdot \\mathbf{g}_1}',
    );
  });
});

describe('step rotation-vectors', () => {
  it('about z at 90°: θu ≈ (0, 0, 1.5708), tan(θ/2)u = (0, 0, 1), tan(θ/4)u ≈ (0, 0, 0.4142), as the core gives them', () => {
    const q = core.quatFromAxisAngle([0, 0, 1], 90 * deg);
    expect(core.rotationVectorFromQuat(q)[2]).toBeCloseTo(Math.PI / 2, 15);
    expect(Math.PI / 2).toBeCloseTo(1.5708, 4);
    expect(core.gibbsVectorFromQuat(q)[2]).toBeCloseTo(1, 15);
    expect(core.mrpFromQuat(q)[2]).toBeCloseTo(Math.SQRT2 - 1, 15);
    expect(Math.tan(22.5 * deg)).toBeCloseTo(Math.SQRT2 - 1, 15);
    expect(Math.SQRT2 - 1).toBeCloseTo(0.4142, 4);
    expect(fr).toContain('(0\\ ;\\ 0\\ ;\\ 1{,}5708)');
    expect(fr).toContain('(0\\ ;\\ 0\\ ;\\ 0{,}4142)');
    expect(en).toContain('(0, 0, 1.5708)');
    expect(en).toContain('(0, 0, 0.4142)');
  });

  it('at 180°: θu = (0, 0, π), the Gibbs vector is infinite (the core refuses it), tan(θ/4)u = (0, 0, 1)', () => {
    const q = core.quatFromAxisAngle([0, 0, 1], Math.PI);
    expect(core.rotationVectorFromQuat(q)[2]).toBeCloseTo(Math.PI, 15);
    expect(() => core.gibbsVectorFromQuat(q)).toThrow(/infinite/);
    expect(core.mrpFromQuat(q)[2]).toBeCloseTo(1, 15);
    expect(Math.tan(45 * deg)).toBeCloseTo(1, 15);
  });

  it('the core keeps θ in [0, π]: ‖p‖ ≤ 1, and p and θu jump at 180° while the Gibbs vector does not change', () => {
    for (let d = 1; d < 360; d++) {
      const q = core.quatFromAxisAngle([1, 2, 2], d * deg);
      expect(Math.hypot(...core.mrpFromQuat(q))).toBeLessThanOrEqual(1 + 1e-15);
      if (d !== 180)
        expect(core.gibbsVectorFromQuat(q)[2]).toBeCloseTo((2 / 3) * Math.tan((d * deg) / 2), 10);
    }
    const before = core.mrpFromQuat(core.quatFromAxisAngle([0, 0, 1], 179 * deg))[2];
    const after = core.mrpFromQuat(core.quatFromAxisAngle([0, 0, 1], 181 * deg))[2];
    expect(before).toBeGreaterThan(0.98);
    expect(after).toBeLessThan(-0.98);
    // (θ, u) and (2π − θ, −u) are one rotation; tan(θ/4)u itself grows without bound towards 2π
    for (const { u, theta } of randomRotations(50, 37))
      expect(maxDiff(rot(u, theta), rot(scale(-1, u), 2 * Math.PI - theta))).toBeLessThan(1e-14);
    expect(Math.tan((359.999 * deg) / 4)).toBeGreaterThan(1e4);
  });

  it('R = exp(θU): the exponential series of θU is the rotation', () => {
    for (const { u, theta } of randomRotations(50, 41)) {
      const A = scale(theta, crossOf(u));
      let term = I;
      let sum = I;
      for (let k = 1; k < 40; k++) {
        term = scale(1 / k, mul(term, A));
        sum = add(sum, term);
      }
      expect(maxDiff(sum, rot(u, theta))).toBeLessThan(1e-13);
    }
  });

  it('names the three vectors in an erratum, in both languages', () => {
    for (const text of [fr, en]) {
      const last = text.lastIndexOf('::: erratum');
      const erratum = text.slice(last, text.indexOf(':::', last + 3));
      for (const v of [
        '\\theta\\,\\mathbf{u}',
        '\\tan(\\theta/2)\\,\\mathbf{u}',
        '\\tan(\\theta/4)\\,\\mathbf{u}',
      ])
        expect(erratum).toContain(v);
    }
  });
});

it('the axes of Rz and of the course’s examples are what the reference says (sanity of the helpers)', () => {
  expect(maxDiff(rot([0, 0, 1], 0.3), Rz(0.3))).toBeLessThan(1e-15);
  expect(maxDiff(crossOf([1, 2, 3]), [0, -3, 2, 3, 0, -1, -2, 1, 0])).toBe(0);
});
