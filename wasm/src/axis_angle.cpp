#include "rot/axis_angle.hpp"

#include <algorithm>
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

RodriguesParts rodriguesParts(const Vec3& axis, double angle, const Vec3& v) {
  requireFinite(angle, "angle");
  requireFinite(v, "v");
  const Vec3 u = requireDirection(axis, "axis");
  RodriguesParts p;
  p.along = glm::dot(u, v) * u;
  p.across = v - p.along;
  p.turned = glm::cross(u, v);
  p.image = p.along + std::cos(angle) * p.across + std::sin(angle) * p.turned;
  return p;
}

RodriguesTerms rodriguesTerms(const Vec3& axis, double angle) {
  requireFinite(angle, "angle");
  const Vec3 u = requireDirection(axis, "axis");
  RodriguesTerms t;
  t.cross = crossMatrix(u);
  t.crossSquared = t.cross * t.cross;
  t.sinTerm = std::sin(angle) * t.cross;
  t.cosTerm = (1.0 - std::cos(angle)) * t.crossSquared;
  t.matrix = Mat3(1.0) + t.sinTerm + t.cosTerm;
  return t;
}

namespace {
// vee(m − mᵀ)/2: the vector w with (m − mᵀ)/2 = W, W its cross-product matrix. For a rotation,
// (R − Rᵀ)/2 = sin θ U, so w = sin θ u. GLM is column-major: m[c][r] is row r, column c.
Vec3 antisymmetricVector(const Mat3& m) {
  return 0.5 * Vec3(m[1][2] - m[2][1], m[2][0] - m[0][2], m[0][1] - m[1][0]);
}
// (tr m − 1)/2, which is cos θ for a rotation (tr R = 1 + 2 cos θ).
double cosineFromTrace(const Mat3& m) { return 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0); }
}  // namespace

AxisAngleByTrace axisAngleByTrace(const Mat3& m) {
  requireRotation(m, "matrix");
  // Deliberately the textbook recipe, with no rescue near 0 or π (the header says what it costs).
  const double c = std::clamp(cosineFromTrace(m), -1.0, 1.0);
  const double angle = std::acos(c);
  // sin θ = √(1 − cos²θ), as one reads it from the trace: exactly 0 when cos θ = ±1, where the
  // recipe cannot read the axis (std::sin(std::acos(-1.0)) would give 1.2e-16 and a noise axis).
  const double s = std::sqrt(1.0 - c * c);
  if (s == 0.0) return {angle, Vec3(0.0), false};
  return {angle, antisymmetricVector(m) / s, true};
}

AxisAngle axisAngleByAtan2(const Mat3& m) {
  requireRotation(m, "matrix");
  const Vec3 w = antisymmetricVector(m);  // sin θ u, absolute error ~ε whatever θ
  const double c = cosineFromTrace(m);    // cos θ, absolute error ~ε whatever θ
  const double s = glm::length(w);        // sin θ ≥ 0, since θ ∈ [0, π]
  // atan2 of two precise legs is precise everywhere, where acos(c) alone loses half the digits
  // near θ = 0 and θ = π (its slope is infinite there).
  const double angle = std::atan2(s, c);
  if (c >= 0.0) {
    // θ ≤ π/2: sin θ ≥ |θ| · 2/π, so u = w/|w| keeps every digit the matrix holds.
    if (s == 0.0) return {Vec3(1, 0, 0), 0.0};  // the identity: any axis, (1, 0, 0) by convention
    return {w / s, angle};
  }
  // θ > π/2: w = sin θ u shrinks to nothing at π, and its direction with it. The symmetric part
  // holds the axis instead: (R + Rᵀ)/2 = cos θ I + (1 − cos θ) uuᵀ, so
  //   (R + Rᵀ)/2 − cos θ I = (1 − cos θ) uuᵀ, with 1 − cos θ ≥ 1 here.
  // Its column j is (1 − cos θ) u_j u: take the column with the largest diagonal entry (u_j² ≥ 1/3,
  // so it is far from zero) and normalize it, which gives u up to the sign of u_j. At θ = π this is
  // the classical "largest column of (R + I)/2". The sign is then the one that makes u · w ≥ 0
  // (w = sin θ u with sin θ ≥ 0); at θ = π exactly, w = 0 and both signs are right.
  Mat3 b = 0.5 * (m + glm::transpose(m));
  for (int k = 0; k < 3; ++k) b[k][k] -= c;
  int j = 0;
  for (int k = 1; k < 3; ++k)
    if (b[k][k] > b[j][j]) j = k;
  Vec3 u = glm::normalize(b[j]);  // column j (GLM stores columns)
  if (glm::dot(u, w) < 0.0) u = -u;
  return {u, angle};
}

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
