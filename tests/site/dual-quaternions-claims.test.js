// What lesson 7 (dual-quaternions) states, recomputed: every number and formula of fr.md / en.md is checked against
// independent maths written here from the definitions (4×4 matrices, quaternions from tests/core/reference.js, dual
// numbers and dual quaternions as pairs, the screw drawn from its axis and angle), never with the core. Each claim is
// also found, word for word, in both texts.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { readLessonFile } from './course-files.js';
import { SIZES } from '../../web/widgets/skinning-frame-time/props.js';
import {
  apply,
  matrixOfQuat,
  mul,
  qaxis,
  qconj,
  qmul,
  qrotate,
  random as prng,
  Rx,
  Rz,
} from '../core/reference.js';

const deg = Math.PI / 180;
const fr = readLessonFile('dual-quaternions', 'fr.md');
const en = readLessonFile('dual-quaternions', 'en.md');
/** the same text in both languages: 0{,}7071 in French is 0.7071 in English */
const both = (frText, enText = frText.replaceAll('{,}', '.')) => {
  expect(fr).toContain(frText);
  expect(en).toContain(enText);
};

const add = (a, b) => a.map((x, i) => x + b[i]);
const sub = (a, b) => a.map((x, i) => x - b[i]);
const scale = (a, s) => a.map((x) => x * s);
const dot = (a, b) => a.reduce((sum, x, i) => sum + x * b[i], 0);
const norm = (a) => Math.sqrt(dot(a, a));
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => scale(a, 1 / norm(a));
const expectVector = (actual, expected, digits = 12) =>
  expected.forEach((x, i) => expect(actual[i], `component ${i}`).toBeCloseTo(x, digits));

/** the 4×4 homogeneous matrix [R t; 0 1], row-major */
const homogeneous = (R, t) => [
  R[0],
  R[1],
  R[2],
  t[0],
  R[3],
  R[4],
  R[5],
  t[1],
  R[6],
  R[7],
  R[8],
  t[2],
  0,
  0,
  0,
  1,
];
function mul4(a, b) {
  const out = new Array(16).fill(0);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) for (let k = 0; k < 4; k++) out[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return out;
}
const apply4 = (M, p) =>
  [0, 1, 2].map((r) => M[4 * r] * p[0] + M[4 * r + 1] * p[1] + M[4 * r + 2] * p[2] + M[4 * r + 3]);

/** dual numbers [a, b] = a + ε b */
const dmul = ([a, b], [c, d]) => [a * c, a * d + b * c];
/** dual quaternions { r, d } = r + ε d */
const dqmul = (A, B) => ({ r: qmul(A.r, B.r), d: add(qmul(A.r, B.d), qmul(A.d, B.r)) });
const pure = (v) => [0, ...v];
/** the lesson's convention: rotate by r, then translate by t: σ = r + ε ½ t r */
const dqOf = (r, t) => ({ r, d: scale(qmul(pure(t), r), 0.5) });
const translationOf = (s) => scale(qmul(s.d, qconj(s.r)), 2).slice(1);
/** the point as the dual quaternion 1 + ε p, moved by σ (1 + ε p) σ̄, σ̄ = r* − ε d* (both conjugations) */
function sandwich(s, p) {
  const bar = { r: qconj(s.r), d: scale(qconj(s.d), -1) };
  return dqmul(dqmul(s, { r: [1, 0, 0, 0], d: pure(p) }), bar).d.slice(1);
}
const randomUnit = (rand) => rand.quaternion();
const randomVector = (rand) => [rand.uniform(-2, 2), rand.uniform(-2, 2), rand.uniform(-2, 2)];
/** a seeded generator with uniform(lo, hi) and quaternion() (tests/core/reference.js) */
const random = (seed) => prng(seed);

/** rotation by θ about the line through c with direction u, then a slide s along u: p ↦ c + R(p − c) + s u */
const screwMotion = (u, theta, c, s) => {
  const R = matrixOfQuat(qaxis(u, theta));
  return (p) => add(add(c, apply(R, sub(p, c))), scale(u, s));
};

