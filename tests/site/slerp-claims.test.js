// What lesson 6 (slerp) states, recomputed: every number of fr.md / en.md is checked against independent maths
// written here from the definitions (quaternions of elementary turns from tests/core/reference.js, the chord, the
// sine formula, the closed form of NLERP's speed, sums of small turns), and, where the prose speaks of what the core
// does, against the core loaded as the site loads it. Each claim is also found, word for word, in both texts.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { readLessonFile } from './course-files.js';
import { qaxis, qmul } from '../core/reference.js';
import { Quaternion } from 'three';

const deg = Math.PI / 180;
const fr = readLessonFile('slerp', 'fr.md');
const en = readLessonFile('slerp', 'en.md');
/** the same text in both languages: 347{,}7 in French is 347.7 in English */
const both = (frText, enText = frText.replaceAll('{,}', '.')) => {
  expect(fr).toContain(frText);
  expect(en).toContain(enText);
};

const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
/** the angle of the rotation from a to b (unit quaternions): 2 acos |a·b| */
const rotationAngle = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(dot(a, b))));
/** intrinsic ZYX (φ about z, θ about y′, ψ about x″): q = q_z(φ) q_y(θ) q_x(ψ) */
const zyx = ([phi, theta, psi]) =>
  qmul(qmul(qaxis([0, 0, 1], phi * deg), qaxis([0, 1, 0], theta * deg)), qaxis([1, 0, 0], psi * deg));
/** how far a body turns along the linear interpolation of its angles: the sum of many small turns */
function eulerPathLength(a, b, steps = 20000) {
  let length = 0;
  let previous = zyx(a);
  for (let k = 1; k <= steps; k++) {
    const q = zyx(a.map((x, i) => x + ((b[i] - x) * k) / steps));
    length += rotationAngle(previous, q);
    previous = q;
  }
  return length;
}
/** SLERP by the sine formula, after the sign check */
function slerp(q0, q1In, t) {
  const q1 = dot(q0, q1In) < 0 ? q1In.map((c) => -c) : q1In;
  const omega = Math.acos(Math.min(1, dot(q0, q1)));
  return q0.map((c, i) => (Math.sin((1 - t) * omega) * c + Math.sin(t * omega) * q1[i]) / Math.sin(omega));
}

let core;
beforeAll(async () => {
  core = await loadCore();
});

describe('step euler-interpolation', () => {
  const pair = (beta) => [
    [-90, beta, 90],
    [90, beta, -90],
  ];
  it('(−90°, β, 90°) and (90°, β, −90°) are 180° − 2β apart: 60° for β = 60°, 20° for β = 80°', () => {
    for (const beta of [0, 30, 60, 80, 89]) {
      const [a, b] = pair(beta);
      expect(rotationAngle(zyx(a), zyx(b)) / deg).toBeCloseTo(180 - 2 * beta, 9);
      expect(
        core.geodesicAngle(
          core.quatFromEuler(
            'ZYX',
            'intrinsic',
            a.map((x) => x * deg),
          ),
          core.quatFromEuler(
            'ZYX',
            'intrinsic',
            b.map((x) => x * deg),
          ),
        ) / deg,
      ).toBeCloseTo(180 - 2 * beta, 9);
    }
    both(
      'à $180° - 2\\beta$ l’une de l’autre : $60°$ pour $\\beta = 60°$, $20°$ pour $\\beta = 80°$'.replace(
        ' :',
        '\u202f:',
      ),
      'are $180° - 2\\beta$ apart: $60°$ for $\\beta = 60°$, $20°$ for $\\beta = 80°$',
    );
  });
  it('interpolating the angles turns the body by 347.7° for β = 60° and by 358.6° for β = 80°', () => {
    expect((eulerPathLength(...pair(60)) / deg).toFixed(1)).toBe('347.7');
    expect((eulerPathLength(...pair(80)) / deg).toFixed(1)).toBe('358.6');
    both(
      'de $347{,}7°$ au total pour $\\beta = 60°$, et de $358{,}6°$ pour $\\beta = 80°$',
      'by $347.7°$ in all for $\\beta = 60°$, and by $358.6°$ for $\\beta = 80°$',
    );
  });
  it('half-way the angles are (0°, β, 0°) = R_y(β), 180° away from SLERP whatever β', () => {
    for (const beta of [5, 30, 60, 80, 89]) {
      const [a, b] = pair(beta);
      const middle = zyx([0, beta, 0]);
      expect(Math.max(...middle.map((c, i) => Math.abs(c - qaxis([0, 1, 0], beta * deg)[i])))).toBeLessThan(
        1e-15,
      );
      expect(rotationAngle(middle, slerp(zyx(a), zyx(b), 0.5)) / deg).toBeCloseTo(180, 6);
    }
    both(
      'les angles valent $(0°, \\beta, 0°)$, c’est-à-dire $R_y(\\beta)$',
      'the angles are $(0°, \\beta, 0°)$, that is $R_y(\\beta)$',
    );
    both(
      'à $180°$ de celui de la SLERP, quel que soit $\\beta$',
      '$180°$ away from the SLERP one, whatever $\\beta$',
    );
  });
});

