#include "rot/batch.hpp"

#include <algorithm>
#include <cmath>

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

void requireFiniteItems(const double* p, int n, int stride, const char* what) {
  for (int i = 0; i < n * stride; ++i)
    if (!std::isfinite(p[i]))
      itemError(what, i / stride, "must hold finite numbers, got " + formatNumber(p[i]));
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
}  // namespace

void quatMultiply(const double* a, const double* b, double* out, int n) {
  requireCount(n);
  requireFiniteItems(a, n, 4, "a");
  requireFiniteItems(b, n, 4, "b");
  for (int i = 0; i < n; ++i) put(out, i, kernel::multiply(quatAt(a, i), quatAt(b, i)));
}

void matrixFromQuat(const double* q, double* out, int n) {
  requireCount(n);
  requireUnitItems(q, n, "q");
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(q, i);
    const double norm = kernel::norm(u);
    put(out, i, kernel::matrixFromUnitQuat(quat(u.w / norm, u.x / norm, u.y / norm, u.z / norm)));
  }
}

void quatFromMatrix(const double* m, double* out, int n) {
  requireCount(n);
  requireFiniteItems(m, n, 9, "m");
  for (int i = 0; i < n; ++i) {
    const Mat3 r = matrixAt(m, i);
    const RotationDefect d = rotationDefect(r, kUnitTolerance);
    Quat q;
    if (!d.isRotation || !kernel::quatFromRotationMatrix(r, q))
      itemError("m", i,
                "is not a rotation: |RᵀR − I| = " + formatNumber(d.orthogonality) +
                    ", det = " + formatNumber(d.determinant));
    put(out, i, quatCanonical(q));
  }
}

void matrixFromEuler(const std::string& seqName, const std::string& kindName, const double* angles,
                     double* out, int n) {
  requireCount(n);
  const EulerSequence seq = parseEulerSequence(seqName);
  const bool intrinsic = parseEulerKind(kindName) == EulerKind::Intrinsic;
  const double* a = angles;
  requireFiniteItems(a, n, 3, "angles");
  // Extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a) (conventions.hpp, claim 8).
  const EulerSequence s = intrinsic ? seq : seq.reversed();
  for (int i = 0; i < n; ++i) {
    const Vec3 v =
        intrinsic ? Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : Vec3(a[3 * i + 2], a[3 * i + 1], a[3 * i]);
    put(out, i, kernel::principalProduct(s.first, s.second, s.third, v));
  }
}

void slerp(const double* q0, const double* q1, const double* t, double* out, int n) {
  requireCount(n);
  requireUnitItems(q0, n, "q0");
  requireUnitItems(q1, n, "q1");
  requireFiniteItems(t, n, 1, "t");
  for (int i = 0; i < n; ++i) {
    const Quat a = quatAt(q0, i);
    Quat b = quatAt(q1, i);
    // The short path: to whichever of ±q1 is nearer q0.
    if (kernel::dot(a, b) < 0) b = kernel::scaled(b, -1);
    put(out, i, kernel::slerpArc(a, b, t[i]));
  }
}

void quatRotate(const double* q, const double* v, double* out, int n) {
  requireCount(n);
  requireUnitItems(q, n, "q");
  requireFiniteItems(v, n, 3, "v");
  const double* p = v;
  double* o = out;
  for (int i = 0; i < n; ++i) {
    const Vec3 r = kernel::rotate(quatAt(q, i), Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    o[3 * i] = r.x, o[3 * i + 1] = r.y, o[3 * i + 2] = r.z;
  }
}

}  // namespace rot::batch
