#include "batch.hpp"

#include <emscripten/val.h>

#include <cmath>
#include <vector>

#include "rot/batch.hpp"
#include "rot/batch_matrix.hpp"
#include "rot/rot.hpp"

namespace batch {

using namespace rot;

namespace {
const double* in(Address a) { return reinterpret_cast<const double*>(a); }
double* outAt(Address a) { return reinterpret_cast<double*>(a); }
}  // namespace

void quatMultiply(Address a, Address b, Address out, int n, bool checked) {
  (checked ? rot::batch::quatMultiply : rot::batch::unchecked::quatMultiply)(in(a), in(b), outAt(out), n);
}
void matrixFromQuat(Address q, Address out, int n, bool checked) {
  (checked ? rot::batch::matrixFromQuat : rot::batch::unchecked::matrixFromQuat)(in(q), outAt(out), n);
}
void quatFromMatrix(Address m, Address out, int n, bool checked) {
  (checked ? rot::batch::quatFromMatrix : rot::batch::unchecked::quatFromMatrix)(in(m), outAt(out), n);
}
void matrixFromEuler(const std::string& seq, const std::string& kind, Address angles, Address out, int n,
                     bool checked) {
  (checked ? rot::batch::matrixFromEuler : rot::batch::unchecked::matrixFromEuler)(seq, kind, in(angles),
                                                                                   outAt(out), n);
}
void slerp(Address q0, Address q1, Address t, Address out, int n, bool checked) {
  (checked ? rot::batch::slerp : rot::batch::unchecked::slerp)(in(q0), in(q1), in(t), outAt(out), n);
}
void quatRotate(Address q, Address v, Address out, int n, bool checked) {
  (checked ? rot::batch::quatRotate : rot::batch::unchecked::quatRotate)(in(q), in(v), outAt(out), n);
}
void matMul(Address a, Address b, Address out, int n, bool checked) {
  (checked ? rot::batch::matMul : rot::batch::unchecked::matMul)(in(a), in(b), outAt(out), n);
}
void matApply(Address m, Address v, Address out, int n, bool checked) {
  (checked ? rot::batch::matApply : rot::batch::unchecked::matApply)(in(m), in(v), outAt(out), n);
}
void stereographicFromQuats(Address q, Address out, int n, bool checked) {
  (checked ? rot::batch::stereographicFromQuats : rot::batch::unchecked::stereographicFromQuats)(
      in(q), outAt(out), n);
}

namespace {
uint64_t seedOf(double seed) {
  if (!(seed >= 0 && seed <= 9007199254740992.0 && std::floor(seed) == seed))
    throw InvalidInput("seed must be a whole number from 0 to 2^53, got " + formatNumber(seed));
  return static_cast<uint64_t>(seed);
}
}  // namespace

void randomQuatsUniform(Address out, int n, double seed) {
  rot::batch::randomQuatsUniform(seedOf(seed), outAt(out), n);
}
void randomQuatsEulerUniform(const std::string& seq, Address out, int n, double seed) {
  rot::batch::randomQuatsEulerUniform(seedOf(seed), seq, outAt(out), n);
}

namespace {
Quat quatAt(const double* p, size_t i) { return quat(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]); }
void put(double* out, size_t i, const Quat& q) {
  out[4 * i] = q.w, out[4 * i + 1] = q.x, out[4 * i + 2] = q.y, out[4 * i + 3] = q.z;
}
}  // namespace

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

val compositionDriftFloat(const val& qJs, int steps, int renormaliseEvery) {
  const auto q = numbers(qJs, "q", 4);
  if (q.size() != 4) throw InvalidInput("q must be one quaternion");
  const FloatDrift d = rot::compositionDriftFloat(quatAt(q.data(), 0), steps, renormaliseEvery);
  // k samples: k step numbers, k norm errors, k defects, then the last quaternion (4) and matrix (9,
  // row-major).
  small.assign(d.steps.begin(), d.steps.end());
  small.insert(small.end(), d.quatNormError.begin(), d.quatNormError.end());
  small.insert(small.end(), d.matrixDefect.begin(), d.matrixDefect.end());
  small.insert(small.end(), {d.quat.w, d.quat.x, d.quat.y, d.quat.z});
  const Array9 m = toRowMajor(d.matrix);
  small.insert(small.end(), m.begin(), m.end());
  return val(emscripten::typed_memory_view(small.size(), small.data()));
}

}  // namespace batch
