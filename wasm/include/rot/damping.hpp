// "Turn towards a target" as game engines write it, frame by frame: cur = slerp(cur, target, α).
// With a fixed α = k·dt the result depends on the frame rate; with α = 1 − e^{−k·dt} the remaining
// angle after time T is Ω₀ e^{−kT} whatever the frame rate, because successive slerps along one great
// arc compose: (1 − α₁)(1 − α₂)… = e^{−k(dt₁ + dt₂ + …)}.
#pragma once

#include <vector>

#include "rot/types.hpp"

namespace rot {

/// 1 − e^{−k·dt}, computed as −expm1(−k·dt) (precise for small k·dt). k ≥ 0 in 1/seconds, dt ≥ 0 in
/// seconds, both finite.
double dampedSlerpFactor(double k, double dt);

/// The orientations after each of `frames` frames (0 ≤ frames ≤ 100000) of cur = slerp(cur, target, α)
/// from cur = q, short path, with α = dampedSlerpFactor(k, dt), or the naive α = k·dt when `naive`
/// (not clamped: past 1 it overshoots the target, as the naive code does).
std::vector<Quat> turnTowards(const Quat& q, const Quat& target, double k, double dt, int frames, bool naive);

}  // namespace rot
