// The native tests' specification of "dual-quat-from-motion": the expected q_d nudged within the tolerance
// grades right; t q_r and ½ q_r t, computed with reference.hpp's Hamilton product, fire their codes.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specDualQuatFromMotion() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto q = v["values"]["qr"]["value"].get<std::vector<double>>();
            const ref::V3 t = valueVector(v["values"], "t");
            const ref::Q4 r = {q[0], q[1], q[2], q[3]}, tq = {0, t[0], t[1], t[2]};
            const ref::Q4 full = ref::qmul(tq, r), other = ref::qmul(r, tq);
            return std::map<std::string, Json>{
                {"half-factor-dropped", submit({full[0], full[1], full[2], full[3]})},
                {"reversed-order", submit({other[0] / 2, other[1] / 2, other[2] / 2, other[3] / 2})}};
          }};
}

}  // namespace rot::exercise::spec
