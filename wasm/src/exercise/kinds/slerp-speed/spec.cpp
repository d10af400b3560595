// The native tests' specification of "slerp-speed": the speed recomputed from the shown quaternions as the
// geodesic angle between the rotations' matrices (from the trace of R0ᵀR1) over the shown duration; the
// mistakes from the shown dot product.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::Q4 shown(const Json& v, const char* name) {
  const auto a = v["values"][name]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2], a[3]};
}
}  // namespace

KindSpec specSlerpSpeed() {
  const auto thetaOf = [](const Json& v) {
    const ref::M3 D =
        ref::mul(ref::transpose(ref::matrixOfQuat(shown(v, "q0"))), ref::matrixOfQuat(shown(v, "q1")));
    const double c = std::max(-1.0, std::min(1.0, (D[0][0] + D[1][1] + D[2][2] - 1) / 2));
    return std::acos(c) / kDegToRad;
  };
  return {[thetaOf](const Json& v) {
            const double T = v["values"]["seconds"]["value"].get<double>();
            return std::vector<Json>{submit({thetaOf(v) / T - 0.1})};
          },
          [thetaOf](const Json& v) {
            const ref::Q4 q0 = shown(v, "q0"), q1 = shown(v, "q1");
            const double d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
            const double T = v["values"]["seconds"]["value"].get<double>();
            std::map<std::string, Json> m = {{"omega-as-angle", submit({thetaOf(v) / 2 / T})}};
            if (d < 0) m["long-way"] = submit({2 * std::acos(d) / kDegToRad / T});
            return m;
          }};
}

}  // namespace rot::exercise::spec
