// The native tests' specification of "frame-matrix": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specFrameMatrix() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            // The axes written as rows, as on the slide.
            const ref::V3 i = valueVector(v["values"], "i1"), j = valueVector(v["values"], "j1"),
                          k = valueVector(v["values"], "k1");
            return std::map<std::string, Json>{
                {"transposed", submit({i[0], i[1], i[2], j[0], j[1], j[2], k[0], k[1], k[2]})},
                {"not-a-rotation", submit({1, 2, 3, 4, 5, 6, 7, 8, 10})}};
          }};
}

}  // namespace rot::exercise::spec
