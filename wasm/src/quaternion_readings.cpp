#include "rot/quaternion_readings.hpp"

#include <algorithm>
#include <cmath>

#include "rot/checks.hpp"
#include "rot/kernels.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
// x, y, z of the trace formulas: the antisymmetric part of m divided by 4w.
Quat fromAntisymmetricPart(const Mat3& mm, double w) {
  auto m = [&](int r, int c) { return mm[c][r]; };
  const double f = 1 / (4 * w);
  return quat(w, (m(2, 1) - m(1, 2)) * f, (m(0, 2) - m(2, 0)) * f, (m(1, 0) - m(0, 1)) * f);
}
}  // namespace

Quat quatFromMatrixBySlide(const Mat3& m) {
  requireRotation(m, "m");
  const double a = m[0][0], b = m[1][1], c = m[2][2];
  // Never zero: 1 + a² + b² + c² ≥ 1.
  return fromAntisymmetricPart(m, std::sqrt((1 + a * a + b * b + c * c) / 4));
}

Quat quatFromMatrixByTrace(const Mat3& m) {
  requireRotation(m, "m");
  const double onePlusTrace = 1 + m[0][0] + m[1][1] + m[2][2];
  if (!(onePlusTrace > 0))
    throw InvalidInput(
        "m has trace −1 (a half turn): w = sqrt(1 + trace)/2 = 0 and the division by 4w is "
        "impossible; Shepperd's method (quatFromMatrix) divides by the largest component");
  return fromAntisymmetricPart(m, std::sqrt(onePlusTrace) / 2);
}

std::string quatFromMatrixBranch(const Mat3& m) {
  requireRotation(m, "m");
  double largest;
  return std::string(1, "wxyz"[kernel::shepperdBranch(m, largest)]);
}

double angleFromQuatBySlide(const Quat& q) {
  requireUnit(q, "q");
  // Clamped: a unit quaternion within tolerance may give a value a little outside [−1, 1].
  return std::acos(std::clamp(q.w * q.w - (q.x * q.x + q.y * q.y + q.z * q.z), -1.0, 1.0));
}

QuatProductParts quatProductParts(const Quat& a, const Quat& b) {
  requireFinite(a, "a");
  requireFinite(b, "b");
  const Vec3 va(a.x, a.y, a.z), vb(b.x, b.y, b.z);
  return {a.w * b.w - glm::dot(va, vb), a.w * vb + b.w * va, glm::cross(va, vb)};
}

double quatCommutatorAngle(const Quat& a, const Quat& b) {
  requireUnit(a, "a");
  requireUnit(b, "b");
  return geodesicAngle(quatNormalize(kernel::multiply(a, b)), quatNormalize(kernel::multiply(b, a)));
}

}  // namespace rot
