// Rotation matrices: the elementary rotations, frames in cosine form, and what makes a matrix a
// rotation (SO(3): RᵀR = I and det R = +1).
#pragma once

#include "rot/types.hpp"

namespace rot {

/// The rotation by `angle` (radians) about x: [1 0 0; 0 c −s; 0 s c] (slide "Rotation autour des axes").
Mat3 rotationX(double angle);
/// The rotation by `angle` (radians) about y: [c 0 s; 0 1 0; −s 0 c].
Mat3 rotationY(double angle);
/// The rotation by `angle` (radians) about z: [c −s 0; s c 0; 0 0 1].
Mat3 rotationZ(double angle);
/// The rotation by `angle` about the principal axis `axis` (0 = x, 1 = y, 2 = z).
Mat3 rotationAboutPrincipalAxis(int axis, double angle);

/// ⁰R₁ from the axes of frame 1 written in frame 0: its COLUMNS are i1, j1, k1, so that
/// p⁰ = ⁰R₁ p¹ (conventions.hpp, claim 7). The axes are taken as given (no orthonormalisation):
/// check the result with rotationDefect.
Mat3 matrixFromFrameAxes(const Vec3& i1, const Vec3& j1, const Vec3& k1);

/// How far m is from being a rotation.
struct RotationDefect {
  double orthogonality;  ///< ‖mᵀm − I‖ (Frobenius): 0 for an orthogonal matrix
  double determinant;    ///< det m: +1 for a rotation, −1 for a reflection
  bool isRotation;       ///< orthogonality and |det − 1| both within the tolerance
};

/// ‖mᵀm − I‖ (Frobenius), unchecked: the one formula behind rotationDefect and the drift report.
double orthogonalityDefect(const Mat3& m);

/// The defect of m; `tolerance` bounds both ‖mᵀm − I‖ and |det m − 1|.
RotationDefect rotationDefect(const Mat3& m, double tolerance);

/// The 3×3 skew matrix U with U v = u × v (slide "Formule de Rodrigues").
Mat3 crossMatrix(const Vec3& u);

}  // namespace rot

namespace rot {
/// Throws unless m is a rotation within kUnitTolerance; the message gives the defect and points to
/// nearestRotation.
void requireRotation(const Mat3& m, const char* what);
}  // namespace rot
