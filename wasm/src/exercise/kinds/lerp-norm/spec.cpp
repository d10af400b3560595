// The native tests' specification of "lerp-norm": the midpoint (q0 + q1)/2 computed from the shown
// quaternions and its Euclidean length; the mistakes: 1, and the shown dot product.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specLerpNorm() {
  return {[](const Json& v) {
            const auto a = v["values"]["q0"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["q1"]["value"].get<std::vector<double>>();
            double n2 = 0;
            for (int i = 0; i < 4; ++i) n2 += (a[i] + b[i]) * (a[i] + b[i]) / 4;
            return std::vector<Json>{submit({std::sqrt(n2)})};
          },
          [](const Json& v) {
            const auto a = v["values"]["q0"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["q1"]["value"].get<std::vector<double>>();
            return std::map<std::string, Json>{
                {"lerp-unnormalized", submit({1})},
                {"omega-as-angle", submit({a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]})}};
          }};
}

}  // namespace rot::exercise::spec
