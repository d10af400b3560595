// The native tests' specification of "double-cover-turn": the end point recomputed by following the turn with
// the reference Hamilton product, q(k·360°, u) q₀, and its opposite as the mistake.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specDoubleCoverTurn() {
  auto endOf = [](const Json& v) {
    const auto q0 = v["values"]["q0"]["value"].get<std::vector<double>>();
    const ref::V3 d = valueVector(v["values"], "axis");
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double turn = v["values"]["turn"]["value"].get<double>() * kDegToRad;
    return ref::qmul(ref::qaxis({d[0] / n, d[1] / n, d[2] / n}, turn), {q0[0], q0[1], q0[2], q0[3]});
  };
  return {[endOf](const Json& v) {
            const ref::Q4 e = endOf(v);
            return std::vector<Json>{submit({e[0], e[1], e[2], e[3]}), nearby(v)};
          },
          [endOf](const Json& v) {
            const ref::Q4 e = endOf(v);
            return std::map<std::string, Json>{{"double-cover", submit({-e[0], -e[1], -e[2], -e[3]})}};
          }};
}

}  // namespace rot::exercise::spec
