#include "rot/rigid_motion.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
void requireFinite(const Array16& m, const char* what) {
  for (double x : m)
    if (!std::isfinite(x))
      throw InvalidInput(std::string(what) + " has a non-finite entry (" + formatNumber(x) + ")");
}

Array16 homogeneous(const Mat3& r, const Vec3& t) {
  Array16 m{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m[4 * row + col] = r[col][row];
    m[4 * row + 3] = t[row];
  }
  m[15] = 1;
  return m;
}
}  // namespace

Array16 rigidMotionMatrix(const Quat& q, const Vec3& t) {
  requireUnit(q, "rotation");
  requireFinite(t, "translation");
  return homogeneous(matrixFromQuat(quatNormalize(q)), t);
}

RigidMotion rigidMotionFromMatrix(const Array16& m) {
  requireFinite(m, "matrix");
  const double lastRow = std::abs(m[12]) + std::abs(m[13]) + std::abs(m[14]) + std::abs(m[15] - 1);
  if (lastRow > kUnitTolerance)
    throw InvalidInput("the matrix is not a rigid motion: its last row is " + formatNumber(m[12]) + " " +
                       formatNumber(m[13]) + " " + formatNumber(m[14]) + " " + formatNumber(m[15]) +
                       ", not 0 0 0 1");
  Mat3 r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[col][row] = m[4 * row + col];
  requireRotation(r, "the matrix's 3×3 block");
  return {quatFromMatrix(r), Vec3(m[3], m[7], m[11])};
}

RigidMotion rigidMotionCompose(const RigidMotion& a, const RigidMotion& b) {
  requireUnit(a.q, "a.q");
  requireUnit(b.q, "b.q");
  requireFinite(a.t, "a.t");
  requireFinite(b.t, "b.t");
  return {quatNormalize(quatMultiply(a.q, b.q)), quatRotate(a.q, b.t) + a.t};
}

RigidMotion rotationAboutPoint(const Quat& q, const Vec3& c) {
  requireUnit(q, "rotation");
  requireFinite(c, "c");
  const Quat r = quatNormalize(q);
  return {r, c - quatRotate(r, c)};
}

LinearBlendRigid linearBlendRigid(const std::vector<RigidMotion>& motions,
                                  const std::vector<double>& weights) {
  if (motions.empty()) throw InvalidInput("linearBlendRigid needs at least one motion");
  if (motions.size() != weights.size())
    throw InvalidInput("linearBlendRigid needs one weight per motion (" + std::to_string(motions.size()) +
                       " motions, " + std::to_string(weights.size()) + " weights)");
  Mat3 r(0.0);
  Vec3 t(0.0);
  for (size_t i = 0; i < motions.size(); ++i) {
    requireUnit(motions[i].q, "motion's rotation");
    requireFinite(motions[i].t, "motion's translation");
    requireFinite(weights[i], "weight");
    r += weights[i] * matrixFromQuat(quatNormalize(motions[i].q));
    t += weights[i] * motions[i].t;
  }
  return {homogeneous(r, t), glm::determinant(r), orthogonalityDefect(r)};
}

}  // namespace rot
