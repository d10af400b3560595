// The mistakes a student makes in lesson 3's exercises, built from what a variant's statement shows with the
// reference maths of tests/core/reference.js (never the kinds' C++): the site test fires every code with them,
// the end-to-end test types some of them into the page.
import { matrixOfQuat, mul, qaxis, qrotate, transpose } from '../core/reference.js';

const DEG = Math.PI / 180;
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.sqrt(dot(a, a)));
const add = (...vs) => [0, 1, 2].map((i) => vs.reduce((s, v) => s + v[i], 0));
const scale = (k, v) => v.map((x) => k * x);
/** The matrix of v ↦ k × v, column j being k × e_j. */
const crossOf = (k) => {
  const cols = [0, 1, 2].map((j) =>
    cross(
      k,
      [0, 1, 2].map((i) => (i === j ? 1 : 0)),
    ),
  );
  return [0, 1, 2].flatMap((r) => cols.map((c) => c[r]));
};
const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const combine = (a, A, b, B) => I.map((x, i) => x + a * A[i] + b * B[i]);
const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const trace = (m) => m[0] + m[4] + m[8];

/** For each kind, the mistakes a student makes, built from what the statement shows: code → submission. */
export const MISTAKES = {
  'matrix-from-axis-angle'(values) {
    const d = values.direction.value;
    const u = unit(d);
    const t = values.angle.value * DEG;
    const [s, c] = [Math.sin(t), Math.cos(t)];
    const U = crossOf(u);
    const D = crossOf(d);
    const R = matrixOfQuat(qaxis(u, t));
    return {
      unnormalized: fields(combine(s, D, 1 - c, mul(D, D))),
      'sin-cos-swapped': fields(combine(c, U, 1 - s, mul(U, U))),
      'cross-term-sign': fields(transpose(R)),
      'degrees-radians': fields(matrixOfQuat(qaxis(u, values.angle.value))),
    };
  },
  'cross-matrix'(values) {
    const d = values.direction.value;
    return {
      unnormalized: fields(crossOf(d)),
      'cross-term-sign': fields(crossOf(unit(d)).map((x) => -x)),
    };
  },
  'rotate-by-rodrigues'(values) {
    const d = values.direction.value;
    const v = values.v.value;
    const u = unit(d);
    const deg = values.angle.value;
    const t = deg * DEG;
    const along = scale(dot(u, v), u);
    const across = add(v, scale(-1, along));
    return {
      unnormalized: fields(
        add(scale(Math.cos(t), v), scale(Math.sin(t), cross(d, v)), scale((1 - Math.cos(t)) * dot(d, v), d)),
      ),
      'sin-cos-swapped': fields(add(along, scale(Math.sin(t), across), scale(Math.cos(t), cross(u, v)))),
      'cross-term-sign': fields(qrotate(qaxis(u, -t), v)),
      'degrees-radians': fields(qrotate(qaxis(u, deg), v)),
    };
  },
  'angle-from-trace'(values) {
    return { 'degrees-radians': fields([Math.acos((trace(values.R.value) - 1) / 2)]) };
  },
  'axis-angle-from-matrix'(values, expected) {
    const R = values.R.value;
    const e = expected.fields.map(Number);
    const w = [R[7] - R[5], R[2] - R[6], R[3] - R[1]];
    const theta = Math.acos(Math.max(-1, Math.min(1, (trace(R) - 1) / 2))) / DEG;
    const m = {
      unnormalized: fields([3 * e[0], 3 * e[1], 3 * e[2], e[3]]),
      'degrees-radians': fields([e[0], e[1], e[2], e[3] * DEG]),
    };
    // θ from acos, the axis against R − Rᵀ: the inverse (not at a half turn, which is its own inverse)
    if (Math.hypot(...w) > 1e-6) m['acos-axis-sign'] = fields([...scale(-1, unit(w)), theta]);
    return m;
  },
  'same-rotation'(values, expected) {
    const R1 = matrixOfQuat(qaxis(unit(values.direction1.value), values.angle1.value * DEG));
    const R2 = matrixOfQuat(qaxis(unit(values.direction2.value), values.angle2.value * DEG));
    const same = R1.every((x, i) => Math.abs(x - R2[i]) < 1e-9);
    if (expected.choice !== (same ? 'same' : 'different'))
      throw new Error(
        `same-rotation expects ${expected.choice}, the reference says ${same ? 'same' : 'different'}`,
      );
    const code = !same
      ? 'angle-sign'
      : values.angle1.value === 180
        ? 'half-turn-one-axis'
        : 'axis-angle-not-unique';
    return { [code]: { choice: same ? 'different' : 'same' } };
  },
};
