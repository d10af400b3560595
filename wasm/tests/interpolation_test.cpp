// Interpolation: endpoints, constant angular speed, the short and the long way, the lecture's
// q0 (q0⁻¹ q1)^t, against a reference SLERP written with acos and the axis–angle form.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

namespace {
// SLERP as a rotation: q0 followed by the fraction t of the relative rotation about its axis.
ref::Q4 referenceSlerp(const ref::Q4& q0, ref::Q4 q1, double t, bool shortPath) {
  double d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
  if (shortPath && d < 0) {
    for (double& x : q1) x = -x;
    d = -d;
  }
  const double omega = std::acos(std::max(-1.0, std::min(1.0, d)));
  ref::Q4 r;
  for (int i = 0; i < 4; ++i)
    r[i] = (std::sin((1 - t) * omega) * q0[i] + std::sin(t * omega) * q1[i]) / std::sin(omega);
  return r;
}
}  // namespace

TEST(Interpolation, SlerpHitsBothEndsAndMatchesTheReference) {
  ref::Random rng(5);
  for (int n = 0; n < 2000; ++n) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    const Quat qa = ref::toCore(a), qb = ref::toCore(b);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(slerp(qa, qb, 0, Path::Short)), a), 1e-14);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(slerp(qa, qb, 1, Path::Short)), b), 1e-14);
    const double t = rng.uniform();
    for (bool shortPath : {true, false}) {
      const ref::Q4 expected =
          referenceSlerp(a, shortPath ? b : ref::Q4{b[0], b[1], b[2], b[3]}, t, shortPath);
      const Quat got = slerp(qa, qb, t, shortPath ? Path::Short : Path::Long);
      const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
      // The long way goes to whichever of ±b is farther.
      const ref::Q4 far = dot > 0 ? ref::Q4{-b[0], -b[1], -b[2], -b[3]} : b;
      const ref::Q4 exp2 = shortPath ? expected : referenceSlerp(a, far, t, false);
      EXPECT_LT(ref::diffUpToSign(ref::fromCore(got), exp2), 1e-9);
    }
  }
}

TEST(Interpolation, SlerpHasConstantAngularSpeedAndNlerpDoesNot) {
  const Quat a = quat(1, 0, 0, 0), b = quatFromAxisAngle(Vec3(1, 2, 3), 2.5);
  const std::vector<double> s = angularSpeedAlong(InterpolationMethod::Slerp, a, b, 21);
  for (double v : s) EXPECT_NEAR(v, 2.5, 1e-5);
  const std::vector<double> nl = angularSpeedAlong(InterpolationMethod::Nlerp, a, b, 21);
  EXPECT_GT(nl[10] - nl[0], 0.3);  // NLERP is fastest in the middle
  // The short path covers the geodesic angle; the long way 2π minus it.
  const std::vector<double> lw = angularSpeedAlong(InterpolationMethod::SlerpLong, a, b, 5);
  for (double v : lw) EXPECT_NEAR(v, 2 * ref::kPi - 2.5, 1e-5);
}

TEST(Interpolation, ShortestPathIgnoresTheSignOfQ1) {
  const Quat a = quatFromAxisAngle(Vec3(0, 0, 1), 0.2), b = quatFromAxisAngle(Vec3(0, 0, 1), 1.0);
  const Quat minusB = quat(-b.w, -b.x, -b.y, -b.z);
  for (double t : {0.25, 0.5, 0.75}) {
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(slerp(a, b, t, Path::Short)),
                                ref::fromCore(slerp(a, minusB, t, Path::Short))),
              1e-15);
    EXPECT_NEAR(
        geodesicAngle(slerp(a, minusB, t, Path::Short), quatFromAxisAngle(Vec3(0, 0, 1), 0.2 + 0.8 * t)), 0,
        1e-7);
  }
}

TEST(Interpolation, TheLecturesPowerFormFollowsQ1AsGiven) {
  ref::Random rng(8);
  for (int n = 0; n < 500; ++n) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    const double t = rng.uniform();
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    const Quat power = slerpByPower(ref::toCore(a), ref::toCore(b), t);
    // q0 (q0⁻¹ q1)^t is the great arc from q0 to q1 itself: the short way when q0·q1 > 0, else the long way.
    const Quat arc = slerp(ref::toCore(a), ref::toCore(b), t, dot >= 0 ? Path::Short : Path::Long);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(power), ref::fromCore(arc)), 1e-9);
  }
}

TEST(Interpolation, LerpIsNotUnitBetweenTheEnds) {
  const Quat a = quat(1, 0, 0, 0), b = quatFromAxisAngle(Vec3(0, 1, 0), 2.0);
  EXPECT_LT(quatNorm(lerp(a, b, 0.5)), 0.99);
  EXPECT_NEAR(quatNorm(nlerp(a, b, 0.5)), 1.0, 1e-15);
  // NLERP and SLERP agree at the midpoint (by symmetry), not elsewhere.
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(nlerp(a, b, 0.5)), ref::fromCore(slerp(a, b, 0.5, Path::Short))),
            1e-15);
  EXPECT_GT(geodesicAngle(nlerp(a, b, 0.2), slerp(a, b, 0.2, Path::Short)), 1e-3);
}
