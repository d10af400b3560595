// One test per bug the fuzz targets (wasm/fuzz/, docs/fuzzing.md) found, each named after what broke, so the
// fix stays fixed in the plain native suite too. Expected values come from the C library or from the maths
// written here, never from the function under test.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "rot/batch.hpp"
#include "rot/number_reader.hpp"
#include "rot/rot.hpp"

namespace {

std::string printed(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// Found by fuzz_number_reader: 10^scale underflowed to 0 below about 1e-308, so the smallest normal double
// and every subnormal printed in full read as 0.
TEST(FuzzRegressions, TheSmallestDoublesReadAsTheyPrint) {
  for (double x :
       {DBL_MIN, std::numeric_limits<double>::denorm_min(), 1e-310, 4.5e-320, 2.5e-308, 1e99, 1e-300}) {
    const std::string text = printed(x);
    const rot::NumberReading r = rot::readNumber(text);
    ASSERT_TRUE(r.ok) << text;
    const double expected = std::strtod(text.c_str(), nullptr);
    const double ulp = std::nextafter(expected, INFINITY) - expected;
    EXPECT_LE(std::abs(r.value - expected), 4 * ulp) << text << " read as " << printed(r.value);
  }
}

// What the core refuses, the reader refuses too (as "not-finite"), so a typed 1e200 never reaches a kind.
TEST(FuzzRegressions, TheReaderRefusesNumbersPastTheCoresRange) {
  for (const char* text : {"1e200", "1.7976931348623157e308", "-1e101", "10^150"}) {
    const rot::NumberReading r = rot::readNumber(text);
    EXPECT_FALSE(r.ok) << text;
    EXPECT_EQ(r.error, rot::ReadingError::NotFinite) << text;
  }
  EXPECT_TRUE(rot::readNumber("1e99").ok);
}

// Found by fuzz_api: finite numbers near 1e308 overflowed to ±∞ or NaN in products, norms and determinants
// (quatMultiply, quatNormalize, matApply, matDeterminant…); now refused by name past rot::kMaxMagnitude.
TEST(FuzzRegressions, NumbersPastTheCoresRangeAreRefusedByName) {
  const rot::Quat huge = rot::quat(1e308, 1e308, 0, 0);
  EXPECT_THROW(rot::quatMultiply(huge, huge), rot::InvalidInput);
  EXPECT_THROW(rot::quatNormalize(huge), rot::InvalidInput);
  EXPECT_THROW(rot::rotationX(1e101), rot::InvalidInput);
  try {
    rot::quatNorm(huge);
    FAIL() << "quatNorm took 1e308";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
  // the batches refuse what the single-item functions refuse
  const double a[4] = {1e200, 0, 0, 0}, b[4] = {1, 0, 0, 0};
  double out[4];
  EXPECT_THROW(rot::batch::quatMultiply(a, b, out, 1), rot::InvalidInput);
  // at the edge of the range, results are finite: (1e100)² · 4 is far below DBL_MAX
  const rot::Quat edge = rot::quat(1e100, -1e100, 1e100, 1e100);
  const rot::Quat product = rot::quatMultiply(edge, edge);
  for (double x : {product.w, product.x, product.y, product.z}) EXPECT_TRUE(std::isfinite(x));
  EXPECT_DOUBLE_EQ(rot::quatNorm(edge), 2e100);
}

// Found by fuzz_api: quatExp returned ∞ once e^w overflowed (w past about 709.78).
TEST(FuzzRegressions, TheExponentialRefusesWhatOverflows) {
  EXPECT_THROW(rot::quatExp(rot::quat(710, 0, 0, 0)), rot::InvalidInput);
  const rot::Quat q = rot::quatExp(rot::quat(709, 0, 0, 0));
  EXPECT_DOUBLE_EQ(q.w, std::exp(709.0));
}

// Found by fuzz_api: a rank-1 matrix (all nine entries about −7.56) was accepted by nearestRotation, which
// returned a matrix off orthonormal by more than 1e-9. Past the condition number kMaxConditionNumber = 1e6 it
// is refused; a matrix at 1e5 (diag(1, 1, 1e-5) turned) is accepted and gives an orthonormal, proper result.
TEST(FuzzRegressions, NearlySingularMatricesHaveNoNearestRotation) {
  using rot::Mat3;
  Mat3 rank1;  // every entry −7.56 (GLM's Mat3(x) would be x·I)
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) rank1[c][row] = -7.56;
  EXPECT_THROW(rot::nearestRotation(rank1), rot::InvalidInput);
  EXPECT_THROW(rot::slideNormalization(rank1), rot::InvalidInput);
  const Mat3 turn = rot::rotationZ(0.7) * rot::rotationX(-1.1);
  Mat3 squashed(1.0);
  squashed[2][2] = 1e-7;  // condition number 1e7
  EXPECT_THROW(rot::nearestRotation(turn * squashed), rot::InvalidInput);
  squashed[2][2] = 1e-5;  // condition number 1e5
  const Mat3 r = rot::nearestRotation(turn * squashed);
  const Mat3 e = glm::transpose(r) * r - Mat3(1.0);
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) EXPECT_NEAR(e[c][row], 0.0, 1e-12);
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
  // the nearest rotation of turn · diag(1, 1, ε) is the turn itself (its polar factor)
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) EXPECT_NEAR(r[c][row], turn[c][row], 1e-12);
  EXPECT_NO_THROW(rot::slideNormalization(turn * squashed));
}

}  // namespace
