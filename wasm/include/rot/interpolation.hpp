// Interpolating rotations (slide "Avantages des quaternions"): LERP, NLERP and SLERP between unit
// quaternions, the lecture's SLERP(q0, q1, t) = q0 (q0⁻¹ q1)^t, and the angular speed along a path.
#pragma once

#include <string>
#include <vector>

#include "rot/types.hpp"

namespace rot {

/// Which way round SLERP goes. q1 and −q1 are the same rotation but not the same point of S³: the
/// short way goes to whichever of them is nearer q0; the long way to the farther one (for teaching).
enum class Path { Short, Long };

/// (1 − t) q0 + t q1, not normalized (its norm dips below 1 between the ends). t in any real.
Quat lerp(const Quat& q0, const Quat& q1, double t);
/// lerp normalized, along the short path (q1 negated when q0·q1 < 0).
Quat nlerp(const Quat& q0, const Quat& q1, double t);
/// Spherical linear interpolation: constant angular speed along the great arc from q0 to q1
/// (or −q1 on the short path). q0 and q1 must be unit quaternions.
Quat slerp(const Quat& q0, const Quat& q1, double t, Path path);
/// The lecture's form q0 (q0⁻¹ q1)^t: the same arc as slerp, but it follows q1 as given, so it
/// takes the long way when q0·q1 < 0.
Quat slerpByPower(const Quat& q0, const Quat& q1, double t);

enum class InterpolationMethod { Lerp, Nlerp, Slerp, SlerpLong };
InterpolationMethod parseInterpolationMethod(const std::string& name);

/// The interpolated rotation at t by `method` (lerp normalized, since a rotation needs |q| = 1).
Quat interpolate(InterpolationMethod method, const Quat& q0, const Quat& q1, double t);

/// The angular speed (radians of rotation per unit of t) of the path at `samples` evenly spaced
/// t in [0, 1], by central differences of the geodesic angle. Constant for SLERP; not for NLERP.
std::vector<double> angularSpeedAlong(InterpolationMethod method, const Quat& q0, const Quat& q1,
                                      int samples);

}  // namespace rot
