// The native tests' specification of "cosine-entry": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specCosineEntry() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const ref::M3 R = valueMatrix(v["values"], "R");
            const std::string a0 = v["values"]["axis0"]["value"], a1 = v["values"]["axis1"]["value"];
            const int r = a0[0] - 'i', c = a1[0] - 'i';
            return std::map<std::string, Json>{{"transposed", submit({std::acos(R[c][r]) / kDegToRad})}};
          }};
}

}  // namespace rot::exercise::spec
