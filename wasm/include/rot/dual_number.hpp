// Dual numbers a + εb with ε² = 0 (lesson 7, the dual-quaternion step): multiplying them drops the ε² term,
// so a function applied to a + εb gives f(a) + ε f′(a) b, the derivative coming out of the algebra.
#pragma once

#include <string>

namespace rot {

struct DualNumber {
  double real;  ///< a
  double dual;  ///< b, the coefficient of ε
};

/// (a + εb)(c + εd) = ac + ε(ad + bc): the εbd term is bd ε² = 0.
DualNumber dualNumberProduct(const DualNumber& x, const DualNumber& y);
/// f(a + εb) = f(a) + ε f′(a) b for f named "sin", "cos", "exp", "sqrt" (a > 0), "square", "inverse" (a ≠ 0).
DualNumber dualNumberApply(const std::string& name, const DualNumber& x);

}  // namespace rot
