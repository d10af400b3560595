// Quaternions as rotations (slides "Quaternions" to "Composition de Rotations par Quaternions").
//
// A quaternion q = [w, v] = w + xi + yj + zk (Hamilton: i² = j² = k² = ijk = −1). The unit
// quaternions form the hypersphere S³ in R⁴; q = [cos θ/2, sin θ/2 u] rotates a vector p, written as
// the pure quaternion [0, p], by p' = q p q*. S³ covers SO(3) twice: q and −q are the same rotation,
// which is why every comparison of rotations here is made "up to sign".
#pragma once

#include "rot/types.hpp"

namespace rot {

/// q1 + q2, componentwise.
Quat quatAdd(const Quat& a, const Quat& b);
/// The Hamilton product a b = [wa wb − va·vb, wa vb + wb va + va × vb]: b first, then a.
Quat quatMultiply(const Quat& a, const Quat& b);
/// q* = [w, −v].
Quat quatConjugate(const Quat& q);
/// ‖q‖ = sqrt(q q*) = sqrt(w² + v·v).
double quatNorm(const Quat& q);
/// q⁻¹ = q* / ‖q‖². q must be non-zero.
Quat quatInverse(const Quat& q);
/// q / ‖q‖. q must be non-zero.
Quat quatNormalize(const Quat& q);
/// The quaternion exponential exp([w, v]) = e^w [cos ‖v‖, sin ‖v‖ v/‖v‖] (any quaternion).
Quat quatExp(const Quat& q);
/// The principal logarithm log q = [ln ‖q‖, atan2(‖v‖, w) v/‖v‖]. q must be non-zero; for a
/// unit quaternion it is the pure quaternion [0, θ/2 u].
Quat quatLog(const Quat& q);
/// q^t = exp(t log q), for a non-zero q and a real t.
Quat quatPow(const Quat& q, double t);

/// The unit quaternion [cos θ/2, sin θ/2 u] of the rotation by `angle` (radians) about `axis`
/// (any non-zero vector: it is normalized here, unlike glm::angleAxis).
Quat quatFromAxisAngle(const Vec3& axis, double angle);

/// Axis and angle of a rotation.
struct AxisAngle {
  Vec3 axis;     ///< unit vector; (1, 0, 0) by convention for the identity
  double angle;  ///< radians, in [0, π]
};

/// The axis and angle of the unit quaternion q: θ = 2 atan2(‖v‖, |w|), u = ±v/‖v‖ (sign of w), right
/// for w < 0 and precise near 0 and π, unlike the slide's θ = cos⁻¹(w² − ‖v‖²).
AxisAngle axisAngleFromQuat(const Quat& q);

/// The rotation matrix of the unit quaternion q (slide "Matrice de Rotation ↔ Conversion en Quaternion").
Mat3 matrixFromQuat(const Quat& q);

/// The unit quaternion of the rotation matrix m, with w ≥ 0, by Shepperd's method: it first picks the
/// largest of w, x, y, z, so it is exact at every trace, including 180° rotations where the slide's
/// division by 4w fails. m must be a rotation (see rotationDefect); it is not re-orthogonalised.
Quat quatFromMatrix(const Mat3& m);

/// p' = q p q*, the rotation of the vector p by the unit quaternion q, computed as
/// t = 2 v × p, p' = p + w t + v × t (15 multiplications, 15 additions).
Vec3 quatRotate(const Quat& q, const Vec3& p);

/// p ↦ c + q (p − c) q*: the rotation q about the axis through the point c (slide "Inconvénients").
Vec3 rotateAboutPoint(const Quat& q, const Vec3& c, const Vec3& p);

/// The unit quaternion nearest to q with w ≥ 0 (the same rotation): the canonical sign.
Quat quatCanonical(const Quat& q);

/// The angle, in [0, π], of the rotation that takes a to b: 2 atan2(‖v‖, |w|) of a* b. The same for
/// b and −b (double-cover safe). Both must be unit quaternions.
double geodesicAngle(const Quat& a, const Quat& b);

/// The unit quaternion of the shortest-arc rotation that takes the direction of a onto the direction
/// of b (both normalized first): [1 + a·b, a × b] normalized, half the angle between them about
/// a × b. Its angle 2 atan2(|a × b|, 1 + a·b) is precise near 0, where acos(a·b) is not; within ε of
/// the half-turn the rounding of 1 + a·b limits it to about 1e-16/ε. When
/// b = −a every half-turn about an axis orthogonal to a takes a to b: the one about `fallbackAxis`
/// made orthogonal to a (it must not be parallel to a). No vector may be zero.
Quat quatShortestArc(const Vec3& a, const Vec3& b, const Vec3& fallbackAxis);

/// The quaternion of the rotation by `angle` about the principal axis (0 = x, 1 = y, 2 = z).
Quat quatAboutPrincipalAxis(int axis, double angle);

}  // namespace rot