describe('step rigid-motions', () => {
  it('B then A is M_A M_B: the rotation R_A R_B and the translation R_A t_B + t_A', () => {
    both('c’est le produit $M_A M_B$', 'it is the product $M_A M_B$');
    both('la translation $R_A\\,t_B + t_A$', 'the translation $R_A\\,t_B + t_A$');
    const rand = random(7);
    for (let k = 0; k < 50; k++) {
      const [RA, RB] = [matrixOfQuat(randomUnit(rand)), matrixOfQuat(randomUnit(rand))];
      const [tA, tB, p] = [randomVector(rand), randomVector(rand), randomVector(rand)];
      const afterBThenA = add(apply(RA, add(apply(RB, p), tB)), tA);
      expectVector(apply4(mul4(homogeneous(RA, tA), homogeneous(RB, tB)), p), afterBThenA);
      expectVector(apply4(homogeneous(mul(RA, RB), add(apply(RA, tB), tA)), p), afterBThenA);
    }
  });

  it('A = R_z(90°), B the translation (1, 0, 0): B then A sends the origin to (0, 1, 0), A then B to (1, 0, 0)', () => {
    both(
      'Soit $A$ la rotation de $90°$ autour de $z$ et $B$ la translation de vecteur $(1, 0, 0)$ : $B$ puis $A$ envoie l’origine en $(0, 1, 0)$, $A$ puis $B$ l’envoie en $(1, 0, 0)$.'.replace(
        ' :',
        '\u202f:',
      ),
      'Let $A$ be the rotation by $90°$ about $z$ and $B$ the translation by $(1, 0, 0)$: $B$ then $A$ sends the origin to $(0, 1, 0)$, $A$ then $B$ sends it to $(1, 0, 0)$.',
    );
    const MA = homogeneous(Rz(90 * deg), [0, 0, 0]);
    const MB = homogeneous([1, 0, 0, 0, 1, 0, 0, 0, 1], [1, 0, 0]);
    expectVector(apply4(mul4(MA, MB), [0, 0, 0]), [0, 1, 0]);
    expectVector(apply4(mul4(MB, MA), [0, 0, 0]), [1, 0, 0]);
  });

  it('the inverse of p ↦ R p + t is p ↦ Rᵀ(p − t)', () => {
    both('$p \\mapsto R^T (p - t)$');
    const rand = random(11);
    for (let k = 0; k < 20; k++) {
      const q = randomUnit(rand);
      const [t, p] = [randomVector(rand), randomVector(rand)];
      const moved = add(qrotate(q, p), t);
      expectVector(qrotate(qconj(q), sub(moved, t)), p);
    }
  });

  it('turning about c is translating by c − R c; for R_z(90°) and c = (1, 0, 0): R c = (0, 1, 0), t = (1, −1, 0)', () => {
    both('$p \\mapsto R\\,p + (c - R\\,c)$');
    both('$R\\,c = (0, 1, 0)$');
    both('$t = (1, -1, 0)$');
    const rand = random(13);
    for (let k = 0; k < 20; k++) {
      const q = randomUnit(rand);
      const [c, p] = [randomVector(rand), randomVector(rand)];
      // the slide's form c + q (p − c) q*, against R p + (c − R c)
      expectVector(add(c, qrotate(q, sub(p, c))), add(qrotate(q, p), sub(c, qrotate(q, c))));
    }
    const q = qaxis([0, 0, 1], 90 * deg);
    const c = [1, 0, 0];
    expectVector(qrotate(q, c), [0, 1, 0]);
    const t = sub(c, qrotate(q, c));
    expectVector(t, [1, -1, 0]);
    // c stays put, the origin goes to t
    expectVector(add(qrotate(q, c), t), c);
  });
});

