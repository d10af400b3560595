// Interpolating rotations (slide "Avantages des quaternions"): LERP, NLERP and SLERP between unit
// quaternions, the lecture's SLERP(q0, q1, t) = q0 (q0⁻¹ q1)^t, and the angular speed along a path.
#pragma once

#include <string>
#include <vector>

#include "rot/euler.hpp"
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

/// The textbook formula (q0 sin((1 − t)Ω) + q1 sin(tΩ)) / sin Ω with Ω = acos(q0·q1), kept naive for
/// teaching: no sign check (it goes the long way when q0·q1 < 0), no small-angle fallback and no
/// renormalisation, so its relative precision collapses as Ω → 0 (acos near 1 keeps only about √ε of
/// Ω). The dot product is clamped into [−1, 1] (else acos is NaN). Throws when sin Ω is 0 as computed
/// (q1 = ±q0 to rounding): the formula is then 0/0. q0 and q1 must be unit quaternions.
Quat slerpNaive(const Quat& q0, const Quat& q1, double t);

/// The interpolation methods a path can be drawn with: interpolate()'s four, and the three Euler
/// angles interpolated linearly (the angles of q0 and q1 as eulerFromQuat reads them).
enum class PathMethod { Lerp, Nlerp, Slerp, SlerpLong, Euler };
PathMethod parsePathMethod(const std::string& name);

/// The Euler reading the 'euler' path interpolates in (ignored by the others).
struct EulerConvention {
  EulerSequence seq;
  EulerKind kind;
};

/// A path sampled at n evenly spaced t in [0, 1] (t_i = i / (n − 1)).
struct InterpolationPath {
  std::vector<Quat> quats;           ///< the points of S³; LERP's as computed (|q| < 1 inside)
  std::vector<double> norms;         ///< |q| of each point (1 but for LERP)
  std::vector<double> angularSpeed;  ///< radians of rotation per unit t, as angularSpeedAlong
};

/// The path from q0 to q1 by `method` at n points (2 ≤ n ≤ 100000). 'lerp' is (1 − t) q0 + t q1 with
/// no sign check and no normalisation (its speed is that of the rotation q/|q|); 'euler' interpolates
/// the angles of `euler` and is sign-aligned so that it starts at q0, not −q0. For the first four
/// methods the speeds are exactly angularSpeedAlong's.
InterpolationPath interpolationPath(PathMethod method, const Quat& q0, const Quat& q1, int n,
                                    const EulerConvention& euler);

/// The angular speed (radians of rotation per unit of t) of the path at `samples` evenly spaced
/// t in [0, 1], by central differences of the geodesic angle. Constant for SLERP; not for NLERP.
std::vector<double> angularSpeedAlong(InterpolationMethod method, const Quat& q0, const Quat& q1,
                                      int samples);

}  // namespace rot
