// The native tests' specification of "screw-slide": the expected slide nudged within the tolerance grades
// right; the mistakes are built from the values shown with reference.hpp's Hamilton product: t = 2 q_d q_r*
// projected on v/|v|, halved, its length, and projected on v unnormalised.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specScrewSlide() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto a = v["values"]["qr"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["qd"]["value"].get<std::vector<double>>();
            const ref::Q4 tq = ref::qmul({b[0], b[1], b[2], b[3]}, ref::qconj({a[0], a[1], a[2], a[3]}));
            const ref::V3 t = {2 * tq[1], 2 * tq[2], 2 * tq[3]}, u = {a[1], a[2], a[3]};
            const double tv = t[0] * u[0] + t[1] * u[1] + t[2] * u[2];
            const double slide = tv / std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
            return std::map<std::string, Json>{
                {"half-factor-dropped", submit({slide / 2})},
                {"slide-is-length", submit({std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2])})},
                {"unnormalized", submit({tv})}};
          }};
}

}  // namespace rot::exercise::spec
