#include "batch.hpp"

#include <cmath>
#include <vector>

#include "module_numbers.hpp"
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
}  // namespace

Address angularSpeedAlong(const std::string& method, Address q0, int q0Count, Address q1, int q1Count,
                          int samples) {
  const Numbers a = numbersAt(q0, q0Count, "q0", 4), b = numbersAt(q1, q1Count, "q1", 4);
  if (a.size != 4 || b.size != 4) throw InvalidInput("q0 and q1 must be one quaternion each");
  const std::vector<double> speeds =
      rot::angularSpeedAlong(parseInterpolationMethod(method), quatAt(a.data, 0), quatAt(b.data, 0), samples);
  Result& r = result();
  r.begin();
  r.push(speeds.begin(), speeds.end());
  return r.done();
}

Address dualQuatBlend(Address dqsAddress, int dqsCount, Address weightsAddress, int weightsCount) {
  const Numbers d = numbersAt(dqsAddress, dqsCount, "dqs", 8);
  const Numbers w = numbersAt(weightsAddress, weightsCount, "weights", 1);
  std::vector<DualQuat> dqs(d.size / 8);
  for (size_t i = 0; i < dqs.size(); ++i) dqs[i] = {quatAt(d.data, 2 * i), quatAt(d.data, 2 * i + 1)};
  const DualQuat blend = rot::dualQuatBlend(dqs, std::vector<double>(w.data, w.data + w.size));
  Result& r = result();
  r.begin();
  r.push(blend.real);
  r.push(blend.dual);
  return r.done();
}

Address compositionDriftFloat(Address qAddress, int qCount, int steps, int renormaliseEvery) {
  const Numbers q = numbersAt(qAddress, qCount, "q", 4);
  if (q.size != 4) throw InvalidInput("q must be one quaternion");
  const FloatDrift d = rot::compositionDriftFloat(quatAt(q.data, 0), steps, renormaliseEvery);
  // k samples: k step numbers, k norm errors, k defects, then the last quaternion (4) and matrix (9,
  // row-major).
  Result& r = result();
  r.begin();
  r.push(d.steps.begin(), d.steps.end());
  r.push(d.quatNormError.begin(), d.quatNormError.end());
  r.push(d.matrixDefect.begin(), d.matrixDefect.end());
  r.push(d.quat);
  const Array9 m = toRowMajor(d.matrix);
  r.push(m.begin(), m.end());
  return r.done();
}

}  // namespace batch
