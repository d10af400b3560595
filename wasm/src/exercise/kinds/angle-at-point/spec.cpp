// The native tests' specification of "angle-at-point": the angle recomputed from the shown quaternion by
// 2 atan2(|v|, |w|) (not the kind's acos), a nearby answer right; each mistake built from the shown w.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specAngleAtPoint() {
  auto angleDeg = [](const Json& v) {
    const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
    return 2 * std::atan2(std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), std::abs(q[0])) / kDegToRad;
  };
  return {[angleDeg](const Json& v) {
            const double t = std::round(angleDeg(v) * 1000) / 1000;
            return std::vector<Json>{withFields(v["expected"], {t}), withFields(v["expected"], {t + 0.3})};
          },
          [angleDeg](const Json& v) {
            const double w = v["values"]["q"]["value"][0].get<double>();
            const double t = angleDeg(v);
            std::map<std::string, Json> m = {
                {"half-angle", withFields(v["expected"], {std::acos(std::abs(w)) / kDegToRad})},
                {"degrees-radians", withFields(v["expected"], {t * kDegToRad})}};
            if (w < 0) m["outside-ball"] = withFields(v["expected"], {2 * std::acos(w) / kDegToRad});
            return m;
          }};
}

}  // namespace rot::exercise::spec