describe('step dual-quaternions', () => {
  it('dual numbers: ε² = 0, the product, and f(a + ε b) = f(a) + ε b f′(a)', () => {
    both("$(a + \\varepsilon\\,b)(a' + \\varepsilon\\,b') = a\\,a' + \\varepsilon\\,(a\\,b' + b\\,a')$");
    both("$f(a + \\varepsilon\\,b) = f(a) + \\varepsilon\\,b\\,f'(a)$");
    expect(dmul([0, 1], [0, 1])).toEqual([0, 0]);
    // the question the step asks first: the ε part of (2 + ε)² is 4
    both(
      'la partie en $\\varepsilon$ de $(2 + \\varepsilon)^2$',
      'the $\\varepsilon$ part of $(2 + \\varepsilon)^2$',
    );
    expect(dmul([2, 1], [2, 1])).toEqual([4, 4]);
    // a polynomial evaluated on a dual number: x³ − 2x at a + ε b, by dual arithmetic, against f(a) + ε b f′(a)
    for (const [a, b] of [
      [0.3, 2],
      [-1.7, 0.5],
      [2.2, -3],
    ]) {
      const x = [a, b];
      const value = add(dmul(dmul(x, x), x), scale(x, -2));
      expect(value[0]).toBeCloseTo(a ** 3 - 2 * a, 12);
      expect(value[1]).toBeCloseTo(b * (3 * a * a - 2), 12);
    }
  });

  it('σ = r + ε ½ t r: r·d = 0, t = 2 d r*, and the point goes to r p r* + t', () => {
    both('$\\sigma = r + \\varepsilon\\,\\tfrac{1}{2}\\,t\\,r,$');
    both('$r \\cdot d = 0$');
    both('$t = 2\\,d\\,r^*$');
    both('$r\\,p\\,r^* + t$');
    const rand = random(17);
    for (let k = 0; k < 50; k++) {
      const r = randomUnit(rand);
      const [t, p] = [randomVector(rand), randomVector(rand)];
      const s = dqOf(r, t);
      expect(dot(s.r, s.d)).toBeCloseTo(0, 12);
      expectVector(translationOf(s), t);
      // the full sandwich of the point 1 + ε p, against r p r* + t
      expectVector(sandwich(s, p), add(qrotate(r, p), t));
      // σ and −σ: the same motion
      expectVector(sandwich({ r: scale(s.r, -1), d: scale(s.d, -1) }, p), add(qrotate(r, p), t));
    }
  });

  it('σ_A σ_B is B then A: the rotation r_A r_B and the translation R_A t_B + t_A', () => {
    both('$\\sigma_A \\sigma_B$ est $B$ puis $A$', '$\\sigma_A \\sigma_B$ is $B$ then $A$');
    const rand = random(19);
    for (let k = 0; k < 50; k++) {
      const [rA, rB] = [randomUnit(rand), randomUnit(rand)];
      const [tA, tB, p] = [randomVector(rand), randomVector(rand), randomVector(rand)];
      const product = dqmul(dqOf(rA, tA), dqOf(rB, tB));
      expectVector(product.r, qmul(rA, rB));
      expectVector(translationOf(product), add(qrotate(rA, tB), tA));
      expectVector(sandwich(product, p), add(qrotate(rA, add(qrotate(rB, p), tB)), tA));
      // the expansion the prose writes: r_A r_B + ε ½ (r_A t_B r_A* + t_A) r_A r_B
      const rotatedTB = qmul(qmul(rA, pure(tB)), qconj(rA));
      expectVector(product.d, scale(qmul(add(rotatedTB, pure(tA)), qmul(rA, rB)), 0.5));
    }
  });

  it('the example: R_z(90°) then t = (1, 0, 2) has r = (0.7071, 0, 0, 0.7071), d = (−0.7071, 0.3536, −0.3536, 0.7071)', () => {
    both('$r = (0{,}7071\\ ;\\ 0\\ ;\\ 0\\ ;\\ 0{,}7071)$', '$r = (0.7071, 0, 0, 0.7071)$');
    both(
      '$d = (-0{,}7071\\ ;\\ 0{,}3536\\ ;\\ -0{,}3536\\ ;\\ 0{,}7071)$',
      '$d = (-0.7071, 0.3536, -0.3536, 0.7071)$',
    );
    const s = dqOf(qaxis([0, 0, 1], 90 * deg), [1, 0, 2]);
    expectVector(s.r, [0.7071, 0, 0, 0.7071], 4);
    expectVector(s.d, [-0.7071, 0.3536, -0.3536, 0.7071], 4);
    expect(dot(s.r, s.d)).toBeCloseTo(0, 15);
  });

  it('Chasles: s = u·t, c = ½ (t⊥ + cot(θ/2) u × t⊥) is on the screw axis; the example slides by 2 about (½, ½, 0)', () => {
    both('$s = u \\cdot t$');
    both('$$c = \\tfrac{1}{2}\\left(t_\\perp + \\cot\\tfrac{\\theta}{2}\\; u \\times t_\\perp\\right).$$');
    both(
      '$s = 2$, $t_\\perp = (1, 0, 0)$ et $c = (\\tfrac{1}{2}, \\tfrac{1}{2}, 0)$',
      '$s = 2$, $t_\\perp = (1, 0, 0)$ and $c = (\\tfrac{1}{2}, \\tfrac{1}{2}, 0)$',
    );
    const screwOf = (u, theta, t) => {
      const s = dot(u, t);
      const across = sub(t, scale(u, s));
      const c = scale(add(across, scale(cross(u, across), 1 / Math.tan(theta / 2))), 0.5);
      return { s, across, c };
    };
    const rand = random(23);
    for (let k = 0; k < 50; k++) {
      const u = unit(randomVector(rand));
      const theta = rand.uniform(0.1, 3.1) * (rand.uniform() < 0.5 ? 1 : -1);
      const t = randomVector(rand);
      const { s, c } = screwOf(u, theta, t);
      // the motion p ↦ R p + t is the screw about the line through c: the same image for every point
      const R = matrixOfQuat(qaxis(u, theta));
      const motion = (p) => add(apply(R, p), t);
      const screw = screwMotion(u, theta, c, s);
      for (let j = 0; j < 3; j++) {
        const p = randomVector(rand);
        expectVector(screw(p), motion(p), 11);
      }
    }
    const example = screwOf([0, 0, 1], 90 * deg, [1, 0, 2]);
    expect(example.s).toBe(2);
    expectVector(example.across, [1, 0, 0]);
    expectVector(example.c, [0.5, 0.5, 0]);
  });

  it('σ = cos(θ̂/2) + û sin(θ̂/2), with θ̂ = θ + ε s and û = u + ε c × u; half the screw is θ̂/2', () => {
    both('$\\hat\\theta = \\theta + \\varepsilon\\,s$');
    both('$\\hat u = u + \\varepsilon\\,c \\times u$');
    both('$\\sigma = \\cos\\tfrac{\\hat\\theta}{2} + \\hat u \\sin\\tfrac{\\hat\\theta}{2}$');
    // cos and sin of a dual angle: f(a + ε b) = f(a) + ε b f′(a)
    const screwDq = (u, theta, c, s) => {
      const [half, halfSlide] = [theta / 2, s / 2];
      const m = cross(c, u);
      const cosHat = [Math.cos(half), -halfSlide * Math.sin(half)];
      const sinHat = [Math.sin(half), halfSlide * Math.cos(half)];
      return {
        r: [cosHat[0], ...scale(u, sinHat[0])],
        d: [cosHat[1], ...add(scale(m, sinHat[0]), scale(u, sinHat[1]))],
      };
    };
    const rand = random(29);
    for (let k = 0; k < 30; k++) {
      const u = unit(randomVector(rand));
      const theta = rand.uniform(0.1, 3.1);
      const s = rand.uniform(-1, 1);
      const c = randomVector(rand);
      const sigma = screwDq(u, theta, c, s);
      const p = randomVector(rand);
      expectVector(sandwich(sigma, p), screwMotion(u, theta, c, s)(p), 11);
      // half the dual angle, done twice, is the whole screw
      const half = screwDq(u, theta / 2, c, s / 2);
      const twice = dqmul(half, half);
      expectVector(twice.r, sigma.r, 12);
      expectVector(twice.d, sigma.d, 12);
    }
  });
});

