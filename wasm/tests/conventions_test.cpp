// One test per claim of conventions.hpp / docs/conventions.md, against the reference maths.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

namespace {
const ref::V3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
}

TEST(Conventions, Claim1_FramesAreRightHanded) {
  // x × y = z, and the quarter turn about z takes x to y (not to −y).
  EXPECT_LT(ref::maxDiff(ref::fromCore(glm::cross(Vec3(1, 0, 0), Vec3(0, 1, 0))), ez), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::apply(ref::fromCore(rotationZ(kPi / 2)), ex), ey), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::apply(ref::fromCore(rotationX(kPi / 2)), ey), ez), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::apply(ref::fromCore(rotationY(kPi / 2)), ez), ex), 1e-15);
}

TEST(Conventions, Claim2_ColumnVectorsActiveRotations) {
  // v' = R v moves the vector: the columns of R are the images of the basis vectors.
  const Mat3 R = rotationZ(0.3);
  const Vec3 v(1, 2, 3);
  const Vec3 moved = R * v;  // GLM's m * v is the column-vector product
  EXPECT_LT(ref::maxDiff(ref::fromCore(moved), ref::rotateRodrigues(ez, 0.3, {1, 2, 3})), 1e-15);
}

TEST(Conventions, Claim3_RadiansAndCounterClockwise) {
  EXPECT_LT(ref::maxDiff(ref::fromCore(rotationX(kPi)), ref::Rx(kPi)), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(rotationY(1.0)), ref::Ry(1.0)), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(rotationZ(-2.0)), ref::Rz(-2.0)), 1e-15);
  // 90 (degrees) is not a quarter turn: the API takes radians.
  EXPECT_GT(ref::maxDiff(ref::fromCore(rotationZ(90)), ref::Rz(kPi / 2)), 0.1);
}

TEST(Conventions, Claim4_HamiltonScalarFirst) {
  const Quat i = quat(0, 1, 0, 0), j = quat(0, 0, 1, 0), k = quat(0, 0, 0, 1);
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(quatMultiply(i, j)), {0, 0, 0, 1}), 1e-15);
  EXPECT_EQ(quatMultiply(i, j).z, 1.0);                    // i j = k
  EXPECT_EQ(quatMultiply(j, i).z, -1.0);                   // j i = −k
  EXPECT_EQ(quatMultiply(i, i).w, -1.0);                   // i² = −1
  EXPECT_EQ(quatMultiply(quatMultiply(i, j), k).w, -1.0);  // i j k = −1
  // [cos θ/2, sin θ/2 u], with w stored first.
  const Quat q = quatFromAxisAngle(Vec3(0, 0, 1), kPi / 3);
  EXPECT_NEAR(q.w, std::cos(kPi / 6), 1e-15);
  EXPECT_NEAR(q.z, std::sin(kPi / 6), 1e-15);
  // p' = q p q* agrees with R p; −q gives the same matrix.
  EXPECT_LT(ref::maxDiff(ref::fromCore(quatRotate(q, Vec3(1, 0, 0))), ref::qrotate(ref::fromCore(q), ex)),
            1e-15);
  const Quat minus = quat(-q.w, -q.x, -q.y, -q.z);
  EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromQuat(minus)), ref::fromCore(matrixFromQuat(q))), 1e-15);
}

TEST(Conventions, Claim5_CompositionOrder) {
  const Quat q1 = quatFromAxisAngle(Vec3(1, 0, 0), kPi / 2), q2 = quatFromAxisAngle(Vec3(0, 1, 0), kPi / 2);
  const Vec3 p(0.3, -1.2, 2.0);
  // q2 q1: q1 first, then q2.
  const Vec3 stepwise = quatRotate(q2, quatRotate(q1, p));
  EXPECT_LT(glm::length(quatRotate(quatMultiply(q2, q1), p) - stepwise), 1e-14);
  EXPECT_GT(glm::length(quatRotate(quatMultiply(q1, q2), p) - stepwise), 0.1);
  // The same order as matrices: R(q2 q1) = R2 R1.
  const ref::M3 r2r1 = ref::mul(ref::Ry(kPi / 2), ref::Rx(kPi / 2));
  EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromQuat(quatMultiply(q2, q1))), r2r1), 1e-15);
}

TEST(Conventions, Claim6_RowMajorAcrossTheBoundary) {
  const Array9 m = toRowMajor(rotationZ(0.4));
  EXPECT_NEAR(m[1], -std::sin(0.4), 1e-16);  // row 0, column 1
  EXPECT_NEAR(m[3], std::sin(0.4), 1e-16);   // row 1, column 0
  EXPECT_EQ(m[8], 1.0);
  const Mat3 back = fromRowMajor(m);
  EXPECT_EQ(ref::maxDiff(ref::fromCore(back), ref::fromCore(rotationZ(0.4))), 0.0);
}

