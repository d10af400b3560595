// What lesson 4 (rotation-space) states, recomputed: every number and identity of fr.md / en.md is checked against
// the independent reference maths of tests/core/reference.js (rotations built from quaternions and elementary
// matrices, never from the core) and, where the prose speaks of what the core does, against the core loaded as the
// site loads it. Each claim is also found, word for word, in both texts.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from '../core/load.js';
import { readLesson, readLessonFile } from './course-files.js';
import {
  Rx,
  Ry,
  Rz,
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
const fr = readLessonFile('rotation-space', 'fr.md');
const en = readLessonFile('rotation-space', 'en.md');
const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];

const unit = (v) => v.map((c) => c / Math.hypot(...v));
const trace = (m) => m[0] + m[4] + m[8];
/** (θ, u) of a rotation matrix, θ ∈ [0, π], by atan2 of the skew part's length and the trace (not the core) */
const axisAngleOf = (m) => {
  const a = [m[7] - m[5], m[2] - m[6], m[3] - m[1]];
  return { angle: Math.atan2(Math.hypot(...a) / 2, (trace(m) - 1) / 2), axis: unit(a) };
};
/** the rotation vector θu of a matrix whose angle is below π */
const rotationVectorOf = (m) => {
  const { angle, axis } = axisAngleOf(m);
  return axis.map((c) => angle * c);
};
/** the angle between two rotations: the angle of R₁ᵀR₂ */
const distanceOf = (a, b) => axisAngleOf(mul(transpose(a), b)).angle;
/** the stereographic projection from −1 onto w = 0, written from its definition */
const project = (q) => [q[1], q[2], q[3]].map((c) => c / (1 + q[0]));
const lengthOf = (v) => Math.hypot(...v);
/** the same number in both texts' formats: 0{,}7071 in French, 0.7071 in English */
const both = (frText, enText = frText.replaceAll('{,}', '.').replaceAll('\\ ;\\ ', ', ')) => {
  expect(fr).toContain(frText);
  expect(en).toContain(enText);
};

let core;
beforeAll(async () => {
  core = await loadCore();
});

