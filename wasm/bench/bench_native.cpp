// Native side of `npm run bench`: the same batches as the WebAssembly batch API (bindings/batch.cpp),
// through the same core functions, over flat arrays of n items. Prints one JSON object per line:
// {"name": …, "nsPerOp": …}; scripts/bench.mjs puts it beside the wasm and three.js figures.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

#include "rot/rot.hpp"

using namespace rot;

namespace {
volatile double sink;  // keeps the optimizer from dropping the work

double bestNsPerOp(size_t n, int repeats, const std::function<void()>& work) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
  }
  return best;
}

Quat at(const std::vector<double>& v, size_t i) {
  return quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
}
}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::mt19937_64 rng(42);
  auto uni = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2 - 1; };
  std::vector<double> qa(4 * n), qb(4 * n), m(9 * n), angles(3 * n), v(3 * n), t(n), out(9 * n);
  for (size_t i = 0; i < n; ++i) {
    const Quat a = quatNormalize(quat(uni(), uni(), uni(), uni()));
    const Quat b = quatNormalize(quat(uni(), uni(), uni(), uni()));
    const Array4 A = toArray(a), B = toArray(b);
    std::copy(A.begin(), A.end(), qa.begin() + 4 * i);
    std::copy(B.begin(), B.end(), qb.begin() + 4 * i);
    const Array9 M = toRowMajor(matrixFromQuat(a));
    std::copy(M.begin(), M.end(), m.begin() + 9 * i);
    for (int k = 0; k < 3; ++k) angles[3 * i + k] = 3 * uni(), v[3 * i + k] = uni();
    t[i] = (uni() + 1) / 2;
  }
  const EulerSequence zyx = parseEulerSequence("ZYX");

  auto report = [&](const char* name, const std::function<void()>& work) {
    std::printf("{\"name\": \"%s\", \"nsPerOp\": %.4f}\n", name, bestNsPerOp(n, repeats, work));
    sink = out[0];
  };
  report("quatMultiply", [&] {
    for (size_t i = 0; i < n; ++i) {
      const Array4 r = toArray(quatMultiply(at(qa, i), at(qb, i)));
      std::copy(r.begin(), r.end(), out.begin() + 4 * i);
    }
  });
  report("matrixFromQuat", [&] {
    for (size_t i = 0; i < n; ++i) {
      const Array9 r = toRowMajor(matrixFromQuat(at(qa, i)));
      std::copy(r.begin(), r.end(), out.begin() + 9 * i);
    }
  });
  report("quatFromMatrix", [&] {
    for (size_t i = 0; i < n; ++i) {
      Array9 a;
      std::copy(m.begin() + 9 * i, m.begin() + 9 * i + 9, a.begin());
      const Array4 r = toArray(quatFromMatrix(fromRowMajor(a)));
      std::copy(r.begin(), r.end(), out.begin() + 4 * i);
    }
  });
  report("matrixFromEuler", [&] {
    for (size_t i = 0; i < n; ++i) {
      const Array9 r = toRowMajor(matrixFromEuler(zyx, EulerKind::Intrinsic,
                                                  Vec3(angles[3 * i], angles[3 * i + 1], angles[3 * i + 2])));
      std::copy(r.begin(), r.end(), out.begin() + 9 * i);
    }
  });
  report("slerp", [&] {
    for (size_t i = 0; i < n; ++i) {
      const Array4 r = toArray(slerp(at(qa, i), at(qb, i), t[i], Path::Short));
      std::copy(r.begin(), r.end(), out.begin() + 4 * i);
    }
  });
  report("quatRotate", [&] {
    for (size_t i = 0; i < n; ++i) {
      const Vec3 r = quatRotate(at(qa, i), Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
      out[3 * i] = r.x, out[3 * i + 1] = r.y, out[3 * i + 2] = r.z;
    }
  });
  return 0;
}
