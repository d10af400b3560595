// Bad input: every function throws rot::InvalidInput with a message that says what was wrong.
#include <gtest/gtest.h>

#include <limits>

#include "reference.hpp"

using namespace rot;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

template <typename F>
std::string messageOf(F f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no exception)";
}
}  // namespace

TEST(BadInput, EachGivesAMessageThatSaysWhatWasWrong) {
  EXPECT_EQ(messageOf([] { rotationX(kNaN); }), "angle must be a finite number, got NaN");
  EXPECT_EQ(messageOf([] { quatFromAxisAngle(Vec3(0, 0, 0), 1); }), "axis must be a non-zero vector");
  EXPECT_EQ(messageOf([] { matrixFromAxisAngle(Vec3(kInf, 0, 0), 1); }),
            "axis[0] must be a finite number, got Infinity");
  EXPECT_EQ(messageOf([] { quatNormalize(quat(0, 0, 0, 0)); }), "q must be a non-zero quaternion");
  EXPECT_EQ(messageOf([] { quatInverse(quat(0, 0, 0, 0)); }), "q must be a non-zero quaternion");
  EXPECT_NE(messageOf([] { quatRotate(quat(2, 0, 0, 0), Vec3(1, 0, 0)); }).find("must be a unit quaternion"),
            std::string::npos);
  EXPECT_NE(messageOf([] { parseEulerSequence("XXY"); }).find("unknown Euler sequence \"XXY\""),
            std::string::npos);
  EXPECT_NE(messageOf([] { parseEulerSequence("ZYZZ"); }).find("use one of XYX"), std::string::npos);
  EXPECT_NE(messageOf([] { parseEulerKind("moving"); }).find("\"intrinsic\" or \"extrinsic\""),
            std::string::npos);
  const Mat3 shear = fromRowMajor({1, 0.5, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_NE(messageOf([&] { quatFromMatrix(shear); }).find("is not a rotation"), std::string::npos);
  EXPECT_NE(messageOf([&] {
              eulerFromMatrix(parseEulerSequence("ZYZ"), EulerKind::Intrinsic, shear);
            }).find("is not a rotation"),
            std::string::npos);
  EXPECT_NE(messageOf([] { nearestRotation(Mat3(0.0)); }).find("singular"), std::string::npos);
  EXPECT_NE(messageOf([] { gibbsVectorFromQuat(quat(0, 1, 0, 0)); }).find("infinite"), std::string::npos);
  EXPECT_NE(
      messageOf([] { slerp(quat(1, 0, 0, 0), quat(1, 0, 0, 0), 0.5, Path::Long); }).find("no unique path"),
      std::string::npos);
  EXPECT_NE(messageOf([] { dualQuatBlend({}, {}); }).find("at least one"), std::string::npos);
  EXPECT_NE(messageOf([] { compositionDrift(Vec3(1, 0, 0), 0.1, 0); }).find("steps"), std::string::npos);
  EXPECT_NE(messageOf([] { parseInterpolationMethod("cubic"); }).find("unknown interpolation method"),
            std::string::npos);
  EXPECT_NE(messageOf([] {
              rotationDefect(fromRowMajor({1, 0, 0, 0, kNaN, 0, 0, 0, 1}), 1e-6);
            }).find("row 2, column 2"),
            std::string::npos);
}

TEST(BadInput, TheCoreKeepsWorkingAfterAnError) {
  EXPECT_THROW(quatNormalize(quat(0, 0, 0, 0)), InvalidInput);
  EXPECT_NEAR(quatNorm(quatNormalize(quat(3, 0, 4, 0))), 1.0, 1e-15);
}
