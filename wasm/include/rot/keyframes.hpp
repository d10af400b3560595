// Interpolating through several keyframes (lesson 6, "beyond the slides"): piecewise SLERP, whose
// angular velocity jumps at every inner key, and Shoemake's SQUAD (1987), a spline on S³ through the
// same keys whose angular velocity is continuous there.
//
// The keys q_0 … q_{K−1} sit at the evenly spaced parameters t_i = i / (K − 1) of t ∈ [0, 1]; segment i
// runs from q_i to q_{i+1}, with the local parameter h = (K − 1) t − i. Both curves first align the
// signs of the keys (q_i negated when q_{i−1}·q_i < 0), so every segment takes the short way.
#pragma once

#include <string>
#include <vector>

#include "rot/types.hpp"

namespace rot {

/// The keys with their signs aligned: each negated when its dot product with the (aligned) one
/// before is negative. The same rotations. 2 to 64 unit quaternions.
std::vector<Quat> alignKeySigns(const std::vector<Quat>& keys);

/// SQUAD's inner control points of the aligned keys: s_i = q_i exp(−(log(q_i⁻¹q_{i+1}) +
/// log(q_i⁻¹q_{i−1}))/4) for the inner keys, s_0 = q_0 and s_{K−1} = q_{K−1} at the ends.
std::vector<Quat> squadControlPoints(const std::vector<Quat>& keys);

/// SQUAD at t ∈ [0, 1]: on segment i, slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 − h))
/// with the aligned keys and the given controls (one per key, from squadControlPoints). It passes
/// through every key.
Quat squad(const std::vector<Quat>& keys, const std::vector<Quat>& controls, double t);

/// Piecewise SLERP at t ∈ [0, 1]: slerp(q_i, q_{i+1}, h) on segment i of the aligned keys.
Quat piecewiseSlerp(const std::vector<Quat>& keys, double t);

enum class KeyframeMethod { PiecewiseSlerp, Squad };
/// "piecewise-slerp" or "squad".
KeyframeMethod parseKeyframeMethod(const std::string& name);

/// A keyframe curve sampled at n evenly spaced t in [0, 1].
struct KeyframePath {
  std::vector<Quat> quats;
  /// ω in the fixed frame (q̇ = ½ ω q), radians per unit t, of the segment the sample belongs to
  /// (at an inner key: the segment that starts there), so a plot shows the jumps at the keys.
  std::vector<Vec3> angularVelocity;
  std::vector<double> angularSpeed;  ///< |ω|
};

/// The curve of `method` through `keys` at n points (2 ≤ n ≤ 100000).
KeyframePath keyframePath(KeyframeMethod method, const std::vector<Quat>& keys, int n);

/// ω of the curve of `method` at t, from the left (the segment ending at t, when t is a key) or the
/// right: so tests and plots can compare both sides of a key.
Vec3 keyframeAngularVelocity(KeyframeMethod method, const std::vector<Quat>& keys, double t, bool fromLeft);

}  // namespace rot
