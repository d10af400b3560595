// The native tests' specification of "same-point": each shown point turned into a rotation matrix with the
// reference maths (a vector θu by Rodrigues' vector formula, a quaternion by its matrix), the two compared,
// and the wrong choice named by what the two points are.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::M3 rotationOf(const Json& point) {
  const auto x = point["value"].get<std::vector<double>>();
  if (point["type"] == "quaternion") return ref::matrixOfQuat({x[0], x[1], x[2], x[3]});
  const double t = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  return ref::matrixAxisAngle({x[0] / t, x[1] / t, x[2] / t}, t);
}
}  // namespace

KindSpec specSamePoint() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const Json& a = v["values"]["first"];
            const Json& b = v["values"]["second"];
            const bool same = ref::maxDiff(rotationOf(a), rotationOf(b)) < 1e-9;
            EXPECT_EQ(v["expected"]["choice"], same ? "same" : "different") << v.dump();
            const auto x = a["value"].get<std::vector<double>>(), y = b["value"].get<std::vector<double>>();
            std::string code;
            if (a["type"] == b["type"]) {
              // Two points of one space: the same rotation only as antipodes (−q; or −πu on the ball's
              // boundary).
              double opposite = 0;
              for (size_t i = 0; i < x.size(); ++i) opposite = std::max(opposite, std::abs(x[i] + y[i]));
              if (same) {
                EXPECT_LT(opposite, 1e-9) << v.dump();
                code = a["type"] == "quaternion" ? "q-minus-q-different" : "antipodal-half-turn";
              } else {
                code = "angle-sign";
              }
            } else if (!same) {
              code = "half-angle";
            }
            if (code.empty()) return std::map<std::string, Json>{};
            return std::map<std::string, Json>{{code, Json{{"choice", same ? "different" : "same"}}}};
          }};
}

}  // namespace rot::exercise::spec
