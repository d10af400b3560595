// The native tests' specification of "dual-quat-translation": the expected t nudged within the tolerance
// grades right; q_d q_r* and 2 q_r* q_d, computed with reference.hpp's Hamilton product, fire their codes.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specDualQuatTranslation() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto a = v["values"]["qr"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["qd"]["value"].get<std::vector<double>>();
            const ref::Q4 r = {a[0], a[1], a[2], a[3]}, d = {b[0], b[1], b[2], b[3]};
            const ref::Q4 once = ref::qmul(d, ref::qconj(r)), other = ref::qmul(ref::qconj(r), d);
            return std::map<std::string, Json>{
                {"half-factor-dropped", submit({once[1], once[2], once[3]})},
                {"reversed-order", submit({2 * other[1], 2 * other[2], 2 * other[3]})}};
          }};
}

}  // namespace rot::exercise::spec
