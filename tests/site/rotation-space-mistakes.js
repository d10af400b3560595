// The mistakes a student makes in lesson 4's exercises, built from what a variant's statement shows with the
// reference maths of tests/core/reference.js (never the kinds' C++): the site test fires every code with them,
// the end-to-end test types some of them into the page.
import { eulerMatrix, matrixOfQuat, mul, qaxis, qmul, transpose } from '../core/reference.js';

const DEG = Math.PI / 180;
const norm = (v) => Math.hypot(...v);
const unit = (v) => v.map((x) => x / norm(v));
const fields = (numbers) => ({ fields: numbers.map((x) => String(x)) });
const dot4 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
const clamp = (x) => Math.max(-1, Math.min(1, x));

/** θ ∈ [0, π] and u of the rotation of a shown quaternion, read on the sign with w ≥ 0. */
function reading(q) {
  const s = q[0] < 0 ? -1 : 1;
  return { theta: 2 * Math.acos(clamp(s * q[0])), u: unit(q.slice(1).map((x) => s * x)), w: q[0] };
}

/** The rotation matrix of a shown point: a rotation vector θu (3 numbers) or a quaternion (4). */
export function rotationOfPoint(point) {
  const x = point.value;
  if (point.type === 'quaternion') return matrixOfQuat(x);
  return matrixOfQuat(qaxis(unit(x), norm(x)));
}

/** The distance in degrees between the rotations of two Euler triples, from the trace of R₁ᵀR₂. */
export function distanceOfTriples(values) {
  const { sequence, kind } = values.angles1;
  const R1 = eulerMatrix(
    sequence,
    kind,
    values.angles1.value.map((a) => a * DEG),
  );
  const R2 = eulerMatrix(
    sequence,
    kind,
    values.angles2.value.map((a) => a * DEG),
  );
  const D = mul(transpose(R1), R2);
  return Math.acos(clamp((D[0] + D[4] + D[8] - 1) / 2)) / DEG;
}

/** A uniform sampling draws uniformly on S³ (the words of each option say how). */
export const UNIFORM_SAMPLINGS = ['gaussian-4d', 'shoemake'];

/** For each kind, the mistakes a student makes, built from what the statement shows: code → submission. */
export const MISTAKES = {
  'rotation-vector'(values) {
    const { theta, u, w } = reading(values.q.value);
    const m = {
      'half-angle': fields(u.map((x) => (theta / 2) * x)),
      'degrees-radians': fields(u.map((x) => (theta / DEG) * x)),
    };
    // 2 acos w of −q about its own vector part: (2π − θ)(−u), outside the ball.
    if (w < 0) m['outside-ball'] = fields(u.map((x) => -(2 * Math.PI - theta) * x));
    return m;
  },
  'point-on-s3'(values) {
    const d = values.direction.value;
    const u = unit(d);
    const t = values.angle.value * DEG;
    const q = qaxis(u, t);
    return {
      'half-angle': fields(qaxis(u, 2 * t)),
      unnormalized: fields([Math.cos(t / 2), ...d.map((x) => Math.sin(t / 2) * x)]),
      'scalar-last': fields([q[1], q[2], q[3], q[0]]),
    };
  },
  'same-point'(values) {
    const { first, second } = values;
    const same =
      Math.max(...rotationOfPoint(first).map((x, i) => Math.abs(x - rotationOfPoint(second)[i]))) < 1e-9;
    const wrong = { choice: same ? 'different' : 'same' };
    if (first.type === second.type) {
      if (!same) return { 'angle-sign': wrong };
      return { [first.type === 'quaternion' ? 'q-minus-q-different' : 'antipodal-half-turn']: wrong };
    }
    return same ? {} : { 'half-angle': wrong };
  },
  'angle-at-point'(values) {
    const q = values.q.value;
    const theta = (2 * Math.atan2(norm(q.slice(1)), Math.abs(q[0]))) / DEG;
    const m = {
      'half-angle': fields([Math.acos(Math.abs(q[0])) / DEG]),
      'degrees-radians': fields([theta * DEG]),
    };
    if (q[0] < 0) m['outside-ball'] = fields([(2 * Math.acos(q[0])) / DEG]);
    return m;
  },
  'rotation-distance'(values) {
    const a = values.angles1.value,
      b = values.angles2.value;
    const d = clamp(dot4(values.q1.value, values.q2.value));
    const m = {
      'euler-distance': fields([norm(a.map((x, i) => x - b[i]))]),
      'half-angle': fields([Math.acos(Math.abs(d)) / DEG]),
    };
    if (d < 0) m['q-minus-q-different'] = fields([(2 * Math.acos(d)) / DEG]);
    return m;
  },
  'double-cover-turn'(values) {
    const u = unit(values.axis.value);
    const end = qmul(qaxis(u, values.turn.value * DEG), values.q0.value);
    return { 'double-cover': fields(end.map((x) => -x)) };
  },
  'uniform-sampling'(values) {
    const naive = [values.first.value, values.second.value].find((m) => !UNIFORM_SAMPLINGS.includes(m));
    return naive ? { 'uniform-parameters': { choice: naive } } : {};
  },
};
