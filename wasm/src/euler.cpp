#include "rot/euler.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/kernels.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
const char kAxisNames[3] = {'X', 'Y', 'Z'};

// +1 when (i, j, k) is a cyclic permutation of (x, y, z), −1 otherwise.
int parity(int i, int j, int k) { return ((j - i + 3) % 3 == 1 && (k - j + 3) % 3 == 1) ? 1 : -1; }

// Extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a): everything below works on the intrinsic product.
EulerSequence reversed(const EulerSequence& s) { return s.reversed(); }
Vec3 reversed(const Vec3& a) { return Vec3(a.z, a.y, a.x); }

struct Intrinsic {
  Vec3 angles, alternative;
  bool lock;
};

// The angles (a, b, c) with m = R_i(a) R_j(b) R_l(c), l the third axis.
Intrinsic intrinsicFromMatrix(const EulerSequence& s, const Mat3& mm) {
  auto m = [&](int r, int c) { return mm[c][r]; };
  const int i = s.first, j = s.second;
  const bool proper = s.isProperEuler();
  const int k = 3 - i - j;  // the axis named in neither of the first two places
  const int e = parity(i, j, k);
  double a, b, sinDistance;
  if (proper) {
    // m(i, i) = cos b and the rest of row i has length sin b.
    sinDistance = std::hypot(m(i, j), m(i, k));
    b = std::atan2(sinDistance, m(i, i));  // in [0, π]
    a = std::atan2(m(j, i), -e * m(k, i));
  } else {
    // m(i, k) = e sin b and the rest of row i has length cos b.
    sinDistance = std::hypot(m(i, i), m(i, j));
    b = std::atan2(e * m(i, k), sinDistance);  // in [−π/2, π/2]
    a = std::atan2(-e * m(j, k), m(k, k));
  }
  Intrinsic out;
  out.lock = sinDistance < kGimbalLockTolerance;
  if (out.lock) {
    // Only a ± c is fixed: by convention c = 0, and column j of m is R_i(a) e_j.
    const int next = (i + 1) % 3, after = (i + 2) % 3;
    a = (j == next) ? std::atan2(m(after, j), m(next, j)) : std::atan2(-m(next, j), m(after, j));
    out.angles = Vec3(wrapAngle(a), b, 0.0);
    out.alternative = out.angles;
    return out;
  }
  // c from what is left, R_j(b)ᵀ R_i(a)ᵀ m = R_l(c), whose entries are O(1) even near the lock
  // (so the noise in a is compensated by c instead of amplified).
  const int l = s.third;
  const Mat3 rest = glm::transpose(rotationAboutPrincipalAxis(j, b)) *
                    glm::transpose(rotationAboutPrincipalAxis(i, a)) * mm;
  const int ln = (l + 1) % 3, la = (l + 2) % 3;
  const double c = std::atan2(rest[ln][la], rest[ln][ln]);  // R_l(c)(la, ln) = sin c
  out.angles = Vec3(wrapAngle(a), b, wrapAngle(c));
  // The second solution: R_i(a + π) R_j(−b) R_i(c + π) for proper sequences,
  // R_i(a + π) R_j(π − b) R_k(c + π) for Tait–Bryan ones.
  out.alternative = Vec3(wrapAngle(a + kPi), wrapAngle(proper ? -b : kPi - b), wrapAngle(c + kPi));
  return out;
}
}  // namespace

std::string EulerSequence::name() const { return {kAxisNames[first], kAxisNames[second], kAxisNames[third]}; }

EulerSequence parseEulerSequence(const std::string& name) {
  std::string upper;
  for (const char ch : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const EulerSequence& s : kEulerSequences)
    if (s.name() == upper) return s;
  // The message lists the 12 in alphabetical order (as it always has).
  std::array<std::string, kEulerSequences.size()> names;
  for (size_t n = 0; n < names.size(); ++n) names[n] = kEulerSequences[n].name();
  std::sort(names.begin(), names.end());
  std::string valid;
  for (const std::string& n : names) valid += (valid.empty() ? "" : " ") + n;
  throw InvalidInput("unknown Euler sequence \"" + name + "\": use one of " + valid);
}

EulerKind parseEulerKind(const std::string& name) {
  if (name == "intrinsic") return EulerKind::Intrinsic;
  if (name == "extrinsic") return EulerKind::Extrinsic;
  throw InvalidInput("unknown Euler kind \"" + name + "\": use \"intrinsic\" or \"extrinsic\"");
}

