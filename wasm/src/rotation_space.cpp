#include "rot/rotation_space.hpp"

#include <algorithm>
#include <cmath>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/euler.hpp"
#include "rot/exercise/random.hpp"
#include "rot/kernels.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
// The pole test shared by the single call and the batch, so both refuse the same points.
bool nearPole(const Quat& q) { return !(1.0 + q.w > kStereographicPoleGap); }
const char* kPoleMessage =
    "is the pole −1 of the projection (the 360° turn): it goes to infinity; project −q, the same "
    "rotation, instead";
}  // namespace

Vec3 stereographicFromQuat(const Quat& q) {
  requireUnit(q, "q");
  if (nearPole(q)) throw InvalidInput(std::string("q ") + kPoleMessage);
  return kernel::stereographic(q);
}

Quat quatFromStereographic(const Vec3& p) {
  requireFinite(p, "p");
  const double p2 = glm::dot(p, p);
  if (!std::isfinite(p2)) throw InvalidInput("p is too far from the origin to be projected back");
  const double s = 1.0 / (1.0 + p2);
  return quat((1.0 - p2) * s, 2 * p.x * s, 2 * p.y * s, 2 * p.z * s);
}

double angleFromQuatByAcos(const Quat& q) {
  requireUnit(q, "q");
  // Clamped: a unit quaternion within tolerance may have w a little above 1.
  return 2.0 * std::acos(std::clamp(q.w, -1.0, 1.0));
}

double angleFromQuatByAtan2(const Quat& q) {
  requireUnit(q, "q");
  return 2.0 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
}

}  // namespace rot

namespace rot::batch {

namespace {
void requireCount(int n) {
  if (n < 0) throw InvalidInput("the number of items must not be negative");
}
Quat quatAt(const double* p, int i) { return quat(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]); }
void put(double* out, int i, const Quat& q) {
  out[4 * i] = q.w, out[4 * i + 1] = q.x, out[4 * i + 2] = q.y, out[4 * i + 3] = q.z;
}

// |q|² inside a band a few ulps narrower than requireUnit's, so an item this passes passes it too;
// an item at the very edge goes to the exact check, which decides. NaN fails every comparison.
constexpr double kLow = (1 - kUnitTolerance) * (1 - kUnitTolerance) * (1 + 1e-14);
constexpr double kHigh = (1 + kUnitTolerance) * (1 + kUnitTolerance) * (1 - 1e-14);

template <bool Checked>
bool stereographicLoop(const double* q, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(q, i);
    if constexpr (Checked) {
      const double n2 = kernel::norm2(u);
      ok &= (n2 >= kLow) & (n2 <= kHigh) & !nearPole(u);
    }
    const Vec3 p = kernel::stereographic(u);
    out[3 * i] = p.x, out[3 * i + 1] = p.y, out[3 * i + 2] = p.z;
  }
  return ok;
}

// The exact checks, in order, once the fast pass has seen a bad item: the first one is named.
void requireProjectableItems(const double* q, int n) {
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(q, i);
    const std::string item = "q, item " + std::to_string(i) + ": ";
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(q[4 * i + k]))
        throw InvalidInput(item + "must hold finite numbers, got " + formatNumber(q[4 * i + k]));
    const double norm = kernel::norm(u);
    if (std::abs(norm - 1) > kUnitTolerance)
      throw InvalidInput(item + "must be a unit quaternion (its norm is " + formatNumber(norm) + ")");
    if (nearPole(u)) throw InvalidInput(item + kPoleMessage);
  }
}

double uniformAngle(exercise::Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }
}  // namespace

void stereographicFromQuats(const double* q, double* out, int n) {
  requireCount(n);
  if (!stereographicLoop<true>(q, out, n)) requireProjectableItems(q, n);
}

void randomQuatsUniform(uint64_t seed, double* out, int n) {
  requireCount(n);
  exercise::Rng rng(seed);
  for (int i = 0; i < n; ++i) put(out, i, rng.rotation());
}

void randomQuatsEulerUniform(uint64_t seed, const std::string& seqName, double* out, int n) {
  requireCount(n);
  const EulerSequence seq = parseEulerSequence(seqName);
  const double midLo = seq.isProperEuler() ? 0.0 : -kPi / 2, midHi = seq.isProperEuler() ? kPi : kPi / 2;
  exercise::Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    // One draw per statement: the order of a call's arguments is unspecified (random.hpp).
    const double a = uniformAngle(rng, -kPi, kPi);
    const double b = uniformAngle(rng, midLo, midHi);
    const double c = uniformAngle(rng, -kPi, kPi);
    put(out, i, quatFromEuler(seq, EulerKind::Intrinsic, Vec3(a, b, c)));
  }
}

namespace unchecked {
void stereographicFromQuats(const double* q, double* out, int n) {
  requireCount(n);
  stereographicLoop<false>(q, out, n);
}
}  // namespace unchecked

}  // namespace rot::batch