describe('step three-paths', () => {
  const ONE = [1, 0, 0, 0];
  const pairOf = (thetaDeg) => [ONE, qaxis([0, 0, 1], thetaDeg * deg)];
  it('Ω, from cos Ω = q₀·q₁, is half the angle of the rotation from q₀ to q₁', () => {
    for (const theta of [10, 90, 180]) {
      const [q0, q1] = pairOf(theta);
      expect(Math.acos(dot(q0, q1)) / deg).toBeCloseTo(theta / 2, 9);
    }
  });
  it('LERP’s norm falls to cos(Ω/2) in the middle, 0.7071 at 180°, and scales lengths by 0.5', () => {
    const [q0, q1] = pairOf(180);
    const middle = q0.map((c, i) => (c + q1[i]) / 2);
    const norm = Math.hypot(...middle);
    expect(norm).toBeCloseTo(Math.cos(Math.PI / 4), 15);
    expect(norm.toFixed(4)).toBe('0.7071');
    // p ↦ q p q* with |q| = 0.7071 multiplies lengths by |q|² = 0.5
    const p = [0, 1, 2, 3];
    const image = qmul(qmul(middle, p), [middle[0], -middle[1], -middle[2], -middle[3]]);
    expect(Math.hypot(...image) / Math.hypot(...p)).toBeCloseTo(0.5, 15);
    const path = core.interpolationPath('lerp', q0, q1, 101, {});
    expect(Math.min(...path.norms)).toBeCloseTo(Math.SQRT1_2, 12);
    both('soit $0{,}7071$ pour $\\theta = 180°$', 'that is $0.7071$ for $\\theta = 180°$');
    both('multiplie les longueurs par $0{,}5$', 'multiplies lengths by $0.5$');
  });
  it('NLERP’s speed 2 sin Ω/|LERP|² runs from 2 sin Ω to 2 sin Ω/cos²(Ω/2): ratio 1.17 at 90°, 2 at 180°', () => {
    for (const [theta, ratio] of [
      [90, '1.17'],
      [180, '2.00'],
    ]) {
      const [q0, q1] = pairOf(theta);
      const omega = (theta / 2) * deg;
      // the speed by differences of the angle along the arc, atan2(t sin Ω, 1 − t + t cos Ω), doubled
      const along = (t) => 2 * Math.atan2(t * Math.sin(omega), 1 - t + t * Math.cos(omega));
      const h = 1e-6;
      const speed = (t) => (along(t + h) - along(t - h)) / (2 * h);
      expect(speed(0.3)).toBeCloseTo(
        (2 * Math.sin(omega)) / Math.hypot(0.7 + 0.3 * Math.cos(omega), 0.3 * Math.sin(omega)) ** 2,
        6,
      );
      expect(speed(h)).toBeCloseTo(2 * Math.sin(omega), 5);
      expect(speed(0.5)).toBeCloseTo((2 * Math.sin(omega)) / Math.cos(omega / 2) ** 2, 6);
      expect((1 / Math.cos(omega / 2) ** 2).toFixed(2)).toBe(ratio);
      const speeds = core.interpolationPath('nlerp', q0, q1, 101, {}).angularSpeed;
      expect(Math.max(...speeds) / Math.min(...speeds)).toBeCloseTo(1 / Math.cos(omega / 2) ** 2, 6);
      // SLERP: constant, θ per unit of t
      const slerpSpeeds = core.interpolationPath('slerp', q0, q1, 101, {}).angularSpeed;
      for (const s of slerpSpeeds) expect(s).toBeCloseTo(theta * deg, 6);
    }
    both(
      '$1{,}17$ pour $\\theta = 90°$, $2$ pour $\\theta = 180°$',
      '$1.17$ for $\\theta = 90°$, $2$ for $\\theta = 180°$',
    );
  });
  it('on the projection from −1 the arc from 1 is a segment: α on S³ at tan(α/2), q₁ at tan(θ/4), 1 at 180°', () => {
    // the projection from its definition, p = (x, y, z)/(1 + w); the core's the same
    const project = (q) => q.slice(1).map((c) => c / (1 + q[0]));
    const u = [0.48, 0.6, 0.64];
    for (const alpha of [0.1, 0.7, 1.2, Math.PI / 2]) {
      const q = qaxis(u, 2 * alpha); // at the angle α from 1 on S³
      const p = project(q);
      expect(Math.hypot(...p)).toBeCloseTo(Math.tan(alpha / 2), 14);
      // along the axis: a segment from the centre
      expect(Math.abs(dot(p, u) / Math.hypot(...p))).toBeCloseTo(1, 14);
      core.stereographicFromQuat(q).forEach((c, i) => expect(c).toBeCloseTo(p[i], 14));
    }
    const [, q1] = pairOf(180);
    expect(Math.hypot(...project(q1))).toBeCloseTo(Math.tan(Math.PI / 4), 14);
    expect(Math.hypot(...project(q1))).toBeCloseTo(1, 14);
    both('donc $q_1$ à $\\tan\\tfrac{\\theta}{4}$', 'so $q_1$ at $\\tan\\tfrac{\\theta}{4}$');
    // equal steps of α look longer away from the centre: tan(α/2) grows ever faster
    const spans = Array.from(
      { length: 10 },
      (_, k) => Math.tan(((k + 1) * Math.PI) / 40) - Math.tan((k * Math.PI) / 40),
    );
    for (let k = 1; k < 10; k++) expect(spans[k]).toBeGreaterThan(spans[k - 1]);
  });
  it('from tick to tick (t = k/10) at 180°: SLERP 18°, NLERP 12.68° at the ends and 22.62° in the middle', () => {
    const [q0, q1] = pairOf(180);
    const omega = Math.PI / 2;
    // NLERP's point is at atan2(t sin Ω, 1 − t + t cos Ω) on the arc, the rotation twice that
    const nlerpTurn = (t) => 2 * Math.atan2(t * Math.sin(omega), 1 - t + t * Math.cos(omega));
    const steps = Array.from({ length: 10 }, (_, k) => (nlerpTurn((k + 1) / 10) - nlerpTurn(k / 10)) / deg);
    expect(steps[0].toFixed(2)).toBe('12.68');
    expect(steps[9].toFixed(2)).toBe('12.68');
    expect(Math.max(...steps).toFixed(2)).toBe('22.62');
    expect(steps[4]).toBeCloseTo(Math.max(...steps), 12);
    // SLERP's rotation from tick to tick, by the sine formula
    for (let k = 0; k < 10; k++)
      expect(rotationAngle(slerp(q0, q1, k / 10), slerp(q0, q1, (k + 1) / 10)) / deg).toBeCloseTo(18, 9);
    // the core's paths at the same ticks
    const path = (method) => core.interpolationPath(method, q0, q1, 11, {}).quats;
    const quat = (quats, k) => Array.from(quats.subarray(4 * k, 4 * k + 4));
    const [slerpTicks, nlerpTicks, lerpTicks] = ['slerp', 'nlerp', 'lerp'].map(path);
    for (let k = 0; k < 10; k++) {
      expect(core.geodesicAngle(quat(slerpTicks, k), quat(slerpTicks, k + 1)) / deg).toBeCloseTo(18, 9);
      expect(core.geodesicAngle(quat(nlerpTicks, k), quat(nlerpTicks, k + 1)) / deg).toBeCloseTo(steps[k], 9);
    }
    // LERP's points divided by their norm are NLERP's
    for (let k = 0; k <= 10; k++) {
      const l = quat(lerpTicks, k);
      const n = Math.hypot(...l);
      quat(nlerpTicks, k).forEach((c, i) => expect(l[i] / n).toBeCloseTo(c, 14));
    }
    both('soit $18°$ pour $\\theta = 180°$', 'that is $18°$ for $\\theta = 180°$');
    both(
      '$12{,}68°$ du premier au deuxième, $22{,}62°$ au milieu',
      '$12.68°$ from the first to the second, $22.62°$ in the middle',
    );
  });
});

