// The native tests' specification of "rotate-by-quaternion": a nearby answer grades right; the
// mistakes rotate the statement's p with reference.hpp's two-product q p q*.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specRotateByQuaternion() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
            const ref::V3 p = valueVector(v["values"], "p");
            const ref::V3 inv = ref::qrotate(ref::qconj({q[0], q[1], q[2], q[3]}), p);
            const ref::V3 xyzw = ref::qrotate({q[1], q[2], q[3], q[0]}, p);
            return std::map<std::string, Json>{{"conjugate", submit({inv[0], inv[1], inv[2]})},
                                               {"scalar-last", submit({xyzw[0], xyzw[1], xyzw[2]})}};
          }};
}

}  // namespace rot::exercise::spec
