#include "rot/quaternion.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/kernels.hpp"
#include "rot/matrix.hpp"

namespace rot {

namespace {
Vec3 vecPart(const Quat& q) { return Vec3(q.x, q.y, q.z); }
Quat fromParts(double w, const Vec3& v) { return quat(w, v.x, v.y, v.z); }

// sin(x)/x, with its Taylor series where the quotient loses digits.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0 + x * x * x * x / 120.0;
  return std::sin(x) / x;
}
}  // namespace

Quat quatAdd(const Quat& a, const Quat& b) {
  requireFinite(a, "a");
  requireFinite(b, "b");
  return quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
}

Quat quatMultiply(const Quat& a, const Quat& b) {
  requireFinite(a, "a");
  requireFinite(b, "b");
  return kernel::multiply(a, b);
}

Quat quatConjugate(const Quat& q) {
  requireFinite(q, "q");
  return quat(q.w, -q.x, -q.y, -q.z);
}

double quatNorm(const Quat& q) {
  requireFinite(q, "q");
  return kernel::norm(q);
}

Quat quatInverse(const Quat& q) {
  requireNonZero(q, "q");
  const double n2 = kernel::norm2(q);
  return quat(q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2);
}

Quat quatNormalize(const Quat& q) {
  requireNonZero(q, "q");
  const double n = quatNorm(q);
  return quat(q.w / n, q.x / n, q.y / n, q.z / n);
}

Quat quatExp(const Quat& q) {
  requireFinite(q, "q");
  // e^w overflows past w ≈ 709.78: refused rather than returned as ∞ (found by wasm/fuzz/).
  if (q.w > 709)
    throw InvalidInput("the exponential overflows: its scalar part must be at most 709, got " +
                       formatNumber(q.w));
  const Vec3 v = vecPart(q);
  const double a = glm::length(v);
  const double ew = std::exp(q.w);
  return fromParts(ew * std::cos(a), ew * sinc(a) * v);
}

Quat quatLog(const Quat& q) {
  requireNonZero(q, "q");
  const Vec3 v = vecPart(q);
  const double vn = glm::length(v);
  const double n = quatNorm(q);
  const double half = std::atan2(vn, q.w);  // the angle of q in its plane, in [0, π]
  // half / vn → 1/w as vn → 0 (w > 0); for w < 0 and vn = 0 the log is not unique (q = −|q|):
  // the x axis is chosen, as for the identity's axis.
  if (vn < 1e-300) {
    if (q.w > 0) return quat(std::log(n), 0, 0, 0);
    return quat(std::log(n), kPi, 0, 0);
  }
  return fromParts(std::log(n), (half / vn) * v);
}

Quat quatPow(const Quat& q, double t) {
  requireFinite(t, "t");
  const Quat l = quatLog(q);
  return quatExp(quat(t * l.w, t * l.x, t * l.y, t * l.z));
}

Quat quatFromAxisAngle(const Vec3& axis, double angle) {
  requireFinite(angle, "angle");
  const Vec3 u = requireDirection(axis, "axis");
  return fromParts(std::cos(angle / 2), std::sin(angle / 2) * u);
}

AxisAngle axisAngleFromQuat(const Quat& qIn) {
  requireUnit(qIn, "q");
  const Quat q = quatCanonical(qIn);
  const Vec3 v = vecPart(q);
  const double vn = glm::length(v);
  if (vn < 1e-300) return {Vec3(1, 0, 0), 0.0};
  return {v / vn, 2.0 * std::atan2(vn, q.w)};
}

Mat3 matrixFromQuat(const Quat& qIn) {
  requireUnit(qIn, "q");
  // Normalising first makes the result orthogonal to rounding even for |q| = 1 ± 1e-6.
  return kernel::matrixFromUnitQuat(quatNormalize(qIn));
}

Quat quatFromMatrix(const Mat3& mm) {
  requireRotation(mm, "matrix");
  Quat q;
  if (!kernel::quatFromRotationMatrix(mm, q))
    throw InvalidInput("matrix is not a rotation (no quaternion has this matrix)");
  return quatCanonical(q);
}

Vec3 quatRotate(const Quat& q, const Vec3& p) {
  requireUnit(q, "q");
  requireFinite(p, "p");
  return kernel::rotate(q, p);
}

Vec3 rotateAboutPoint(const Quat& q, const Vec3& c, const Vec3& p) {
  requireFinite(c, "c");
  return c + quatRotate(q, p - c);
}

Quat quatCanonical(const Quat& q) {
  requireFinite(q, "q");
  // w = 0 is a 180° rotation: q and −q are both "w ≥ 0"; take the first non-zero part positive
  // so the canonical form is unique.
  const double parts[4] = {q.w, q.x, q.y, q.z};
  for (double p : parts) {
    if (p > 0) return q;
    if (p < 0) return quat(-q.w, -q.x, -q.y, -q.z);
  }
  return q;
}

double geodesicAngle(const Quat& a, const Quat& b) {
  requireUnit(a, "a");
  requireUnit(b, "b");
  const Quat d = quatMultiply(quatConjugate(a), b);
  return 2.0 * std::atan2(glm::length(vecPart(d)), std::abs(d.w));
}

Quat quatShortestArc(const Vec3& aIn, const Vec3& bIn, const Vec3& fallbackAxis) {
  const Vec3 a = requireDirection(aIn, "a"), b = requireDirection(bIn, "b");
  requireFinite(fallbackAxis, "fallbackAxis");
  const Vec3 c = glm::cross(a, b);
  const Quat arc = quat(1.0 + glm::dot(a, b), c.x, c.y, c.z);
  // ‖[1 + a·b, a × b]‖ = sqrt(2 (1 + a·b)): zero only for b = −a, where no axis is singled out.
  const double n = kernel::norm(arc);
  if (n >= 1e-9) return quat(arc.w / n, arc.x / n, arc.y / n, arc.z / n);
  const Vec3 f = fallbackAxis - glm::dot(fallbackAxis, a) * a;
  if (!(glm::length(f) > 1e-9 * glm::length(fallbackAxis)))
    throw InvalidInput(
        "fallbackAxis must not be parallel to a (b = −a: the half-turn needs an axis orthogonal to a)");
  const Vec3 u = glm::normalize(f);
  return quat(0.0, u.x, u.y, u.z);
}

Quat quatAboutPrincipalAxis(int axis, double angle) {
  requireFinite(angle, "angle");
  if (axis < 0 || axis > 2)
    throw InvalidInput("axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
  Vec3 u(0.0);
  u[axis] = 1.0;
  return quatFromAxisAngle(u, angle);
}

}  // namespace rot
