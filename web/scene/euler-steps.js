/**
 * The orientations an Euler sequence passes through, step by step, all computed by the rotation core (matMul of its
 * elementary rotations): widgets animate and pose objects with these matrices and never multiply anything
 * themselves. Angles in radians; matrices row-major number[9] as the core gives them.
 *
 * The two readings of one product (conventions.md, claim 8): intrinsic ABC (a, b, c) turns about the moving axes,
 * each new factor on the RIGHT; extrinsic ABC (a, b, c) turns about the fixed axes, each new factor on the LEFT.
 */

export const UNIT_AXES = Object.freeze({ X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] });
const ELEMENTARY = { X: 'rotationX', Y: 'rotationY', Z: 'rotationZ' };
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** The core's elementary rotation about `axis` ('X', 'Y' or 'Z'; 'x' also accepted). */
export function elementary(core, axis, angle) {
  const name = ELEMENTARY[axis.toUpperCase()];
  if (!name) throw new Error(`elementary: unknown axis ${axis}`);
  return core[name](angle);
}

/**
 * The orientation after `progress` steps of the sequence (0 = identity, 3 = the whole product; a fraction turns the
 * current step part of the way, by that fraction of its angle).
 * @param {object} core the rotation core
 * @param {string} sequence e.g. 'ZYX'
 * @param {'intrinsic'|'extrinsic'} kind
 * @param {number[]} angles three angles, radians
 * @param {number} progress in [0, 3]
 * @returns {number[]} row-major 3×3
 */
export function orientationAt(core, sequence, kind, angles, progress) {
  const p = Math.max(0, Math.min(3, progress));
  let m = IDENTITY;
  for (let i = 0; i < 3 && i < p; i++) {
    const fraction = Math.min(1, p - i);
    const step = elementary(core, sequence[i], angles[i] * fraction);
    m = kind === 'intrinsic' ? core.matMul(m, step) : core.matMul(step, m);
  }
  return m;
}

/**
 * The axis step `index` (0, 1, 2) turns about, in frame 0, when the steps before it are done: for intrinsic, the
 * moving axis (the orientation so far applied to the unit axis); for extrinsic, the fixed unit axis itself.
 * @returns {number[]} unit vector [x, y, z]
 */
export function stepAxis(core, sequence, kind, angles, index) {
  const unit = UNIT_AXES[sequence[index]];
  if (kind === 'extrinsic') return [...unit];
  return core.matApply(orientationAt(core, sequence, kind, angles, index), unit);
}

/**
 * The three partial products of an intrinsic sequence, outermost first: P1 = R_A(a), P2 = R_A(a) R_B(b),
 * P3 = R_A(a) R_B(b) R_C(c). They pose the rings of a gimbal rig (ring k turns with P_k; its axis is P_k e_k).
 */
export function gimbalPoses(core, sequence, angles) {
  return [1, 2, 3].map((k) => orientationAt(core, sequence, 'intrinsic', angles, k));
}

/**
 * The sequence and angles that give the same matrix read the other way (claim 8): intrinsic ABC (a, b, c) =
 * extrinsic CBA (c, b, a), and back.
 * @returns {{ sequence: string, kind: 'intrinsic'|'extrinsic', angles: number[] }}
 */
export function otherReading(sequence, kind, angles) {
  return {
    sequence: [...sequence].reverse().join(''),
    kind: kind === 'intrinsic' ? 'extrinsic' : 'intrinsic',
    angles: [...angles].reverse(),
  };
}

/** Whether a sequence is proper Euler (ABA) rather than Tait–Bryan (ABC). */
export const isProperSequence = (sequence) => sequence[0] === sequence[2];

/** The one letter of X, Y, Z that is neither `a` nor `b` (the direction a locked rig cannot start turning about). */
export const thirdAxis = (a, b) => ['X', 'Y', 'Z'].find((l) => l !== a && l !== b);

/**
 * The one-parameter family of triples at gimbal lock, as the core reads it back: `lockAngles` are the core's angles
 * at the lock (the last angle of the intrinsic product is 0; for extrinsic the first, claim 9). Setting the free
 * angle to `free` and compensating in the other outer angle (by sum or by difference, whichever the core confirms
 * rebuilds `matrix`) gives another triple of the family.
 * @returns {{ angles: number[], relation: 'sum'|'difference', error: number }} error: the core's geodesic angle
 *   between the matrix of `angles` and `matrix` (radians)
 */
export function lockFamilyMember(core, sequence, kind, matrix, lockAngles, free) {
  const freeSlot = kind === 'intrinsic' ? 2 : 0;
  const otherSlot = 2 - freeSlot;
  const member = (relation, t) => {
    const angles = [...lockAngles];
    angles[freeSlot] = core.wrapAngle(t);
    // sum: other + free stays what the core read; difference: other − free does
    angles[otherSlot] = core.wrapAngle(lockAngles[otherSlot] + (relation === 'sum' ? -t : t));
    const error = core.geodesicAngleMatrices(core.matrixFromEuler(sequence, kind, angles), matrix);
    return { angles, relation, error };
  };
  // Which relation holds is decided on a probe away from 0 (at free = 0 both rebuild the matrix).
  const probe = (relation) => member(relation, 1).error;
  const relation = probe('sum') <= probe('difference') ? 'sum' : 'difference';
  return member(relation, free);
}