describe('step blending', () => {
  it('½(I + R_z(θ)) is cos(θ/2) R_z(θ/2) in the xy plane; lengths × 0.7071 at 90°, 0 at 180°; det cos²(θ/2)', () => {
    both('$\\cos\\tfrac{\\theta}{2}\\,R_z(\\tfrac{\\theta}{2})$');
    both(
      'soit $0{,}7071$ pour $\\theta = 90°$ et $0$ pour $\\theta = 180°$',
      'that is $0.7071$ for $\\theta = 90°$ and $0$ for $\\theta = 180°$',
    );
    both('$\\cos^2\\tfrac{\\theta}{2}$');
    const average = (theta) => add([1, 0, 0, 0, 1, 0, 0, 0, 1], Rz(theta)).map((x) => x / 2);
    const det = (m) =>
      m[0] * (m[4] * m[8] - m[5] * m[7]) -
      m[1] * (m[3] * m[8] - m[5] * m[6]) +
      m[2] * (m[3] * m[7] - m[4] * m[6]);
    for (const theta of [30, 90, 150, 180].map((d) => d * deg)) {
      const M = average(theta);
      const expected = Rz(theta / 2).map((x) => x * Math.cos(theta / 2));
      for (const i of [0, 1, 3, 4]) expect(M[i]).toBeCloseTo(expected[i], 14);
      expect(M[8]).toBe(1);
      expect(det(M)).toBeCloseTo(Math.cos(theta / 2) ** 2, 14);
    }
    expect(norm(apply(average(90 * deg), [1, 0, 0]))).toBeCloseTo(0.7071, 4);
    // the question the step asks first: a half-turn twist, equal weights: the average is singular
    both('pour une torsion d’un demi-tour et des poids égaux', 'for a half-turn twist and equal weights');
    expect(det(average(180 * deg))).toBeCloseTo(0, 15);
    expect(norm(apply(average(180 * deg), [1, 0, 0]))).toBeCloseTo(0, 15);
  });

  it('LBS of a vertex weighted ½ and ½ on a twist θ: radius × cos(θ/2), cross-section × cos²(θ/2): half at 90°, nothing at 180°', () => {
    both('dans le rapport $\\cos\\tfrac{\\theta}{2}$', 'in the ratio $\\cos\\tfrac{\\theta}{2}$');
    both(
      'dans le rapport $\\cos^2\\tfrac{\\theta}{2}$ : la moitié pour $90°$, rien pour $180°$'.replace(
        ' :',
        '\u202f:',
      ),
      'in the ratio $\\cos^2\\tfrac{\\theta}{2}$: half for $90°$, nothing for $180°$',
    );
    // the arm along x; a ring of vertices of radius 1 around it; the second bone twisted about x
    const ring = Array.from({ length: 64 }, (_, k) => [
      0.3,
      Math.cos((2 * Math.PI * k) / 64),
      Math.sin((2 * Math.PI * k) / 64),
    ]);
    const area = (points) => {
      // the area of the polygon of the (y, z) coordinates
      let sum = 0;
      points.forEach((p, k) => {
        const q = points[(k + 1) % points.length];
        sum += p[1] * q[2] - q[1] * p[2];
      });
      return Math.abs(sum) / 2;
    };
    const restArea = area(ring);
    for (const twist of [0, 60, 90, 135, 180]) {
      const R = Rx(twist * deg);
      const blended = ring.map((v) => scale(add(v, apply(R, v)), 0.5));
      for (const v of blended) expect(Math.hypot(v[1], v[2])).toBeCloseTo(Math.cos((twist * deg) / 2), 12);
      expect(area(blended) / restArea).toBeCloseTo(Math.cos((twist * deg) / 2) ** 2, 12);
    }
    const half = ring.map((v) => scale(add(v, apply(Rx(90 * deg), v)), 0.5));
    expect(area(half) / restArea).toBeCloseTo(0.5, 12);
  });

  /** DLB as the prose writes it: align the signs on the first, sum, divide by |Σ w r|, make d orthogonal to r */
  function dlb(sigmas, weights) {
    let r = [0, 0, 0, 0];
    let d = [0, 0, 0, 0];
    sigmas.forEach((s, i) => {
      const w = dot(s.r, sigmas[0].r) < 0 ? -weights[i] : weights[i];
      r = add(r, scale(s.r, w));
      d = add(d, scale(s.d, w));
    });
    const n = norm(r);
    r = scale(r, 1 / n);
    d = scale(d, 1 / n);
    return { r, d: sub(d, scale(r, dot(r, d))) };
  }

  it('DLB of a twist by 180°: the vertex weighted ½ and ½ turns by 90° and keeps its distance from the axis', () => {
    both('$$\\hat\\sigma = \\frac{\\sum_i w_i\\,\\sigma_i}{\\lVert \\sum_i w_i\\,r_i \\rVert},$$');
    both(
      'tourne de $90°$ et reste à sa distance de l’axe',
      'turns by $90°$ and stays at its distance from the axis',
    );
    // the twist about a line parallel to x through a = (0, 0.5, 0.3), not through the origin
    const a = [0, 0.5, 0.3];
    const twist = (theta) => {
      const r = qaxis([1, 0, 0], theta);
      return dqOf(r, sub(a, qrotate(r, a)));
    };
    const blended = dlb([dqOf([1, 0, 0, 0], [0, 0, 0]), twist(180 * deg)], [0.5, 0.5]);
    expect(norm(blended.r)).toBeCloseTo(1, 14);
    expect(dot(blended.r, blended.d)).toBeCloseTo(0, 14);
    for (const v of [
      [0.3, 1.5, 0.3],
      [1, 0.5, 1.3],
      [-0.2, -0.2, -0.4],
    ]) {
      const image = sandwich(blended, v);
      const radius = (p) => Math.hypot(p[1] - a[1], p[2] - a[2]);
      expect(radius(image)).toBeCloseTo(radius(v), 12);
      // turned by 90° about the line: the same as the rotation by 90° about it
      expectVector(image, screwMotion([1, 0, 0], 90 * deg, a, 0)(v), 12);
    }
  });

  it('with the sign check, the vertex turns by 89.5° for a twist of 179°, by −89.5° for 181°', () => {
    both(
      'il tourne de $89{,}5°$ pour une torsion de $179°$, et de $-89{,}5°$ pour $181°$',
      'it turns by $89.5°$ for a twist of $179°$, and by $-89.5°$ for $181°$',
    );
    const turn = (twist) => {
      const blended = dlb(
        [dqOf([1, 0, 0, 0], [0, 0, 0]), dqOf(qaxis([1, 0, 0], twist * deg), [0, 0, 0])],
        [0.5, 0.5],
      );
      const image = sandwich(blended, [0, 1, 0]);
      return Math.atan2(image[2], image[1]) / deg;
    };
    expect(turn(179)).toBeCloseTo(89.5, 10);
    expect(turn(181)).toBeCloseTo(-89.5, 10);
    // without the check, two bones nearly aligned but of opposite signs cancel: the real parts sum to almost 0
    const s = dqOf(qaxis([1, 0, 0], 1 * deg), [0, 0, 0]);
    const opposite = add(scale([1, 0, 0, 0], 0.5), scale(s.r, -0.5));
    expect(norm(opposite)).toBeLessThan(0.01);
  });
});