Mat3 matrixFromEuler(const EulerSequence& seq, EulerKind kind, const Vec3& angles) {
  requireFinite(angles, "angles");
  const EulerSequence s = kind == EulerKind::Intrinsic ? seq : reversed(seq);
  const Vec3 a = kind == EulerKind::Intrinsic ? angles : reversed(angles);
  return kernel::principalProduct(s.first, s.second, s.third, a);
}

Quat quatFromEuler(const EulerSequence& seq, EulerKind kind, const Vec3& angles) {
  requireFinite(angles, "angles");
  const EulerSequence s = kind == EulerKind::Intrinsic ? seq : reversed(seq);
  const Vec3 a = kind == EulerKind::Intrinsic ? angles : reversed(angles);
  return quatMultiply(
      quatMultiply(quatAboutPrincipalAxis(s.first, a.x), quatAboutPrincipalAxis(s.second, a.y)),
      quatAboutPrincipalAxis(s.third, a.z));
}

EulerAngles eulerFromMatrix(const EulerSequence& seq, EulerKind kind, const Mat3& m) {
  requireRotation(m, "matrix");
  const bool intrinsic = kind == EulerKind::Intrinsic;
  const Intrinsic r = intrinsicFromMatrix(intrinsic ? seq : reversed(seq), m);
  if (intrinsic) return {r.angles, r.alternative, r.lock};
  return {reversed(r.angles), reversed(r.alternative), r.lock};
}

EulerAngles eulerFromQuat(const EulerSequence& seq, EulerKind kind, const Quat& q) {
  return eulerFromMatrix(seq, kind, matrixFromQuat(q));
}

EulerReading otherReading(const EulerSequence& seq, EulerKind kind, const Vec3& angles) {
  requireFinite(angles, "angles");
  const EulerKind other = kind == EulerKind::Intrinsic ? EulerKind::Extrinsic : EulerKind::Intrinsic;
  return {seq.reversed(), other, reversed(angles)};
}

Mat3 eulerPartialProduct(const EulerSequence& seq, EulerKind kind, const Vec3& angles, double progress) {
  requireFinite(angles, "angles");
  requireFinite(progress, "progress");
  const double p = std::clamp(progress, 0.0, 3.0);
  const int axes[3] = {seq.first, seq.second, seq.third};
  Mat3 m(1.0);
  for (int i = 0; i < 3 && i < p; ++i) {
    const double fraction = std::min(1.0, p - i);
    const Mat3 step = rotationAboutPrincipalAxis(axes[i], angles[i] * fraction);
    m = kind == EulerKind::Intrinsic ? m * step : step * m;
  }
  return m;
}

Vec3 eulerStepAxis(const EulerSequence& seq, EulerKind kind, const Vec3& angles, int index) {
  requireFinite(angles, "angles");
  if (index < 0 || index > 2)
    throw InvalidInput("index must be 0, 1 or 2 (the step), got " + std::to_string(index));
  const int axes[3] = {seq.first, seq.second, seq.third};
  Vec3 unit(0.0);
  unit[axes[index]] = 1.0;
  if (kind == EulerKind::Extrinsic) return unit;
  return eulerPartialProduct(seq, kind, angles, index) * unit;
}

LockFamilyMember eulerLockFamilyMember(const EulerSequence& seq, EulerKind kind, const Mat3& m,
                                       const Vec3& lockAngles, double free) {
  requireRotation(m, "matrix");
  requireFinite(lockAngles, "lockAngles");
  requireFinite(free, "free");
  // In the intrinsic reading i j l: s = e_i · R_j(b) e_l, ±1 at the lock.
  const EulerSequence s = kind == EulerKind::Intrinsic ? seq : seq.reversed();
  const Mat3 middle = rotationAboutPrincipalAxis(s.second, lockAngles.y);
  const double sign = middle[s.third][s.first];  // row first, column third
  LockFamilyMember out;
  out.relation = sign >= 0 ? LockRelation::Sum : LockRelation::Difference;
  const int freeSlot = kind == EulerKind::Intrinsic ? 2 : 0, otherSlot = 2 - freeSlot;
  out.angles = lockAngles;
  out.angles[freeSlot] = wrapAngle(free);
  // sum: other + free stays what was read at the lock; difference: other − free does.
  out.angles[otherSlot] =
      wrapAngle(lockAngles[otherSlot] + (out.relation == LockRelation::Sum ? -free : free));
  out.error = geodesicAngle(quatFromMatrix(matrixFromEuler(seq, kind, out.angles)), quatFromMatrix(m));
  return out;
}

double wrapAngle(double a) {
  requireFinite(a, "angle");
  double r = std::remainder(a, 2 * kPi);  // in [−π, π]
  if (r <= -kPi) r += 2 * kPi;
  return r;
}

}  // namespace rot
