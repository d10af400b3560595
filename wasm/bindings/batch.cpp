#include "batch.hpp"

#include <emscripten/val.h>

#include <vector>

#include "rot/kernels.hpp"
#include "rot/rot.hpp"

namespace batch {

using namespace rot;

namespace {
const double* in(Address a) { return reinterpret_cast<const double*>(a); }
double* outAt(Address a) { return reinterpret_cast<double*>(a); }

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
    const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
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

void quatMultiply(Address a, Address b, Address out, int n) {
  requireCount(n);
  requireFiniteItems(in(a), n, 4, "a");
  requireFiniteItems(in(b), n, 4, "b");
  for (int i = 0; i < n; ++i) put(outAt(out), i, kernel::multiply(quatAt(in(a), i), quatAt(in(b), i)));
}

void matrixFromQuat(Address q, Address out, int n) {
  requireCount(n);
  requireUnitItems(in(q), n, "q");
  for (int i = 0; i < n; ++i) {
    const Quat u = quatAt(in(q), i);
    const double norm = std::sqrt(u.w * u.w + u.x * u.x + u.y * u.y + u.z * u.z);
    put(outAt(out), i, kernel::matrixFromUnitQuat(quat(u.w / norm, u.x / norm, u.y / norm, u.z / norm)));
  }
}

void quatFromMatrix(Address m, Address out, int n) {
  requireCount(n);
  requireFiniteItems(in(m), n, 9, "m");
  for (int i = 0; i < n; ++i) {
    const Mat3 r = matrixAt(in(m), i);
    const RotationDefect d = rotationDefect(r, kUnitTolerance);
    Quat q;
    if (!d.isRotation || !kernel::quatFromRotationMatrix(r, q))
      itemError("m", i,
                "is not a rotation: |RᵀR − I| = " + formatNumber(d.orthogonality) +
                    ", det = " + formatNumber(d.determinant));
    put(outAt(out), i, quatCanonical(q));
  }
}

void matrixFromEuler(const std::string& seqName, const std::string& kindName, Address angles, Address out,
                     int n) {
  requireCount(n);
  const EulerSequence seq = parseEulerSequence(seqName);
  const bool intrinsic = parseEulerKind(kindName) == EulerKind::Intrinsic;
  const double* a = in(angles);
  requireFiniteItems(a, n, 3, "angles");
  // Extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a) (conventions.hpp, claim 8).
  const int i0 = intrinsic ? seq.first : seq.third, i2 = intrinsic ? seq.third : seq.first;
  for (int i = 0; i < n; ++i) {
    const Vec3 v =
        intrinsic ? Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]) : Vec3(a[3 * i + 2], a[3 * i + 1], a[3 * i]);
    put(outAt(out), i, kernel::principalProduct(i0, seq.second, i2, v));
  }
}

void slerp(Address q0, Address q1, Address t, Address out, int n) {
  requireCount(n);
  requireUnitItems(in(q0), n, "q0");
  requireUnitItems(in(q1), n, "q1");
  requireFiniteItems(in(t), n, 1, "t");
  for (int i = 0; i < n; ++i) {
    const Quat a = quatAt(in(q0), i);
    Quat b = quatAt(in(q1), i);
    // The short path: to whichever of ±q1 is nearer q0.
    if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0) b = quat(-b.w, -b.x, -b.y, -b.z);
    put(outAt(out), i, kernel::slerpArc(a, b, in(t)[i]));
  }
}

void quatRotate(Address q, Address v, Address out, int n) {
  requireCount(n);
  requireUnitItems(in(q), n, "q");
  requireFiniteItems(in(v), n, 3, "v");
  const double* p = in(v);
  double* o = outAt(out);
  for (int i = 0; i < n; ++i) {
    const Vec3 r = kernel::rotate(quatAt(in(q), i), Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    o[3 * i] = r.x, o[3 * i + 1] = r.y, o[3 * i + 2] = r.z;
  }
}

namespace {
std::vector<double> small;  // result of the two val-based entries; copied by the facade at once

std::vector<double> numbers(const val& array, const char* what, size_t stride) {
  if (!array.instanceof (val::global("Float64Array")))
    throw InvalidInput(std::string(what) + " must be a Float64Array");
  std::vector<double> v = emscripten::convertJSArrayToNumberVector<double>(array);
  if (v.size() % stride != 0)
    throw InvalidInput(std::string(what) + " must hold a multiple of " + std::to_string(stride) + " numbers");
  return v;
}
}  // namespace

val angularSpeedAlong(const std::string& method, const val& q0Js, const val& q1Js, int samples) {
  const auto q0 = numbers(q0Js, "q0", 4), q1 = numbers(q1Js, "q1", 4);
  if (q0.size() != 4 || q1.size() != 4) throw InvalidInput("q0 and q1 must be one quaternion each");
  small = rot::angularSpeedAlong(parseInterpolationMethod(method), quatAt(q0.data(), 0), quatAt(q1.data(), 0),
                                 samples);
  return val(emscripten::typed_memory_view(small.size(), small.data()));
}

val dualQuatBlend(const val& dqsJs, const val& weightsJs) {
  const auto d = numbers(dqsJs, "dqs", 8), w = numbers(weightsJs, "weights", 1);
  std::vector<DualQuat> dqs(d.size() / 8);
  for (size_t i = 0; i < dqs.size(); ++i) dqs[i] = {quatAt(d.data(), 2 * i), quatAt(d.data(), 2 * i + 1)};
  const DualQuat r = rot::dualQuatBlend(dqs, w);
  small.assign(8, 0.0);
  put(small.data(), 0, r.real);
  put(small.data(), 1, r.dual);
  return val(emscripten::typed_memory_view(8, small.data()));
}

}  // namespace batch
