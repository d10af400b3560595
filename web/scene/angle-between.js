/**
 * The angle between two unit vectors a and b, and the axis that turns a onto b, from the core only: the
 * quaternion of the shortest arc is [1 + a·b, a × b] normalized (half the angle, about a × b), and
 * core.axisAngleFromQuat reads its angle, θ = 2 atan2(|a × b|, 1 + a·b), which is precise at every angle (acos is
 * not near 0 and 180°). When b = −a the arc is a half-turn about any axis orthogonal to a: `fallbackAxis`.
 * @param {object} core the rotation core
 * @param {number[]} a unit vector
 * @param {number[]} b unit vector
 * @param {number} dot a · b, as the caller already has it from the core (an entry of a rotation matrix)
 * @param {number[]} fallbackAxis a unit vector orthogonal to a
 * @returns {{ angle: number, axis: number[] }} angle in radians, in [0, π]
 */
export function angleBetween(core, a, b, dot, fallbackAxis) {
  const cross = core.matApply(core.crossMatrix(a), b);
  const unnormalized = core.quatAdd([1, 0, 0, 0], [dot, ...cross]);
  const q = core.quatNorm(unnormalized) < 1e-9 ? [0, ...fallbackAxis] : core.quatNormalize(unnormalized);
  return core.axisAngleFromQuat(q);
}
