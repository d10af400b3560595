import { Matrix4, Quaternion } from 'three';

/**
 * The one place where the rotation core's numbers become three.js objects. The core speaks row-major 3×3 matrices
 * (`m[3*r + c]`, column vectors, v' = R v) and Hamilton quaternions stored scalar first `[w, x, y, z]`; three.js
 * keeps Matrix4 column-major internally and stores Quaternion as x, y, z, w. Nothing here computes a rotation: it
 * only moves numbers into the right slots.
 */

/**
 * The 4×4 rigid transform [R t; 0 1] of a core rotation matrix (and an optional translation).
 * `Matrix4.set` takes its arguments row by row, so the row-major core matrix goes in as it reads.
 * @param {number[]} m rotation, 9 numbers row-major
 * @param {number[]} [t] translation [x, y, z], scene units
 * @param {Matrix4} [target]
 * @returns {Matrix4}
 */
export function matrix4FromCore(m, t = [0, 0, 0], target = new Matrix4()) {
  if (m.length !== 9) throw new Error(`a rotation matrix has 9 entries, got ${m.length}`);
  return target.set(m[0], m[1], m[2], t[0], m[3], m[4], m[5], t[1], m[6], m[7], m[8], t[2], 0, 0, 0, 1);
}

/**
 * A three.js Quaternion from a core quaternion [w, x, y, z].
 * @param {number[]} q
 * @param {Quaternion} [target]
 * @returns {Quaternion}
 */
export function quaternionFromCore(q, target = new Quaternion()) {
  if (q.length !== 4) throw new Error(`a quaternion has 4 entries [w, x, y, z], got ${q.length}`);
  return target.set(q[1], q[2], q[3], q[0]);
}

/**
 * A core quaternion [w, x, y, z] from a three.js Quaternion (x, y, z, w), for a widget that shows what three.js's own
 * maths (Quaternion.slerp) gives beside the core's.
 * @param {Quaternion} q
 * @returns {number[]}
 */
export function coreFromQuaternion(q) {
  return [q.w, q.x, q.y, q.z];
}

/**
 * Poses `object` by a core rotation matrix: its local matrix is set directly (three.js does not decompose it into
 * its own Euler angles or quaternion), so what is drawn is exactly the core's matrix.
 * @param {import('three').Object3D} object
 * @param {number[]} m rotation, 9 numbers row-major
 * @param {number[]} [t] translation [x, y, z]
 */
export function setObjectRotation(object, m, t) {
  object.matrixAutoUpdate = false;
  matrix4FromCore(m, t, object.matrix);
  object.matrixWorldNeedsUpdate = true;
}

/**
 * Poses `object` by any 3×3 matrix, not only a rotation: a reflection, a shear, a scaling, even a singular matrix
 * (the matrix editor shows what a typed matrix does to a frame). The matrix goes in exactly as for a rotation;
 * three.js draws mirrored objects with their faces turned the right way (it checks the determinant itself).
 * @param {import('three').Object3D} object
 * @param {number[]} m any linear map, 9 numbers row-major
 * @param {number[]} [t] translation [x, y, z]
 */
export function setObjectLinearMap(object, m, t) {
  setObjectRotation(object, m, t);
}
