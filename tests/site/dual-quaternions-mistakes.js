// The mistakes a student makes in lesson 7's exercises, built from what a variant's statement shows with the
// reference maths of tests/core/reference.js (never the kinds' C++): the site test fires every code with them, the
// end-to-end test types some of them into the page.
import { apply, matrixOfQuat, qconj, qmul, qrotate } from '../core/reference.js';

const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const add = (a, b) => a.map((x, i) => x + b[i]);
const scale = (a, s) => a.map((x) => x * s);
const dot = (a, b) => a.reduce((sum, x, i) => sum + x * b[i], 0);
const vec = (q) => q.slice(1);
const pure = (v) => [0, ...v];
/** t = 2 q_d q_r*, the vector part. */
const translation = (r, d) => scale(vec(qmul(d, qconj(r))), 2);
/** [R t; 0 1] applied to p, with the reference matrix of q. */
const move = (q, t, p) => add(apply(matrixOfQuat(q), p), t);
/** The vector part of r p r* + 2 d r* for r + εd as it is (unit or not). */
const sandwich = (r, d, p) => add(vec(qmul(qmul(r, pure(p)), qconj(r))), scale(vec(qmul(d, qconj(r))), 2));

/** The blend w₁ σ₁ + w₂ s σ₂ of the two bones (s = ±1), normalised by |r| when asked, as [r, d]. */
function blend(values, sign, normalise) {
  const w1 = values.w1.value,
    w2 = values.w2.value * sign;
  const bone = (q, t) => [q, scale(qmul(pure(t), q), 0.5)];
  const [r1, d1] = bone(values.q1.value, values.t1.value);
  const [r2, d2] = bone(values.q2.value, values.t2.value);
  let r = add(scale(r1, w1), scale(r2, w2)),
    d = add(scale(d1, w1), scale(d2, w2));
  if (normalise) {
    const n = Math.hypot(...r);
    r = scale(r, 1 / n);
    d = scale(d, 1 / n);
  }
  return [r, d];
}
const signOf = (values) => (dot(values.q1.value, values.q2.value) < 0 ? -1 : 1);
function lbs(values, w1) {
  const { q1, t1, q2, t2, v } = values;
  return add(scale(move(q1.value, t1.value, v.value), w1), scale(move(q2.value, t2.value, v.value), 1 - w1));
}
const dlb = (values, sign, normalise) => sandwich(...blend(values, sign, normalise), values.v.value);

/** By kind: the submissions that make each misconception the variant can meet. */
export const MISTAKES = {
  'dual-quat-from-motion': ({ qr, t }) => ({
    'half-factor-dropped': fields(qmul(pure(t.value), qr.value)),
    'reversed-order': fields(scale(qmul(qr.value, pure(t.value)), 0.5)),
  }),
  'dual-quat-translation': ({ qr, qd }) => ({
    'half-factor-dropped': fields(vec(qmul(qd.value, qconj(qr.value)))),
    'reversed-order': fields(scale(vec(qmul(qconj(qr.value), qd.value)), 2)),
  }),
  'dual-quat-transform-point': ({ qr, qd, p }) => {
    const t = translation(qr.value, qd.value);
    return {
      'half-factor-dropped': fields(add(qrotate(qr.value, p.value), scale(t, 0.5))),
      'reversed-order': fields(qrotate(qr.value, add(p.value, t))),
      conjugate: fields(add(qrotate(qconj(qr.value), p.value), t)),
    };
  },
  'compose-rigid-motions': ({ qb, ta, tb }) => ({
    'reversed-order': fields(move(qb.value, tb.value, ta.value)),
    'translation-not-rotated': fields(add(ta.value, tb.value)),
  }),
  'lbs-vertex': (values) => ({
    'weights-swapped': fields(lbs(values, values.w2.value)),
    'blend-method-swapped': fields(dlb(values, signOf(values), true)),
  }),
  'dlb-vertex': (values) => ({
    'blend-not-normalized': fields(dlb(values, signOf(values), false)),
    'blend-method-swapped': fields(lbs(values, values.w1.value)),
    ...(signOf(values) < 0 ? { 'blend-sign-not-aligned': fields(dlb(values, 1, true)) } : {}),
  }),
  'screw-slide': ({ qr, qd }) => {
    const t = translation(qr.value, qd.value),
      v = vec(qr.value);
    const slide = dot(t, v) / Math.hypot(...v);
    return {
      'half-factor-dropped': fields([slide / 2]),
      'slide-is-length': fields([Math.hypot(...t)]),
      unnormalized: fields([dot(t, v)]),
    };
  },
};

/** The right answers, computed here (for the variants' checks). */
export const RIGHT = {
  dlb: (values) => dlb(values, signOf(values), true),
  lbs: (values) => lbs(values, values.w1.value),
  slide: ({ qr, qd }) => dot(translation(qr.value, qd.value), vec(qr.value)) / Math.hypot(...vec(qr.value)),
};