describe('step formula', () => {
  it('the power form and the sine formula give one point (the core’s two forms agree with the reference)', () => {
    const q0 = qaxis([1, 0, 0], 1);
    const q1 = qmul(q0, qaxis([0.6, 0, 0.8], 1.3));
    for (const t of [0, 0.25, 0.5, 0.9, 1]) {
      const reference = qmul(q0, qaxis([0.6, 0, 0.8], 1.3 * t));
      const sine = slerp(q0, q1, t);
      expect(Math.max(...sine.map((c, i) => Math.abs(c - reference[i])))).toBeLessThan(1e-14);
      for (const q of [core.slerpByPower(q0, q1, t), core.slerpNaive(q0, q1, t), core.slerp(q0, q1, t)])
        expect(Math.max(...q.map((c, i) => Math.abs(c - reference[i])))).toBeLessThan(1e-14);
    }
  });
  it('below Ω ≈ 1.05 × 10⁻⁸, q₀·q₁ = cos Ω rounds to exactly 1 and the sine formula is 0/0', () => {
    // cos Ω = 1 − Ω²/2 rounds to 1 once Ω²/2 is under half the gap 2⁻⁵³ between 1 and the double below it
    const threshold = Math.sqrt(2 * 2 ** -54);
    expect(threshold.toPrecision(3)).toBe('1.05e-8');
    expect(Math.cos(1.1e-8)).toBeLessThan(1);
    expect(Math.cos(1.0e-8)).toBe(1);
    const q0 = [1, 0, 0, 0];
    expect(() => core.slerpNaive(q0, [Math.cos(1.0e-8), Math.sin(1.0e-8), 0, 0], 0.5)).toThrow(/0\/0/);
    expect(core.slerp(q0, [Math.cos(1.0e-8), Math.sin(1.0e-8), 0, 0], 0.5)[1]).toBeCloseTo(0.5e-8, 22);
    both('sous $1{,}05 \\times 10^{-8}$ environ', 'below about $1.05 \\times 10^{-8}$');
  });
});

