// The shortest-arc quaternion between two directions, against the reference's rotation of a
// vector (two full Hamilton products) and the angle read from the dot product.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

namespace {
double dot3(const ref::V3& a, const ref::V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

TEST(ShortestArc, TurnsAOntoBByTheAngleBetweenThemAboutTheirNormal) {
  ref::Random rng(7);
  for (int n = 0; n < 500; ++n) {
    const ref::V3 a = rng.unitVector(), b = rng.unitVector();
    const Quat q = quatShortestArc(ref::toCore(a), ref::toCore(b), Vec3(0, 0, 1));
    const ref::Q4 q4 = ref::fromCore(q);
    EXPECT_NEAR(std::sqrt(dot3({q4[1], q4[2], q4[3]}, {q4[1], q4[2], q4[3]}) + q4[0] * q4[0]), 1, 1e-15);
    EXPECT_LT(ref::maxDiff(ref::qrotate(q4, a), b), 1e-14) << n;
    // Shortest: the angle is the angle between a and b, and the axis is orthogonal to both.
    EXPECT_NEAR(2 * std::acos(std::min(1.0, std::abs(q4[0]))), std::acos(dot3(a, b)), 1e-7) << n;
    const ref::V3 axis = {q4[1], q4[2], q4[3]};
    EXPECT_NEAR(dot3(axis, a), 0, 1e-15);
    EXPECT_NEAR(dot3(axis, b), 0, 1e-15);
  }
}

TEST(ShortestArc, NormalizesItsInputsAndIsPreciseNearZeroAndHalfTurn) {
  // Lengths do not matter, only directions.
  const Quat q = quatShortestArc(Vec3(5, 0, 0), Vec3(0, 0.5, 0), Vec3(0, 0, 1));
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(q), ref::qaxis({0, 0, 1}, ref::kPi / 2)), 1e-15);
  // 1e-8 rad apart: acos(a·b) has lost every digit; the arc has not.
  const double t = 1e-8;
  const Quat tiny = quatShortestArc(Vec3(1, 0, 0), Vec3(std::cos(t), std::sin(t), 0), Vec3(0, 0, 1));
  EXPECT_NEAR(2 * std::atan2(std::hypot(tiny.x, tiny.y, tiny.z), tiny.w), t, 1e-22);
  // 1e-6 rad short of the half-turn: 1 + a·b ≈ 5e-13 carries the 1e-16 rounding of a·b, so the
  // angle is good to about 1e-16 / 1e-6 (header), still far from the fallback.
  const Vec3 nearlyOpposite(std::cos(ref::kPi - 1e-6), std::sin(ref::kPi - 1e-6), 0);
  const Quat wide = quatShortestArc(Vec3(1, 0, 0), nearlyOpposite, Vec3(0, 1, 0));
  EXPECT_NEAR(2 * std::atan2(std::hypot(wide.x, wide.y, wide.z), wide.w),
              std::atan2(nearlyOpposite.y, nearlyOpposite.x), 1e-9);
  EXPECT_GT(wide.z, 0);  // about +z, not the fallback: b is not exactly −a
}

TEST(ShortestArc, AntiparallelIsTheHalfTurnAboutTheFallbackMadeOrthogonal) {
  const Quat q = quatShortestArc(Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0));
  EXPECT_EQ(ref::fromCore(q), (ref::Q4{0, 0, 1, 0}));
  // A fallback with a component along a is projected onto the plane orthogonal to a.
  const Quat p = quatShortestArc(Vec3(0, 0, 2), Vec3(0, 0, -3), Vec3(1, 0, 1));
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(p), ref::Q4{0, 1, 0, 0}), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::qrotate(ref::fromCore(p), {0, 0, 1}), ref::V3{0, 0, -1}), 1e-15);
  EXPECT_THROW(quatShortestArc(Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(2, 0, 0)), InvalidInput);
  EXPECT_THROW(quatShortestArc(Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0)), InvalidInput);
  EXPECT_THROW(quatShortestArc(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(std::nan(""), 0, 0)), InvalidInput);
}