describe('step rotation-ball', () => {
  it('R_z(90°) is the point (0, 0, π/2) ≈ (0, 0, 1.5708) of the ball', () => {
    expect(maxDiff(rotationVectorOf(Rz(90 * deg)), [0, 0, Math.PI / 2])).toBeLessThan(1e-15);
    expect(maxDiff(core.rotationVectorFromMatrix(Rz(90 * deg)), [0, 0, Math.PI / 2])).toBeLessThan(1e-15);
    expect((Math.PI / 2).toFixed(4)).toBe('1.5708');
    both('$(0, 0, \\pi/2) \\approx (0\\ ;\\ 0\\ ;\\ 1{,}5708)$', '$(0, 0, \\pi/2) \\approx (0, 0, 1.5708)$');
  });

  it('intrinsic ZYZ (30°, 45°, 60°), a turn of about 98.42°, is the point (0.2247, 0.8387, 1.4822) within 1e-4', () => {
    const m = eulerMatrix('ZYZ', 'intrinsic', [30 * deg, 45 * deg, 60 * deg]);
    expect(axisAngleOf(m).angle / deg).toBeCloseTo(98.42, 2);
    const v = rotationVectorOf(m);
    expect(maxDiff(v, [0.2247, 0.8387, 1.4822])).toBeLessThan(5e-5);
    expect(maxDiff(core.rotationVectorFromMatrix(m), v)).toBeLessThan(1e-14);
    expect(lengthOf(v)).toBeLessThanOrEqual(Math.PI);
    both('$98{,}42°$');
    both('$(0{,}2247\\ ;\\ 0{,}8387\\ ;\\ 1{,}4822)$', '$(0.2247, 0.8387, 1.4822)$');
  });

  it('every rotation lands in the ball of radius π, at the distance of its angle', () => {
    const rng = random(41);
    for (let i = 0; i < 200; i++) {
      const q = rng.quaternion();
      const v = core.rotationVectorFromQuat(q);
      expect(lengthOf(v)).toBeLessThanOrEqual(Math.PI + 1e-12);
      expect(lengthOf(v)).toBeCloseTo(axisAngleOf(matrixOfQuat(q)).angle, 9);
    }
  });

  it('half turns have two axes: R(π, u) = R(π, −u), so opposite points of the boundary are one rotation', () => {
    const rng = random(42);
    for (let i = 0; i < 50; i++) {
      const u = unit([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]);
      const minus = u.map((c) => -c);
      expect(maxDiff(matrixOfQuat(qaxis(u, Math.PI)), matrixOfQuat(qaxis(minus, Math.PI)))).toBeLessThan(
        1e-15,
      );
    }
    both('$R(\\pi, \\mathbf{u}) = R(\\pi, -\\mathbf{u})$');
  });

  it('about z, 170° is at (0, 0, 2.9671) and 190° = −170° at (0, 0, −2.9671): a 20° turn, a jump across the ball', () => {
    const a = Rz(170 * deg);
    const b = Rz(190 * deg);
    expect(maxDiff(b, Rz(-170 * deg))).toBeLessThan(1e-15);
    expect(maxDiff(rotationVectorOf(a), [0, 0, 2.9671])).toBeLessThan(5e-5);
    expect(maxDiff(rotationVectorOf(b), [0, 0, -2.9671])).toBeLessThan(5e-5);
    expect(maxDiff(core.rotationVectorFromMatrix(b), [0, 0, -170 * deg])).toBeLessThan(1e-14);
    expect(distanceOf(a, b) / deg).toBeCloseTo(20, 10);
    both('$(0, 0, 2{,}9671)$');
    both('$(0, 0, -2{,}9671)$');
    both('$20°$');
  });
});

