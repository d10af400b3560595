/**
 * The angle between two unit vectors a and b, and the axis that turns a onto b: the core's shortest-arc quaternion
 * (quatShortestArc: [1 + a·b, a × b] normalized, the half-turn about `fallbackAxis` when b = −a) read back as an axis
 * and an angle θ = 2 atan2(|a × b|, 1 + a·b), precise where acos(a·b) is not.
 * @param {import('../core/rotation-core.js').RotationCore} core the rotation core
 * @param {import('../core/rotation-core.js').Vec3} a unit vector
 * @param {import('../core/rotation-core.js').Vec3} b unit vector
 * @param {import('../core/rotation-core.js').Vec3} fallbackAxis a vector orthogonal to a (made so if it is not)
 * @returns {{ angle: number, axis: number[] }} angle in radians, in [0, π]
 */
export function angleBetween(core, a, b, fallbackAxis) {
  return core.axisAngleFromQuat(core.quatShortestArc(a, b, fallbackAxis));
}
