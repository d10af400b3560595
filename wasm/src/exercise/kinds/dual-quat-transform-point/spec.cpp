// The native tests' specification of "dual-quat-transform-point": the expected point nudged within the
// tolerance grades right; the mistakes are built with reference.hpp's q p q* and Hamilton product from the
// values shown.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specDualQuatTransformPoint() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto a = v["values"]["qr"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["qd"]["value"].get<std::vector<double>>();
            const ref::V3 p = valueVector(v["values"], "p");
            const ref::Q4 r = {a[0], a[1], a[2], a[3]}, d = {b[0], b[1], b[2], b[3]};
            const ref::Q4 tq = ref::qmul(d, ref::qconj(r));
            const ref::V3 t = {2 * tq[1], 2 * tq[2], 2 * tq[3]};
            const ref::V3 rp = ref::qrotate(r, p), back = ref::qrotate(ref::qconj(r), p);
            const ref::V3 first = ref::qrotate(r, {p[0] + t[0], p[1] + t[1], p[2] + t[2]});
            return std::map<std::string, Json>{
                {"half-factor-dropped", submit({rp[0] + t[0] / 2, rp[1] + t[1] / 2, rp[2] + t[2] / 2})},
                {"reversed-order", submit({first[0], first[1], first[2]})},
                {"conjugate", submit({back[0] + t[0], back[1] + t[1], back[2] + t[2]})}};
          }};
}

}  // namespace rot::exercise::spec