TEST(Conventions, Claim7_FrameMatrixColumnsAreFrame1Axes) {
  ref::Random rng(7);
  const ref::M3 R = ref::matrixOfQuat(rng.quaternion());
  const ref::V3 i1{R[0][0], R[1][0], R[2][0]}, j1{R[0][1], R[1][1], R[2][1]}, k1{R[0][2], R[1][2], R[2][2]};
  const Mat3 R01 = matrixFromFrameAxes(ref::toCore(i1), ref::toCore(j1), ref::toCore(k1));
  // p⁰ = p¹x i1 + p¹y j1 + p¹z k1 = ⁰R₁ p¹.
  const ref::V3 p1{0.5, -2, 1.25};
  ref::V3 p0;
  for (int r = 0; r < 3; ++r) p0[r] = p1[0] * i1[r] + p1[1] * j1[r] + p1[2] * k1[r];
  EXPECT_LT(ref::maxDiff(ref::fromCore(R01 * ref::toCore(p1)), p0), 1e-14);
  // Cosine form: entry (r, c) = (axis c of frame 1) · (axis r of frame 0).
  const ref::V3 axes1[3] = {i1, j1, k1};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(R01[c][r], axes1[c][r], 1e-15);
  // ¹R₀ = ⁰R₁ᵀ maps back; the slide's matrix (rows i1, j1, k1) is this transpose.
  EXPECT_LT(ref::maxDiff(ref::fromCore(glm::transpose(R01) * R01), ref::fromCore(Mat3(1.0))), 1e-14);
  const Mat3 slide(Vec3(i1[0], j1[0], k1[0]), Vec3(i1[1], j1[1], k1[1]), Vec3(i1[2], j1[2], k1[2]));
  EXPECT_LT(ref::maxDiff(ref::fromCore(slide), ref::fromCore(glm::transpose(R01))), 1e-15);
}

TEST(Conventions, Claim8_IntrinsicExtrinsicAndRollPitchYaw) {
  const Vec3 a(0.3, -0.7, 1.1);
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    const ref::V3 av{a.x, a.y, a.z};
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(s, EulerKind::Intrinsic, a)),
                           ref::eulerMatrix(name, true, av)),
              1e-15)
        << name;
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(s, EulerKind::Extrinsic, a)),
                           ref::eulerMatrix(name, false, av)),
              1e-15)
        << name;
    // Intrinsic: each rotation about the axis as moved by the previous ones.
    ref::M3 moving = ref::Raxis(name[0], a.x);
    for (int step = 1; step < 3; ++step) {
      ref::V3 e{0, 0, 0};
      e[name[step] - 'X'] = 1;
      const ref::V3 movedAxis = ref::apply(moving, e);
      moving = ref::mul(ref::matrixAxisAngle(movedAxis, step == 1 ? a.y : a.z), moving);
    }
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(s, EulerKind::Intrinsic, a)), moving), 1e-14)
        << name;
    // Intrinsic ABC (a, b, c) = extrinsic CBA (c, b, a).
    const std::string rev{name[2], name[1], name[0]};
    EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(s, EulerKind::Intrinsic, a)),
                           ref::fromCore(matrixFromEuler(parseEulerSequence(rev), EulerKind::Extrinsic,
                                                         Vec3(a.z, a.y, a.x)))),
              1e-15)
        << name;
  }
  // Roll–pitch–yaw: R_xyz(Φ, Θ, Ψ) = Rz(Φ) Ry(Θ) Rx(Ψ).
  const double Phi = 0.4, Theta = -0.2, Psi = 1.3;
  const ref::M3 rpy = ref::mul(ref::mul(ref::Rz(Phi), ref::Ry(Theta)), ref::Rx(Psi));
  EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(parseEulerSequence("XYZ"), EulerKind::Extrinsic,
                                                       Vec3(Psi, Theta, Phi))),
                         rpy),
            1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(matrixFromEuler(parseEulerSequence("ZYX"), EulerKind::Intrinsic,
                                                       Vec3(Phi, Theta, Psi))),
                         rpy),
            1e-15);
}

TEST(Conventions, Claim9_RangesAndTheLockConvention) {
  ref::Random rng(9);
  for (int n = 0; n < 500; ++n) {
    const Mat3 m = ref::toCore(ref::matrixOfQuat(rng.quaternion()));
    for (const std::string& name : ref::allSequences()) {
      const EulerSequence s = parseEulerSequence(name);
      const EulerAngles e = eulerFromMatrix(s, EulerKind::Intrinsic, m);
      if (s.isProperEuler()) {
        EXPECT_GE(e.angles.y, 0.0);
        EXPECT_LE(e.angles.y, kPi);
      } else {
        EXPECT_GE(e.angles.y, -kPi / 2);
        EXPECT_LE(e.angles.y, kPi / 2);
      }
      for (double x : {e.angles.x, e.angles.z}) {
        EXPECT_GT(x, -kPi);
        EXPECT_LE(x, kPi);
      }
    }
  }
  // At the lock the last intrinsic angle is 0 and the first carries the sum (ZYZ, θ = 0: φ + ψ).
  const EulerSequence zyz = parseEulerSequence("ZYZ");
  const EulerAngles e =
      eulerFromMatrix(zyz, EulerKind::Intrinsic, ref::toCore(ref::mul(ref::Rz(0.5), ref::Rz(0.25))));
  EXPECT_TRUE(e.gimbalLock);
  EXPECT_NEAR(e.angles.x, 0.75, 1e-15);
  EXPECT_EQ(e.angles.y, 0.0);
  EXPECT_EQ(e.angles.z, 0.0);
  // For the extrinsic kind it is the first angle (the same rotation of the intrinsic product).
  const EulerAngles x = eulerFromMatrix(zyz, EulerKind::Extrinsic, ref::toCore(ref::Rz(0.75)));
  EXPECT_TRUE(x.gimbalLock);
  EXPECT_EQ(x.angles.x, 0.0);
  EXPECT_NEAR(x.angles.z, 0.75, 1e-15);
}
