// Keeping rotations rotations (slide "Normalisation"): composing many rotations drifts away from
// SO(3) (matrices) or from S³ (quaternions). A quaternion is mended by q/‖q‖; a matrix by its polar
// factor R (RᵀR)^(−1/2), the nearest rotation in the Frobenius norm. The slide writes the exponent
// +1/2, which does not give an orthogonal matrix.
#pragma once

#include <string>

#include "rot/types.hpp"

namespace rot {

/// The rotation nearest to m in the Frobenius norm. For det m > 0 it is m (mᵀm)^(−1/2); for
/// det m < 0 (a reflection) it flips the smallest singular direction. m must be non-singular.
Mat3 nearestRotation(const Mat3& m);

/// The slide's formula m (mᵀm)^(1/2), kept to show the erratum: it is not orthogonal unless m is.
Mat3 slideNormalization(const Mat3& m);

/// The symmetric matrix s^p for a symmetric positive-definite s (p = 1/2 or −1/2 here).
Mat3 symmetricPower(const Mat3& s, double p);

/// What composing `steps` copies of one small rotation accumulates, in float and in double.
struct DriftReport {
  double floatMatrixDefect, doubleMatrixDefect;          ///< ‖RᵀR − I‖ of the composed matrix
  double floatQuatNormError, doubleQuatNormError;        ///< |‖q‖ − 1| of the composed quaternion
  double floatMatrixAngleError, doubleMatrixAngleError;  ///< angle between composed and exact rotation (rad)
  double floatQuatAngleError, doubleQuatAngleError;
};

/// Composes the rotation by `stepAngle` (radians) about `axis` `steps` times, as matrices and as
/// quaternions, in float and in double, and compares with the exact rotation by steps·stepAngle.
DriftReport compositionDrift(const Vec3& axis, double stepAngle, int steps);

}  // namespace rot
