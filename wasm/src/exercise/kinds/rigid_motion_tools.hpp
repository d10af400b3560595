// What lesson 7's kinds share: rigid motions a student can compute with by hand (a rotation whose quaternion
// has rational components, an integer translation), the quaternion algebra of ½ t q written out, and the
// hidden numbers read back.
#pragma once

#include <cmath>

#include "rot/exercise/kind_tools.hpp"
#include "rot/exercise/nice_quaternions.hpp"
#include "rot/quaternion.hpp"

namespace rot::exercise::rigid {

/// A unit quaternion with short decimal components, (1, 1, 1, 1)/2 or (1, 2, 2, 4)/5 in any order and signs,
/// so the statement shows it exactly (0.5, 0.2, 0.4, 0.8; a norm of 6, 7 or 9 would show 0.571… rounded):
/// never about a principal axis, never by a multiple of 90°.
inline Quat niceRotation(Rng& rng) {
  for (;;) {
    const Quat q = niceIntegerQuat(rng);
    const double n = quatNorm(q);
    if (n == 2 || n == 5) return quatNormalize(q);
  }
}

/// An integer translation, components in [−3, 3], at most one of them 0 (never along an axis, never zero).
inline Vec3 niceTranslation(Rng& rng) {
  for (;;) {
    // One draw per statement: the order of a call's arguments is unspecified (random.hpp).
    const int x = rng.integer(-3, 3);
    const int y = rng.integer(-3, 3);
    const int z = rng.integer(-3, 3);
    if ((x == 0) + (y == 0) + (z == 0) <= 1) return Vec3(x, y, z);
  }
}

inline Quat pure(const Vec3& v) { return quat(0, v.x, v.y, v.z); }
inline Vec3 vectorPart(const Quat& q) { return Vec3(q.x, q.y, q.z); }
inline Quat scaledQuat(const Quat& q, double s) { return quat(s * q.w, s * q.x, s * q.y, s * q.z); }
/// ½ t r: the dual part of the motion "rotate by r, then translate by t".
inline Quat dualPart(const Quat& r, const Vec3& t) { return scaledQuat(quatMultiply(pure(t), r), 0.5); }
/// 2 d r*: the translation of r + εd.
inline Vec3 translationOf(const Quat& r, const Quat& d) {
  return 2.0 * vectorPart(quatMultiply(d, quatConjugate(r)));
}
/// The largest difference of two quaternions' components, sign included.
inline double signedQuatDiff(const Quat& a, const Quat& b) {
  return std::fmax(std::fmax(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                   std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

inline Value numbers(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline Value numbers(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Quat hiddenQuat(const Value& hidden, const char* key) {
  const Value& j = hidden[key];
  return quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
}
inline Vec3 hiddenVec(const Value& hidden, const char* key) {
  const Value& j = hidden[key];
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace rot::exercise::rigid
