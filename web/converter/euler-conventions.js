import { EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES } from '../core/euler-sequences.js';

/**
 * The 24 Euler conventions (12 sequences × intrinsic/extrinsic) and how each library names them. One table, read by
 * the page (the Euler field, the table of all 24, the library translator) and by the tests that check each name
 * against the library itself (tests/site/converter-libraries.test.js, over tests/site/library-conventions.json).
 *
 * The course's definitions (docs/conventions.md claim 8): intrinsic ABC (a, b, c) = R_A(a) R_B(b) R_C(c), about the
 * moving axes; extrinsic ABC (a, b, c) = R_C(c) R_B(b) R_A(a), about the fixed axes, first named first; the two
 * readings of one product: intrinsic ABC (a, b, c) = extrinsic CBA (c, b, a).
 */

/** @typedef {{ seq: string, kind: 'intrinsic'|'extrinsic', id: string }} EulerConvention */

/** All 24, intrinsic first, each sequence in the core's order. @type {readonly EulerConvention[]} */
export const EULER_CONVENTIONS = Object.freeze(
  ['intrinsic', 'extrinsic'].flatMap((kind) =>
    EULER_SEQUENCES.map((seq) => Object.freeze({ seq, kind, id: conventionId(seq, kind) })),
  ),
);

/** The URL's short name of a convention: `ZYX-i`, `xyz-e`. */
export function conventionId(seq, kind) {
  return `${seq}-${kind === 'intrinsic' ? 'i' : 'e'}`;
}

/** @returns {EulerConvention | null} */
export function conventionFromId(id) {
  return EULER_CONVENTIONS.find((c) => c.id === id) ?? null;
}

const reversed = (seq) => [...seq].reverse().join('');

/**
 * scipy's `Rotation.from_euler(seq, angles)` / `as_euler(seq)`: upper case = intrinsic, lower case = extrinsic,
 * angles in the order of the letters. All 24 exist.
 * @returns {string}
 */
export function scipySequence(seq, kind) {
  return kind === 'intrinsic' ? seq.toUpperCase() : seq.toLowerCase();
}

/**
 * The same rotation as an intrinsic product, the form GLM's `eulerAngleABC`, Eigen's `eulerAngles(a, b, c)` and
 * three.js's `Euler` orders take: extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a).
 * @param {string} seq @param {'intrinsic'|'extrinsic'} kind @param {number[]} angles
 * @returns {{ seq: string, angles: number[] }}
 */
export function asIntrinsic(seq, kind, angles) {
  return kind === 'intrinsic'
    ? { seq, angles: [...angles] }
    : { seq: reversed(seq), angles: [...angles].reverse() };
}

/**
 * three.js `Euler(x, y, z, order)`: orders are intrinsic Tait–Bryan only, and the three arguments are the angles
 * **about x, y and z** whatever the order. Null for a proper Euler sequence (three.js has none).
 * @returns {{ order: string, xyz: number[] } | null}
 */
export function threeEuler(seq, kind, angles) {
  const intrinsic = asIntrinsic(seq, kind, angles);
  if (!TAIT_BRYAN_SEQUENCES.includes(intrinsic.seq)) return null;
  const about = (axis) => intrinsic.angles[intrinsic.seq.indexOf(axis)];
  return { order: intrinsic.seq, xyz: [about('X'), about('Y'), about('Z')] };
}

/** Eigen's axis index of a letter, for `eulerAngles(i, j, k)` and `Vector3d::Unit(i)`. */
export const eigenAxis = (letter) => 'XYZ'.indexOf(letter);

/**
 * ROS / tf2 `setRPY(roll, pitch, yaw)`: fixed axes x, then y, then z — the course's extrinsic XYZ (roll, pitch, yaw).
 */
export const ROS_RPY = Object.freeze({ seq: 'XYZ', kind: 'extrinsic' });

/**
 * Unity `Quaternion.Euler(x, y, z)` (degrees): about z, then x, then y, fixed axes — extrinsic ZXY with the angles
 * (z, x, y) — in Unity's own left-handed, y-up frame (see library-translator.js for the change of frame).
 */
export const UNITY_EULER = Object.freeze({ seq: 'ZXY', kind: 'extrinsic' });
