// The mistakes a student makes in lesson 6's exercises, built from what a variant's statement shows with the
// reference maths of tests/core/reference.js (never the kinds' C++): the site test fires every code with them,
// the end-to-end test types some of them into the page.
import { matrixOfQuat, mul, qaxis, qconj, qmul, transpose } from '../core/reference.js';

const DEG = Math.PI / 180;
const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const dot4 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
const clamp = (x) => Math.max(-1, Math.min(1, x));
const neg = (q) => q.map((x) => -x);
const normalize = (q) => q.map((x) => x / Math.hypot(...q));

/** The angle in degrees of the rotation from q0 to q1, from the trace of R0ᵀR1. */
export function rotationAngle(q0, q1) {
  const D = mul(transpose(matrixOfQuat(q0)), matrixOfQuat(q1));
  return Math.acos(clamp((D[0] + D[4] + D[8] - 1) / 2)) / DEG;
}

/** The fraction f of the path from the identity to q, its own way (the long one when w < 0). */
function fractionFromIdentity(q, f) {
  const s = Math.hypot(q[1], q[2], q[3]);
  const angle = 2 * Math.atan2(s, q[0]);
  return qaxis([q[1] / s, q[2] / s, q[3] / s], f * angle);
}

/** q0 followed by the fraction f of the rotation q0* q1, towards q1 as given. */
export function slerpTowards(q0, q1, f) {
  return qmul(q0, fractionFromIdentity(qmul(qconj(q0), q1), f));
}

/** SLERP's rows of the which-path statement: angles tθ at t = ¼, ½, ¾ (degrees), norms 1. */
export function slerpRow(values) {
  const theta = rotationAngle(values.q0.value, values.q1.value);
  return [0.25, 0.5, 0.75].map((t) => t * theta);
}

/** NLERP's angles at t = ¼, ½, ¾ along the chord of the short arc. */
function nlerpRow(values) {
  const q0 = values.q0.value;
  const q1 = dot4(q0, values.q1.value) < 0 ? neg(values.q1.value) : values.q1.value;
  return [0.25, 0.5, 0.75].map((t) =>
    rotationAngle(q0, normalize(q0.map((x, i) => (1 - t) * x + t * q1[i]))),
  );
}

const near = (a, b, tol) => a.every((x, i) => Math.abs(x - b[i]) <= tol);

/** Each kind of lesson 6: misconception code → a submission built from the statement's values. */
export const MISTAKES = {
  'slerp-midpoint'({ q0, q1 }) {
    const d = dot4(q0.value, q1.value);
    const q1near = d < 0 ? neg(q1.value) : q1.value;
    const m = { 'lerp-unnormalized': fields(q0.value.map((x, i) => (x + q1near[i]) / 2)) };
    if (d < 0) m['long-way'] = fields(slerpTowards(q0.value, q1.value, 0.5));
    return m;
  },
  'slerp-omega'({ q0, q1 }) {
    const d = dot4(q0.value, q1.value);
    const m = { 'omega-as-angle': fields([rotationAngle(q0.value, q1.value)]) };
    if (d < 0) m['long-way'] = fields([Math.acos(clamp(d)) / DEG]);
    return m;
  },
  'sign-check'({ q0, q1 }) {
    return { 'long-way': { choice: dot4(q0.value, q1.value) < 0 ? 'keep' : 'negate' } };
  },
  'slerp-speed'({ q0, q1, seconds }) {
    const theta = rotationAngle(q0.value, q1.value);
    const m = { 'omega-as-angle': fields([theta / 2 / seconds.value]) };
    if (dot4(q0.value, q1.value) < 0) m['long-way'] = fields([(360 - theta) / seconds.value]);
    return m;
  },
  'lerp-norm'({ q0, q1 }) {
    return { 'lerp-unnormalized': fields([1]), 'omega-as-angle': fields([dot4(q0.value, q1.value)]) };
  },
  'which-path'(values) {
    const m = {};
    for (const label of ['A', 'B', 'C']) {
      const choice = `path-${label.toLowerCase()}`;
      const angles = values[`angles${label}`].value,
        norms = values[`norms${label}`].value;
      if (norms[1] < 1 - 1e-6) m['lerp-unnormalized'] = { choice };
      else if (near(angles, slerpRow(values), 6e-4)) continue;
      else if (near(angles, nlerpRow(values), 6e-4)) m['nlerp-speed'] = { choice };
      else m['euler-interpolation'] = { choice };
    }
    return m;
  },
  'slerp-at-t'({ q1, angles1, t }) {
    const q = q1.value,
      f = t.value;
    const q1near = q[0] < 0 ? neg(q) : q;
    const [a, b, c] = angles1.value.map((x) => f * x * DEG);
    const m = {
      'euler-interpolation': fields(
        qmul(qmul(qaxis([0, 0, 1], a), qaxis([0, 1, 0], b)), qaxis([1, 0, 0], c)),
      ),
      'lerp-unnormalized': fields(q1near.map((x, i) => (i === 0 ? 1 - f : 0) + f * x)),
      'omega-as-angle': fields(fractionFromIdentity(q1near, f / 2)),
    };
    if (q[0] < 0) m['long-way'] = fields(fractionFromIdentity(q, f));
    return m;
  },
};
