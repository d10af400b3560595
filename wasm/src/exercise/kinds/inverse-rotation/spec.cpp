// The native tests' specification of "inverse-rotation": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specInverseRotation() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            return std::map<std::string, Json>{
                {"inverse-not-taken", submit(flat(valueMatrix(v["values"], "R")))},
                // A slip that leaves SO(3): columns that are not orthonormal.
                {"not-a-rotation", submit({1, 2, 3, 4, 5, 6, 7, 8, 10})}};
          }};
}

}  // namespace rot::exercise::spec
