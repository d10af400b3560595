// The mistakes a student makes in lesson 5's exercises, built from what a variant's statement shows with the
// reference maths of tests/core/reference.js (never the kinds' C++): the site test fires every code with them,
// the end-to-end test types some of them into the page.
import { matrixOfQuat, qconj, qmul, qrotate, transpose } from '../core/reference.js';

const DEG = Math.PI / 180;
const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const norm = (q) => Math.hypot(...q);
const xyzw = (q) => [q[1], q[2], q[3], q[0]];

/** The slide's w = √((1 + m11² + m22² + m33²)/4), then x, y, z by 4w, from a row-major matrix. */
export function quatBySlide(m) {
  const w = Math.sqrt((1 + m[0] ** 2 + m[4] ** 2 + m[8] ** 2) / 4);
  return [w, (m[7] - m[5]) / (4 * w), (m[2] - m[6]) / (4 * w), (m[3] - m[1]) / (4 * w)];
}

/** kind → (values of a variant) → { code: submission }. */
export const MISTAKES = {
  'quat-product': ({ a, b }) => {
    const ab = qmul(a.value, b.value),
      ba = qmul(b.value, a.value);
    return {
      'reversed-order': fields(ba),
      'cross-term-dropped': fields(ab.map((x, i) => (x + ba[i]) / 2)),
      'scalar-last': fields(xyzw(ab)),
    };
  },
  'quat-inverse': ({ q }) => {
    const c = qconj(q.value),
      n = norm(q.value);
    return {
      'conjugate-for-inverse': fields(c),
      'norm-not-squared': fields(c.map((x) => x / n)),
      'scalar-last': fields(xyzw(c.map((x) => x / (n * n)))),
    };
  },
  'quat-from-axis-angle': ({ direction, angle }) => {
    const d = direction.value,
      u = d.map((x) => x / norm(d)),
      h = (angle.value * DEG) / 2;
    const q = [Math.cos(h), ...u.map((x) => Math.sin(h) * x)];
    return {
      'half-angle': fields([Math.cos(2 * h), ...u.map((x) => Math.sin(2 * h) * x)]),
      conjugate: fields(qconj(q)),
      'scalar-last': fields(xyzw(q)),
      unnormalized: fields([Math.cos(h), ...d.map((x) => Math.sin(h) * x)]),
      'degrees-radians': fields([Math.cos(h / DEG), ...u.map((x) => Math.sin(h / DEG) * x)]),
    };
  },
  'rotate-by-quaternion': ({ q, p }) => ({
    conjugate: fields(qrotate(qconj(q.value), p.value)),
    'scalar-last': fields(qrotate(xyzw(q.value), p.value)),
  }),
  'compose-quaternions': ({ q1, q2 }) => ({ 'reversed-order': fields(qmul(q1.value, q2.value)) }),
  'matrix-from-quat': ({ q }) => {
    const n = norm(q.value),
      u = q.value.map((x) => x / n),
      r = matrixOfQuat(u);
    return {
      unnormalized: fields(r.map((x) => x * n * n)),
      transposed: fields(transpose(r)),
      'scalar-last': fields(matrixOfQuat(xyzw(u))),
    };
  },
  'quat-from-matrix': ({ R }) => {
    const slide = quatBySlide(R.value);
    // The right quaternion from the matrix with the largest of 4w², 4x², 4y², 4z² first, written again here.
    const m = R.value,
      t = m[0] + m[4] + m[8];
    const squares = [1 + t, 1 + 2 * m[0] - t, 1 + 2 * m[4] - t, 1 + 2 * m[8] - t];
    const k = squares.indexOf(Math.max(...squares));
    const s = Math.sqrt(squares[k]) / 2;
    const q = [
      [s, (m[7] - m[5]) / (4 * s), (m[2] - m[6]) / (4 * s), (m[3] - m[1]) / (4 * s)],
      [(m[7] - m[5]) / (4 * s), s, (m[1] + m[3]) / (4 * s), (m[2] + m[6]) / (4 * s)],
      [(m[2] - m[6]) / (4 * s), (m[1] + m[3]) / (4 * s), s, (m[5] + m[7]) / (4 * s)],
      [(m[3] - m[1]) / (4 * s), (m[2] + m[6]) / (4 * s), (m[5] + m[7]) / (4 * s), s],
    ][k];
    const mistakes = { 'slide-w-formula': fields(slide), 'scalar-last': fields(xyzw(q)) };
    // At a half turn q* = −q, the same rotation: no mistake to name.
    if (Math.abs(q[0]) > 1e-9) mistakes.conjugate = fields(qconj(q));
    return mistakes;
  },
  'axis-angle-from-quat': ({ q }) => {
    const [w, ...v] = q.value,
      vn = norm(v),
      u = v.map((x) => x / vn);
    return {
      'slide-angle-formula': fields([...u, Math.acos(w * w - vn * vn) / DEG]),
      'half-angle': fields([...u, Math.acos(w) / DEG]),
      unnormalized: fields([...v, (2 * Math.atan2(vn, w)) / DEG]),
    };
  },
};
