// Euler angles: the 12 sequences of three rotations about principal axes, intrinsic and extrinsic
// (slides "Angles d'Euler" to "Gimbal Lock : exemple"). conventions.hpp, claims 8 and 9, fix what a
// triple means; every function here takes the sequence and the kind with the angles, never a bare
// triple.
#pragma once

#include <array>
#include <string>

#include "rot/types.hpp"

namespace rot {

enum class EulerKind { Intrinsic, Extrinsic };

/// A sequence of three principal axes (0 = x, 1 = y, 2 = z) in the order they are named.
struct EulerSequence {
  int first, second, third;
  /// ABA sequences (ZYZ…), as opposed to Tait–Bryan ABC (XYZ…).
  constexpr bool isProperEuler() const { return first == third; }
  /// The axes read backwards, CBA for ABC: extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a).
  constexpr EulerSequence reversed() const { return {third, second, first}; }
  std::string name() const;
};

/// The 12 sequences, defined here once: proper Euler first (XYX XZX YXY YZY ZXZ ZYZ), then
/// Tait–Bryan (XYZ XZY YXZ YZX ZXY ZYX). The JS side reads this list through the binding
/// eulerSequences (web/core/euler-sequences.js is checked against it).
inline constexpr std::array<EulerSequence, 12> kEulerSequences = {{{0, 1, 0},
                                                                   {0, 2, 0},
                                                                   {1, 0, 1},
                                                                   {1, 2, 1},
                                                                   {2, 0, 2},
                                                                   {2, 1, 2},
                                                                   {0, 1, 2},
                                                                   {0, 2, 1},
                                                                   {1, 0, 2},
                                                                   {1, 2, 0},
                                                                   {2, 0, 1},
                                                                   {2, 1, 0}}};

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

/// A sequence, a kind and angles together: one reading of a rotation.
struct EulerReading {
  EulerSequence seq;
  EulerKind kind;
  Vec3 angles;
};

/// The same rotation read the other way (claim 8): intrinsic ABC (a, b, c) is extrinsic CBA
/// (c, b, a), and back.
EulerReading otherReading(const EulerSequence& seq, EulerKind kind, const Vec3& angles);

/// The orientation after `progress` steps of the sequence (clamped to [0, 3]: 0 the identity, 3 the
/// whole product; a fraction turns the current step by that fraction of its angle). Intrinsic: each
/// new factor on the right (about the moving axes); extrinsic: on the left (about the fixed ones).
Mat3 eulerPartialProduct(const EulerSequence& seq, EulerKind kind, const Vec3& angles, double progress);

/// The axis, in frame 0, that step `index` (0, 1, 2) turns about once the steps before it are done:
/// for intrinsic the moving axis (the partial product applied to the unit axis); for extrinsic the
/// fixed unit axis itself.
Vec3 eulerStepAxis(const EulerSequence& seq, EulerKind kind, const Vec3& angles, int index);

/// At gimbal lock only a ± c is fixed: "sum" when the outer angles add, "difference" when they subtract.
enum class LockRelation { Sum, Difference };

/// A member of the one-parameter family of triples at gimbal lock.
struct LockFamilyMember {
  Vec3 angles;            ///< the triple, free angle and compensating angle wrapped to (−π, π]
  LockRelation relation;  ///< which combination of the outer angles the lock keeps
  double error;           ///< geodesic angle (rad) between the triple's rotation and m: 0 on the family
};

/// The member of the lock family of m whose free angle (the last of the intrinsic product, the first
/// for extrinsic: the one eulerFromMatrix sets to 0, claim 9) is `free`, the other outer angle
/// compensating. `lockAngles` are the angles read at the lock. Intrinsic R_i(a) R_j(b) R_l(c) at the
/// lock has R_j(b) e_l = s e_i with s = ±1, so R_i(a) R_j(b) R_l(c) = R_i(a + s c) R_j(b): a + c is
/// kept for s = +1 (sum), a − c for s = −1 (difference). m must be a rotation.
LockFamilyMember eulerLockFamilyMember(const EulerSequence& seq, EulerKind kind, const Mat3& m,
                                       const Vec3& lockAngles, double free);

/// Wraps an angle to (−π, π].
double wrapAngle(double a);

}  // namespace rot
