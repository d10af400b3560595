#include "rot/dual_quaternion_algebra.hpp"

#include <cmath>
#include <limits>

#include "rot/checks.hpp"
#include "rot/interpolation.hpp"
#include "rot/kernels.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
using kernel::dot;
using kernel::scaled;

void requireFiniteDual(const DualQuat& dq) {
  requireFinite(dq.real, "dual quaternion's real part");
  requireFinite(dq.dual, "dual quaternion's dual part");
}
DualQuat negated(const DualQuat& dq) { return {scaled(dq.real, -1), scaled(dq.dual, -1)}; }
}  // namespace

DualQuat dualQuatConjugate(const DualQuat& dq) {
  requireFiniteDual(dq);
  return {quatConjugate(dq.real), quatConjugate(dq.dual)};
}

DualQuat dualQuatConjugateCombined(const DualQuat& dq) {
  requireFiniteDual(dq);
  return {quatConjugate(dq.real), scaled(quatConjugate(dq.dual), -1)};
}

DualQuatNorm dualQuatNorm(const DualQuat& dq) {
  requireFiniteDual(dq);
  requireNonZero(dq.real, "dual quaternion's real part");
  const double a = quatNorm(dq.real);
  return {a, dot(dq.real, dq.dual) / a};
}

DualQuat dualQuatNormalize(const DualQuat& dq) {
  const DualQuatNorm n = dualQuatNorm(dq);
  // 1 / (a + εb) = 1/a − ε b/a²: the dual part loses its component along r.
  return {scaled(dq.real, 1 / n.real),
          quatAdd(scaled(dq.dual, 1 / n.real), scaled(dq.real, -n.dual / (n.real * n.real)))};
}

Array16 dualQuatToMatrix(const DualQuat& dq) { return rigidMotionMatrix(dq.real, dualQuatTranslation(dq)); }

DualQuat dualQuatFromMatrix(const Array16& m) {
  const RigidMotion motion = rigidMotionFromMatrix(m);
  return dualQuatFromRotationTranslation(motion.q, motion.t);
}

Screw dualQuatScrew(const DualQuat& dq) {
  requireUnit(dq.real, "dual quaternion's real part");
  requireFinite(dq.dual, "dual quaternion's dual part");
  // σ and −σ are the same motion; w ≥ 0 gives the angle in [0, π].
  const DualQuat s = dq.real.w < 0 ? negated(dq) : dq;
  const Quat r = quatNormalize(s.real);
  const Vec3 t = dualQuatTranslation({r, s.dual});
  const Vec3 v(r.x, r.y, r.z);
  const double sinHalf = glm::length(v);
  Screw screw{};
  if (sinHalf < 1e-12) {
    const double length = glm::length(t);
    screw.angle = 0;
    screw.slide = length;
    screw.direction = length > 0 ? t / length : Vec3(1, 0, 0);
    screw.moment = screw.point = Vec3(0.0);
    screw.pitch = std::numeric_limits<double>::infinity();
    screw.pureTranslation = true;
    return screw;
  }
  const Vec3 l = v / sinHalf;
  screw.angle = 2 * std::atan2(sinHalf, r.w);
  screw.direction = l;
  screw.slide = glm::dot(t, l);
  // (I − R) c = t − d l for the axis point c ⊥ l; in the plane ⊥ l, 1/(1 − e^{iθ}) = ½ + ½ i cot(θ/2).
  const Vec3 across = t - screw.slide * l;
  screw.point = 0.5 * (across + (r.w / sinHalf) * glm::cross(l, across));
  screw.moment = glm::cross(screw.point, l);
  screw.pitch = screw.slide / screw.angle;
  screw.pureTranslation = false;
  return screw;
}

DualQuat dualQuatFromScrew(const Screw& screw) {
  requireFinite(screw.angle, "screw angle");
  requireFinite(screw.slide, "screw slide");
  requireFinite(screw.point, "screw point");
  const Vec3 l = requireDirection(screw.direction, "screw direction");
  const Quat q = quatFromAxisAngle(l, screw.angle);
  return dualQuatFromRotationTranslation(q, screw.point - quatRotate(q, screw.point) + screw.slide * l);
}

DualQuat sclerp(const DualQuat& dq0, const DualQuat& dq1, double t) {
  requireUnit(dq0.real, "dq0's real part");
  requireUnit(dq1.real, "dq1's real part");
  requireFinite(dq0.dual, "dq0's dual part");
  requireFinite(dq1.dual, "dq1's dual part");
  requireFinite(t, "t");
  const DualQuat to = dot(dq0.real, dq1.real) < 0 ? negated(dq1) : dq1;
  Screw relative = dualQuatScrew(dualQuatMultiply(dualQuatConjugate(dq0), to));
  relative.angle *= t;
  relative.slide *= t;
  return dualQuatMultiply(dq0, dualQuatFromScrew(relative));
}

RigidPathMethod parseRigidPathMethod(const std::string& name) {
  if (name == "sclerp") return RigidPathMethod::Sclerp;
  if (name == "separate") return RigidPathMethod::Separate;
  if (name == "dlb") return RigidPathMethod::Dlb;
  throw InvalidInput("unknown rigid interpolation \"" + name + "\": use sclerp, separate or dlb");
}

RigidInterpolationPath rigidInterpolationPath(RigidPathMethod method, const DualQuat& dq0,
                                              const DualQuat& dq1, int n) {
  if (n < 2 || n > 100000) throw InvalidInput("a rigid interpolation path needs 2 to 100000 samples");
  const Vec3 t0 = dualQuatTranslation(dq0), t1 = dualQuatTranslation(dq1);
  RigidInterpolationPath path;
  path.quats.reserve(n);
  path.translations.reserve(n);
  for (int k = 0; k < n; ++k) {
    const double t = double(k) / (n - 1);
    if (method == RigidPathMethod::Separate) {
      path.quats.push_back(slerp(dq0.real, dq1.real, t, Path::Short));
      path.translations.push_back((1 - t) * t0 + t * t1);
      continue;
    }
    const DualQuat dq =
        method == RigidPathMethod::Sclerp ? sclerp(dq0, dq1, t) : dualQuatBlend({dq0, dq1}, {1 - t, t});
    path.quats.push_back(dq.real);
    path.translations.push_back(dualQuatTranslation(dq));
  }
  return path;
}

}  // namespace rot
