// Lesson 5's core functions on the WebAssembly build (docs/core-api.md, "Quaternions: the slides, right and wrong,
// and what they cost"), each against tests/core/reference.js: the slides' formulas kept wrong on purpose, the
// product's parts, the counts of the cost table, the float drift, the matrix batches the page times.
import { beforeAll, describe, expect, it } from 'vitest';
import { core as loadCore } from './load.js';
import * as ref from './reference.js';

let core;
beforeAll(async () => {
  core = await loadCore();
});

const normalize = (q) => q.map((x) => x / Math.hypot(...q));
const canonical = (q) => (q[0] < 0 ? q.map((x) => -x) : q);

describe('the slide’s matrix → quaternion, and the right ones', () => {
  it('reads w = 0.692 for the erratum’s example, where the right w is 0.8', () => {
    const q = normalize([0.8, 0.2, 0.5, 0.265]);
    const m = ref.matrixOfQuat(q);
    const slide = core.quatFromMatrixBySlide(m);
    expect(slide[0]).toBeCloseTo(0.6917, 4);
    expect(core.quatFromMatrixByTrace(m)[0]).toBeCloseTo(q[0], 14);
    expect(q[0]).toBeCloseTo(0.8, 3);
    // x, y, z: the antisymmetric part over 4 w_slide
    for (let k = 1; k < 4; k++) expect(slide[k]).toBeCloseTo((q[k] * q[0]) / slide[0], 14);
  });

  it('by trace: right away from 180°, digits lost near it, refused at trace −1; Shepperd right everywhere', () => {
    const rnd = ref.random(51);
    for (let i = 0; i < 100; i++) {
      const q = canonical(rnd.quaternion());
      if (q[0] < 0.3) continue;
      expect(ref.diffUpToSign(core.quatFromMatrixByTrace(ref.matrixOfQuat(q)), q)).toBeLessThan(1e-14);
    }
    const s = 1 / Math.sqrt(3);
    const near = ref.qaxis([s, -s, s], Math.PI - 1e-6);
    const m = ref.matrixOfQuat(near);
    const byTrace = ref.diffUpToSign(core.quatNormalize(core.quatFromMatrixByTrace(m)), near);
    const shepperd = ref.diffUpToSign(core.quatFromMatrix(m), near);
    expect(byTrace).toBeGreaterThan(1e-12);
    expect(shepperd).toBeLessThan(1e-15);
    expect(() => core.quatFromMatrixByTrace([1, 0, 0, 0, -1, 0, 0, 0, -1])).toThrow(
      /^quatFromMatrixByTrace: m has trace −1/,
    );
    expect(() => core.quatFromMatrixBySlide([2, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/quatFromMatrixBySlide/);
  });

  it('names the branch Shepperd’s method takes: the largest component', () => {
    expect(core.quatFromMatrixBranch([1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe('w');
    expect(core.quatFromMatrixBranch(ref.Rx(Math.PI))).toBe('x');
    expect(core.quatFromMatrixBranch(ref.Ry(3))).toBe('y');
    expect(core.quatFromMatrixBranch(ref.Rz(-3))).toBe('z');
    const rnd = ref.random(52);
    for (let i = 0; i < 100; i++) {
      const q = rnd.quaternion();
      const sq = q.map((x) => x * x);
      const sorted = [...sq].sort((a, b) => b - a);
      if (sorted[0] - sorted[1] < 1e-9) continue;
      expect(core.quatFromMatrixBranch(ref.matrixOfQuat(q))).toBe('wxyz'[sq.indexOf(sorted[0])]);
    }
  });
});

describe('the slide’s angle acos(w² − |v|²)', () => {
  it('gives 90° for 270° about z, and 360° − θ whenever w < 0', () => {
    expect(core.angleFromQuatBySlide(ref.qaxis([0, 0, 1], 1.5 * Math.PI))).toBeCloseTo(Math.PI / 2, 12);
    for (const theta of [0.3, 1.2, 2.9, 3.5, 4.4, 6]) {
      const want = theta <= Math.PI ? theta : 2 * Math.PI - theta;
      expect(core.angleFromQuatBySlide(ref.qaxis([0.6, 0, 0.8], theta))).toBeCloseTo(want, 7);
      expect(core.angleFromQuatByAtan2(ref.qaxis([0.6, 0, 0.8], theta))).toBeCloseTo(theta, 12);
    }
  });
});

describe('the product’s parts', () => {
  it('add up to ab; only the cross part changes sign in ba', () => {
    const rnd = ref.random(53);
    for (let i = 0; i < 50; i++) {
      const a = rnd.quaternion().map((x) => 2 * x),
        b = rnd.quaternion();
      const p = core.quatProductParts(a, b);
      const ab = ref.qmul(a, b),
        ba = ref.qmul(b, a);
      expect(p.scalar).toBeCloseTo(ab[0], 14);
      for (let k = 0; k < 3; k++) {
        expect(p.sym[k] + p.cross[k]).toBeCloseTo(ab[k + 1], 14);
        expect(p.sym[k] - p.cross[k]).toBeCloseTo(ba[k + 1], 14);
      }
    }
  });

  it('the commutator angle: 0 about one axis, 120° for quarter turns about x and y', () => {
    expect(core.quatCommutatorAngle(ref.qaxis([0, 0, 1], 1), ref.qaxis([0, 0, 1], -2))).toBeCloseTo(0, 14);
    const h = Math.SQRT1_2;
    expect(core.quatCommutatorAngle([h, h, 0, 0], [h, 0, h, 0])).toBeCloseTo((2 * Math.PI) / 3, 14);
  });
});

describe('the cost table', () => {
  it('counts the kernels the batches run: the corrected table of NOTES.md', () => {
    const rows = core
      .operationCounts()
      .map((r) => [r.operation, r.form, r.batch, r.multiplications, r.additions]);
    expect(rows).toEqual([
      ['compose', 'matrix', 'matMul', 27, 18],
      ['compose', 'quaternion', 'quatMultiply', 16, 12],
      ['rotate', 'matrix', 'matApply', 9, 6],
      ['rotate', 'cross-form', 'quatRotate', 15, 15],
      ['rotate', 'hamilton-products', '', 32, 24],
    ]);
    for (const r of core.operationCounts()) if (r.batch) expect(typeof core.batch[r.batch]).toBe('function');
  });

  it('batch.matMul and batch.matApply compute the products, and name a bad item', () => {
    const rnd = ref.random(54);
    const n = 40;
    const a = new Float64Array(9 * n),
      b = new Float64Array(9 * n),
      v = new Float64Array(3 * n);
    for (let i = 0; i < 9 * n; i++) ((a[i] = rnd.uniform(-1, 1)), (b[i] = rnd.uniform(-1, 1)));
    for (let i = 0; i < 3 * n; i++) v[i] = rnd.uniform(-2, 2);
    const ab = core.batch.matMul(a, b),
      av = core.batch.matApply(a, v);
    for (let i = 0; i < n; i++) {
      const A = Array.from(a.subarray(9 * i, 9 * i + 9)),
        B = Array.from(b.subarray(9 * i, 9 * i + 9));
      expect(ref.maxDiff(Array.from(ab.subarray(9 * i, 9 * i + 9)), ref.mul(A, B))).toBeLessThan(1e-15);
      expect(
        ref.maxDiff(
          Array.from(av.subarray(3 * i, 3 * i + 3)),
          ref.apply(A, Array.from(v.subarray(3 * i, 3 * i + 3))),
        ),
      ).toBeLessThan(1e-15);
      // The single calls give the same numbers.
      expect(ref.maxDiff(core.matMul(A, B), Array.from(ab.subarray(9 * i, 9 * i + 9)))).toBeLessThan(1e-15);
    }
    b[9 + 2] = NaN;
    expect(() => core.batch.matMul(a, b)).toThrow(/^batch\.matMul: b, item 1: must hold finite numbers/);
    const ws = core.batch.workspace('matApply', 4);
    ws.inputs.m.set(a.subarray(0, 36));
    ws.inputs.v.set(v.subarray(0, 12));
    expect(Array.from(ws.runUnchecked(4))).toEqual(Array.from(av.subarray(0, 12)));
    ws.free();
  });
});

describe('the float drift', () => {
  it('drifts visibly in float, stays at float rounding when renormalised', () => {
    const q = ref.qaxis([0.48, 0.6, 0.64], 0.01);
    const free = core.compositionDriftFloat(q, 20000, 0);
    expect(free.steps).toHaveLength(100);
    expect(free.steps[0]).toBe(200);
    expect(free.steps.at(-1)).toBe(20000);
    expect(Math.abs(free.quatNormError.at(-1))).toBeGreaterThan(1e-5);
    expect(free.matrixDefect.at(-1)).toBeGreaterThan(1e-5);
    expect(ref.diffUpToSign(core.quatNormalize(free.quat), ref.qaxis([0.48, 0.6, 0.64], 200))).toBeLessThan(
      1e-3,
    );
    expect(free.matrix).toHaveLength(9);
    const kept = core.compositionDriftFloat(q, 20000, 200);
    for (const e of kept.quatNormError) expect(Math.abs(e)).toBeLessThan(3e-7);
    for (const e of kept.matrixDefect) expect(e).toBeLessThan(3e-7);
    expect(() => core.compositionDriftFloat(q, 0, 0)).toThrow(
      /^compositionDriftFloat: steps must be between/,
    );
    expect(() => core.compositionDriftFloat([2, 0, 0, 0], 5, 0)).toThrow(/^compositionDriftFloat: q/);
    expect(() => core.compositionDriftFloat(q, 5)).toThrow('compositionDriftFloat takes 3 arguments, got 2');
  });
});
