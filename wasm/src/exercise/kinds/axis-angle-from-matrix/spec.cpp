// The native tests' specification of "axis-angle-from-matrix": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specAxisAngleFromMatrix() {
  return {[](const Json& v) {
            // (−θ, −u), θ + 360°, and the same axis typed with a rounding error.
            const std::vector<double> e = numbersOf(v["expected"]);
            return std::vector<Json>{withFields(v["expected"], {-e[0], -e[1], -e[2], -e[3]}),
                                     withFields(v["expected"], {e[0], e[1], e[2], e[3] + 360}),
                                     withFields(v["expected"], {e[0] * 1.001, e[1], e[2], e[3]})};
          },
          [](const Json& v) {
            const std::vector<double> e = numbersOf(v["expected"]);
            const double rad = e[3] * kDegToRad;
            std::map<std::string, Json> m = {
                {"angle-sign", withFields(v["expected"], {e[0], e[1], e[2], -e[3]})},
                {"unnormalized", withFields(v["expected"], {3 * e[0], 3 * e[1], 3 * e[2], e[3]})}};
            // Radians typed in the degrees box: only a mistake the grader can name when it
            // does not happen to build the same rotation.
            const ref::M3 R = valueMatrix(v["values"], "R");
            const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            const ref::M3 asDegrees = ref::matrixAxisAngle({e[0] / n, e[1] / n, e[2] / n}, rad * kDegToRad);
            if (ref::maxDiff(asDegrees, R) > 0.05)
              m["degrees-radians"] = withFields(v["expected"], {e[0], e[1], e[2], rad});
            return m;
          }};
}

}  // namespace rot::exercise::spec