describe('step skinning', () => {
  it('the mesh of the step goes from a thousand to a hundred thousand vertices; its times are medians of sixty frames', () => {
    both('de mille à cent mille', 'from a thousand to a hundred thousand');
    both('la médiane des soixante dernières images', 'the median of the last sixty frames');
    expect([Math.min(...SIZES), Math.max(...SIZES)]).toEqual([1000, 100000]);
    const widget = readFileSync(
      new URL('../../web/widgets/skinning-frame-time/widget.js', import.meta.url),
      'utf8',
    );
    expect(widget).toMatch(/const WINDOW = 60;/);
  });

  it('a 3 × 4 matrix has twelve numbers, a dual quaternion eight; 60 frames per second leave 16.7 ms each', () => {
    both('deux matrices de douze nombres', 'two matrices of twelve numbers');
    both('deux fois huit nombres', 'twice eight numbers');
    both(
      'À $60$ images par seconde, chaque image dispose de $16{,}7$ ms',
      'At $60$ frames per second, each frame has $16.7$ ms',
    );
    expect(homogeneous(Rz(0.3), [1, 2, 3]).slice(0, 12)).toHaveLength(12);
    const s = dqOf(qaxis([0, 0, 1], 0.3), [1, 2, 3]);
    expect([...s.r, ...s.d]).toHaveLength(8);
    expect(Number((1000 / 60).toFixed(1))).toBe(16.7);
  });
});

