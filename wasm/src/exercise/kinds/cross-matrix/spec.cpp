// The native tests' specification of "cross-matrix": the answers that must grade right besides the expected
// one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
// The matrix of v ↦ k × v, column by column: column j is k × e_j.
ref::M3 crossColumns(const ref::V3& k) {
  ref::M3 m{};
  for (int j = 0; j < 3; ++j) {
    ref::V3 e{0, 0, 0};
    e[j] = 1;
    const ref::V3 x = {k[1] * e[2] - k[2] * e[1], k[2] * e[0] - k[0] * e[2], k[0] * e[1] - k[1] * e[0]};
    for (int i = 0; i < 3; ++i) m[i][j] = x[i];
  }
  return m;
}
}  // namespace

KindSpec specCrossMatrix() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const ref::V3 d = valueVector(v["values"], "direction");
            const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const ref::V3 u = {d[0] / n, d[1] / n, d[2] / n};
            return std::map<std::string, Json>{
                {"unnormalized", submit(flat(crossColumns(d)))},
                {"cross-term-sign", submit(flat(ref::transpose(crossColumns(u))))}};
          }};
}

}  // namespace rot::exercise::spec
