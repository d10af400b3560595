// What lesson 6's kinds share: a pair of orientations (q0, q1) whose components the page shows exactly, and
// the numbers every SLERP exercise is made of (the dot product, Ω, the rotation angle 2Ω).
#pragma once

#include <cmath>

#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise::slerp {

/// A unit quaternion the page shows in exact form (½, √2/2, √3/2, √6/4, √2/4, ¼…): the product of rotations
/// about two distinct principal axes by multiples of 60° or 90° (half angles of 30° or 45°).
inline Quat niceQuat(Rng& rng) {
  static const std::vector<int> kAngles = {60, 90, 120, 180, -60, -90, -120};
  const int i = rng.integer(0, 2);
  const int j = (i + rng.integer(1, 2)) % 3;
  const int a = rng.pick(kAngles);
  const int b = rng.pick(kAngles);
  return quatMultiply(quatAboutPrincipalAxis(i, a * kDeg), quatAboutPrincipalAxis(j, b * kDeg));
}

inline double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

/// Two orientations and what SLERP between them is made of.
struct Pair {
  Quat q0, q1;
  double dot;       ///< q0·q1 as given (negative in about half the pairs when signs are drawn)
  double omegaDeg;  ///< Ω = acos |q0·q1|, the angle between q0 and ±q1 on S³ (short path), degrees
  double thetaDeg;  ///< 2Ω, the angle of the rotation from q0 to q1, degrees
};

inline Pair pairOf(const Quat& q0, const Quat& q1) {
  const double d = dot(q0, q1);
  const double omega = std::acos(std::fmin(1.0, std::fabs(d))) / kDeg;
  return {q0, q1, d, omega, 2 * omega};
}

/// A pair whose rotation angle is in [minDeg, maxDeg] and whose |q0·q1| is at least 0.1 (so the sign of the
/// dot product is plain); q1's sign drawn (negativeDot: "any"), or made to give q0·q1 > 0 ("never").
inline Pair nicePair(Rng& rng, double minDeg, double maxDeg, bool drawSign) {
  return generateDistinct<Pair>(
      [&] {
        const Quat q0 = niceQuat(rng);
        Quat q1 = niceQuat(rng);
        if (drawSign ? rng.integer(0, 1) == 1 : dot(q0, q1) < 0) q1 = -q1;
        return pairOf(q0, q1);
      },
      [&](const Pair& p) { return p.thetaDeg >= minDeg && p.thetaDeg <= maxDeg && std::fabs(p.dot) >= 0.1; });
}

/// q1 on q0's side of S³: q1, or −q1 when q0·q1 < 0 (the sign check of the short path).
inline Quat nearSide(const Pair& p) { return p.dot < 0 ? -p.q1 : p.q1; }

}  // namespace rot::exercise::slerp
