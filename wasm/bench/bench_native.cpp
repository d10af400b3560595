// Native side of `npm run bench`: the same batch functions as the WebAssembly batch API
// (rot/batch.hpp), checked and unchecked, over flat arrays of n items, each timing running the batch
// `passes` times over the same arrays (n = 10⁶, 1 pass: out of cache; n = 4096, many passes: in
// cache, as a frame). Prints one JSON object per line: {"name": …, "nsPerOp": …}, the unchecked
// ones named "<batch>/unchecked"; bench/core-bench.mjs puts them beside the wasm and three.js figures.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

#include "rot/batch.hpp"
#include "rot/rot.hpp"

using namespace rot;

namespace {
volatile double sink;  // keeps the optimizer from dropping the work

double bestNsPerOp(size_t n, int repeats, int passes, const std::function<void()>& work) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int p = 0; p < passes; ++p) work();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(
        best, std::chrono::duration<double, std::nano>(t1 - t0).count() / (static_cast<double>(n) * passes));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const int passes = argc > 3 ? std::atoi(argv[3]) : 1;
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

  auto report = [&](const char* name, const std::function<void()>& work) {
    std::printf("{\"name\": \"%s\", \"nsPerOp\": %.4f}\n", name, bestNsPerOp(n, repeats, passes, work));
    sink = out[0];
  };
  // The very functions the WebAssembly batch API runs (rot/batch.hpp), on the same kind of data.
  const int count = static_cast<int>(n);
  report("quatMultiply", [&] { batch::quatMultiply(qa.data(), qb.data(), out.data(), count); });
  report("matrixFromQuat", [&] { batch::matrixFromQuat(qa.data(), out.data(), count); });
  report("quatFromMatrix", [&] { batch::quatFromMatrix(m.data(), out.data(), count); });
  report("matrixFromEuler",
         [&] { batch::matrixFromEuler("ZYX", "intrinsic", angles.data(), out.data(), count); });
  report("slerp", [&] { batch::slerp(qa.data(), qb.data(), t.data(), out.data(), count); });
  report("quatRotate", [&] { batch::quatRotate(qa.data(), v.data(), out.data(), count); });
  namespace u = batch::unchecked;
  report("quatMultiply/unchecked", [&] { u::quatMultiply(qa.data(), qb.data(), out.data(), count); });
  report("matrixFromQuat/unchecked", [&] { u::matrixFromQuat(qa.data(), out.data(), count); });
  report("quatFromMatrix/unchecked", [&] { u::quatFromMatrix(m.data(), out.data(), count); });
  report("matrixFromEuler/unchecked",
         [&] { u::matrixFromEuler("ZYX", "intrinsic", angles.data(), out.data(), count); });
  report("slerp/unchecked", [&] { u::slerp(qa.data(), qb.data(), t.data(), out.data(), count); });
  report("quatRotate/unchecked", [&] { u::quatRotate(qa.data(), v.data(), out.data(), count); });
  // The libm calls the SLERP and Euler kernels make, alone: what the C library costs here (glibc
  // natively, musl compiled to wasm inside the module), beside JS's Math in bench/core-bench.mjs.
  report("libm sin+cos", [&] {
    double acc = 0;
    for (size_t i = 0; i < n; ++i) acc += std::sin(angles[3 * i]) + std::cos(angles[3 * i + 1]);
    out[0] = acc;
  });
  report("libm atan2", [&] {
    double acc = 0;
    for (size_t i = 0; i < n; ++i) acc += std::atan2(v[3 * i], v[3 * i + 1]);
    out[0] = acc;
  });
  return 0;
}
