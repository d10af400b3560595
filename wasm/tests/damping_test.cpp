// "Turn towards a target": the factor 1 − e^{−k dt}, and the frame-rate independence it buys (the same
// remaining angle Ω₀ e^{−kT} at 30 and 144 frames per second), which the naive factor k·dt lacks.
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"

using namespace rot;

TEST(Damping, FactorIsOneMinusExpAndPreciseForSmallSteps) {
  for (double k : {0.0, 0.5, 3.0, 40.0})
    for (double dt : {0.0, 1.0 / 144, 1.0 / 30, 0.5})
      EXPECT_NEAR(dampedSlerpFactor(k, dt), 1 - std::exp(-k * dt), 1e-15);
  // 1 − exp(−x) for x = 1e-12 keeps about 4 digits; expm1 keeps all: x − x²/2.
  EXPECT_NEAR(dampedSlerpFactor(1e-6, 1e-6) / 1e-12, 1 - 0.5e-12, 1e-15);
  EXPECT_THROW(dampedSlerpFactor(-1, 0.1), InvalidInput);
  EXPECT_THROW(dampedSlerpFactor(1, -0.1), InvalidInput);
  EXPECT_THROW(dampedSlerpFactor(std::nan(""), 0.1), InvalidInput);
}

TEST(Damping, SameTimeSamePlaceAtEveryFrameRate) {
  const Quat from = quatFromAxisAngle(Vec3(1, 2, 2), 0.4), target = quatFromAxisAngle(Vec3(0, -1, 3), 2.6);
  const double omega0 = geodesicAngle(from, target), k = 3;
  const std::vector<Quat> at30 = turnTowards(from, target, k, 1.0 / 30, 30, false);
  const std::vector<Quat> at144 = turnTowards(from, target, k, 1.0 / 144, 144, false);
  ASSERT_EQ(at30.size(), 30u);
  ASSERT_EQ(at144.size(), 144u);
  // After one second both are Ω₀ e^{−k} from the target, at the same orientation.
  EXPECT_NEAR(geodesicAngle(at30.back(), target), omega0 * std::exp(-k), 1e-12);
  EXPECT_NEAR(geodesicAngle(at144.back(), target), omega0 * std::exp(-k), 1e-12);
  EXPECT_LT(geodesicAngle(at30.back(), at144.back()), 1e-12);
  // At every frame of the 30 fps run, the remaining angle is Ω₀ e^{−k t}.
  for (int f = 0; f < 30; ++f)
    EXPECT_NEAR(geodesicAngle(at30[f], target), omega0 * std::exp(-k * (f + 1) / 30.0), 1e-12);
  // The naive k·dt: (1 − k dt)^frames, which depends on the frame rate.
  const std::vector<Quat> n30 = turnTowards(from, target, k, 1.0 / 30, 30, true);
  const std::vector<Quat> n144 = turnTowards(from, target, k, 1.0 / 144, 144, true);
  EXPECT_NEAR(geodesicAngle(n30.back(), target), omega0 * std::pow(1 - k / 30, 30), 1e-12);
  EXPECT_NEAR(geodesicAngle(n144.back(), target), omega0 * std::pow(1 - k / 144, 144), 1e-12);
  EXPECT_GT(geodesicAngle(n30.back(), n144.back()), 0.005);
}

TEST(Damping, StaysOnTheGreatArcTowardsTheTarget) {
  const Quat from = quat(1, 0, 0, 0), target = quatFromAxisAngle(Vec3(0, 0, 1), 2.0);
  const std::vector<Quat> frames = turnTowards(from, target, 5, 0.02, 50, false);
  for (const Quat& q : frames) {
    // Rotations about z only: x and y stay 0, w and z on the arc.
    EXPECT_NEAR(q.x, 0, 1e-15);
    EXPECT_NEAR(q.y, 0, 1e-15);
    EXPECT_NEAR(q.w * q.w + q.z * q.z, 1, 1e-14);
  }
  EXPECT_TRUE(turnTowards(from, target, 5, 0.02, 0, false).empty());
  EXPECT_THROW(turnTowards(from, target, 5, 0.02, -1, false), InvalidInput);
  EXPECT_THROW(turnTowards(quat(2, 0, 0, 0), target, 5, 0.02, 3, false), InvalidInput);
}
