// Rotation about a point, dual quaternions, matrix normalization and drift.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

TEST(RotationAboutAPoint, FixesThePointAndRotatesTheRest) {
  const Quat q = quatFromAxisAngle(Vec3(0, 0, 1), ref::kPi / 2);
  const Vec3 c(1, 1, 0);
  EXPECT_LT(glm::length(rotateAboutPoint(q, c, c) - c), 1e-15);
  // (2, 1, 0) is one unit along x from c: a quarter turn takes it to one unit along y.
  EXPECT_LT(glm::length(rotateAboutPoint(q, c, Vec3(2, 1, 3)) - Vec3(1, 2, 3)), 1e-15);
}

TEST(DualQuaternions, TransformAndComposeLikeRigidMotions) {
  ref::Random rng(13);
  for (int n = 0; n < 500; ++n) {
    const ref::Q4 qa = rng.quaternion(), qb = rng.quaternion();
    const ref::V3 ta = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const ref::V3 tb = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const ref::V3 p = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const DualQuat a = dualQuatFromRotationTranslation(ref::toCore(qa), ref::toCore(ta));
    const DualQuat b = dualQuatFromRotationTranslation(ref::toCore(qb), ref::toCore(tb));
    // x ↦ R x + t, computed with matrices.
    auto motion = [](const ref::Q4& q, const ref::V3& t, const ref::V3& x) {
      ref::V3 r = ref::apply(ref::matrixOfQuat(q), x);
      for (int i = 0; i < 3; ++i) r[i] += t[i];
      return r;
    };
    EXPECT_LT(ref::maxDiff(ref::fromCore(dualQuatTransformPoint(a, ref::toCore(p))), motion(qa, ta, p)),
              1e-13);
    EXPECT_LT(ref::maxDiff(ref::fromCore(dualQuatTranslation(a)), ta), 1e-14);
    // a b: b first, then a.
    EXPECT_LT(ref::maxDiff(ref::fromCore(dualQuatTransformPoint(dualQuatMultiply(a, b), ref::toCore(p))),
                           motion(qa, ta, motion(qb, tb, p))),
              1e-12);
  }
}

TEST(DualQuaternions, BlendingAlignsSignsAndInterpolatesTheMotion) {
  const Quat q0 = quat(1, 0, 0, 0), q1 = quatFromAxisAngle(Vec3(0, 0, 1), ref::kPi / 2);
  const DualQuat a = dualQuatFromRotationTranslation(q0, Vec3(0, 0, 0));
  const DualQuat b = dualQuatFromRotationTranslation(q1, Vec3(2, 0, 0));
  const DualQuat bNeg = {quat(-b.real.w, -b.real.x, -b.real.y, -b.real.z),
                         quat(-b.dual.w, -b.dual.x, -b.dual.y, -b.dual.z)};
  const DualQuat mid = dualQuatBlend({a, b}, {0.5, 0.5});
  const DualQuat midNeg = dualQuatBlend({a, bNeg}, {0.5, 0.5});
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(mid.real), ref::fromCore(midNeg.real)), 1e-15);
  EXPECT_LT(glm::length(dualQuatTranslation(mid) - dualQuatTranslation(midNeg)), 1e-15);
  // Halfway: rotation by 45° about z; the result is a unit dual quaternion (r·d = 0).
  EXPECT_NEAR(geodesicAngle(mid.real, quatFromAxisAngle(Vec3(0, 0, 1), ref::kPi / 4)), 0, 1e-7);
  EXPECT_NEAR(
      mid.real.w * mid.dual.w + mid.real.x * mid.dual.x + mid.real.y * mid.dual.y + mid.real.z * mid.dual.z,
      0, 1e-15);
  // Weights (1, 0) give the first motion back.
  const DualQuat first = dualQuatBlend({a, b}, {1, 0});
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(first.real), ref::fromCore(a.real)), 1e-15);
}

TEST(Normalization, NearestRotationIsThePolarFactorAndTheSlideFormIsNot) {
  ref::Random rng(17);
  for (int n = 0; n < 300; ++n) {
    const ref::M3 R = ref::matrixOfQuat(rng.quaternion());
    ref::M3 noisy = R;
    for (auto& row : noisy)
      for (double& x : row) x += rng.uniform(-1e-2, 1e-2);
    const Mat3 fixed = nearestRotation(ref::toCore(noisy));
    EXPECT_TRUE(rotationDefect(fixed, 1e-13).isRotation);
    // The polar factor U satisfies noisy = U S with S = Uᵀ noisy symmetric positive definite.
    const ref::M3 S = ref::mul(ref::transpose(ref::fromCore(fixed)), noisy);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(S[i][j], S[j][i], 1e-13);
    EXPECT_GT(S[0][0], 0);
    // Nearest: no worse than the original rotation R it was perturbed from.
    auto frob = [](const ref::M3& a, const ref::M3& b) {
      double s = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s += (a[i][j] - b[i][j]) * (a[i][j] - b[i][j]);
      return std::sqrt(s);
    };
    EXPECT_LE(frob(ref::fromCore(fixed), noisy), frob(R, noisy) + 1e-15);
    // The slide's R (RᵀR)^(1/2) stays far from orthogonal (NOTES.md: about 3e-2).
    EXPECT_GT(rotationDefect(slideNormalization(ref::toCore(noisy)), 1e-6).orthogonality, 1e-3);
  }
}

TEST(Normalization, NearestRotationOfAReflectionIsARotation) {
  const Mat3 reflection = fromRowMajor({1, 0, 0, 0, 1, 0, 0, 0, -1.01});
  const Mat3 r = nearestRotation(reflection);
  EXPECT_TRUE(rotationDefect(r, 1e-13).isRotation);
}

TEST(Normalization, DoubleDriftsFarLessThanFloat) {
  const DriftReport d = compositionDrift(Vec3(1, 2, 3), 1e-3, 100000);
  EXPECT_GT(d.floatMatrixDefect, 1000 * d.doubleMatrixDefect);
  EXPECT_GT(d.floatQuatNormError, 1000 * d.doubleQuatNormError);
  EXPECT_LT(d.doubleMatrixDefect, 1e-9);
  EXPECT_LT(d.doubleQuatAngleError, 1e-9);
  EXPECT_GT(d.floatQuatAngleError, d.doubleQuatAngleError);
}
