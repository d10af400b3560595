// What every fuzz target shares: turning libFuzzer's bytes into the inputs a caller can send
// (doubles with the hostile ones often: NaN, ±∞, −0, subnormals, 1e308; unit quaternions and rotation
// matrices often enough that the paths behind the checks are reached), and the properties each
// result must have, checked with formulas written here, apart from the core's.
//
// A violated property aborts with a message naming the function, so libFuzzer saves the input.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "rot/types.hpp"

namespace fuzz {

using rot::Array3;
using rot::Array4;
using rot::Array9;

// The numbers and names drawn for the current input, printed with a violation so it reads without a debugger.
inline std::string& trace() {
  static std::string drawn;
  return drawn;
}

[[noreturn]] inline void fail(const std::string& function, const std::string& what) {
  std::fprintf(stderr, "\nPROPERTY VIOLATED in %s: %s\ninputs drawn: %s\n", function.c_str(), what.c_str(),
               trace().c_str());
  std::abort();
}

// A double with all its digits, for messages.
inline std::string exact(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// The doubles that break arithmetic, each a case the core must either take or refuse by name.
inline constexpr double kHostile[] = {std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      -0.0,
                                      0.0,
                                      1e308,
                                      -1e308,
                                      DBL_MAX,
                                      std::numeric_limits<double>::denorm_min(),
                                      -std::numeric_limits<double>::denorm_min(),
                                      DBL_MIN,
                                      1e-300,
                                      1e154,   // its square is near DBL_MAX
                                      1e-162,  // its square underflows
                                      3.141592653589793,
                                      1.0};

// Draws inputs from the fuzzer's bytes and remembers whether any was not finite (then the call must
// refuse: a NaN in is never a number out).
class Inputs {
 public:
  explicit Inputs(const uint8_t* data, size_t size) : fdp_(data, size) { trace().clear(); }

  bool nonFinite = false;  // some double drawn was NaN or infinite
  bool badName = false;    // some name drawn is not one the core knows

  FuzzedDataProvider& provider() { return fdp_; }

  double number() {
    const uint8_t mode = fdp_.ConsumeIntegral<uint8_t>();
    double x;
    if (mode % 8 == 0)
      x = kHostile[(mode / 8) % (sizeof kHostile / sizeof kHostile[0])];
    else if (mode % 8 == 1)
      x = fdp_.ConsumeFloatingPoint<double>();  // anywhere in the doubles
    else
      x = fdp_.ConsumeFloatingPointInRange<double>(-8.0, 8.0);
    nonFinite = nonFinite || !std::isfinite(x);
    note(x);
    return x;
  }

  static void note(double x) { trace() += exact(x) + " "; }
  static void note(const std::string& s) { trace() += "\"" + s + "\" "; }

  Array3 vec() { return {number(), number(), number()}; }

  // Mostly a unit quaternion (sometimes off by about the core's tolerance), else any four numbers.
  Array4 quat() {
    const uint8_t mode = fdp_.ConsumeIntegral<uint8_t>() % 8;
    if (mode >= 6) return {number(), number(), number(), number()};
    Array4 q{};
    for (double& c : q) c = fdp_.ConsumeFloatingPointInRange<double>(-1.0, 1.0);
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 1e-3)) return {1, 0, 0, 0};
    for (double& c : q) c /= n;
    if (mode == 5)
      q[fdp_.ConsumeIntegral<uint8_t>() % 4] += fdp_.ConsumeFloatingPointInRange<double>(-3e-6, 3e-6);
    trace() += "q:";
    for (double c : q) note(c);
    return q;
  }

  // Mostly a rotation matrix (sometimes with one entry moved), else any nine numbers.
  Array9 matrix() {
    const uint8_t mode = fdp_.ConsumeIntegral<uint8_t>() % 8;
    if (mode >= 6) {
      Array9 m{};
      for (double& c : m) c = number();
      return m;
    }
    Array9 m = rotationOfUnitQuat(quat());
    if (mode == 5) m[fdp_.ConsumeIntegral<uint8_t>() % 9] += number() * 1e-6;
    return m;
  }

  // One of `names`, or (sometimes) a short string of the fuzzer's, which the core may not know.
  std::string name(const std::vector<std::string>& names) {
    const uint8_t mode = fdp_.ConsumeIntegral<uint8_t>();
    if (mode < 240) {
      note(names[mode % names.size()]);
      return names[mode % names.size()];
    }
    std::string s = fdp_.ConsumeRandomLengthString(8);
    note(s);
    bool known = false;
    for (const std::string& n : names) known = known || n == s;
    badName = badName || !known;
    return s;
  }

  // The rotation matrix (row-major) of a unit quaternion [w, x, y, z], from the half-angle formula.
  static Array9 rotationOfUnitQuat(const Array4& q) {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return {w * w + x * x - y * y - z * z, 2 * (x * y - w * z),           2 * (x * z + w * y),
            2 * (x * y + w * z),           w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
            2 * (x * z - w * y),           2 * (y * z + w * x),           w * w - x * x - y * y + z * z};
  }

 private:
  FuzzedDataProvider fdp_;
};

template <size_t N>
bool allFinite(const std::array<double, N>& a) {
  for (double x : a)
    if (!std::isfinite(x)) return false;
  return true;
}

template <size_t N>
void requireFiniteResult(const std::string& function, const std::array<double, N>& a) {
  if (!allFinite(a)) fail(function, "returned a number that is not finite for a valid input");
}

inline void requireFiniteResult(const std::string& function, double x) {
  if (!std::isfinite(x)) fail(function, "returned a number that is not finite for a valid input");
}

// A rotation "within tolerance": orthonormal columns to 1e-9 and determinant 1 to 1e-9 (what the
// core builds from unit quaternions and angles is far better; what it refuses must fail this).
inline constexpr double kRotationTolerance = 1e-9;

inline void requireRotationResult(const std::string& function, const Array9& m) {
  requireFiniteResult(function, m);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double dot = 0;
      for (int r = 0; r < 3; ++r) dot += m[3 * r + a] * m[3 * r + b];
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > kRotationTolerance)
        fail(function, "returned a matrix whose columns are not orthonormal");
    }
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                     m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (std::abs(det - 1.0) > kRotationTolerance)
    fail(function, "returned a matrix whose determinant is not 1");
}

inline void requireUnitResult(const std::string& function, const Array4& q) {
  requireFiniteResult(function, q);
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(n - 1.0) > kRotationTolerance) fail(function, "returned a quaternion that is not a unit one");
}

inline void requireUnitResult(const std::string& function, const Array3& v) {
  requireFiniteResult(function, v);
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (std::abs(n - 1.0) > kRotationTolerance) fail(function, "returned an axis that is not a unit vector");
}

}  // namespace fuzz
