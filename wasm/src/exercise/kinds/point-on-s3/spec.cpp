// The native tests' specification of "point-on-s3": −q and a nearby q grade right; the mistakes are built
// from the statement's direction and angle with the reference maths of wasm/tests/reference.hpp.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specPointOnS3() {
  return {[](const Json& v) {
            std::vector<double> q = numbersOf(v["expected"]);
            return std::vector<Json>{withFields(v["expected"], {-q[0], -q[1], -q[2], -q[3]}), nearby(v)};
          },
          [](const Json& v) {
            const ref::V3 dir = valueVector(v["values"], "direction");
            const double deg = v["values"]["angle"]["value"],
                         n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
            const ref::V3 u{dir[0] / n, dir[1] / n, dir[2] / n};
            const ref::Q4 q = ref::qaxis(u, deg * kDegToRad);
            const ref::Q4 full = ref::qaxis(u, 2 * deg * kDegToRad);
            const double h = deg * kDegToRad / 2;
            return std::map<std::string, Json>{
                {"half-angle", submit({full[0], full[1], full[2], full[3]})},
                {"unnormalized",
                 submit({std::cos(h), std::sin(h) * dir[0], std::sin(h) * dir[1], std::sin(h) * dir[2]})},
                {"scalar-last", submit({q[1], q[2], q[3], q[0]})}};
          }};
}

}  // namespace rot::exercise::spec
