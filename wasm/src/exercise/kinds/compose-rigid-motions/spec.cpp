// The native tests' specification of "compose-rigid-motions": the expected translation nudged within the
// tolerance grades right; the 4×4 product the other way round (B A, with reference.hpp's matrix of a
// quaternion) fires reversed-order, the translations added fire translation-not-rotated.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specComposeRigidMotions() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto qb = v["values"]["qb"]["value"].get<std::vector<double>>();
            const ref::V3 ta = valueVector(v["values"], "ta"), tb = valueVector(v["values"], "tb");
            // The last column of [R_b t_b; 0 1][R_a t_a; 0 1]: R_b t_a + t_b.
            const ref::V3 rbta = ref::apply(ref::matrixOfQuat({qb[0], qb[1], qb[2], qb[3]}), ta);
            return std::map<std::string, Json>{
                {"reversed-order", submit({rbta[0] + tb[0], rbta[1] + tb[1], rbta[2] + tb[2]})},
                {"translation-not-rotated", submit({ta[0] + tb[0], ta[1] + tb[1], ta[2] + tb[2]})}};
          }};
}

}  // namespace rot::exercise::spec
