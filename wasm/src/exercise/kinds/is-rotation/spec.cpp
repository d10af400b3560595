// The native tests' specification of "is-rotation": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specIsRotation() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const ref::M3 M = valueMatrix(v["values"], "M");
            const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                               M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
            const ref::M3 MtM = ref::mul(ref::transpose(M), M);
            const bool orthogonal = ref::maxDiff(MtM, ref::Rx(0)) < 1e-9;
            std::map<std::string, Json> m;
            if (orthogonal && det < 0) m["determinant-ignored"] = {{"choice", "rotation"}};
            if (!orthogonal) m["not-a-rotation"] = {{"choice", "rotation"}};
            return m;
          }};
}

}  // namespace rot::exercise::spec