describe('step formula, precision', () => {
  it('Ω read by arccos errs by about ε/Ω² (ε ≈ 2.2 × 10⁻¹⁶), by atan2 it keeps its digits; the point stays right', () => {
    expect(Number.EPSILON.toPrecision(2)).toBe('2.2e-16');
    const q0 = qaxis([1, 0, 0], 1);
    const u = [1 / 3, 2 / 3, 2 / 3];
    let worstAcos = 0;
    for (const theta of [1e-3, 1e-4, 1e-5, 1e-6, 1e-7]) {
      const omega = theta / 2;
      const q1 = qmul(q0, qaxis(u, theta));
      const turn = core.quatMultiply(core.quatConjugate(q0), q1);
      const byAcos = Math.abs(core.angleFromQuatByAcos(turn) / 2 - omega) / omega;
      const byAtan2 = Math.abs(core.geodesicAngle(q0, q1) / 2 - omega) / omega;
      worstAcos = Math.max(worstAcos, byAcos / (Number.EPSILON / omega ** 2));
      // atan2 is limited only by the rounding of q₁ itself, about ε/Ω
      expect(byAtan2).toBeLessThan((10 * Number.EPSILON) / omega);
      // the sine formula's point, while it gives one, is the arc's point to rounding
      const exact = qmul(q0, qaxis(u, 0.3 * theta));
      const naive = core.slerpNaive(q0, q1, 0.3);
      expect(Math.max(...naive.map((c, i) => Math.abs(c - exact[i])))).toBeLessThan(1e-15);
    }
    // of the order of ε/Ω²: never more than a few times it
    expect(worstAcos).toBeLessThan(4);
    both(
      'de l’ordre de $\\varepsilon/\\Omega^2$, où $\\varepsilon \\approx 2{,}2 \\times 10^{-16}$',
      'of the order of $\\varepsilon/\\Omega^2$, where $\\varepsilon \\approx 2.2 \\times 10^{-16}$',
    );
  });
});

