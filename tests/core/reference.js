// Independent reference maths for the JS tests of the core: plain JS from the textbook formulas,
// never calling the core, so each test compares two computations.

export const PI = Math.PI;

/** Row-major 3×3 product. */
export function mul(a, b) {
  const r = new Array(9).fill(0);
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}
export const transpose = (m) => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
export const apply = (m, v) =>
  [0, 1, 2].map((r) => m[3 * r] * v[0] + m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2]);

export const Rx = (t) => [1, 0, 0, 0, Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t)];
export const Ry = (t) => [Math.cos(t), 0, Math.sin(t), 0, 1, 0, -Math.sin(t), 0, Math.cos(t)];
export const Rz = (t) => [Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t), 0, 0, 0, 1];
export const R = { X: Rx, Y: Ry, Z: Rz };

/** Hamilton product from the table i j = k, j k = i, k i = j, i² = −1, expanded. */
export function qmul(a, b) {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}
export const qconj = (q) => [q[0], -q[1], -q[2], -q[3]];
export const qaxis = (u, t) => [Math.cos(t / 2), ...u.map((x) => x * Math.sin(t / 2))];
export function qrotate(q, v) {
  const r = qmul(qmul(q, [0, ...v]), qconj(q));
  return r.slice(1);
}
/** The matrix whose columns are q e_x q*, q e_y q*, q e_z q*. */
export function matrixOfQuat(q) {
  const cols = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((e) => qrotate(q, e));
  return [0, 1, 2].flatMap((r) => cols.map((c) => c[r]));
}

/**
 * @param {string} seq
 * @param {string} kind
 * @param {number[]} angles
 */
export function eulerMatrix(seq, kind, angles) {
  const [a, b, c] = angles;
  const [A, B, C] = seq;
  return kind === 'intrinsic' ? mul(mul(R[A](a), R[B](b)), R[C](c)) : mul(mul(R[C](c), R[B](b)), R[A](a));
}

export const maxDiff = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
export const diffUpToSign = (a, b) =>
  Math.min(
    maxDiff(a, b),
    maxDiff(
      a,
      b.map((x) => -x),
    ),
  );

/** A small deterministic PRNG (mulberry32) and uniform unit quaternions (Shoemake). */
export function random(seed) {
  let s = seed >>> 0;
  const next = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    uniform: (lo = 0, hi = 1) => lo + (hi - lo) * next(),
    quaternion() {
      const u1 = next(),
        u2 = 2 * PI * next(),
        u3 = 2 * PI * next();
      const a = Math.sqrt(1 - u1),
        b = Math.sqrt(u1);
      return [b * Math.cos(u3), a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3)];
    },
  };
}

const s3 = 1 / Math.sqrt(3);
/**
 * The tricky rotations, as unit quaternions.
 * @type {[string, number[]][]}
 */
export const TRICKY = [
  ['identity', [1, 0, 0, 0]],
  ['pi about x', qaxis([1, 0, 0], PI)],
  ['pi about y', qaxis([0, 1, 0], PI)],
  ['pi about z', qaxis([0, 0, 1], PI)],
  ['pi about skew', qaxis([s3, -s3, s3], PI)],
  ['1e-8 rad', qaxis([s3, -s3, s3], 1e-8)],
  ['pi - 1e-9', qaxis([s3, -s3, s3], PI - 1e-9)],
  ['w < 0', qaxis([0, 0, 1], 1.5 * PI)],
];

/** @type {import('../../web/core/rotation-core.js').EulerSequence[]} */
export const SEQUENCES = ['XYX', 'XYZ', 'XZX', 'XZY', 'YXY', 'YXZ', 'YZX', 'YZY', 'ZXY', 'ZXZ', 'ZYX', 'ZYZ'];
