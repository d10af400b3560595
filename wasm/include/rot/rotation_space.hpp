// The space of rotations as a place (lesson 4, slides "Espace des rotations : idée intuitive" and
// "Paramétrisation"): the hypersphere S³ of unit quaternions seen through a stereographic
// projection, the angle of a point of S³ read two ways, and rotations drawn at random.
//
// The projection is from the pole −1 = (−1, 0, 0, 0) onto the 3-space w = 0:
//   p = (x, y, z) / (1 + w),   back: q = ((1 − |p|²), 2p) / (1 + |p|²).
// For q = (cos θ/2, sin θ/2 u) this is p = tan(θ/4) u: the identity goes to the origin, the half
// turns (w = 0) to the unit sphere, and −q (the angle θ + 2π about u) to −cot(θ/4) u = −p/|p|²,
// outside it: q and −q, the same rotation, are two points exchanged by the inversion p ↦ −p/|p|².
// The projection keeps both: unlike mrpFromQuat it never flips q to w ≥ 0.
#pragma once

#include <cstdint>
#include <string>

#include "rot/types.hpp"

namespace rot {

/// How close to the pole −1 the projection refuses to go: 1 + w below this would put the point
/// beyond |p| ≈ 1.4·10⁶ with no correct digit left in 1 + w.
inline constexpr double kStereographicPoleGap = 1e-12;

/// p = (x, y, z)/(1 + w) of the unit quaternion q. Refuses q = −1 (the pole, sent to infinity).
/// Near the pole 1 + w keeps an absolute error of about ε, so p a relative one of about ε(1 + |p|²).
Vec3 stereographicFromQuat(const Quat& q);
/// The unit quaternion ((1 − |p|²), 2p)/(1 + |p|²) whose projection is p (any finite p).
Quat quatFromStereographic(const Vec3& p);

/// θ = 2 acos w, the slide's formula, in [0, 2π]. \warning Near the identity (w ≈ 1) acos has an
/// infinite slope: θ keeps only about √ε ≈ 1e-8 of absolute precision, and every θ below about
/// 2e-8 reads as 0 (cos of it rounds to 1).
double angleFromQuatByAcos(const Quat& q);
/// θ = 2 atan2(|v|, w), in [0, 2π]: the same angle, precise everywhere (relative 1e-16 near 0).
double angleFromQuatByAtan2(const Quat& q);

namespace kernel {
/// The projection without checks (q unit, 1 + w not near 0).
inline Vec3 stereographic(const Quat& q) {
  const double s = 1.0 / (1.0 + q.w);
  return Vec3(q.x * s, q.y * s, q.z * s);
}
}  // namespace kernel

}  // namespace rot

namespace rot::batch {

/// The projection of n unit quaternions (4n numbers) into 3n numbers; an error names the first
/// item that is not a unit quaternion or sits at the pole −1.
void stereographicFromQuats(const double* q, double* out, int n);

/// n rotations uniform over SO(3) (the Haar measure), as 4n numbers: Shoemake's method with the
/// exercises' PRNG (rot/exercise/random.hpp), so a seed gives the same points in every browser (and
/// natively, up to the last bit of sin and cos). The sign of each q is as drawn (w ≥ 0 is not forced):
/// uniform over S³ as well.
void randomQuatsUniform(uint64_t seed, double* out, int n);

/// n rotations from three Euler angles each drawn uniformly in its range (first and third in
/// [−π, π), the middle one in [0, π] for proper Euler, [−π/2, π/2] for Tait–Bryan), the naive way:
/// NOT uniform over rotations (the middle angle should have density ∝ sin β, resp. cos β). The
/// sequence is intrinsic, q = q_A(a) q_B(b) q_C(c), sign as the product gives it.
void randomQuatsEulerUniform(uint64_t seed, const std::string& seq, double* out, int n);

namespace unchecked {
void stereographicFromQuats(const double* q, double* out, int n);
}  // namespace unchecked

}  // namespace rot::batch
