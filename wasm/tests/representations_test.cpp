// The property suite (after Sophus's): every representation and conversion, over the tricky
// fixtures and 2000 seeded random rotations, each checked against the reference maths.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

namespace {
const std::vector<ref::Fixture>& rotations() {
  static const std::vector<ref::Fixture> all = ref::propertyRotations(2000);
  return all;
}
}  // namespace

TEST(Representations, MatrixOfQuaternionIsARotationAndMatchesConjugation) {
  for (const auto& f : rotations()) {
    const Mat3 R = matrixFromQuat(ref::toCore(f.q));
    EXPECT_LT(ref::maxDiff(ref::fromCore(R), ref::matrixOfQuat(f.q)), 1e-15) << f.name;
    const RotationDefect d = rotationDefect(R, 1e-14);
    EXPECT_TRUE(d.isRotation) << f.name << " defect " << d.orthogonality << " det " << d.determinant;
  }
}

TEST(Representations, QuaternionFromMatrixRoundTripsUpToSign) {
  for (const auto& f : rotations()) {
    const Quat q = quatFromMatrix(ref::toCore(ref::matrixOfQuat(f.q)));
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(q), f.q), 1e-14) << f.name;
    EXPECT_GE(q.w, 0.0) << f.name;
  }
}

TEST(Representations, AxisAngleRoundTripsAndRodriguesMatchesTheVectorForm) {
  for (const auto& f : rotations()) {
    const AxisAngle aa = axisAngleFromQuat(ref::toCore(f.q));
    EXPECT_GE(aa.angle, 0.0);
    EXPECT_LE(aa.angle, ref::kPi);
    EXPECT_NEAR(glm::length(aa.axis), 1.0, 1e-15) << f.name;
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatFromAxisAngle(aa.axis, aa.angle)), f.q), 1e-14) << f.name;
    const ref::M3 expected = ref::matrixAxisAngle(ref::fromCore(aa.axis), aa.angle);
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromAxisAngle(aa.axis, aa.angle)), expected), 1e-14) << f.name;
    EXPECT_LT(ref::maxDiff(expected, ref::matrixOfQuat(f.q)), 1e-14) << f.name;
    const AxisAngle fromM = axisAngleFromMatrix(ref::toCore(expected));
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatFromAxisAngle(fromM.axis, fromM.angle)), f.q), 1e-13)
        << f.name;
  }
}

TEST(Representations, RotationVectorRoundTrips) {
  for (const auto& f : rotations()) {
    const Vec3 v = rotationVectorFromQuat(ref::toCore(f.q));
    EXPECT_LE(glm::length(v), ref::kPi + 1e-15);
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromRotationVector(v)), ref::matrixOfQuat(f.q)), 1e-14)
        << f.name;
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatFromRotationVector(v)), f.q), 1e-14) << f.name;
    const Vec3 vm = rotationVectorFromMatrix(ref::toCore(ref::matrixOfQuat(f.q)));
    // Near π, v and −v are the same rotation: compare the rotations they build.
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromRotationVector(vm)), ref::matrixOfQuat(f.q)), 1e-13)
        << f.name;
  }
}

TEST(Representations, GibbsAndModifiedRodriguesRoundTrip) {
  for (const auto& f : rotations()) {
    const Quat q = ref::toCore(f.q);
    const AxisAngle aa = axisAngleFromQuat(q);
    const Vec3 p = mrpFromQuat(q);
    EXPECT_LT(glm::length(p - std::tan(aa.angle / 4) * aa.axis), 1e-13) << f.name;
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatFromMrp(p)), f.q), 1e-14) << f.name;
    if (aa.angle > ref::kPi - 1e-6) continue;  // tan(θ/2) blows up at π
    const Vec3 g = gibbsVectorFromQuat(q);
    EXPECT_LT(glm::length(g - std::tan(aa.angle / 2) * aa.axis), 1e-9 * (1 + glm::length(g))) << f.name;
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatFromGibbsVector(g)), f.q), 1e-14) << f.name;
  }
}

TEST(Representations, QuaternionRotationMatchesFullHamiltonProducts) {
  ref::Random rng(3);
  for (const auto& f : rotations()) {
    const ref::V3 p = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    EXPECT_LT(ref::maxDiff(ref::fromCore(quatRotate(ref::toCore(f.q), ref::toCore(p))), ref::qrotate(f.q, p)),
              1e-14)
        << f.name;
  }
}

TEST(Representations, EulerRoundTripsForAll24SequenceKindPairs) {
  for (const auto& f : rotations()) {
    const ref::M3 R = ref::matrixOfQuat(f.q);
    for (const std::string& name : ref::allSequences()) {
      const EulerSequence seq = parseEulerSequence(name);
      for (bool intrinsic : {true, false}) {
        const EulerKind kind = intrinsic ? EulerKind::Intrinsic : EulerKind::Extrinsic;
        const EulerAngles e = eulerFromMatrix(seq, kind, ref::toCore(R));
        const ref::M3 back = ref::eulerMatrix(name, intrinsic, ref::fromCore(e.angles));
        EXPECT_LT(ref::maxDiff(back, R), 1e-13)
            << f.name << " " << name << (intrinsic ? " intrinsic" : " extrinsic");
        if (!e.gimbalLock) {
          const ref::M3 alt = ref::eulerMatrix(name, intrinsic, ref::fromCore(e.alternative));
          EXPECT_LT(ref::maxDiff(alt, R), 1e-13) << f.name << " " << name << " alternative";
        }
        const Quat q = quatFromEuler(seq, kind, e.angles);
        EXPECT_LT(ref::diffUpToSign(ref::fromCore(q), f.q), 1e-13) << f.name << " " << name;
        const EulerAngles eq = eulerFromQuat(seq, kind, ref::toCore(f.q));
        EXPECT_LT(ref::maxDiff(ref::eulerMatrix(name, intrinsic, ref::fromCore(eq.angles)), R), 1e-13);
      }
    }
  }
}

TEST(Representations, ExpLogPowerAndDoubleCover) {
  for (const auto& f : rotations()) {
    const Quat q = ref::toCore(f.q);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatExp(quatLog(q))), f.q), 1e-14) << f.name;
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatPow(q, 2.0)), ref::qmul(f.q, f.q)), 1e-13) << f.name;
    const Quat half = quatPow(q, 0.5);
    EXPECT_LT(ref::diffUpToSign(ref::qmul(ref::fromCore(half), ref::fromCore(half)), f.q), 1e-13) << f.name;
    const Quat minus = quat(-q.w, -q.x, -q.y, -q.z);
    EXPECT_NEAR(geodesicAngle(q, minus), 0.0, 1e-7) << f.name;  // atan2 of a rounding-size vector
    EXPECT_NEAR(geodesicAngle(quat(1, 0, 0, 0), q), axisAngleFromQuat(q).angle, 1e-12) << f.name;
  }
}

TEST(Representations, GeodesicAngleIsTheAngleOfTheRelativeRotation) {
  ref::Random rng(11);
  for (int n = 0; n < 1000; ++n) {
    const ref::Q4 a = rng.quaternion();
    const ref::V3 u = rng.unitVector();
    const double t = rng.uniform(0, ref::kPi);
    const ref::Q4 b = ref::qmul(a, ref::qaxis(u, t));
    EXPECT_NEAR(geodesicAngle(ref::toCore(a), ref::toCore(b)), t, 1e-12);
    const ref::Q4 minusB = {-b[0], -b[1], -b[2], -b[3]};
    EXPECT_NEAR(geodesicAngle(ref::toCore(a), ref::toCore(minusB)), t, 1e-12);
  }
}
