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

/// The pieces of Rodrigues' vector formula for v, u = axis/|axis| (slide "Formule de Rodrigues"):
/// R(θ, u) v = P v + cos θ (I − P) v + sin θ u × v, with P = uuᵀ the projection on the axis.
struct RodriguesParts {
  Vec3 along;   ///< P v = u(uᵀv): the part on the axis, which the rotation does not move
  Vec3 across;  ///< (I − P) v = v − along: the part that turns in the plane ⟂ u
  Vec3 turned;  ///< u × v: `across` turned by +90° about u (same length, in the same plane)
  Vec3 image;   ///< along + cos θ across + sin θ turned = R(θ, u) v
};
/// The decomposition of v about `axis` (any non-zero vector, normalized here), `angle` in radians.
RodriguesParts rodriguesParts(const Vec3& axis, double angle, const Vec3& v);

/// The three terms of the matrix form R(θ, u) = I + sin θ U + (1 − cos θ) U², and the factors they
/// are made of (slide "Formule de Rodrigues", matrix form).
struct RodriguesTerms {
  Mat3 cross;         ///< U, the cross-product matrix of u: U v = u × v, Uᵀ = −U
  Mat3 crossSquared;  ///< U² = uuᵀ − I
  Mat3 sinTerm;       ///< sin θ U
  Mat3 cosTerm;       ///< (1 − cos θ) U²
  Mat3 matrix;        ///< I + sinTerm + cosTerm = R(θ, u)
};
/// The terms for `axis` (any non-zero vector, normalized here) and `angle` in radians.
RodriguesTerms rodriguesTerms(const Vec3& axis, double angle);

/// What the naive recipe reads from a rotation matrix: θ and u, and whether u could be read at all.
struct AxisAngleByTrace {
  double angle;      ///< acos((tr m − 1)/2), in [0, π]
  Vec3 axis;         ///< vee(m − mᵀ) / (2 sin θ), NOT renormalized; [0, 0, 0] when sin θ = 0
  bool axisDefined;  ///< false when sin θ is exactly 0, i.e. cos θ = ±1 (the recipe divides by it)
};
/// The recipe a student writes first: θ = acos((tr m − 1)/2), the argument clamped to [−1, 1], then
/// u = vee(m − mᵀ)/(2 sin θ), sin θ = √(1 − cos²θ). Kept naive on purpose, for the lesson to show what it
/// costs: \warning near θ = 0 and θ = π, acos has an infinite slope, so θ keeps only about √ε ≈ 1e-8 of
/// absolute precision; near π the axis is divided by a tiny, imprecise sin θ and loses its length,
/// and at θ = 0 or π exactly it is not defined at all. Use axisAngleByAtan2 instead.
AxisAngleByTrace axisAngleByTrace(const Mat3& m);

/// The robust recipe the lesson teaches: θ = atan2(|w|, c) with w = vee(m − mᵀ)/2 = sin θ u and
/// c = (tr m − 1)/2 = cos θ, both precise, so θ ∈ [0, π] is precise everywhere; u = w/|w| while
/// θ ≤ π/2, and from the symmetric part beyond, where w gets small and (m + mᵀ)/2 = c I + (1 − c) uuᵀ
/// holds the axis instead (derivation in the definition and in docs/conventions.md). At θ = π either
/// of ±u is returned; for the identity the axis is [1, 0, 0], as axisAngleFromMatrix.
AxisAngle axisAngleByAtan2(const Mat3& m);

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
