// Lesson 5's readings of a quaternion, right and wrong (slides "Opérations sur Quaternions",
// "Matrice de Rotation ↔ Conversion en Quaternion", "\"Deconstruction\" d'un Quaternion").
//
// Two of the slides' formulas are kept here as written, so that a widget can show where they fail
// beside the right ones: the matrix → quaternion formula for w, and the angle θ = acos(w² − |v|²).
// Neither is used by the core to compute anything; quatFromMatrix and axisAngleFromQuat are.
#pragma once

#include <string>

#include "rot/types.hpp"

namespace rot {

/// The slide's matrix → quaternion conversion, as written: w = sqrt((1 + m11² + m22² + m33²)/4)
/// (the squares are the erratum: the trace 1 + m11 + m22 + m33 is meant), then x, y, z by
/// dividing the antisymmetric part by 4w. Not normalised. \warning Wrong for every rotation but
/// the identity and the half turns about a principal axis. m must be a rotation.
Quat quatFromMatrixBySlide(const Mat3& m);

/// The right trace formula: w = sqrt(1 + tr m)/2, x = (m32 − m23)/(4w), y = (m13 − m31)/(4w),
/// z = (m21 − m12)/(4w). Not normalised. \warning Unstable as tr m → −1 (rotations near 180°,
/// w → 0): the errors of m are divided by 4w. m must be a rotation; throws when 1 + tr m ≤ 0
/// (w = 0: the division is impossible; quatFromMatrix handles it).
Quat quatFromMatrixByTrace(const Mat3& m);

/// Which branch quatFromMatrix (Shepperd's method) takes for the rotation m: "w", "x", "y" or
/// "z", the component with the largest square, the one it computes first and divides by.
std::string quatFromMatrixBranch(const Mat3& m);

/// The slide's angle θ = acos(w² − |v|²) of a unit quaternion, in [0, π]. \warning w² − |v|² =
/// cos θ loses the sign of w: for w < 0 (θ in (π, 2π)) it gives 2π − θ (270° reads 90°).
double angleFromQuatBySlide(const Quat& q);

/// The three parts of the Hamilton product a b = [scalar, sym + cross].
struct QuatProductParts {
  double scalar;  ///< w₁w₂ − v₁·v₂
  Vec3 sym;       ///< w₁v₂ + w₂v₁, the same for b a
  Vec3 cross;     ///< v₁ × v₂, the part that changes sign in b a: what breaks commutativity
};
/// The parts of a b for any finite a, b.
QuatProductParts quatProductParts(const Quat& a, const Quat& b);

/// The angle, in [0, π], between the rotations a b and b a (0 when they commute: the same axis, or
/// a half turn about perpendicular axes… up to sign). Both must be unit quaternions.
double quatCommutatorAngle(const Quat& a, const Quat& b);

}  // namespace rot
