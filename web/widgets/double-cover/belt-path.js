/** how many plates the belt is drawn with (the first at the wall, the last under the body) */
export const PLATES = 25;
/** the body turns about x, the belt's own direction (the belt trick: a twist of the belt) */
export const TURN_AXIS = [1, 0, 0];

/**
 * The axis of the second half of the turn when the belt is untangled by `untangle` ∈ [0, 1]: x at 0, tilting
 * through y to −x at 1.
 * @param {number} untangle
 * @returns {number[]}
 */
export const secondAxis = (untangle) => [Math.cos(Math.PI * untangle), Math.sin(Math.PI * untangle), 0];

/**
 * The orientation of every plate of the belt, as unit quaternions from the core: plate k at s = k/(PLATES − 1)
 * along the belt (0 at the wall, 1 under the body) is turned by
 *   q(s) = q(x, sθ/2) q(n, sθ/2),   n = secondAxis(untangle),
 * a turn of sθ/2 about n, then sθ/2 about x. For untangle = 0 (n = x) this is q(x, sθ): the belt twisted evenly
 * by the body's turn θ. Tilting n from x to −x untwists the belt completely (at n = −x the two halves cancel).
 * The last plate, the body, stays put only if q(x, θ/2) q(n, θ/2) does not depend on n, that is if θ/2 is a whole
 * number of turns: a turn of 2π is −1 about any axis, so at θ = 720° the end is (−1)(−1) = 1 for every n, while at
 * θ = 360° it is q(x, π) q(n, π) = −x n, which moves with n. That is the belt trick, in quaternions.
 * @param {object} core the rotation core
 * @param {number} angle the body's turn θ, radians
 * @param {number} untangle in [0, 1]
 * @returns {Float64Array} 4 × PLATES numbers, [w, x, y, z] per plate
 */
export function beltQuats(core, angle, untangle) {
  const out = new Float64Array(4 * PLATES);
  for (let k = 0; k < PLATES; k++) out.set(plateQuat(core, (k / (PLATES - 1)) * angle, untangle), 4 * k);
  return out;
}

/**
 * One plate's quaternion q(x, a/2) q(n, a/2), for the plate a turn `a` along the belt (the body's own plate: a = θ).
 * @param {object} core @param {number} a radians @param {number} untangle in [0, 1]
 * @returns {number[]} [w, x, y, z]
 */
export function plateQuat(core, a, untangle) {
  return core.quatMultiply(
    core.quatFromAxisAngle(TURN_AXIS, a / 2),
    core.quatFromAxisAngle(secondAxis(untangle), a / 2),
  );
}