describe('step sclerp', () => {
  // σ₁: the rotation by 180° about the vertical line through c = (1, 0, 0)
  const c = [1, 0, 0];
  const r1 = qaxis([0, 0, 1], 180 * deg);
  const t1 = sub(c, qrotate(r1, c));
  /** ScLERP from the identity: the screw of σ₁ done to the fraction t (angle t θ about the same line, no slide) */
  const sclerpPoint = (t, p) => screwMotion([0, 0, 1], t * 180 * deg, c, 0)(p);
  /** separately: SLERP of the rotation from the identity (the fraction t of its angle), the translation t t₁ */
  const separatePoint = (t, p) => add(qrotate(qaxis([0, 0, 1], t * 180 * deg), p), scale(t1, t));

  it('the translation of the rotation by 180° about the line through c = (1, 0, 0) is t = (2, 0, 0)', () => {
    both('$t = c - R\\,c = (2, 0, 0)$');
    expectVector(t1, [2, 0, 0]);
  });

  it('ScLERP: the origin runs along the half circle of centre c and radius 1, at (1, −1, 0) for t = ½', () => {
    both('à $t = \\tfrac{1}{2}$ elle est en $(1, -1, 0)$', 'at $t = \\tfrac{1}{2}$ it is at $(1, -1, 0)$');
    for (let k = 0; k <= 20; k++) {
      const p = sclerpPoint(k / 20, [0, 0, 0]);
      expect(norm(sub(p, c))).toBeCloseTo(1, 14);
      expect(p[2]).toBe(0);
    }
    expectVector(sclerpPoint(0.5, [0, 0, 0]), [1, -1, 0]);
    expectVector(sclerpPoint(1, [0, 0, 0]), [2, 0, 0]);
    // the same as σ₀(σ₀*σ₁)^t with σ₀ the identity: the half screw, squared, is σ₁
    const half = dqOf(qaxis([0, 0, 1], 90 * deg), sub(c, qrotate(qaxis([0, 0, 1], 90 * deg), c)));
    const whole = dqmul(half, half);
    const sigma1 = dqOf(r1, t1);
    expectVector(whole.r, sigma1.r);
    expectVector(whole.d, sigma1.d);
    expectVector(sandwich(half, [0, 0, 0]), [1, -1, 0]);
  });

  it('separately, the origin goes straight from (0, 0, 0) to (2, 0, 0), at (1, 0, 0) for t = ½', () => {
    both(
      'elle va en ligne droite de $(0, 0, 0)$ à $(2, 0, 0)$, et passe en $(1, 0, 0)$ à $t = \\tfrac{1}{2}$',
      'it goes in a straight line from $(0, 0, 0)$ to $(2, 0, 0)$, and passes $(1, 0, 0)$ at $t = \\tfrac{1}{2}$',
    );
    for (let k = 0; k <= 20; k++) expectVector(separatePoint(k / 20, [0, 0, 0]), [(2 * k) / 20, 0, 0]);
    expectVector(separatePoint(0.5, [0, 0, 0]), [1, 0, 0]);
  });

  it('ScLERP does not depend on the origin, the separate interpolation does; they agree when the axis runs through it', () => {
    // the same motion seen from an origin moved to c: x = p − c; there it is the rotation about the origin
    for (let k = 0; k <= 10; k++) {
      const t = k / 10;
      const p = [0.4, -0.7, 0.2];
      const inShiftedFrame = (x) => qrotate(qaxis([0, 0, 1], t * 180 * deg), x);
      // ScLERP: the same point of space either way
      expectVector(add(inShiftedFrame(sub(p, c)), c), sclerpPoint(t, p));
    }
    // the separate interpolation seen from c gives ScLERP's points, not its own from the first origin
    const seenFromC = add(qrotate(qaxis([0, 0, 1], 90 * deg), sub([0, 0, 0], c)), c);
    expectVector(seenFromC, sclerpPoint(0.5, [0, 0, 0]));
    expect(norm(sub(seenFromC, separatePoint(0.5, [0, 0, 0])))).toBeCloseTo(1, 12);
  });

  it('DLB between two poses turns about the same screw axis, but not at constant speed', () => {
    both('$\\frac{(1 - t)\\,\\sigma_0 + t\\,\\sigma_1}{\\lVert (1 - t)\\,r_0 + t\\,r_1 \\rVert}$');
    const sigma0 = dqOf([1, 0, 0, 0], [0, 0, 0]);
    const sigma1 = dqOf(r1, t1);
    for (const t of [0.25, 0.5, 0.75]) {
      const blended = (() => {
        const r = add(scale(sigma0.r, 1 - t), scale(sigma1.r, t));
        const d = add(scale(sigma0.d, 1 - t), scale(sigma1.d, t));
        const n = norm(r);
        const rn = scale(r, 1 / n);
        const dn = scale(d, 1 / n);
        return { r: rn, d: sub(dn, scale(rn, dot(rn, dn))) };
      })();
      // c stays fixed: the axis is the same vertical line through c
      expectVector(sandwich(blended, c), c, 12);
      expectVector(sandwich(blended, add(c, [0, 0, 1])), add(c, [0, 0, 1]), 12);
      const angle = 2 * Math.atan2(blended.r[3], blended.r[0]);
      const expected = 2 * Math.atan2(t * Math.sin(90 * deg), 1 - t + t * Math.cos(90 * deg));
      expect(angle).toBeCloseTo(expected, 12);
      if (t !== 0.5) expect(Math.abs(angle - t * Math.PI)).toBeGreaterThan(0.1);
    }
  });
});

describe('docs/conventions.md, rigid motions and dual quaternions', () => {
  it('names, for each claim, a test of this file', () => {
    const docs = readFileSync(new URL('../../docs/conventions.md', import.meta.url), 'utf8');
    const section = docs.slice(docs.indexOf('## Rigid motions and dual quaternions'));
    const rows = section
      .split('\n')
      .filter((line) => line.startsWith('| ') && !line.startsWith('| Claim') && !line.startsWith('| ---'));
    expect(rows.length).toBeGreaterThanOrEqual(9);
    const self = readFileSync(new URL(import.meta.url), 'utf8');
    const titles = [...self.matchAll(/\bit\(\s*'([^']+)'/g)].map((m) => m[1]);
    for (const row of rows) {
      const named = [
        ...row
          .split('|')
          .at(-2)
          .matchAll(/"([^"]+)"/g),
      ].map((m) => m[1].replace(/ ?…$/, ''));
      expect(named.length, row).toBeGreaterThan(0);
      for (const name of named)
        expect(
          titles.some((title) => title.startsWith(name)),
          `"${name}" is a test here`,
        ).toBe(true);
    }
  });
});
