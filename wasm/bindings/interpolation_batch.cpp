// Lesson 6's interpolation entries that take or return many quaternions: lists of numbers in the module's
// memory (an address and a count each), one result buffer out (module_numbers.hpp; the facade copies it at
// once).
#include <string>
#include <vector>

#include "batch.hpp"
#include "module_numbers.hpp"
#include "rot/rot.hpp"

namespace batch {

using namespace rot;

Address interpolationPath(const std::string& method, const std::string& seq, const std::string& kind,
                          Address q0, int q0Count, Address q1, int q1Count, int n) {
  const PathMethod m = parsePathMethod(method);
  const EulerConvention euler = m == PathMethod::Euler
                                    ? EulerConvention{parseEulerSequence(seq), parseEulerKind(kind)}
                                    : EulerConvention{kEulerSequences[0], EulerKind::Intrinsic};
  const Quat from = oneQuatAt(q0, q0Count, "q0");
  const InterpolationPath path = rot::interpolationPath(m, from, oneQuatAt(q1, q1Count, "q1"), n, euler);
  Result& r = result();
  r.begin();
  for (const Quat& q : path.quats) r.push(q);
  r.push(path.norms.begin(), path.norms.end());
  r.push(path.angularSpeed.begin(), path.angularSpeed.end());
  return r.done();
}

Address alignKeySigns(Address keys, int count) {
  const std::vector<Quat> q = rot::alignKeySigns(quatsAt(keys, count, "keys"));
  Result& r = result();
  r.begin();
  for (const Quat& k : q) r.push(k);
  return r.done();
}

Address squadControlPoints(Address keys, int count) {
  const std::vector<Quat> s = rot::squadControlPoints(quatsAt(keys, count, "keys"));
  Result& r = result();
  r.begin();
  for (const Quat& k : s) r.push(k);
  return r.done();
}

Address squad(Address keys, int keyCount, Address controls, int controlCount, double t) {
  const std::vector<Quat> k = quatsAt(keys, keyCount, "keys");
  const Quat q = rot::squad(k, quatsAt(controls, controlCount, "controls"), t);
  Result& r = result();
  r.begin();
  r.push(q);
  return r.done();
}

Address piecewiseSlerp(Address keys, int count, double t) {
  const Quat q = rot::piecewiseSlerp(quatsAt(keys, count, "keys"), t);
  Result& r = result();
  r.begin();
  r.push(q);
  return r.done();
}

Address keyframePath(const std::string& method, Address keys, int count, int n) {
  const KeyframeMethod m = parseKeyframeMethod(method);
  const KeyframePath path = rot::keyframePath(m, quatsAt(keys, count, "keys"), n);
  Result& r = result();
  r.begin();
  for (const Quat& q : path.quats) r.push(q);
  for (const Vec3& w : path.angularVelocity) r.push(w);
  r.push(path.angularSpeed.begin(), path.angularSpeed.end());
  return r.done();
}

Address keyframeAngularVelocity(const std::string& method, Address keys, int count, double t, bool fromLeft) {
  const KeyframeMethod m = parseKeyframeMethod(method);
  const Vec3 w = rot::keyframeAngularVelocity(m, quatsAt(keys, count, "keys"), t, fromLeft);
  Result& r = result();
  r.begin();
  r.push(w);
  return r.done();
}

Address turnTowards(Address q, int qCount, Address target, int targetCount, double k, double dt, int frames,
                    bool naive) {
  const Quat to = oneQuatAt(target, targetCount, "target");
  const std::vector<Quat> path = rot::turnTowards(oneQuatAt(q, qCount, "q"), to, k, dt, frames, naive);
  Result& r = result();
  r.begin();
  for (const Quat& p : path) r.push(p);
  for (const Quat& p : path) r.push(geodesicAngle(p, to));
  return r.done();
}

}  // namespace batch
