// The native tests' specification of "slerp-omega": Ω recomputed from the shown quaternions as half the angle
// of the rotation q0* q1 read with atan2 (folded into [0°, 90°]), and the mistakes from the shown dot
// product.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::Q4 shown(const Json& v, const char* name) {
  const auto a = v["values"][name]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2], a[3]};
}
}  // namespace

KindSpec specSlerpOmega() {
  const auto omegaOf = [](const Json& v) {
    const ref::Q4 r = ref::qmul(ref::qconj(shown(v, "q0")), shown(v, "q1"));
    const double half = std::atan2(std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]), std::abs(r[0]));
    return half / kDegToRad;
  };
  return {[omegaOf](const Json& v) { return std::vector<Json>{submit({omegaOf(v) + 0.5})}; },
          [omegaOf](const Json& v) {
            const ref::Q4 q0 = shown(v, "q0"), q1 = shown(v, "q1");
            const double d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
            std::map<std::string, Json> m = {{"omega-as-angle", submit({2 * omegaOf(v)})}};
            if (d < 0) m["long-way"] = submit({std::acos(d) / kDegToRad});
            return m;
          }};
}

}  // namespace rot::exercise::spec
