import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import {
  PI,
  diffUpToSign,
  eulerMatrix,
  matrixOfQuat,
  maxDiff,
  qaxis,
  qconj,
  qmul,
  random,
} from './reference.js';

// Lesson 6's functions through the facade, on the wasm build, against formulas written here again: SLERP as q0
// followed by the fraction t of the relative rotation, LERP as the plain sum, Euler paths as matrices from the
// convention, the damped factor as 1 − e^{−k dt}.

let core;
beforeAll(async () => {
  core = await loadCore();
});

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
const at = (flat, i, n = 4) => Array.from(flat.subarray(n * i, n * i + n));

/** q0 then the fraction t of q0* q1 about its axis (q1 as given: the long way when q0·q1 < 0). */
function axisAngleSlerp(q0, q1, t) {
  const r = qmul(qconj(q0), q1);
  const s = Math.hypot(r[1], r[2], r[3]);
  const angle = 2 * Math.atan2(s, r[0]);
  return qmul(q0, qaxis([r[1] / s, r[2] / s, r[3] / s], t * angle));
}

const keys = () => [
  qaxis([0, 0, 1], 0),
  qaxis([0, 0, 1], 0.9),
  qaxis([0, -1, 0], PI / 2).map((x) => -x),
  qaxis([Math.SQRT1_2, Math.SQRT1_2, 0], 1.2),
  qaxis(
    [0.2, -1, 0.4].map((x) => x / Math.hypot(0.2, 1, 0.4)),
    2.0,
  ),
];

describe('slerpNaive', () => {
  it('is the textbook formula: the long way when q0·q1 < 0, and 0/0 refused', () => {
    const rng = random(17);
    for (let k = 0; k < 100; k++) {
      const a = rng.quaternion(),
        b = rng.quaternion(),
        t = rng.uniform();
      expect(maxDiff(core.slerpNaive(a, b, t), axisAngleSlerp(a, b, t))).toBeLessThan(1e-9);
    }
    const q1 = qaxis([0, 0, 1], 1);
    expect(
      core.geodesicAngle(
        [1, 0, 0, 0],
        core.slerpNaive(
          [1, 0, 0, 0],
          q1.map((x) => -x),
          0.5,
        ),
      ),
    ).toBeCloseTo(PI - 0.5, 12);
    expect(() => core.slerpNaive(q1, q1, 0.3)).toThrow(/^slerpNaive: .*0\/0/);
  });
});

describe('slerpByPower at large t', () => {
  it('returns a unit quaternion for inputs accepted as unit', () => {
    const a = [1 + 5e-7, 0, 0, 0],
      b = [0.8, 0.6 * (1 - 1e-6), 0, 0];
    for (const t of [-1e12, -4, 0.5, 9, 1e8, 1e100])
      expect(core.quatNorm(core.slerpByPower(a, b, t))).toBeCloseTo(1, 14);
  });
});

describe('interpolationPath', () => {
  it('samples SLERP on the great arc, with the speeds of angularSpeedAlong', () => {
    const rng = random(18);
    for (let k = 0; k < 20; k++) {
      const a = rng.quaternion(),
        b = rng.quaternion();
      const near = dot(a, b) < 0 ? b.map((x) => -x) : b;
      const n = 9;
      const path = core.interpolationPath('slerp', a, b, n);
      expect(path.quats).toBeInstanceOf(Float64Array);
      expect(path.quats.length).toBe(36);
      for (let i = 0; i < n; i++) {
        expect(maxDiff(at(path.quats, i), axisAngleSlerp(a, near, i / 8))).toBeLessThan(1e-9);
        expect(path.norms[i]).toBeCloseTo(1, 14);
      }
      for (const method of ['lerp', 'nlerp', 'slerp', 'slerp-long'])
        expect(Array.from(core.interpolationPath(method, a, b, n).angularSpeed)).toEqual(
          core.angularSpeedAlong(method, a, b, n),
        );
    }
  });

  it('gives LERP as the plain sum, its norm sagging to cos(Ω/2) at t = ½', () => {
    const a = qaxis([0, 0, 1], 0.3),
      b = qaxis([0.6, 0.8, 0], 2.2);
    const path = core.interpolationPath('lerp', a, b, 3);
    expect(
      maxDiff(
        at(path.quats, 1),
        a.map((x, i) => (x + b[i]) / 2),
      ),
    ).toBeLessThan(1e-15);
    expect(path.norms[1]).toBeCloseTo(Math.sqrt((1 + dot(a, b)) / 2), 15);
    expect(path.norms[0]).toBeCloseTo(1, 15);
  });

  it('interpolates Euler angles linearly, starting at q0 itself', () => {
    const a = core.quatFromEuler('ZYX', 'intrinsic', [0.1, 0.2, 0.1]);
    const b = core.quatFromEuler('ZYX', 'intrinsic', [2.5, 1.2, -2.0]);
    const path = core.interpolationPath('euler', a, b, 5, { seq: 'ZYX', kind: 'intrinsic' });
    expect(maxDiff(at(path.quats, 0), a)).toBeLessThan(1e-12);
    for (let i = 0; i < 5; i++) {
      const t = i / 4;
      const angles = [0.1, 0.2, 0.1].map((x, c) => (1 - t) * x + t * [2.5, 1.2, -2.0][c]);
      expect(maxDiff(matrixOfQuat(at(path.quats, i)), eulerMatrix('ZYX', 'intrinsic', angles))).toBeLessThan(
        1e-12,
      );
    }
    expect(() => core.interpolationPath('euler', a, b, 5)).toThrow(/options \{ seq, kind \}/);
    expect(() => core.interpolationPath('euler', a, b, 5, { seq: 'ABC', kind: 'intrinsic' })).toThrow(
      /^interpolationPath: /,
    );
  });

  it('refuses bad input with a message', () => {
    expect(() => core.interpolationPath('cubic', [1, 0, 0, 0], [0, 1, 0, 0], 5)).toThrow(
      /unknown path method/,
    );
    expect(() => core.interpolationPath('slerp', [1, 0, 0, 0], [0, 1, 0, 0], 1)).toThrow(
      /n must be between 2/,
    );
    expect(() => core.interpolationPath('slerp', [1, 0, 0], [0, 1, 0, 0], 5)).toThrow(
      /q0 must be a quaternion/,
    );
  });
});

