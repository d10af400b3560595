#include "rot/axis_angle.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/matrix.hpp"

namespace rot {

Mat3 matrixFromAxisAngle(const Vec3& axis, double angle) {
  requireFinite(angle, "angle");
  const Vec3 u = requireDirection(axis, "axis");
  const Mat3 U = crossMatrix(u);
  return Mat3(1.0) + std::sin(angle) * U + (1.0 - std::cos(angle)) * (U * U);
}

AxisAngle axisAngleFromMatrix(const Mat3& m) { return axisAngleFromQuat(quatFromMatrix(m)); }

Mat3 matrixFromRotationVector(const Vec3& v) {
  requireFinite(v, "rotation vector");
  const double t = glm::length(v);
  const Mat3 V = crossMatrix(v);
  // R = I + (sin t / t) V + ((1 − cos t) / t²) V², both coefficients by Taylor near 0 where the
  // quotients lose every digit.
  double a, b;
  if (t < 1e-4) {
    a = 1.0 - t * t / 6.0 + t * t * t * t / 120.0;
    b = 0.5 - t * t / 24.0 + t * t * t * t / 720.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / (t * t);
  }
  return Mat3(1.0) + a * V + b * (V * V);
}

Vec3 rotationVectorFromQuat(const Quat& qIn) {
  requireUnit(qIn, "q");
  const Quat q = quatCanonical(qIn);
  const Vec3 v(q.x, q.y, q.z);
  const double vn = glm::length(v);
  // θ/vn = 2 atan2(vn, w)/vn → 2/w as vn → 0 (w ≈ 1 there since w ≥ 0).
  if (vn < 1e-8) return (2.0 / q.w) * (1.0 - vn * vn / (3.0 * q.w * q.w)) * v;
  return (2.0 * std::atan2(vn, q.w) / vn) * v;
}

Vec3 rotationVectorFromMatrix(const Mat3& m) { return rotationVectorFromQuat(quatFromMatrix(m)); }

Quat quatFromRotationVector(const Vec3& v) {
  requireFinite(v, "rotation vector");
  return quatExp(quat(0, v.x / 2, v.y / 2, v.z / 2));
}

Vec3 gibbsVectorFromQuat(const Quat& qIn) {
  requireUnit(qIn, "q");
  const Quat q = quatCanonical(qIn);
  if (std::abs(q.w) < 1e-12)
    throw InvalidInput("the Gibbs vector tan(θ/2)u is infinite for a 180° rotation (w = 0)");
  return Vec3(q.x, q.y, q.z) / q.w;
}

Quat quatFromGibbsVector(const Vec3& g) {
  requireFinite(g, "Gibbs vector");
  const double n = std::sqrt(1.0 + glm::dot(g, g));
  return quat(1.0 / n, g.x / n, g.y / n, g.z / n);
}

Vec3 mrpFromQuat(const Quat& qIn) {
  requireUnit(qIn, "q");
  const Quat q = quatCanonical(qIn);
  return Vec3(q.x, q.y, q.z) / (1.0 + q.w);
}

Quat quatFromMrp(const Vec3& p) {
  requireFinite(p, "modified Rodrigues parameters");
  const double p2 = glm::dot(p, p);
  const double d = 1.0 + p2;
  return quatCanonical(quat((1.0 - p2) / d, 2 * p.x / d, 2 * p.y / d, 2 * p.z / d));
}

}  // namespace rot
