// The native tests' specification of "quat-inverse": the exact fractions, typed as fractions, grade
// right; the mistakes are built from the statement's q with reference.hpp's conjugate.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specQuatInverse() {
  return {[](const Json& v) {
            const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
            const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
            // "−2/25": what a student who kept fractions types.
            Json f = Json::array();
            const double signs[4] = {1, -1, -1, -1};
            for (int k = 0; k < 4; ++k) f.push_back(formatNumber(signs[k] * q[k]) + "/" + formatNumber(n2));
            return std::vector<Json>{Json{{"fields", f}}};
          },
          [](const Json& v) {
            const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
            const ref::Q4 c = ref::qconj({q[0], q[1], q[2], q[3]});
            const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            const double n2 = n * n;
            return std::map<std::string, Json>{
                {"conjugate-for-inverse", submit({c[0], c[1], c[2], c[3]})},
                {"norm-not-squared", submit({c[0] / n, c[1] / n, c[2] / n, c[3] / n})},
                {"scalar-last", submit({c[1] / n2, c[2] / n2, c[3] / n2, c[0] / n2})}};
          }};
}

}  // namespace rot::exercise::spec