describe('keyframes', () => {
  it('passes SQUAD and piecewise SLERP through every key', () => {
    const k = keys();
    const aligned = core.alignKeySigns(k);
    const s = core.squadControlPoints(k);
    expect(s).toHaveLength(5);
    for (let i = 0; i < 5; i++) {
      expect(diffUpToSign(aligned[i], k[i])).toBeLessThan(1e-15);
      if (i > 0) expect(dot(aligned[i - 1], aligned[i])).toBeGreaterThanOrEqual(0);
      expect(maxDiff(core.squad(k, s, i / 4), aligned[i])).toBeLessThan(1e-14);
      expect(maxDiff(core.piecewiseSlerp(k, i / 4), aligned[i])).toBeLessThan(1e-14);
    }
  });

  it('shows the kinks of piecewise SLERP at the keys and SQUAD’s continuity', () => {
    const k = keys();
    for (const t of [0.25, 0.5, 0.75]) {
      const jump = (m) =>
        Math.hypot(
          ...core
            .keyframeAngularVelocity(m, k, t, true)
            .map((x, c) => x - core.keyframeAngularVelocity(m, k, t, false)[c]),
        );
      expect(jump('piecewise-slerp')).toBeGreaterThan(0.5);
      expect(jump('squad')).toBeLessThan(1e-4);
    }
    const path = core.keyframePath('squad', k, 17);
    expect(path.quats.length).toBe(68);
    expect(path.angularVelocity.length).toBe(51);
    for (let i = 0; i < 17; i++) {
      expect(path.angularSpeed[i]).toBeCloseTo(Math.hypot(...at(path.angularVelocity, i, 3)), 12);
      expect(diffUpToSign(at(path.quats, i), core.squad(k, core.squadControlPoints(k), i / 16))).toBeLessThan(
        1e-15,
      );
    }
  });

  it('refuses bad keys', () => {
    expect(() => core.squadControlPoints([[1, 0, 0, 0]])).toThrow(/keys must hold 2 to 64/);
    expect(() =>
      core.piecewiseSlerp(
        [
          [1, 0, 0, 0],
          [1, 2],
        ],
        0.5,
      ),
    ).toThrow(/keys\[1\] must be a quaternion/);
    expect(() => core.keyframePath('bezier', keys(), 5)).toThrow(/unknown keyframe method/);
    expect(() => core.squad(keys(), keys().slice(1), 0.5)).toThrow(/one quaternion per key/);
  });
});

describe('turning towards a target', () => {
  it('uses 1 − e^{−k dt}, so 30 and 144 frames per second reach the same place in a second', () => {
    expect(core.dampedSlerpFactor(3, 1 / 30)).toBeCloseTo(1 - Math.exp(-0.1), 15);
    const from = qaxis([1, 0, 0], 0.4),
      target = qaxis([0, 0.6, 0.8], 2.6);
    const omega0 = core.geodesicAngle(from, target);
    const a = core.turnTowards(from, target, 3, 1 / 30, 30);
    const b = core.turnTowards(from, target, 3, 1 / 144, 144);
    expect(a.quats.length).toBe(120);
    expect(a.angleToTarget[29]).toBeCloseTo(omega0 * Math.exp(-3), 12);
    expect(b.angleToTarget[143]).toBeCloseTo(omega0 * Math.exp(-3), 12);
    const na = core.turnTowards(from, target, 3, 1 / 30, 30, true);
    const nb = core.turnTowards(from, target, 3, 1 / 144, 144, true);
    expect(na.angleToTarget[29]).toBeCloseTo(omega0 * (1 - 0.1) ** 30, 12);
    expect(Math.abs(na.angleToTarget[29] - nb.angleToTarget[143])).toBeGreaterThan(0.005);
    expect(() => core.dampedSlerpFactor(-1, 0.1)).toThrow(/^dampedSlerpFactor: k must be ≥ 0/);
  });
});
