// The native tests' specification of "sign-check": the right choice decided from the shown quaternions by
// comparing the rotation angle of the SLERP towards q1 as given (q0* q1 read with atan2, in [0°, 360°)) with
// 180°: beyond it the path is the long way and q1 must be negated.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specSignCheck() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const auto a = v["values"]["q0"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["q1"]["value"].get<std::vector<double>>();
            const ref::Q4 r = ref::qmul(ref::qconj({a[0], a[1], a[2], a[3]}), {b[0], b[1], b[2], b[3]});
            const double turn = 2 * std::atan2(std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]), r[0]);
            const bool longWay = turn > ref::kPi;
            EXPECT_EQ(v["expected"]["choice"], longWay ? "negate" : "keep") << v.dump();
            return std::map<std::string, Json>{{"long-way", Json{{"choice", longWay ? "keep" : "negate"}}}};
          }};
}

}  // namespace rot::exercise::spec
