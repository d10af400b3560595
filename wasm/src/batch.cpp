#include "rot/batch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rot/kernels.hpp"
#include "rot/rot.hpp"

namespace rot::batch {

namespace {

void requireCount(int n) {
  if (n < 0) throw InvalidInput("the number of items must not be negative");
}

// Names the item and what is wrong, as the single-item API does for its argument.
[[noreturn]] void itemError(const char* what, int i, const std::string& why) {
  throw InvalidInput(std::string(what) + ", item " + std::to_string(i) + ": " + why);
}

// The exact checks, in order, run only once the fused pass has seen a bad item: they find the
// first one and throw its message.
void requireFiniteItems(const double* p, int n, int stride, const char* what) {
  for (int i = 0; i < n * stride; ++i) {
    if (!std::isfinite(p[i]))
      itemError(what, i / stride, "must hold finite numbers, got " + formatNumber(p[i]));
    if (std::abs(p[i]) > kMaxMagnitude)
      itemError(
          what, i / stride,
          "holds a number too large (" + formatNumber(p[i]) + "): at most " + formatNumber(kMaxMagnitude));
  }
}

Quat quatAt(const double* p, int i) { return quat(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]); }

void requireUnitItems(const double* p, int n, const char* what) {
  requireFiniteItems(p, n, 4, what);
  for (int i = 0; i < n; ++i) {
    const Quat q = quatAt(p, i);
    const double norm = kernel::norm(q);
    if (std::abs(norm - 1) > kUnitTolerance)
      itemError(what, i, "must be a unit quaternion (its norm is " + formatNumber(norm) + ")");
  }
}

// The fused pass's tests: cheap, branch-free, and never looser than the exact ones above.
// Within ±kMaxMagnitude (the single-item API's range, checks.hpp); NaN fails every comparison.
inline bool finite1(double x) { return std::abs(x) <= kMaxMagnitude; }
inline bool finite3(double x, double y, double z) { return finite1(x) & finite1(y) & finite1(z); }
// |q| within kUnitTolerance of 1, tested on |q|² (no square root) against a band a few ulps
// narrower than the exact one, so an item this passes also passes requireUnitItems; an item at the
// very edge goes to the exact check, which decides. NaN and ±∞ fail the comparison.
constexpr double kLow = (1 - kUnitTolerance) * (1 - kUnitTolerance) * (1 + 1e-14);
constexpr double kHigh = (1 + kUnitTolerance) * (1 + kUnitTolerance) * (1 - 1e-14);
inline bool unitBand(const Quat& q) {
  const double n2 = kernel::norm2(q);
  return n2 >= kLow && n2 <= kHigh;
}

// m a rotation within kUnitTolerance (rotationDefect's test) without its square root: ‖mᵀm − I‖²
// and |det m − 1| against bounds a few ulps tighter, so a matrix this passes rotationDefect passes;
// one at the edge goes to rotationDefect. NaN and ±∞ fail the comparisons.
inline bool rotationBand(const Mat3& m) {
  const Mat3 g = glm::transpose(m) * m;
  double e2 = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double e = g[c][r] - (r == c ? 1.0 : 0.0);
      e2 += e * e;
    }
  constexpr double kTol2 = kUnitTolerance * kUnitTolerance * (1 - 1e-12);
  return e2 <= kTol2 && std::abs(glm::determinant(m) - 1) <= kUnitTolerance * (1 - 1e-12);
}

Mat3 matrixAt(const double* p, int i) {
  Array9 a;
  std::copy(p + 9 * i, p + 9 * i + 9, a.begin());
  return fromRowMajor(a);
}

void put(double* out, int i, const Quat& q) {
  out[4 * i] = q.w, out[4 * i + 1] = q.x, out[4 * i + 2] = q.y, out[4 * i + 3] = q.z;
}
void put(double* out, int i, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[9 * i + 3 * r + c] = m[c][r];
}

// Each operation once, with or without the checks (a compile-time flag, so the unchecked loops
// carry no trace of them). A checked loop returns false if some item failed a check.

template <bool Checked>
bool quatMultiplyLoop(const double* a, const double* b, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Quat x = quatAt(a, i), y = quatAt(b, i);
    if constexpr (Checked) ok &= finite3(x.w, x.x, x.y) && finite3(x.z, y.w, y.x) && finite3(y.y, y.z, 0.0);
    put(out, i, kernel::multiply(x, y));
  }
  return ok;
}

template <bool Checked>
bool matrixFromQuatLoop(const double* q, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(q, i);
    if constexpr (Checked) ok &= unitBand(u);
    // Divided by its norm as the single call does, so both give the same bits.
    const double norm = kernel::norm(u);
    put(out, i, kernel::matrixFromUnitQuat(quat(u.w / norm, u.x / norm, u.y / norm, u.z / norm)));
  }
  return ok;
}

[[noreturn]] void notRotation(const double* m, int i) {
  const RotationDefect d = rotationDefect(matrixAt(m, i), kUnitTolerance);
  itemError("m", i,
            "is not a rotation: |RᵀR − I| = " + formatNumber(d.orthogonality) +
                ", det = " + formatNumber(d.determinant));
}

