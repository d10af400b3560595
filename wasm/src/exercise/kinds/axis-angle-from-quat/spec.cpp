// The native tests' specification of "axis-angle-from-quat": (360° − θ, −u) and θ + 360° grade right;
// the mistakes apply each wrong recipe to the statement's q with plain acos and sqrt.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specAxisAngleFromQuat() {
  return {[](const Json& v) {
            const std::vector<double> e = numbersOf(v["expected"]);
            return std::vector<Json>{withFields(v["expected"], {-e[0], -e[1], -e[2], 360 - e[3]}),
                                     withFields(v["expected"], {e[0], e[1], e[2], e[3] + 360})};
          },
          [](const Json& v) {
            const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
            const double vn = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            const double slide = std::acos(q[0] * q[0] - vn * vn) / kDegToRad;
            const double half = std::acos(q[0]) / kDegToRad;
            const double theta = 2 * std::atan2(vn, q[0]) / kDegToRad;
            return std::map<std::string, Json>{
                {"slide-angle-formula", submit({q[1] / vn, q[2] / vn, q[3] / vn, slide})},
                {"half-angle", submit({q[1] / vn, q[2] / vn, q[3] / vn, half})},
                {"unnormalized", submit({q[1], q[2], q[3], theta})}};
          }};
}

}  // namespace rot::exercise::spec
