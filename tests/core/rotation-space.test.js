// The space of rotations through the wasm build (lesson 4): the stereographic projection of S³, the angle of a point
// read two ways, and the seeded samplers, each against a computation of its own (tan(θ/4), an atan series, the Haar
// law of |w|), never the core's formula again.
import { beforeAll, describe, expect, it } from 'vitest';
import { core } from './load.js';
import * as ref from './reference.js';

let c;
beforeAll(async () => {
  c = await core();
});

const norm = (v) => Math.hypot(...v);
const unitVector = (rng) => {
  const z = rng.uniform(-1, 1),
    phi = rng.uniform(0, 2 * Math.PI),
    r = Math.sqrt(1 - z * z);
  return [r * Math.cos(phi), r * Math.sin(phi), z];
};

describe('the stereographic projection from −1', () => {
  it('sends (cos θ/2, sin θ/2 u) to tan(θ/4) u, for θ over the whole of (0, 2π)', () => {
    const rng = ref.random(15);
    for (let i = 0; i < 300; i++) {
      const u = unitVector(rng);
      const theta = rng.uniform(1e-3, 2 * Math.PI - 1e-2);
      const p = c.stereographicFromQuat(ref.qaxis(u, theta));
      const want = u.map((x) => Math.tan(theta / 4) * x);
      // 1 + w carries an absolute error of about ε, so far out (near the pole) p keeps ε(1 + |p|²) of relative
      // precision.
      expect(ref.maxDiff(p, want)).toBeLessThan(4e-15 * (1 + norm(want)) ** 3);
    }
  });

  it('puts the identity at the centre, the half turns on the unit sphere, −q at −p/|p|²', () => {
    expect(c.stereographicFromQuat([1, 0, 0, 0])).toEqual([0, 0, 0]);
    const rng = ref.random(16);
    for (let i = 0; i < 100; i++) {
      expect(norm(c.stereographicFromQuat(ref.qaxis(unitVector(rng), Math.PI)))).toBeCloseTo(1, 14);
      const q = rng.quaternion();
      const p = c.stereographicFromQuat(q);
      const m = c.stereographicFromQuat(q.map((x) => -x));
      const p2 = p[0] ** 2 + p[1] ** 2 + p[2] ** 2;
      expect(
        ref.maxDiff(
          m,
          p.map((x) => -x / p2),
        ),
      ).toBeLessThan(1e-12 * (1 + norm(m)));
    }
  });

  it('refuses the pole −1 and what is not a unit quaternion, with the reason', () => {
    expect(() => c.stereographicFromQuat([-1, 0, 0, 0])).toThrow(/stereographicFromQuat: q is the pole −1/);
    expect(() => c.stereographicFromQuat([2, 0, 0, 0])).toThrow(/must be a unit quaternion/);
    expect(() => c.stereographicFromQuat([1, 0, 0])).toThrow(/must be a quaternion/);
    expect(() => c.quatFromStereographic([Infinity, 0, 0])).toThrow(/finite/);
  });

  it('comes back by quatFromStereographic with its sign: w < 0 outside the unit ball', () => {
    const rng = ref.random(17);
    for (let i = 0; i < 300; i++) {
      const u = unitVector(rng);
      const theta = rng.uniform(0, 2 * Math.PI - 1e-2);
      const q = c.quatFromStereographic(u.map((x) => Math.tan(theta / 4) * x));
      expect(ref.maxDiff(q, ref.qaxis(u, theta))).toBeLessThan(1e-13);
    }
    expect(c.quatFromStereographic([0, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(c.quatFromStereographic([3, 0, 0])[0]).toBeLessThan(0);
  });

  it('batch.stereographicFromQuats gives the single calls bit for bit, thousands at a time, and names a bad item', () => {
    const qs = c.batch.randomQuatsUniform(5000, 1);
    const ps = c.batch.stereographicFromQuats(qs);
    expect(ps.length).toBe(15000);
    for (let i = 0; i < 5000; i += 7)
      expect(Array.from(ps.slice(3 * i, 3 * i + 3))).toEqual(
        c.stereographicFromQuat(Array.from(qs.slice(4 * i, 4 * i + 4))),
      );
    expect(() => c.batch.stereographicFromQuats(new Float64Array([1, 0, 0, 0, -1, 0, 0, 0]))).toThrow(
      'batch.stereographicFromQuats: q, item 1: is the pole −1',
    );
    const ws = c.batch.workspace('stereographicFromQuats', 2);
    ws.inputs.q.set([0, 1, 0, 0, 0, 0, 0.6, 0.8]);
    expect(Array.from(ws.run())).toEqual([1, 0, 0, 0, 0.6, 0.8]);
    ws.free();
  });
});

describe('the angle of a point of S³, by acos and by atan2', () => {
  // θ = 2 atan(|v|/w) of the double quaternion itself, by the series x − x³/3 + x⁵/5 − x⁷/7 (x ≤ 5e-4: the rest is
  // below 1e-30 relative), so the reference has none of the rounding of cos near 1.
  const seriesAngle = (q) => {
    const x = norm(q.slice(1)) / q[0];
    return 2 * (x - x ** 3 / 3 + x ** 5 / 5 - x ** 7 / 7);
  };
  const u = [2 / 3, -1 / 3, 2 / 3];

  it('atan2 keeps every digit near the identity; the slide’s 2 acos w loses them', () => {
    for (const t of [1e-12, 1e-9, 1e-7, 1e-5, 1e-3]) {
      const q = ref.qaxis(u, t);
      const want = seriesAngle(q);
      expect(Math.abs(c.angleFromQuatByAtan2(q) - want) / want).toBeLessThan(1e-15);
    }
    // cos(5e-10) rounds to 1: the slide's formula sees no rotation at all.
    expect(c.angleFromQuatByAcos(ref.qaxis(u, 1e-9))).toBe(0);
    const rel = Math.abs(c.angleFromQuatByAcos(ref.qaxis(u, 1e-6)) - 1e-6) / 1e-6;
    expect(rel).toBeGreaterThan(1e-6);
    expect(rel).toBeLessThan(1e-2);
  });

  it('both give θ ∈ [0, 2π] far from the identity, 2π − θ for −q', () => {
    for (const t of [0.5, 2, Math.PI, 4, 5.5]) {
      const q = ref.qaxis(u, t);
      expect(c.angleFromQuatByAcos(q)).toBeCloseTo(t, 13);
      expect(c.angleFromQuatByAtan2(q)).toBeCloseTo(t, 13);
      expect(c.angleFromQuatByAtan2(q.map((x) => -x))).toBeCloseTo(2 * Math.PI - t, 13);
    }
    expect(() => c.angleFromQuatByAcos([1, 1, 0, 0])).toThrow(
      /angleFromQuatByAcos: q must be a unit quaternion/,
    );
  });
});

// The Haar law of |w|: density (4/π)√(1 − w²) on [0, 1] (the sphere of radius √(1 − w²) at height w of S³), so
// F(a) = (2/π)(a√(1 − a²) + asin a).
const absWCdf = (a) => (2 / Math.PI) * (a * Math.sqrt(1 - a * a) + Math.asin(a));
function chiSquareOfAbsW(qs, bins = 20, component = 0) {
  const n = qs.length / 4;
  const count = new Array(bins).fill(0);
  for (let i = 0; i < n; i++) count[Math.min(bins - 1, Math.floor(Math.abs(qs[4 * i + component]) * bins))]++;
  let chi2 = 0;
  for (let b = 0; b < bins; b++) {
    const expected = n * (absWCdf((b + 1) / bins) - absWCdf(b / bins));
    chi2 += (count[b] - expected) ** 2 / expected;
  }
  return chi2;
}
// χ² with 19 degrees of freedom exceeds 43.82 with probability 0.001.
const CHI2_19_AT_0001 = 43.82;

describe('seeded sampling of rotations', () => {
  it('randomQuatsUniform follows the Haar law of |w| and of |x| (χ², fixed seed), signs as drawn', () => {
    const qs = c.batch.randomQuatsUniform(20000, 2026);
    expect(qs.length).toBe(80000);
    expect(chiSquareOfAbsW(qs)).toBeLessThan(CHI2_19_AT_0001);
    expect(chiSquareOfAbsW(qs, 20, 1)).toBeLessThan(CHI2_19_AT_0001);
    let negative = 0;
    for (let i = 0; i < 20000; i++) {
      expect(Math.abs(norm(qs.slice(4 * i, 4 * i + 4)) - 1)).toBeLessThan(1e-15);
      negative += qs[4 * i] < 0 ? 1 : 0;
    }
    expect(Math.abs(negative - 10000)).toBeLessThan(4 * Math.sqrt(5000));
  });

  it('the χ² test rejects a law it should (w uniform), and rejects Euler angles drawn uniformly', () => {
    const rng = ref.random(3);
    const wrong = new Float64Array(80000);
    for (let i = 0; i < 20000; i++) {
      const w = rng.uniform(-1, 1);
      const v = unitVector(rng).map((x) => x * Math.sqrt(1 - w * w));
      wrong.set([w, ...v], 4 * i);
    }
    expect(chiSquareOfAbsW(wrong)).toBeGreaterThan(10 * CHI2_19_AT_0001);
    for (const seq of ['ZYZ', 'XYZ', 'ZXY']) {
      const naive = c.batch.randomQuatsEulerUniform(20000, 2026, seq);
      expect(chiSquareOfAbsW(naive), seq).toBeGreaterThan(10 * CHI2_19_AT_0001);
    }
  });

  it('a seed gives the same draw, another seed another; the first n of a longer draw are the draw of n', () => {
    const a = c.batch.randomQuatsUniform(100, 7);
    expect(c.batch.randomQuatsUniform(100, 7)).toEqual(a);
    expect(c.batch.randomQuatsUniform(100, 8)).not.toEqual(a);
    expect(c.batch.randomQuatsUniform(200, 7).slice(0, 400)).toEqual(a);
    const out = new Float64Array(400);
    expect(c.batch.randomQuatsUniform(100, 7, out)).toBe(out);
    expect(out).toEqual(a);
  });

  it('Euler samples are the rotations of triples of the sequence, their middle angle over its whole range', () => {
    const qs = c.batch.randomQuatsEulerUniform(2000, 99, 'ZYZ');
    const middles = [];
    for (let i = 0; i < 2000; i++)
      middles.push(c.eulerFromQuat('ZYZ', 'intrinsic', Array.from(qs.slice(4 * i, 4 * i + 4))).angles[1]);
    expect(Math.min(...middles)).toBeLessThan(0.01);
    expect(Math.max(...middles)).toBeGreaterThan(Math.PI - 0.01);
    // Uniform in β, not in cos β: as many middle angles below 30° as between 75° and 105°.
    const below = middles.filter((b) => b < Math.PI / 6).length;
    const around = middles.filter((b) => Math.abs(b - Math.PI / 2) < Math.PI / 12).length;
    expect(Math.abs(below - around)).toBeLessThan(100);
  });

  it('refuses a bad count, seed, sequence or out with a clear message', () => {
    expect(() => c.batch.randomQuatsUniform(-1, 1)).toThrow(
      'batch.randomQuatsUniform: n must be a whole number',
    );
    expect(() => c.batch.randomQuatsUniform(2, 0.5)).toThrow(
      'batch.randomQuatsUniform: seed must be a whole number',
    );
    expect(() => c.batch.randomQuatsEulerUniform(2, 1, 'ABC')).toThrow(
      'batch.randomQuatsEulerUniform: unknown Euler sequence "ABC"',
    );
    expect(() => c.batch.randomQuatsEulerUniform(2, 1)).toThrow(
      'batch.randomQuatsEulerUniform: seq must be a string',
    );
    expect(() => c.batch.randomQuatsUniform(2, 1, new Float64Array(3))).toThrow(
      'out must be a Float64Array of 8',
    );
  });
});
