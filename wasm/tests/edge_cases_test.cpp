// Edge cases and the lecture's errata, each shown failing with the slide's formula and passing
// with the core's.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

TEST(EdgeCases, SmallAnglesKeepTheirDigits) {
  const ref::V3 u = {0.6, 0.0, 0.8};
  for (double t : {1e-8, 1e-12, 3e-15}) {
    const AxisAngle aa = axisAngleFromMatrix(ref::toCore(ref::matrixAxisAngle(u, t)));
    // The matrix itself holds the angle to about 1e-16 absolute.
    EXPECT_NEAR(aa.angle, t, 2e-16) << t;
    const AxisAngle fromQ = axisAngleFromQuat(ref::toCore(ref::qaxis(u, t)));
    EXPECT_NEAR(fromQ.angle, t, t * 1e-10) << t;
    EXPECT_LT(ref::maxDiff(ref::fromCore(fromQ.axis), u), 1e-9) << t;
    const Vec3 v = rotationVectorFromQuat(ref::toCore(ref::qaxis(u, t)));
    EXPECT_NEAR(glm::length(v), t, t * 1e-10);
  }
}

TEST(EdgeCases, NearHalfTurnKeepsItsDigits) {
  const double s = 1 / std::sqrt(3.0);
  const ref::V3 u = {s, s, -s};
  for (double t : {ref::kPi - 1e-9, ref::kPi - 1e-6, ref::kPi}) {
    const ref::M3 R = ref::matrixAxisAngle(u, t);
    const AxisAngle aa = axisAngleFromMatrix(ref::toCore(R));
    EXPECT_NEAR(aa.angle, t, 1e-12);
    // At π the axis is only defined up to sign.
    EXPECT_LT(std::min(ref::maxDiff(ref::fromCore(aa.axis), u), ref::maxDiff(ref::fromCore(-aa.axis), u)),
              1e-7);
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromAxisAngle(aa.axis, aa.angle)), R), 1e-14);
  }
}

TEST(Errata, SlideQuaternionFromMatrixFormulaIsWrongTheCoreIsRight) {
  // NOTES.md: q = (0.8, 0.2, 0.5, 0.265): the slide's w = sqrt((1 + m11² + m22² + m33²)/4) gives 0.692.
  const ref::Q4 q = {0.8, 0.2, 0.5, 0.265};
  const ref::M3 R = ref::matrixOfQuat(q);
  const double slideW = std::sqrt((1 + R[0][0] * R[0][0] + R[1][1] * R[1][1] + R[2][2] * R[2][2]) / 4);
  EXPECT_NEAR(slideW, 0.692, 1e-3);
  const double n = std::sqrt(0.8 * 0.8 + 0.2 * 0.2 + 0.5 * 0.5 + 0.265 * 0.265);
  EXPECT_NEAR(quatFromMatrix(ref::toCore(ref::matrixOfQuat({0.8 / n, 0.2 / n, 0.5 / n, 0.265 / n}))).w,
              0.8 / n, 1e-14);
  // At 180° the slide divides by 4w = 0; the core is exact.
  const Quat half = quatFromMatrix(ref::toCore(ref::Rx(ref::kPi)));
  EXPECT_NEAR(std::abs(half.x), 1.0, 1e-15);
  EXPECT_TRUE(std::isfinite(half.y) && std::isfinite(half.z));
}

TEST(Errata, SlideAngleFromQuaternionFailsForNegativeW) {
  // 270° about z: the slide's θ = acos(w² − |v|²) with u = v/|v| says 90° about +z.
  const ref::Q4 q = ref::qaxis({0, 0, 1}, 1.5 * ref::kPi);
  ASSERT_LT(q[0], 0.0);
  const double slideTheta = std::acos(q[0] * q[0] - q[3] * q[3]);
  EXPECT_NEAR(slideTheta, ref::kPi / 2, 1e-12);
  EXPECT_GT(ref::maxDiff(ref::matrixAxisAngle({0, 0, 1}, slideTheta), ref::matrixOfQuat(q)), 1.0);
  // The core: 90° about −z, which is the same rotation as 270° about +z.
  const AxisAngle aa = axisAngleFromQuat(ref::toCore(q));
  EXPECT_NEAR(aa.angle, ref::kPi / 2, 1e-15);
  EXPECT_NEAR(aa.axis.z, -1.0, 1e-15);
  EXPECT_LT(ref::maxDiff(ref::matrixAxisAngle(ref::fromCore(aa.axis), aa.angle), ref::matrixOfQuat(q)),
            1e-15);
}

