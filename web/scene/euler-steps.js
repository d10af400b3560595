/**
 * The orientations an Euler sequence passes through, step by step, all computed by the rotation core
 * (eulerPartialProduct, eulerStepAxis, otherReading, eulerLockFamilyMember: the formulas live in
 * wasm/src/euler.cpp with their native tests): widgets animate and pose objects with these matrices and never
 * multiply anything themselves. Angles in radians; matrices row-major number[9] as the core gives them.
 *
 * The two readings of one product (conventions.md, claim 8): intrinsic ABC (a, b, c) turns about the moving axes,
 * each new factor on the RIGHT; extrinsic ABC (a, b, c) turns about the fixed axes, each new factor on the LEFT.
 */

import { PROPER_EULER_SEQUENCES } from '../core/euler-sequences.js';

export const UNIT_AXES = Object.freeze({ X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] });
/** @typedef {import('../core/rotation-core.js').RotationCore} RotationCore */
/** @typedef {import('../core/rotation-core.js').EulerSequence} EulerSequence */
/** @typedef {import('../core/rotation-core.js').EulerKind} EulerKind */
/** @typedef {import('../core/rotation-core.js').Vec3} Vec3 */
/** @typedef {import('../core/rotation-core.js').Mat3} Mat3 */

/** @type {Record<string, 'rotationX' | 'rotationY' | 'rotationZ'>} */
const ELEMENTARY = { X: 'rotationX', Y: 'rotationY', Z: 'rotationZ' };

/**
 * The core's elementary rotation about `axis` ('X', 'Y' or 'Z'; 'x' also accepted).
 * @param {RotationCore} core
 * @param {string} axis
 * @param {number} angle radians
 * @returns {Mat3}
 */
export function elementary(core, axis, angle) {
  const name = ELEMENTARY[axis.toUpperCase()];
  if (!name) throw new Error(`elementary: unknown axis ${axis}`);
  return core[name](angle);
}

/**
 * The orientation after `progress` steps of the sequence (0 = identity, 3 = the whole product; a fraction turns the
 * current step part of the way, by that fraction of its angle).
 * @param {RotationCore} core the rotation core
 * @param {EulerSequence} sequence e.g. 'ZYX'
 * @param {EulerKind} kind
 * @param {Vec3} angles three angles, radians
 * @param {number} progress in [0, 3]
 * @returns {Mat3} row-major 3×3
 */
export function orientationAt(core, sequence, kind, angles, progress) {
  return core.eulerPartialProduct(sequence, kind, angles, progress);
}

/**
 * The axis step `index` (0, 1, 2) turns about, in frame 0, when the steps before it are done: for intrinsic, the
 * moving axis (the orientation so far applied to the unit axis); for extrinsic, the fixed unit axis itself.
 * @param {RotationCore} core
 * @param {EulerSequence} sequence
 * @param {EulerKind} kind
 * @param {Vec3} angles radians
 * @param {number} index
 * @returns {Vec3} unit vector [x, y, z]
 */
export function stepAxis(core, sequence, kind, angles, index) {
  return core.eulerStepAxis(sequence, kind, angles, index);
}

/**
 * The three partial products of an intrinsic sequence, outermost first: P1 = R_A(a), P2 = R_A(a) R_B(b),
 * P3 = R_A(a) R_B(b) R_C(c). They pose the rings of a gimbal rig (ring k turns with P_k; its axis is P_k e_k).
 * @param {RotationCore} core
 * @param {EulerSequence} sequence
 * @param {Vec3} angles radians
 * @returns {Mat3[]}
 */
export function gimbalPoses(core, sequence, angles) {
  return [1, 2, 3].map((k) => orientationAt(core, sequence, 'intrinsic', angles, k));
}

/**
 * The sequence and angles that give the same matrix read the other way (claim 8): intrinsic ABC (a, b, c) =
 * extrinsic CBA (c, b, a), and back. Pure bookkeeping, no core needed; the same rule as the core's otherReading
 * (tests/site/euler-steps.test.js compares them for every sequence).
 * @param {string} sequence
 * @param {EulerKind} kind
 * @param {number[]} angles
 * @returns {{ sequence: string, kind: EulerKind, angles: number[] }}
 */
export function otherReading(sequence, kind, angles) {
  return {
    sequence: [...sequence].reverse().join(''),
    kind: kind === 'intrinsic' ? 'extrinsic' : 'intrinsic',
    angles: [...angles].reverse(),
  };
}

/**
 * Whether a sequence is proper Euler (ABA) rather than Tait–Bryan (ABC), by the core's list.
 * @param {string} sequence
 */
export const isProperSequence = (sequence) => PROPER_EULER_SEQUENCES.includes(sequence.toUpperCase());

/**
 * The one letter of X, Y, Z that is neither `a` nor `b` (the direction a locked rig cannot start turning about).
 * @param {string} a
 * @param {string} b
 */
export const thirdAxis = (a, b) => ['X', 'Y', 'Z'].find((l) => l !== a && l !== b);

/**
 * The one-parameter family of triples at gimbal lock, as the core reads it back: `lockAngles` are the core's angles
 * at the lock (the last angle of the intrinsic product is 0; for extrinsic the first, claim 9). Setting the free
 * angle to `free` and compensating in the other outer angle (by sum or by difference, as the middle angle decides:
 * wasm/include/rot/euler.hpp) gives another triple of the family.
 * @param {RotationCore} core
 * @param {EulerSequence} sequence
 * @param {EulerKind} kind
 * @param {Mat3} matrix the rotation at the lock
 * @param {Vec3} lockAngles radians
 * @param {number} free radians
 * @returns {{ angles: number[], relation: 'sum'|'difference', error: number }} error: the core's geodesic angle
 *   between the matrix of `angles` and `matrix` (radians)
 */
export function lockFamilyMember(core, sequence, kind, matrix, lockAngles, free) {
  return core.eulerLockFamilyMember(sequence, kind, matrix, lockAngles, free);
}