template <bool Checked>
void quatFromMatrixLoop(const double* m, double* out, int n) {
  for (int i = 0; i < n; ++i) {
    const Mat3 r = matrixAt(m, i);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Quat q(nan, nan, nan, nan);
    if constexpr (Checked) {
      // A non-finite number makes the defect NaN, so it fails here too; its own message comes first.
      const bool rotation = rotationBand(r) || rotationDefect(r, kUnitTolerance).isRotation;
      if (!rotation || !kernel::quatFromRotationMatrix(r, q)) {
        requireFiniteItems(m, n, 9, "m");
        notRotation(m, i);
      }
    } else {
      kernel::quatFromRotationMatrix(r, q);
    }
    // Shepperd's q has w ≥ 0, which is already canonical unless w = 0 (a half turn: then the first
    // non-zero part decides). quatCanonical only there: it is a call, and it throws on NaN.
    if (q.w == 0) q = quatCanonical(q);
    put(out, i, q);
  }
}

template <bool Checked>
bool matrixFromEulerLoop(const EulerSequence& seq, bool intrinsic, const double* a, double* out, int n) {
  bool ok = true;
  // Extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a) (conventions.hpp, claim 8).
  const EulerSequence s = intrinsic ? seq : seq.reversed();
  for (int i = 0; i < n; ++i) {
    const Vec3 v =
        intrinsic ? Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : Vec3(a[3 * i + 2], a[3 * i + 1], a[3 * i]);
    if constexpr (Checked) ok &= finite3(v.x, v.y, v.z);
    put(out, i, kernel::principalProduct(s.first, s.second, s.third, v));
  }
  return ok;
}

template <bool Checked>
bool slerpLoop(const double* q0, const double* q1, const double* t, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Quat a = quatAt(q0, i);
    Quat b = quatAt(q1, i);
    if constexpr (Checked) ok &= unitBand(a) && unitBand(b) && finite1(t[i]);
    // The short path: to whichever of ±q1 is nearer q0.
    if (kernel::dot(a, b) < 0) b = kernel::scaled(b, -1);
    put(out, i, kernel::slerpArc(a, b, t[i]));
  }
  return ok;
}

template <bool Checked>
bool quatRotateLoop(const double* q, const double* v, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(q, i);
    const Vec3 p(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    if constexpr (Checked) ok &= unitBand(u) && finite3(p.x, p.y, p.z);
    const Vec3 r = kernel::rotate(u, p);
    out[3 * i] = r.x, out[3 * i + 1] = r.y, out[3 * i + 2] = r.z;
  }
  return ok;
}

}  // namespace

void quatMultiply(const double* a, const double* b, double* out, int n) {
  requireCount(n);
  if (!quatMultiplyLoop<true>(a, b, out, n)) {
    requireFiniteItems(a, n, 4, "a");
    requireFiniteItems(b, n, 4, "b");
  }
}

void matrixFromQuat(const double* q, double* out, int n) {
  requireCount(n);
  if (!matrixFromQuatLoop<true>(q, out, n)) requireUnitItems(q, n, "q");
}

void quatFromMatrix(const double* m, double* out, int n) {
  requireCount(n);
  quatFromMatrixLoop<true>(m, out, n);
}

void matrixFromEuler(const std::string& seqName, const std::string& kindName, const double* angles,
                     double* out, int n) {
  requireCount(n);
  const EulerSequence seq = parseEulerSequence(seqName);
  const bool intrinsic = parseEulerKind(kindName) == EulerKind::Intrinsic;
  if (!matrixFromEulerLoop<true>(seq, intrinsic, angles, out, n)) requireFiniteItems(angles, n, 3, "angles");
}

void slerp(const double* q0, const double* q1, const double* t, double* out, int n) {
  requireCount(n);
  if (!slerpLoop<true>(q0, q1, t, out, n)) {
    requireUnitItems(q0, n, "q0");
    requireUnitItems(q1, n, "q1");
    requireFiniteItems(t, n, 1, "t");
  }
}

void quatRotate(const double* q, const double* v, double* out, int n) {
  requireCount(n);
  if (!quatRotateLoop<true>(q, v, out, n)) {
    requireUnitItems(q, n, "q");
    requireFiniteItems(v, n, 3, "v");
  }
}

namespace unchecked {

void quatMultiply(const double* a, const double* b, double* out, int n) {
  requireCount(n);
  quatMultiplyLoop<false>(a, b, out, n);
}
void matrixFromQuat(const double* q, double* out, int n) {
  requireCount(n);
  matrixFromQuatLoop<false>(q, out, n);
}
void quatFromMatrix(const double* m, double* out, int n) {
  requireCount(n);
  quatFromMatrixLoop<false>(m, out, n);
}
void matrixFromEuler(const std::string& seqName, const std::string& kindName, const double* angles,
                     double* out, int n) {
  requireCount(n);
  const EulerSequence seq = parseEulerSequence(seqName);
  matrixFromEulerLoop<false>(seq, parseEulerKind(kindName) == EulerKind::Intrinsic, angles, out, n);
}
void slerp(const double* q0, const double* q1, const double* t, double* out, int n) {
  requireCount(n);
  slerpLoop<false>(q0, q1, t, out, n);
}
void quatRotate(const double* q, const double* v, double* out, int n) {
  requireCount(n);
  quatRotateLoop<false>(q, v, out, n);
}

}  // namespace unchecked

}  // namespace rot::batch
