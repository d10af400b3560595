// The native tests' specification of "matrix-from-axis-angle": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
// I + a K + b K², K the cross-product matrix of k typed in entry by entry, the products by ref::mul.
ref::M3 rodriguesWith(const ref::V3& k, double a, double b) {
  const ref::M3 K = {{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
  const ref::M3 K2 = ref::mul(K, K);
  ref::M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = (i == j ? 1.0 : 0.0) + a * K[i][j] + b * K2[i][j];
  return m;
}
}  // namespace

KindSpec specMatrixFromAxisAngle() {
  return {[](const Json& v) {
            // The same matrix typed as exact forms would parse: within the 6-digit rounding.
            return std::vector<Json>{nearby(v)};
          },
          [](const Json& v) {
            const ref::V3 d = valueVector(v["values"], "direction");
            const double deg = v["values"]["angle"]["value"];
            const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const ref::V3 u = {d[0] / n, d[1] / n, d[2] / n};
            const double t = deg * kDegToRad, s = std::sin(t), c = std::cos(t);
            // The right answer from the vector form, column by column, to check the statement first.
            EXPECT_LT(ref::maxDiff(rodriguesWith(u, s, 1 - c), ref::matrixAxisAngle(u, t)), 1e-12);
            return std::map<std::string, Json>{
                {"unnormalized", submit(flat(rodriguesWith(d, s, 1 - c)))},
                {"sin-cos-swapped", submit(flat(rodriguesWith(u, c, 1 - s)))},
                {"cross-term-sign", submit(flat(ref::transpose(ref::matrixAxisAngle(u, t))))},
                {"degrees-radians", submit(flat(ref::matrixAxisAngle(u, deg)))}};
          }};
}

}  // namespace rot::exercise::spec
