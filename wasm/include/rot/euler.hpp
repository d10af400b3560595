// Euler angles: the 12 sequences of three rotations about principal axes, intrinsic and extrinsic
// (slides "Angles d'Euler" to "Gimbal Lock : exemple"). conventions.hpp, claims 8 and 9, fix what a
// triple means; every function here takes the sequence and the kind with the angles, never a bare
// triple.
#pragma once

#include <string>

#include "rot/types.hpp"

namespace rot {

enum class EulerKind { Intrinsic, Extrinsic };

/// A sequence of three principal axes (0 = x, 1 = y, 2 = z) in the order they are named.
struct EulerSequence {
  int first, second, third;
  /// ABA sequences (ZYZ…), as opposed to Tait–Bryan ABC (XYZ…).
  bool isProperEuler() const { return first == third; }
  std::string name() const;
};

/// Parses "ZYZ", "xyz"… into a sequence; throws for anything else, naming the 12 valid ones.
EulerSequence parseEulerSequence(const std::string& name);
/// Parses "intrinsic" or "extrinsic".
EulerKind parseEulerKind(const std::string& name);

/// The rotation matrix of the angles (radians) in the sequence and kind: intrinsic ABC (a, b, c)
/// is R_A(a) R_B(b) R_C(c); extrinsic ABC (a, b, c) is R_C(c) R_B(b) R_A(a).
Mat3 matrixFromEuler(const EulerSequence& seq, EulerKind kind, const Vec3& angles);
/// The unit quaternion of the same rotation, q_A(a) q_B(b) q_C(c) for intrinsic.
Quat quatFromEuler(const EulerSequence& seq, EulerKind kind, const Vec3& angles);

/// Angles read back from a rotation.
struct EulerAngles {
  Vec3 angles;       ///< the principal solution (ranges: conventions.hpp, claim 9)
  Vec3 alternative;  ///< the other solution away from the lock (wrapped to (−π, π]); = angles at the lock
  bool gimbalLock;   ///< the middle angle is at its singularity: only a sum or difference is determined
};

/// The angles of the rotation m in the sequence and kind. At gimbal lock the last angle of the
/// intrinsic product is set to 0 (for extrinsic: the first angle, which is the same rotation).
EulerAngles eulerFromMatrix(const EulerSequence& seq, EulerKind kind, const Mat3& m);
/// The same, from a unit quaternion.
EulerAngles eulerFromQuat(const EulerSequence& seq, EulerKind kind, const Quat& q);

/// Wraps an angle to (−π, π].
double wrapAngle(double a);

}  // namespace rot
