// The rest of the dual-quaternion algebra lesson 7 uses, beside rot/dual_quaternion.hpp: the two
// conjugations, the dual norm and normalisation, the 4×4 matrix, the screw motion (Chasles: every rigid
// motion is a rotation about a line and a slide along it), ScLERP and the three ways to interpolate a
// rigid motion.
#pragma once

#include <string>
#include <vector>

#include "rot/dual_quaternion.hpp"
#include "rot/rigid_motion.hpp"

namespace rot {

/// σ* = r* + ε d*: the quaternion conjugate of both parts. For a unit σ it is the inverse motion.
DualQuat dualQuatConjugate(const DualQuat& dq);
/// σ̄* = r* − ε d*: both conjugations at once (quaternion and dual); σ (1 + ε p) σ̄* moves the point p.
DualQuat dualQuatConjugateCombined(const DualQuat& dq);

/// ‖σ‖ = |r| + ε (r·d)/|r|, a dual number: a unit dual quaternion has |r| = 1 and r·d = 0.
struct DualQuatNorm {
  double real;
  double dual;
};
DualQuatNorm dualQuatNorm(const DualQuat& dq);
/// σ / ‖σ‖ (dual division): the result has |r| = 1 and r·d = 0 exactly, up to rounding. Refuses r = 0.
DualQuat dualQuatNormalize(const DualQuat& dq);

Array16 dualQuatToMatrix(const DualQuat& dq);
/// Refuses a matrix that is not a rigid motion (as rigidMotionFromMatrix).
DualQuat dualQuatFromMatrix(const Array16& m);

/// The screw of a rigid motion: rotate by `angle` about the line through `point` along `direction`, and
/// slide by `slide` along it. The sign of σ is chosen so that angle ∈ [0, π].
struct Screw {
  double angle;          ///< θ ∈ [0, π]
  double slide;          ///< d, along the direction
  Vec3 direction;        ///< l, a unit vector
  Vec3 moment;           ///< m = point × l (Plücker coordinates of the axis)
  Vec3 point;            ///< the point of the axis nearest the origin
  double pitch;          ///< d / θ; infinite for a pure translation
  bool pureTranslation;  ///< θ = 0: no axis; direction is along t (or x for the identity), point is 0
};
Screw dualQuatScrew(const DualQuat& dq);
/// The motion of a screw (angle, slide, direction, point are read; moment and pitch are not).
DualQuat dualQuatFromScrew(const Screw& screw);

/// Screw linear interpolation dq0 (dq0* dq1)^t: the screw of the relative motion scaled by t (θt and dt
/// about the same axis). Short path: dq1 is negated when r0·r1 < 0.
DualQuat sclerp(const DualQuat& dq0, const DualQuat& dq1, double t);

enum class RigidPathMethod { Sclerp, Separate, Dlb };
/// "sclerp", "separate" (SLERP the rotation, LERP the translation), "dlb" (normalised linear blend).
RigidPathMethod parseRigidPathMethod(const std::string& name);
struct RigidInterpolationPath {
  std::vector<Quat> quats;         ///< the rotation at t = k / (n − 1)
  std::vector<Vec3> translations;  ///< the translation at the same t
};
/// n ≥ 2 samples from dq0 (t = 0) to dq1 (t = 1).
RigidInterpolationPath rigidInterpolationPath(RigidPathMethod method, const DualQuat& dq0,
                                              const DualQuat& dq1, int n);

}  // namespace rot
