// Axis–angle, the rotation vector θu, Rodrigues' formula, and the vectors named after Rodrigues
// (slides "Unicité ?", "Formule de Rodrigues", "Représentation de l'Orientation").
//
// R(θ, u) = R(θ + 2kπ, u) = R(−θ, −u) for every integer k (the slide writes k ∈ ℕ: ℤ is right).
// Three 3-vectors are called "Rodrigues vectors" in the literature; the course names them apart:
//   rotation vector θu, Rodrigues/Gibbs vector tan(θ/2)u, modified Rodrigues parameters tan(θ/4)u.
#pragma once

#include "rot/quaternion.hpp"
#include "rot/types.hpp"

namespace rot {

/// Rodrigues' formula R = I + sin θ U + (1 − cos θ) U², U the cross-product matrix of u = axis/|axis|.
Mat3 matrixFromAxisAngle(const Vec3& axis, double angle);

/// The axis and angle (in [0, π]) of the rotation m, through its quaternion: precise near 0 and π.
AxisAngle axisAngleFromMatrix(const Mat3& m);

/// The rotation of angle |v| about v/|v| (identity for v = 0), with Taylor terms near 0.
Mat3 matrixFromRotationVector(const Vec3& v);
/// θu with θ in [0, π] (the quaternion logarithm, doubled), precise near 0.
Vec3 rotationVectorFromMatrix(const Mat3& m);
/// The unit quaternion exp([0, v/2]) of the rotation vector v.
Quat quatFromRotationVector(const Vec3& v);
/// θu of the unit quaternion q, θ in [0, π].
Vec3 rotationVectorFromQuat(const Quat& q);

/// The Rodrigues (Gibbs) vector tan(θ/2) u = v/w of q; infinite at θ = π, so q must have w ≠ 0.
Vec3 gibbsVectorFromQuat(const Quat& q);
/// The unit quaternion [1, g] / sqrt(1 + |g|²) of the Gibbs vector g.
Quat quatFromGibbsVector(const Vec3& g);
/// The modified Rodrigues parameters tan(θ/4) u = v / (1 + w) of q (taken with w ≥ 0).
Vec3 mrpFromQuat(const Quat& q);
/// The unit quaternion [1 − |p|², 2p] / (1 + |p|²) of the modified Rodrigues parameters p.
Quat quatFromMrp(const Vec3& p);

}  // namespace rot
