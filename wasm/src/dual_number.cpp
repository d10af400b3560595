#include "rot/dual_number.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/types.hpp"

namespace rot {

DualNumber dualNumberProduct(const DualNumber& x, const DualNumber& y) {
  for (const DualNumber* v : {&x, &y}) {
    requireFinite(v->real, "dual number's real part");
    requireFinite(v->dual, "dual number's dual part");
  }
  return {x.real * y.real, x.real * y.dual + x.dual * y.real};
}

DualNumber dualNumberApply(const std::string& name, const DualNumber& x) {
  requireFinite(x.real, "dual number's real part");
  requireFinite(x.dual, "dual number's dual part");
  const double a = x.real, b = x.dual;
  // Each line is f(a) and f′(a): the dual part is f′(a) b.
  if (name == "sin") return {std::sin(a), std::cos(a) * b};
  if (name == "cos") return {std::cos(a), -std::sin(a) * b};
  if (name == "exp") return {std::exp(a), std::exp(a) * b};
  if (name == "square") return {a * a, 2 * a * b};
  if (name == "sqrt") {
    if (!(a > 0))
      throw InvalidInput("sqrt of a dual number needs a real part > 0 (got " + formatNumber(a) + ")");
    return {std::sqrt(a), b / (2 * std::sqrt(a))};
  }
  if (name == "inverse") {
    if (a == 0) throw InvalidInput("a dual number εb with no real part has no inverse (ε has none)");
    return {1 / a, -b / (a * a)};
  }
  throw InvalidInput("unknown function \"" + name +
                     "\" of a dual number: use sin, cos, exp, sqrt, square, inverse");
}

}  // namespace rot