describe('step shortest-path', () => {
  it('the rotation by 300° about z: q₁ ≈ (−0.8660, 0, 0, 0.5), q₀·q₁ < 0, SLERP as it stands turns by 300°, towards −q₁ by 60°', () => {
    const q0 = [1, 0, 0, 0];
    const q1 = qaxis([0, 0, 1], 300 * deg);
    expect(q1.map((c) => c.toFixed(4))).toEqual(['-0.8660', '0.0000', '0.0000', '0.5000']);
    expect(dot(q0, q1)).toBeLessThan(0);
    // the turn travelled along q₀ (q₀⁻¹ q₁)^t: the angle 2 atan2(|v|, w) of its end, followed continuously
    const longWay = core.slerpByPower(q0, q1, 1);
    expect(Math.max(...longWay.map((c, i) => Math.abs(c - q1[i])))).toBeLessThan(1e-12);
    const half = core.slerpByPower(q0, q1, 0.5);
    expect((2 * Math.atan2(Math.hypot(half[1], half[2], half[3]), half[0])) / deg).toBeCloseTo(150, 9);
    const shortHalf = core.slerp(q0, q1, 0.5);
    expect(
      (2 * Math.atan2(Math.hypot(shortHalf[1], shortHalf[2], shortHalf[3]), Math.abs(shortHalf[0]))) / deg,
    ).toBeCloseTo(30, 9);
    both('\\approx (-0{,}8660\\ ;\\ 0\\ ;\\ 0\\ ;\\ 0{,}5)$', '\\approx (-0.8660, 0, 0, 0.5)$');
    both('tourne de $300°$, celle vers $-q_1$ de $60°$', 'turns by $300°$, the one towards $-q_1$ by $60°$');
  });
});

