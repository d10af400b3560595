// Native (and "wasm inside") side of the skinning benchmark (bench/skinning-bench.mjs): rot::skinning's LBS
// and DLB, checked and unchecked, over a mesh of n vertices with k bones each, one whole-mesh deformation a
// "frame", each timing the best of `repeats` runs of `passes` frames. Prints one JSON object per line:
// {"name": "lbs" | "dlb" | "lbs/unchecked" | "dlb/unchecked", "nsPerVertex": …}. The timing is this process's
// CPU time (std::clock), as the JS side reads process.cpuUsage(): on a shared machine the wall clock charges
// the work for the time others hold the processor.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <random>
#include <vector>

#include "rot/rot.hpp"
#include "rot/skinning.hpp"

using namespace rot;

namespace {
volatile double sink;  // keeps the optimizer from dropping the work

double bestNsPerVertex(int n, int repeats, int passes, const std::function<void()>& frame) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t t0 = std::clock();
    for (int p = 0; p < passes; ++p) frame();
    const std::clock_t t1 = std::clock();
    const double ns = 1e9 * static_cast<double>(t1 - t0) / CLOCKS_PER_SEC;
    best = std::min(best, ns / (static_cast<double>(n) * passes));
  }
  return best;
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int k = argc > 2 ? std::atoi(argv[2]) : 4;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  const int passes = argc > 4 ? std::atoi(argv[4]) : 10;
  const int boneCount = 8;
  // The same kind of mesh and pose as the JS side: random positions, k random bones with weights summing
  // to 1.
  std::mt19937_64 rng(42);
  auto uni = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<double> rest(3 * n), weights(k * n), out(3 * n), matrices(12 * boneCount),
      dualQuats(8 * boneCount);
  std::vector<int32_t> bones(k * n);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) rest[3 * i + c] = 6 * uni() - 3;
    double sum = 0;
    for (int j = 0; j < k; ++j) sum += weights[k * i + j] = 0.05 + uni();
    for (int j = 0; j < k; ++j) {
      weights[k * i + j] /= sum;
      bones[k * i + j] = static_cast<int32_t>(rng() % boneCount);
    }
  }
  for (int b = 0; b < boneCount; ++b) {
    const Quat q = quatNormalize(quat(uni() - 0.5, uni() - 0.5, uni() - 0.5, uni() - 0.5));
    const Vec3 t(4 * uni() - 2, 4 * uni() - 2, 4 * uni() - 2);
    const Array9 r = toRowMajor(matrixFromQuat(q));
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) matrices[12 * b + 4 * row + c] = r[3 * row + c];
      matrices[12 * b + 4 * row + 3] = t[row];
    }
    const DualQuat dq = dualQuatFromRotationTranslation(q, t);
    const Array4 re = toArray(dq.real), du = toArray(dq.dual);
    std::copy(re.begin(), re.end(), dualQuats.begin() + 8 * b);
    std::copy(du.begin(), du.end(), dualQuats.begin() + 8 * b + 4);
  }
  auto report = [&](const char* name, const std::function<void()>& frame) {
    std::printf("{\"name\": \"%s\", \"nsPerVertex\": %.4f}\n", name,
                bestNsPerVertex(n, repeats, passes, frame));
    sink = out[0];
  };
  namespace s = skinning;
  const double* m = matrices.data();
  const double* d = dualQuats.data();
  report("lbs",
         [&] { s::linearBlend(rest.data(), bones.data(), weights.data(), k, m, boneCount, out.data(), n); });
  report("dlb", [&] {
    s::dualQuatBlend(rest.data(), bones.data(), weights.data(), k, d, boneCount, out.data(), n);
  });
  report("lbs/unchecked", [&] {
    s::unchecked::linearBlend(rest.data(), bones.data(), weights.data(), k, m, boneCount, out.data(), n);
  });
  report("dlb/unchecked", [&] {
    s::unchecked::dualQuatBlend(rest.data(), bones.data(), weights.data(), k, d, boneCount, out.data(), n);
  });
  return 0;
}
