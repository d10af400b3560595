// Lesson 6's interpolation entries that take or return many quaternions: Float64Arrays in, one view of
// numbers out (into a buffer kept here until the next call; the facade copies it at once).
#include <emscripten/val.h>

#include <string>
#include <vector>

#include "batch.hpp"
#include "rot/rot.hpp"

namespace batch {

using namespace rot;

namespace {
std::vector<double> result;

std::vector<double> numbers(const val& array, const char* what) {
  if (!array.instanceof (val::global("Float64Array")))
    throw InvalidInput(std::string(what) + " must be a Float64Array");
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

std::vector<Quat> quats(const val& array, const char* what) {
  const std::vector<double> v = numbers(array, what);
  if (v.size() % 4 != 0) throw InvalidInput(std::string(what) + " must hold 4 numbers per quaternion");
  std::vector<Quat> q(v.size() / 4);
  for (size_t i = 0; i < q.size(); ++i) q[i] = quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
  return q;
}

Quat oneQuat(const val& array, const char* what) {
  const std::vector<Quat> q = quats(array, what);
  if (q.size() != 1) throw InvalidInput(std::string(what) + " must be one quaternion");
  return q[0];
}

void push(const Quat& q) { result.insert(result.end(), {q.w, q.x, q.y, q.z}); }
void push(const Vec3& v) { result.insert(result.end(), {v.x, v.y, v.z}); }

val view() { return val(emscripten::typed_memory_view(result.size(), result.data())); }
}  // namespace

val interpolationPath(const std::string& method, const std::string& seq, const std::string& kind,
                      const val& q0, const val& q1, int n) {
  const PathMethod m = parsePathMethod(method);
  const EulerConvention euler = m == PathMethod::Euler
                                    ? EulerConvention{parseEulerSequence(seq), parseEulerKind(kind)}
                                    : EulerConvention{kEulerSequences[0], EulerKind::Intrinsic};
  const InterpolationPath path = rot::interpolationPath(m, oneQuat(q0, "q0"), oneQuat(q1, "q1"), n, euler);
  result.clear();
  for (const Quat& q : path.quats) push(q);
  result.insert(result.end(), path.norms.begin(), path.norms.end());
  result.insert(result.end(), path.angularSpeed.begin(), path.angularSpeed.end());
  return view();
}

val alignKeySigns(const val& keys) {
  const std::vector<Quat> q = rot::alignKeySigns(quats(keys, "keys"));
  result.clear();
  for (const Quat& k : q) push(k);
  return view();
}

val squadControlPoints(const val& keys) {
  const std::vector<Quat> s = rot::squadControlPoints(quats(keys, "keys"));
  result.clear();
  for (const Quat& k : s) push(k);
  return view();
}

val squad(const val& keys, const val& controls, double t) {
  const Quat q = rot::squad(quats(keys, "keys"), quats(controls, "controls"), t);
  result.clear();
  push(q);
  return view();
}

val piecewiseSlerp(const val& keys, double t) {
  const Quat q = rot::piecewiseSlerp(quats(keys, "keys"), t);
  result.clear();
  push(q);
  return view();
}

val keyframePath(const std::string& method, const val& keys, int n) {
  const KeyframePath path = rot::keyframePath(parseKeyframeMethod(method), quats(keys, "keys"), n);
  result.clear();
  for (const Quat& q : path.quats) push(q);
  for (const Vec3& w : path.angularVelocity) push(w);
  result.insert(result.end(), path.angularSpeed.begin(), path.angularSpeed.end());
  return view();
}

val keyframeAngularVelocity(const std::string& method, const val& keys, double t, bool fromLeft) {
  const Vec3 w = rot::keyframeAngularVelocity(parseKeyframeMethod(method), quats(keys, "keys"), t, fromLeft);
  result.clear();
  push(w);
  return view();
}

val turnTowards(const val& q, const val& target, double k, double dt, int frames, bool naive) {
  const Quat to = oneQuat(target, "target");
  const std::vector<Quat> path = rot::turnTowards(oneQuat(q, "q"), to, k, dt, frames, naive);
  result.clear();
  for (const Quat& p : path) push(p);
  for (const Quat& p : path) result.push_back(geodesicAngle(p, to));
  return view();
}

}  // namespace batch