TEST(Errata, GlmAngleAxisWantsAUnitAxis) {
  // The slide feeds (1, 1, 0) to glm::angleAxis: the result has norm sqrt(1.5) and scales vectors.
  const glm::dquat slide = glm::angleAxis(ref::kPi / 2, glm::dvec3(1, 1, 0));
  EXPECT_NEAR(std::sqrt(slide.w * slide.w + slide.x * slide.x + slide.y * slide.y + slide.z * slide.z),
              std::sqrt(1.5), 1e-15);
  const Quat ours = quatFromAxisAngle(Vec3(1, 1, 0), ref::kPi / 2);
  EXPECT_NEAR(quatNorm(ours), 1.0, 1e-15);
}

TEST(Errata, UniquenessHoldsForEveryIntegerK) {
  const Vec3 u(0, 0.6, 0.8);
  for (int k = -3; k <= 3; ++k) {
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromAxisAngle(u, 0.7 + 2 * k * ref::kPi)),
                           ref::fromCore(matrixFromAxisAngle(u, 0.7))),
              1e-14)
        << k;
  }
  EXPECT_LT(
      ref::maxDiff(ref::fromCore(matrixFromAxisAngle(-u, -0.7)), ref::fromCore(matrixFromAxisAngle(u, 0.7))),
      1e-15);
}

TEST(GimbalLock, ExactLockIsDetectedAndReconstructs) {
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    const double middles[2] = {s.isProperEuler() ? 0.0 : ref::kPi / 2,
                               s.isProperEuler() ? ref::kPi : -ref::kPi / 2};
    for (double b : middles) {
      for (bool intrinsic : {true, false}) {
        const ref::V3 a = {0.4, b, -1.1};
        const ref::M3 R = ref::eulerMatrix(name, intrinsic, a);
        const EulerAngles e =
            eulerFromMatrix(s, intrinsic ? EulerKind::Intrinsic : EulerKind::Extrinsic, ref::toCore(R));
        EXPECT_TRUE(e.gimbalLock) << name << " b=" << b;
        EXPECT_EQ(intrinsic ? e.angles.z : e.angles.x, 0.0) << name;
        EXPECT_LT(ref::maxDiff(ref::eulerMatrix(name, intrinsic, ref::fromCore(e.angles)), R), 1e-14) << name;
      }
    }
  }
}

TEST(GimbalLock, OneHundredMillionthFromTheLockIsNotLockedAndStillExact) {
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    const double b = (s.isProperEuler() ? 0.0 : ref::kPi / 2) + (s.isProperEuler() ? 1e-8 : -1e-8);
    const ref::V3 a = {0.4, b, -1.1};
    const ref::M3 R = ref::eulerMatrix(name, true, a);
    const EulerAngles e = eulerFromMatrix(s, EulerKind::Intrinsic, ref::toCore(R));
    EXPECT_FALSE(e.gimbalLock) << name;
    EXPECT_LT(ref::maxDiff(ref::eulerMatrix(name, true, ref::fromCore(e.angles)), R), 1e-14) << name;
  }
}

TEST(GimbalLock, ZyzAtThetaZeroCollapsesToRzOfTheSum) {
  // Slide "Gimbal Lock : exemple": Rz(φ) Ry(0) Rz(ψ) = Rz(φ + ψ); φ and ψ do the same thing.
  const EulerSequence zyz = parseEulerSequence("ZYZ");
  const Mat3 a = matrixFromEuler(zyz, EulerKind::Intrinsic, Vec3(0.3, 0.0, 0.5));
  const Mat3 b = matrixFromEuler(zyz, EulerKind::Intrinsic, Vec3(0.6, 0.0, 0.2));
  EXPECT_LT(ref::maxDiff(ref::fromCore(a), ref::Rz(0.8)), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(b), ref::Rz(0.8)), 1e-15);
}

TEST(EulerOrder, RyRxIsNotRxRy) {
  // Slide "Attention : Euler Rxyz <> Ryxz".
  const Mat3 yx = rotationY(ref::kPi / 2) * rotationX(ref::kPi / 2);
  const Mat3 xy = rotationX(ref::kPi / 2) * rotationY(ref::kPi / 2);
  EXPECT_GT(ref::maxDiff(ref::fromCore(yx), ref::fromCore(xy)), 0.9);
  EXPECT_LT(ref::maxDiff(ref::fromCore(yx), {{{0, 1, 0}, {0, 0, -1}, {-1, 0, 0}}}), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(xy), {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}}), 1e-15);
}
