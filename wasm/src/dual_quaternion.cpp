#include "rot/dual_quaternion.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/kernels.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
using kernel::dot;
using kernel::scaled;
void requireUnitDual(const DualQuat& dq) {
  requireUnit(dq.real, "dual quaternion's real part");
  requireFinite(dq.dual, "dual quaternion's dual part");
}
}  // namespace

DualQuat dualQuatFromRotationTranslation(const Quat& q, const Vec3& t) {
  requireUnit(q, "rotation");
  requireFinite(t, "translation");
  const Quat r = quatNormalize(q);
  return {r, scaled(quatMultiply(quat(0, t.x, t.y, t.z), r), 0.5)};
}

Vec3 dualQuatTranslation(const DualQuat& dq) {
  requireUnitDual(dq);
  const Quat t = quatMultiply(dq.dual, quatConjugate(dq.real));
  return 2.0 * Vec3(t.x, t.y, t.z);
}

DualQuat dualQuatMultiply(const DualQuat& a, const DualQuat& b) {
  requireUnitDual(a);
  requireUnitDual(b);
  return {quatMultiply(a.real, b.real), quatAdd(quatMultiply(a.real, b.dual), quatMultiply(a.dual, b.real))};
}

Vec3 dualQuatTransformPoint(const DualQuat& dq, const Vec3& p) {
  requireFinite(p, "p");
  return quatRotate(dq.real, p) + dualQuatTranslation(dq);
}

DualQuat dualQuatBlend(const std::vector<DualQuat>& dqs, const std::vector<double>& weights) {
  if (dqs.empty()) throw InvalidInput("dualQuatBlend needs at least one dual quaternion");
  if (dqs.size() != weights.size())
    throw InvalidInput("dualQuatBlend needs one weight per dual quaternion (" + std::to_string(dqs.size()) +
                       " dual quaternions, " + std::to_string(weights.size()) + " weights)");
  Quat r = quat(0, 0, 0, 0), d = quat(0, 0, 0, 0);
  for (size_t n = 0; n < dqs.size(); ++n) {
    requireUnitDual(dqs[n]);
    requireFinite(weights[n], "weight");
    // Align with the first: −σ is the same motion, and blending it unaligned would cancel.
    const double w = dot(dqs[n].real, dqs[0].real) < 0 ? -weights[n] : weights[n];
    r = quatAdd(r, scaled(dqs[n].real, w));
    d = quatAdd(d, scaled(dqs[n].dual, w));
  }
  const double n = quatNorm(r);
  if (n < 1e-12) throw InvalidInput("dualQuatBlend: the weighted sum has no rotation part (weights cancel)");
  r = scaled(r, 1 / n);
  d = scaled(d, 1 / n);
  // Remove the part of d along r so that r·d = 0, the second condition of a unit dual quaternion.
  d = quatAdd(d, scaled(r, -dot(r, d)));
  return {r, d};
}

}  // namespace rot
