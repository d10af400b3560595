#include "batch.hpp"

#include <emscripten/val.h>

#include <vector>

#include "rot/rot.hpp"

namespace batch {

using namespace rot;

namespace {
std::vector<double> out;  // reused between calls: the facade copies the view before the next one

std::vector<double> numbers(const val& array, const char* what, size_t stride) {
  if (!array.instanceof (val::global("Float64Array")))
    throw InvalidInput(std::string(what) + " must be a Float64Array");
  std::vector<double> v = emscripten::convertJSArrayToNumberVector<double>(array);
  if (v.size() % stride != 0)
    throw InvalidInput(std::string(what) + " must hold a multiple of " + std::to_string(stride) +
                       " numbers, got " + std::to_string(v.size()));
  return v;
}

size_t sameCount(size_t a, size_t b, const char* what) {
  if (a != b)
    throw InvalidInput(std::string(what) + ": the arrays hold different numbers of items (" +
                       std::to_string(a) + " and " + std::to_string(b) + ")");
  return a;
}

val view(size_t n) { return val(emscripten::typed_memory_view(n, out.data())); }

Quat quatAt(const std::vector<double>& v, size_t i) {
  return quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
}

void put(const Quat& q, size_t i) {
  out[4 * i] = q.w;
  out[4 * i + 1] = q.x;
  out[4 * i + 2] = q.y;
  out[4 * i + 3] = q.z;
}

// Runs f(i) for every item and names the item in the message of any error.
template <typename F>
void forEach(size_t n, F f) {
  size_t i = 0;
  try {
    for (; i < n; ++i) f(i);
  } catch (const InvalidInput& e) {
    throw InvalidInput("item " + std::to_string(i) + ": " + e.what());
  }
}
}  // namespace

val quatMultiply(const val& aJs, const val& bJs) {
  const auto a = numbers(aJs, "a", 4), b = numbers(bJs, "b", 4);
  const size_t n = sameCount(a.size() / 4, b.size() / 4, "quatMultiply");
  out.resize(4 * n);
  forEach(n, [&](size_t i) { put(rot::quatMultiply(quatAt(a, i), quatAt(b, i)), i); });
  return view(4 * n);
}

val matrixFromQuat(const val& qJs) {
  const auto q = numbers(qJs, "q", 4);
  const size_t n = q.size() / 4;
  out.resize(9 * n);
  forEach(n, [&](size_t i) {
    const Array9 m = toRowMajor(rot::matrixFromQuat(quatAt(q, i)));
    std::copy(m.begin(), m.end(), out.begin() + 9 * i);
  });
  return view(9 * n);
}

val quatFromMatrix(const val& mJs) {
  const auto m = numbers(mJs, "m", 9);
  const size_t n = m.size() / 9;
  out.resize(4 * n);
  forEach(n, [&](size_t i) {
    Array9 a;
    std::copy(m.begin() + 9 * i, m.begin() + 9 * i + 9, a.begin());
    put(rot::quatFromMatrix(fromRowMajor(a)), i);
  });
  return view(4 * n);
}

val matrixFromEuler(const std::string& seqName, const std::string& kindName, const val& anglesJs) {
  const EulerSequence seq = parseEulerSequence(seqName);
  const EulerKind kind = parseEulerKind(kindName);
  const auto a = numbers(anglesJs, "angles", 3);
  const size_t n = a.size() / 3;
  out.resize(9 * n);
  forEach(n, [&](size_t i) {
    const Array9 m = toRowMajor(rot::matrixFromEuler(seq, kind, Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2])));
    std::copy(m.begin(), m.end(), out.begin() + 9 * i);
  });
  return view(9 * n);
}

val slerp(const val& q0Js, const val& q1Js, const val& tJs) {
  const auto q0 = numbers(q0Js, "q0", 4), q1 = numbers(q1Js, "q1", 4), t = numbers(tJs, "t", 1);
  const size_t n = sameCount(sameCount(q0.size() / 4, q1.size() / 4, "slerp"), t.size(), "slerp");
  out.resize(4 * n);
  forEach(n, [&](size_t i) { put(rot::slerp(quatAt(q0, i), quatAt(q1, i), t[i], Path::Short), i); });
  return view(4 * n);
}

val quatRotate(const val& qJs, const val& vJs) {
  const auto q = numbers(qJs, "q", 4), v = numbers(vJs, "v", 3);
  const size_t n = sameCount(q.size() / 4, v.size() / 3, "quatRotate");
  out.resize(3 * n);
  forEach(n, [&](size_t i) {
    const Vec3 p = rot::quatRotate(quatAt(q, i), Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
    out[3 * i] = p.x;
    out[3 * i + 1] = p.y;
    out[3 * i + 2] = p.z;
  });
  return view(3 * n);
}

val angularSpeedAlong(const std::string& method, const val& q0Js, const val& q1Js, int samples) {
  const auto q0 = numbers(q0Js, "q0", 4), q1 = numbers(q1Js, "q1", 4);
  if (q0.size() != 4 || q1.size() != 4) throw InvalidInput("q0 and q1 must be one quaternion each");
  out = rot::angularSpeedAlong(parseInterpolationMethod(method), quatAt(q0, 0), quatAt(q1, 0), samples);
  return view(out.size());
}

val dualQuatBlend(const val& dqsJs, const val& weightsJs) {
  const auto d = numbers(dqsJs, "dqs", 8), w = numbers(weightsJs, "weights", 1);
  std::vector<DualQuat> dqs(d.size() / 8);
  for (size_t i = 0; i < dqs.size(); ++i) dqs[i] = {quatAt(d, 2 * i), quatAt(d, 2 * i + 1)};
  const DualQuat r = rot::dualQuatBlend(dqs, w);
  out.resize(8);
  put(r.real, 0);
  put(r.dual, 1);
  return view(8);
}

}  // namespace batch
