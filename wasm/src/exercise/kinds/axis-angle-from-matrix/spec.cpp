// The native tests' specification of "axis-angle-from-matrix": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specAxisAngleFromMatrix() {
  return {[](const Json& v) {
            // (−θ, −u), θ + 360°, the same axis typed with a rounding error, and (θ, −u) at a half turn.
            const std::vector<double> e = numbersOf(v["expected"]);
            std::vector<Json> same = {withFields(v["expected"], {-e[0], -e[1], -e[2], -e[3]}),
                                      withFields(v["expected"], {e[0], e[1], e[2], e[3] + 360}),
                                      withFields(v["expected"], {e[0] * 1.001, e[1], e[2], e[3]})};
            if (e[3] == 180) same.push_back(withFields(v["expected"], {-e[0], -e[1], -e[2], 180}));
            return same;
          },
          [](const Json& v) {
            const std::vector<double> e = numbersOf(v["expected"]);
            const ref::M3 R = valueMatrix(v["values"], "R");
            std::map<std::string, Json> m = {
                {"unnormalized", withFields(v["expected"], {3 * e[0], 3 * e[1], 3 * e[2], e[3]})}};
            // θ = acos((tr R − 1)/2), then the axis with the wrong sign: the one opposite to
            // vee(R − Rᵀ) = 2 sin θ u. A half turn is symmetric (R − Rᵀ = 0): no such mistake there.
            const ref::V3 w = {R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
            const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            const double theta = std::acos((R[0][0] + R[1][1] + R[2][2] - 1) / 2) / kDegToRad;
            if (wn > 1e-6)
              m["acos-axis-sign"] = withFields(v["expected"], {-w[0] / wn, -w[1] / wn, -w[2] / wn, theta});
            // Radians typed in the degrees box: only a mistake the grader can name when it does not
            // happen to build the same rotation.
            const double rad = e[3] * kDegToRad;
            const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            const ref::M3 asDegrees = ref::matrixAxisAngle({e[0] / n, e[1] / n, e[2] / n}, rad * kDegToRad);
            if (ref::maxDiff(asDegrees, R) > 0.05)
              m["degrees-radians"] = withFields(v["expected"], {e[0], e[1], e[2], rad});
            return m;
          }};
}

}  // namespace rot::exercise::spec
