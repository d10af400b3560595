#include "rot/euler.hpp"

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
EulerSequence reversed(const EulerSequence& s) { return {s.third, s.second, s.first}; }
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
  const std::string valid = "XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ ZYX ZYZ";
  int axes[3];
  bool ok = name.size() == 3;
  for (int n = 0; ok && n < 3; ++n) {
    const char ch = static_cast<char>(std::toupper(static_cast<unsigned char>(name[n])));
    axes[n] = ch == 'X' ? 0 : ch == 'Y' ? 1 : ch == 'Z' ? 2 : -1;
    ok = axes[n] >= 0;
  }
  ok = ok && axes[0] != axes[1] && axes[1] != axes[2];
  if (!ok) throw InvalidInput("unknown Euler sequence \"" + name + "\": use one of " + valid);
  return {axes[0], axes[1], axes[2]};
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

double wrapAngle(double a) {
  requireFinite(a, "angle");
  double r = std::remainder(a, 2 * kPi);  // in [−π, π]
  if (r <= -kPi) r += 2 * kPi;
  return r;
}

}  // namespace rot
