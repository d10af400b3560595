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
  for (double x : {DBL_MIN, std::numeric_limits<double>::denorm_min(), 1e-310, 4.5e-320, 2.5e-308, DBL_MAX,
                   1e308, 1e-300}) {
    const std::string text = printed(x);
    const rot::NumberReading r = rot::readNumber(text);
    ASSERT_TRUE(r.ok) << text;
    const double expected = std::strtod(text.c_str(), nullptr);
    const double ulp = std::nextafter(expected, INFINITY) - expected;
    EXPECT_LE(std::abs(r.value - expected), 4 * ulp) << text << " read as " << printed(r.value);
  }
}

}  // namespace