describe('step slide-picture', () => {
  /** the point (w, x, y) of the globe of the rotation by θ about u in the plane z = 0 */
  const globe = (u, theta) => {
    const q = qaxis(u, theta);
    expect(q[3]).toBe(0);
    return [q[0], q[1], q[2]];
  };
  /** the angular distance on the globe from the North pole (1, 0, 0) */
  const fromNorth = (p) => Math.acos(Math.max(-1, Math.min(1, p[0])));

  it('a point of the globe is at θ/2 from the North pole; the equator carries the half turns', () => {
    for (const degrees of [0, 30, 90, 180, 250, 360]) {
      const p = globe([0.6, 0.8, 0], degrees * deg);
      expect(lengthOf(p)).toBeCloseTo(1, 15);
      expect(fromNorth(p)).toBeCloseTo((degrees * deg) / 2, 7);
    }
    expect(globe([0.6, 0.8, 0], Math.PI)[0]).toBeCloseTo(0, 15);
    both('$\\theta/2$');
  });

  it('90° about x is at (0.7071, 0.7071, 0), 45° from the pole; 270° about x at (−0.7071, 0.7071, 0), 135°', () => {
    const p90 = globe([1, 0, 0], 90 * deg);
    const p270 = globe([1, 0, 0], 270 * deg);
    expect(maxDiff(p90, [0.7071, 0.7071, 0])).toBeLessThan(5e-5);
    expect(maxDiff(p270, [-0.7071, 0.7071, 0])).toBeLessThan(5e-5);
    expect(fromNorth(p90) / deg).toBeCloseTo(45, 10);
    expect(fromNorth(p270) / deg).toBeCloseTo(135, 10);
    both('$(0{,}7071\\ ;\\ 0{,}7071\\ ;\\ 0)$', '$(0.7071, 0.7071, 0)$');
    both('$(-0{,}7071\\ ;\\ 0{,}7071\\ ;\\ 0)$', '$(-0.7071, 0.7071, 0)$');
    both('$45°$');
    both('$135°$');
  });

  it('270° about x is 90° about −x, at the opposite point (0.7071, −0.7071, 0); the South pole is the identity', () => {
    const q270 = qaxis([1, 0, 0], 270 * deg);
    const q90minus = qaxis([-1, 0, 0], 90 * deg);
    expect(maxDiff(matrixOfQuat(q270), matrixOfQuat(q90minus))).toBeLessThan(1e-15);
    expect(
      maxDiff(
        q270,
        q90minus.map((c) => -c),
      ),
    ).toBeLessThan(1e-15);
    expect(maxDiff(globe([-1, 0, 0], 90 * deg), [0.7071, -0.7071, 0])).toBeLessThan(5e-5);
    expect(maxDiff(qaxis([0.6, 0.8, 0], 2 * Math.PI), [-1, 0, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(matrixOfQuat(qaxis([0.6, 0.8, 0], 2 * Math.PI)), I)).toBeLessThan(1e-15);
    both('$(0{,}7071\\ ;\\ -0{,}7071\\ ;\\ 0)$', '$(0.7071, -0.7071, 0)$');
  });
});

describe('step hypersphere', () => {
  it('q = (cos θ/2, sin θ/2 u) is a unit 4-vector, and θ + 2π gives −q, the same rotation', () => {
    const rng = random(43);
    for (let i = 0; i < 50; i++) {
      const u = unit([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]);
      const theta = rng.uniform(-Math.PI, Math.PI);
      const q = qaxis(u, theta);
      expect(lengthOf(q)).toBeCloseTo(1, 15);
      const turned = qaxis(u, theta + 2 * Math.PI);
      expect(
        maxDiff(
          turned,
          q.map((c) => -c),
        ),
      ).toBeLessThan(1e-14);
      expect(maxDiff(matrixOfQuat(turned), matrixOfQuat(q))).toBeLessThan(1e-14);
    }
    both('$w^2 + x^2 + y^2 + z^2 = \\cos^2\\tfrac{\\theta}{2} + \\sin^2\\tfrac{\\theta}{2} = 1$');
  });

  it('projected from −1, |p| = tan(θ/4): the identity at the centre, half turns on the unit sphere; the MRP vector', () => {
    const rng = random(44);
    for (let i = 0; i < 100; i++) {
      const u = unit([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]);
      const theta = rng.uniform(0, 1.9 * Math.PI);
      const q = qaxis(u, theta);
      expect(lengthOf(project(q))).toBeCloseTo(Math.tan(theta / 4), 12);
      expect(maxDiff(core.stereographicFromQuat(q), project(q))).toBeLessThan(1e-12);
      // w ≥ 0: the modified Rodrigues parameters of lesson 3 are the same vector
      if (q[0] >= 0) expect(maxDiff(core.mrpFromQuat(q), project(q))).toBeLessThan(1e-12);
    }
    expect(maxDiff(project([1, 0, 0, 0]), [0, 0, 0])).toBe(0);
    expect(lengthOf(project(qaxis([0, 0, 1], Math.PI)))).toBeCloseTo(1, 15);
    both(
      '$\\mathbf{p} = \\frac{\\mathbf{v}}{1 + w}, \\qquad \\lVert \\mathbf{p} \\rVert = \\tan\\tfrac{\\theta}{4}.$',
    );
  });

  it('the slice of angle θ is a sphere of radius sin θ/2 on S³, projected to radius tan θ/4: 0.4142, 1, 2.4142', () => {
    const rng = random(45);
    for (const degrees of [90, 180, 270]) {
      const radii = Array.from({ length: 20 }, () => {
        const u = unit([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]);
        const q = qaxis(u, degrees * deg);
        expect(q[0]).toBeCloseTo(Math.cos((degrees * deg) / 2), 15);
        expect(lengthOf(q.slice(1))).toBeCloseTo(Math.sin((degrees * deg) / 2), 15);
        return lengthOf(project(q));
      });
      for (const r of radii) expect(r).toBeCloseTo(radii[0], 12);
    }
    expect(lengthOf(project(qaxis([0, 0, 1], 90 * deg))).toFixed(4)).toBe('0.4142');
    expect(lengthOf(project(qaxis([0, 0, 1], 180 * deg))).toFixed(4)).toBe('1.0000');
    expect(lengthOf(project(qaxis([0, 0, 1], 270 * deg))).toFixed(4)).toBe('2.4142');
    both(
      '$0{,}4142$ pour $90°$, $1$ pour $180°$, $2{,}4142$ pour $270°$',
      '$0.4142$ for $90°$, $1$ for $180°$, $2.4142$ for $270°$',
    );
  });

  it('−q goes to −v/(1 − w) = −p/|p|²', () => {
    const rng = random(46);
    for (let i = 0; i < 100; i++) {
      const q = rng.quaternion();
      const p = project(q);
      const pm = project(q.map((c) => -c));
      const n2 = lengthOf(p) ** 2;
      expect(
        maxDiff(
          pm,
          p.map((c) => -c / n2),
        ),
      ).toBeLessThan(1e-9 * Math.max(1, lengthOf(pm)));
      expect(maxDiff(core.stereographicFromQuat(q.map((c) => -c)), pm)).toBeLessThan(
        1e-9 * Math.max(1, lengthOf(pm)),
      );
    }
    both('$-\\mathbf{v}/(1 - w) = -\\mathbf{p}/\\lVert \\mathbf{p} \\rVert^2$');
  });

  it('R_z(90°): q = (0.7071, 0, 0, 0.7071), projected to (0, 0, 0.4142), −q to (0, 0, −2.4142)', () => {
    const q = qaxis([0, 0, 1], 90 * deg);
    expect(maxDiff(matrixOfQuat(q), Rz(90 * deg))).toBeLessThan(1e-15);
    expect(maxDiff(q, [0.7071, 0, 0, 0.7071])).toBeLessThan(5e-5);
    expect(maxDiff(project(q), [0, 0, 0.4142])).toBeLessThan(5e-5);
    expect(maxDiff(project(q.map((c) => -c)), [0, 0, -2.4142])).toBeLessThan(5e-5);
    both('$q = (0{,}7071\\ ;\\ 0\\ ;\\ 0\\ ;\\ 0{,}7071)$', '$q = (0.7071, 0, 0, 0.7071)$');
    both('$(0, 0, 0{,}4142)$');
    both('$(0, 0, -2{,}4142)$');
  });
});

describe('step double-cover', () => {
  it('q(t) = (cos t/2, sin t/2 u): after one turn −1, after two turns 1; the body is back both times', () => {
    const u = unit([1, 2, 2]);
    expect(maxDiff(qaxis(u, 2 * Math.PI), [-1, 0, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(qaxis(u, 4 * Math.PI), [1, 0, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(matrixOfQuat(qaxis(u, 2 * Math.PI)), I)).toBeLessThan(1e-15);
    // on a great circle at half the body's speed: the angle on S³ from 1 is t/2
    for (const t of [0.5, 1, 2, 3]) expect(Math.acos(qaxis(u, t)[0])).toBeCloseTo(t / 2, 12);
    both('$q(2\\pi) = (\\cos\\pi, \\sin\\pi\\,\\mathbf{u}) = (-1, 0, 0, 0)$');
    both('$q(4\\pi) = (1, 0, 0, 0)$');
    both('$720°$');
    both('$360°$');
  });
});

describe('step coordinates', () => {
  it('ZYZ at θ = 0 and θ = 180°: a whole segment of triples gives one rotation (φ + ψ, resp. φ − ψ, alone counts)', () => {
    const zyz = (a, b, c) => eulerMatrix('ZYZ', 'intrinsic', [a * deg, b * deg, c * deg]);
    expect(maxDiff(zyz(10, 0, 50), zyz(40, 0, 20))).toBeLessThan(1e-15);
    expect(maxDiff(zyz(10, 180, -20), zyz(40, 180, 10))).toBeLessThan(1e-15);
    expect(maxDiff(zyz(10, 90, 50), zyz(40, 90, 20))).toBeGreaterThan(0.1);
    both('$\\theta = 0$ et $\\theta = 180°$', '$\\theta = 0$ and $\\theta = 180°$');
  });

  it('erratum: θ = 2 × the distance from the North pole = 180° − 2λ for a latitude λ', () => {
    for (const latitude of [90, 60, 0, -45, -90]) {
      // the point of the globe at latitude λ on the meridian of x: w = sin λ
      const w = Math.sin(latitude * deg);
      const theta = 2 * Math.acos(w);
      expect(theta / deg).toBeCloseTo(180 - 2 * latitude, 9);
    }
    both('$\\theta = 180° - 2\\lambda$');
    expect(fr).toContain('::: erratum');
    expect(en).toContain('::: erratum');
  });

  it('θ = 1e-8 rad: w rounds to exactly 1, 2 acos w gives 0, 2 atan2(|v|, w) gives 1e-8 to machine precision', () => {
    const q = qaxis(unit([1, -1, 1]), 1e-8);
    expect(q[0]).toBe(1);
    expect(2 * Math.acos(q[0])).toBe(0);
    expect(core.angleFromQuatByAcos(q)).toBe(0);
    expect(Math.abs(2 * Math.atan2(lengthOf(q.slice(1)), q[0]) - 1e-8)).toBeLessThan(1e-23);
    expect(Math.abs(core.angleFromQuatByAtan2(q) - 1e-8)).toBeLessThan(1e-23);
    // and for w < 0 (angles beyond 180°) too
    expect(core.angleFromQuatByAtan2(qaxis([0, 0, 1], 1.5 * Math.PI))).toBeCloseTo(1.5 * Math.PI, 14);
    both('$\\theta = 10^{-8}$ rad');
    both('$\\theta = 2\\operatorname{atan2}(\\lVert \\mathbf{v} \\rVert, w)$');
  });
});

describe('step distance', () => {
  it('the angle of R₁ᵀR₂ is 2 acos |q₁·q₂|, and the core’s 2 atan2(|v|, |w|) of q₁*q₂ whose w is q₁·q₂', () => {
    const rng = random(47);
    for (let i = 0; i < 100; i++) {
      const a = rng.quaternion();
      const b = rng.quaternion();
      const dot = a.reduce((s, c, k) => s + c * b[k], 0);
      const d = distanceOf(matrixOfQuat(a), matrixOfQuat(b));
      expect(2 * Math.acos(Math.min(1, Math.abs(dot)))).toBeCloseTo(d, 7);
      expect(core.geodesicAngle(a, b)).toBeCloseTo(d, 9);
      expect(
        core.geodesicAngle(
          a,
          b.map((c) => -c),
        ),
      ).toBeCloseTo(d, 12);
      const between = qmul([a[0], -a[1], -a[2], -a[3]], b);
      expect(between[0]).toBeCloseTo(dot, 14);
    }
    both('$d(R_1, R_2) = 2\\arccos \\lvert q_1 \\cdot q_2 \\rvert$');
  });

  it('ZYX (170°, 20°, 30°) and (−170°, 20°, 30°): 340° apart in the first angle, 20° apart as rotations', () => {
    const a = eulerMatrix('ZYX', 'intrinsic', [170 * deg, 20 * deg, 30 * deg]);
    const b = eulerMatrix('ZYX', 'intrinsic', [-170 * deg, 20 * deg, 30 * deg]);
    expect(distanceOf(a, b) / deg).toBeCloseTo(20, 10);
    expect(core.geodesicAngleMatrices(a, b) / deg).toBeCloseTo(20, 10);
    expect(170 - -170).toBe(340);
    // R₁ᵀR₂ = Rx(30°)ᵀ Ry(20°)ᵀ Rz(20°) Ry(20°) Rx(30°): a turn by 20°
    const conj = mul(
      transpose(mul(Ry(20 * deg), Rx(30 * deg))),
      mul(Rz(20 * deg), mul(Ry(20 * deg), Rx(30 * deg))),
    );
    expect(maxDiff(mul(transpose(a), b), conj)).toBeLessThan(1e-14);
    both('$(170°, 20°, 30°)$ et $(-170°, 20°, 30°)$', '$(170°, 20°, 30°)$ and $(-170°, 20°, 30°)$');
    both('$340°$');
  });
});

describe('step random-rotations', () => {
  /** the Haar share of rotations by at most α, integrated numerically from the density (1 − cos)/π */
  const share = (alpha, steps = 20000) => {
    let s = 0;
    for (let k = 0; k < steps; k++) {
      const x = ((k + 0.5) * alpha) / steps;
      s += (1 - Math.cos(x)) / Math.PI;
    }
    return (s * alpha) / steps;
  };

  it('the density (1 − cos α)/π integrates to 1 on [0, π], its share up to α is (α − sin α)/π: 18.17 % up to 90°', () => {
    expect(share(Math.PI)).toBeCloseTo(1, 8);
    for (const alpha of [0.3, 1, 2, 3])
      expect(share(alpha)).toBeCloseTo((alpha - Math.sin(alpha)) / Math.PI, 8);
    expect((100 * share(Math.PI / 2)).toFixed(2)).toBe('18.17');
    both('$18{,}17\\,\\%$');
  });

  it('normalised 4-D Gaussians and the core’s uniform draw both give that law; the mean of |w| is 4/(3π) ≈ 0.4244', () => {
    // four Gaussians by Box–Muller from the reference PRNG, normalised
    const rng = random(48);
    const gaussian = () =>
      Math.sqrt(-2 * Math.log(1 - rng.uniform())) * Math.cos(2 * Math.PI * rng.uniform());
    const n = 20000;
    let belowGauss = 0;
    let meanGauss = 0;
    for (let i = 0; i < n; i++) {
      const q = unit([gaussian(), gaussian(), gaussian(), gaussian()]);
      if (2 * Math.acos(Math.abs(q[0])) <= Math.PI / 2) belowGauss++;
      meanGauss += Math.abs(q[0]) / n;
    }
    const quats = core.batch.randomQuatsUniform(n, 7);
    let belowCore = 0;
    let meanCore = 0;
    for (let i = 0; i < n; i++) {
      const w = Math.abs(quats[4 * i]);
      if (2 * Math.acos(w) <= Math.PI / 2) belowCore++;
      meanCore += w / n;
    }
    // within about four standard deviations of a sample of 20 000
    for (const below of [belowGauss, belowCore]) expect(Math.abs(below / n - 0.1817)).toBeLessThan(0.012);
    for (const mean of [meanGauss, meanCore]) expect(Math.abs(mean - 4 / (3 * Math.PI))).toBeLessThan(0.008);
    expect((4 / (3 * Math.PI)).toFixed(4)).toBe('0.4244');
    both('$4/(3\\pi) \\approx 0{,}4244$');
  });

  it('an angle drawn uniformly gives a mean |w| of 2/π ≈ 0.6366; three uniform Euler angles are not uniform either', () => {
    let s = 0;
    const steps = 20000;
    for (let k = 0; k < steps; k++) s += Math.cos(((k + 0.5) * Math.PI) / steps / 2) / steps;
    expect(s).toBeCloseTo(2 / Math.PI, 8);
    expect((2 / Math.PI).toFixed(4)).toBe('0.6366');
    // the core's naive draw: ZYZ angles uniform, θ uniform in [0, π]: too many rotations near θ = 0 and 180°
    const n = 20000;
    const quats = core.batch.randomQuatsEulerUniform(n, 7, 'ZYZ');
    let mean = 0;
    for (let i = 0; i < n; i++) mean += Math.abs(quats[4 * i]) / n;
    // about 0.443 against 0.4244: ten standard deviations (0.0018) of a mean over 20 000 draws
    expect(Math.abs(mean - 4 / (3 * Math.PI))).toBeGreaterThan(0.01);
    both('$2/\\pi \\approx 0{,}6366$');
  });

  it('the uniform density in ZYZ Euler angles is proportional to sin θ (the volume of the chart)', () => {
    // the Jacobian of (φ, θ, ψ) ↦ R: the volume of the three tangent directions, measured as rotation vectors
    const zyz = (a, b, c) => eulerMatrix('ZYZ', 'intrinsic', [a, b, c]);
    const h = 1e-5;
    const volume = (a, b, c) => {
      const R = zyz(a, b, c);
      const d = [zyz(a + h, b, c), zyz(a, b + h, c), zyz(a, b, c + h)].map((m) =>
        rotationVectorOf(mul(transpose(R), m)).map((x) => x / h),
      );
      const [u, v, w] = d;
      return Math.abs(
        u[0] * (v[1] * w[2] - v[2] * w[1]) -
          u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0]),
      );
    };
    for (const b of [0.3, 1, 2, 2.8]) expect(volume(0.4, b, -0.7)).toBeCloseTo(Math.sin(b), 4);
    both('proportionnelle à $\\sin\\theta$', 'proportional to $\\sin\\theta$');
  });
});

describe('the widgets start where the prose says', () => {
  const steps = Object.fromEntries(readLesson('rotation-space').steps.map((step) => [step.id, step.widgets]));
  const props = (step, widget) => steps[step].find((w) => w.widget === widget).props;

  it('the ball: the body at the identity, turned about z from 150° (the prose: from 150° to 200° about z)', () => {
    const ball = props('rotation-ball', 'rotation-ball');
    expect(ball.angles).toEqual([0, 0, 0]);
    expect(ball.turnAxis).toEqual([0, 0, 1]);
    expect(ball.turn).toBe(150);
    both('de $150°$ à $200°$', 'from $150°$ to $200°$');
  });

  it('the distance: the prose’s two ZYX triples', () => {
    const distance = props('distance', 'rotation-distance');
    expect([distance.sequence, distance.kind]).toEqual(['ZYX', 'intrinsic']);
    expect(distance.angles1).toEqual([170, 20, 30]);
    expect(distance.angles2).toEqual([-170, 20, 30]);
  });

  it('the hypersphere: a body inside the unit sphere, its −q outside and in view', () => {
    const { sequence, kind, angles } = props('hypersphere', 'hypersphere-projection');
    const m = eulerMatrix(
      sequence,
      kind,
      angles.map((a) => a * deg),
    );
    const theta = axisAngleOf(m).angle;
    expect(Math.tan(theta / 4)).toBeLessThan(1);
    expect(1 / Math.tan(theta / 4)).toBeGreaterThan(1);
    expect(1 / Math.tan(theta / 4)).toBeLessThan(3);
  });

  it('every step opens on the goal its widget carries, where it carries one', () => {
    for (const [step, widgets] of Object.entries(steps))
      for (const { props: p } of widgets)
        if (p?.goal) {
          const words = (text) => text.replace(/[$\\{}]/g, '').replace(/\s+/g, ' ');
          const section = (text) => text.split(new RegExp(`\\{#${step}\\}`))[1];
          expect(words(section(fr)), step).toContain(words(p.goal.fr).slice(0, 30));
          expect(words(section(en)), step).toContain(words(p.goal.en).slice(0, 30));
        }
  });
});
