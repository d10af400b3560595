// Unit dual quaternions for rigid motions (rotation + translation), after Kavan, Collins, Žára and
// O'Sullivan, "Skinning with dual quaternions" (I3D 2007) and TCD-CS-2006-46, which the lecture
// cites as the fix for composing translations with rotations (slide "Inconvénients").
//
// σ = r + ε d with ε² = 0: r is the unit rotation quaternion, d = ½ t r for the translation t (the
// rotation first, then the translation). The point p goes to r p r* + t.
#pragma once

#include <vector>

#include "rot/types.hpp"

namespace rot {

struct DualQuat {
  Quat real;  ///< the rotation, a unit quaternion
  Quat dual;  ///< ½ t real
};

/// The rigid motion "rotate by q, then translate by t".
DualQuat dualQuatFromRotationTranslation(const Quat& q, const Vec3& t);
/// The translation t = 2 d r* of a unit dual quaternion.
Vec3 dualQuatTranslation(const DualQuat& dq);
/// a b: b first, then a (as for quaternions).
DualQuat dualQuatMultiply(const DualQuat& a, const DualQuat& b);
/// r p r* + t.
Vec3 dualQuatTransformPoint(const DualQuat& dq, const Vec3& p);
/// Dual-quaternion linear blending (DLB): Σ wᵢ σᵢ with each σᵢ's sign aligned to σ₀ (so q and −q
/// blend as the same rotation), divided by the norm of its real part. Weights must not all vanish.
DualQuat dualQuatBlend(const std::vector<DualQuat>& dqs, const std::vector<double>& weights);

}  // namespace rot
