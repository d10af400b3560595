#include "rot/checks.hpp"

#include <cstdio>

#include "rot/conventions.hpp"
#include "rot/kernels.hpp"

namespace rot {

std::string formatNumber(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

namespace {
// Every finite-number check ends here: ±∞ and NaN, then a magnitude beyond kMaxMagnitude.
void requireInRange(double x, const std::string& what) {
  if (!std::isfinite(x)) throw InvalidInput(what + " must be a finite number, got " + formatNumber(x));
  if (std::abs(x) > kMaxMagnitude)
    throw InvalidInput(what + " is too large (" + formatNumber(x) + "): numbers must be at most " +
                       formatNumber(kMaxMagnitude) + " in magnitude");
}
}  // namespace

void requireFinite(double x, const char* what) { requireInRange(x, what); }

void requireFinite(const Vec3& v, const char* what) {
  for (int i = 0; i < 3; ++i) requireInRange(v[i], std::string(what) + "[" + std::to_string(i) + "]");
}

void requireFinite(const Quat& q, const char* what) {
  const double parts[4] = {q.w, q.x, q.y, q.z};
  const char* names[4] = {"w", "x", "y", "z"};
  for (int i = 0; i < 4; ++i) requireInRange(parts[i], std::string(what) + "." + names[i]);
}

void requireFinite(const Mat3& m, const char* what) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      requireInRange(m[c][r], std::string(what) + " entry (row " + std::to_string(r + 1) + ", column " +
                                  std::to_string(c + 1) + ")");
}

Vec3 requireDirection(const Vec3& v, const char* what) {
  requireFinite(v, what);
  const double n = glm::length(v);
  // Below this the direction is noise: no axis can be read from it.
  if (!(n > 1e-300) || !std::isfinite(n))
    throw InvalidInput(std::string(what) + " must be a non-zero vector");
  return v / n;
}

void requireUnit(const Quat& q, const char* what) {
  requireFinite(q, what);
  const double n = kernel::norm(q);
  if (std::abs(n - 1.0) > kUnitTolerance)
    throw InvalidInput(std::string(what) + " must be a unit quaternion (its norm is " + formatNumber(n) +
                       "); normalize it first");
}

void requireNonZero(const Quat& q, const char* what) {
  requireFinite(q, what);
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
    throw InvalidInput(std::string(what) + " must be a non-zero quaternion");
}

}  // namespace rot
