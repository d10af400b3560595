// The native tests' specification of "quat-from-matrix": −q and a nearby q grade right; the mistakes
// are computed from the statement's matrix, entry by entry, as a student following each wrong
// recipe would (reference maths only). The conjugate is not a mistake at a half turn (q* = −q).
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specQuatFromMatrix() {
  return {[](const Json& v) {
            std::vector<double> q = numbersOf(v["expected"]);
            return std::vector<Json>{withFields(v["expected"], {-q[0], -q[1], -q[2], -q[3]}), nearby(v)};
          },
          [](const Json& v) {
            const ref::M3 m = valueMatrix(v["values"], "R");
            const std::vector<double> q = numbersOf(v["expected"]);
            const double ws = std::sqrt((1 + m[0][0] * m[0][0] + m[1][1] * m[1][1] + m[2][2] * m[2][2]) / 4);
            std::map<std::string, Json> mistakes{
                {"slide-w-formula", submit({ws, (m[2][1] - m[1][2]) / (4 * ws),
                                            (m[0][2] - m[2][0]) / (4 * ws), (m[1][0] - m[0][1]) / (4 * ws)})},
                {"scalar-last", submit({q[1], q[2], q[3], q[0]})}};
            if (std::abs(q[0]) > 1e-9) mistakes["conjugate"] = submit({q[0], -q[1], -q[2], -q[3]});
            return mistakes;
          }};
}

}  // namespace rot::exercise::spec