describe('step in-practice', () => {
  it('three.js’s Quaternion.slerp flips the sign, applies the sine formula, and below a 3.62° turn (dot ≥ 0.9995) computes NLERP, at most 10⁻⁶ rad off', () => {
    const toThree = (q) => new Quaternion(q[1], q[2], q[3], q[0]);
    const fromThree = (q) => [q.w, q.x, q.y, q.z];
    const q0 = qaxis([0, 0, 1], 0.4);
    // far apart, with q₁ given on the long side: the short arc, as the core's slerp
    const q1 = qaxis([0.6, 0.8, 0], 2.5).map((c) => -c);
    for (const t of [0.2, 0.5, 0.8]) {
      const three = fromThree(toThree(q0).slerp(toThree(q1), t));
      const ours = core.slerp(q0, q1, t);
      expect(Math.max(...three.map((c, i) => Math.abs(c - ours[i])))).toBeLessThan(1e-12);
    }
    // the threshold: cos Ω = 0.9995, a rotation of 2Ω ≈ 3.62°
    expect(((2 * Math.acos(0.9995)) / deg).toFixed(2)).toBe('3.62');
    // just inside it, NLERP: three.js gives the core's nlerp, and is at most about 10⁻⁶ rad from SLERP
    const near = qmul(q0, qaxis([0.6, 0.8, 0], 2 * Math.acos(0.9995) * 0.999));
    let worst = 0;
    for (let k = 0; k <= 200; k++) {
      const t = k / 200;
      const three = fromThree(toThree(q0).slerp(toThree(near), t));
      const nlerp = core.nlerp(q0, near, t);
      expect(Math.max(...three.map((c, i) => Math.abs(c - nlerp[i])))).toBeLessThan(1e-12);
      worst = Math.max(worst, rotationAngle(three, core.slerp(q0, near, t)));
    }
    expect(worst).toBeGreaterThan(0.5e-6);
    expect(worst).toBeLessThan(1.1e-6);
    both('rotation de moins de $3{,}62°$ environ', 'rotation of less than about $3.62°$');
    both('au plus de $10^{-6}$ rad environ', 'at most about $10^{-6}$ rad');
  });
  /** the angle left after `seconds` of frames q ← slerp(q, target, factor), by the core's slerp */
  function leftAfter(factor, fps, seconds) {
    const target = qaxis([0, 0.6, 0.8], 2);
    let q = [1, 0, 0, 0];
    for (let frame = 0; frame < Math.round(fps * seconds); frame++) q = core.slerp(q, target, factor);
    return rotationAngle(q, target) / 2;
  }
  it('with t = kΔt, k = 4 s⁻¹, (1 − 4/30)¹⁵ ≈ 11.7 % remains after 0.5 s at 30 fps and (1 − 4/144)⁷² ≈ 13.2 % at 144', () => {
    expect(0.5 * 30).toBe(15);
    expect(0.5 * 144).toBe(72);
    expect((100 * (1 - 4 / 30) ** 15).toFixed(1)).toBe('11.7');
    expect((100 * (1 - 4 / 144) ** 72).toFixed(1)).toBe('13.2');
    // SLERP along the arc leaves (1 − t) of the angle at each frame
    expect(leftAfter(4 / 30, 30, 0.5)).toBeCloseTo((1 - 4 / 30) ** 15, 12);
    expect(leftAfter(4 / 144, 144, 0.5)).toBeCloseTo((1 - 4 / 144) ** 72, 12);
    both('$(1 - 4/30)^{15} \\approx 11{,}7\\,\\%$', '$(1 - 4/30)^{15} \\approx 11.7\\,\\%$');
    both('$(1 - 4/144)^{72} \\approx 13{,}2\\,\\%$', '$(1 - 4/144)^{72} \\approx 13.2\\,\\%$');
  });
  it('with t = 1 − e^{−kΔt}, e^{−kT} remains whatever the rate: e^{−2} ≈ 13.5 % after 0.5 s', () => {
    for (const fps of [30, 60, 144])
      expect(leftAfter(1 - Math.exp(-4 / fps), fps, 0.5)).toBeCloseTo(Math.exp(-2), 12);
    expect((100 * Math.exp(-2)).toFixed(1)).toBe('13.5');
    both('$e^{-2} \\approx 13{,}5\\,\\%$', '$e^{-2} \\approx 13.5\\,\\%$');
  });
});
