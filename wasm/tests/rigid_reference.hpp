// Lesson 7's reference maths for the exercise specifications, written again from the formulas with
// reference.hpp's plain arrays: a dual quaternion as 8 numbers, its blend and the point it moves to.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "reference.hpp"

namespace ref {

using D8 = std::array<double, 8>;  // real w x y z, dual w x y z

/// q + ε ½ (0, t) q.
inline D8 dualOf(const Q4& q, const V3& t) {
  const Q4 d = qmul({0, t[0], t[1], t[2]}, q);
  return {q[0], q[1], q[2], q[3], d[0] / 2, d[1] / 2, d[2] / 2, d[3] / 2};
}
/// The vector part of r v r̄ + 2 d r̄, for r + εd as it is; r̄ the conjugate.
inline V3 moveByDual(const D8& s, const V3& v) {
  const Q4 r = {s[0], s[1], s[2], s[3]}, d = {s[4], s[5], s[6], s[7]};
  const Q4 a = qmul(qmul(r, {0, v[0], v[1], v[2]}), qconj(r)), b = qmul(d, qconj(r));
  return {a[1] + 2 * b[1], a[2] + 2 * b[2], a[3] + 2 * b[3]};
}
/// w₁ a + w₂ b, divided by the norm of its real part when `normalise`.
inline D8 blend(const D8& a, double w1, const D8& b, double w2, bool normalise) {
  D8 s{};
  for (int i = 0; i < 8; ++i) s[i] = w1 * a[i] + w2 * b[i];
  if (normalise) {
    const double n = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
    for (double& x : s) x /= n;
  }
  return s;
}

}  // namespace ref
