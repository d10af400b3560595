// The native tests' specification of "compose-quaternions": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specComposeQuaternions() {
  return {[](const Json& v) {
            std::vector<double> q = numbersOf(v["expected"]);
            return std::vector<Json>{withFields(v["expected"], {-q[0], -q[1], -q[2], -q[3]})};
          },
          [](const Json& v) {
            const auto a = v["values"]["q1"]["value"].get<std::vector<double>>();
            const auto b = v["values"]["q2"]["value"].get<std::vector<double>>();
            const ref::Q4 r = ref::qmul({a[0], a[1], a[2], a[3]}, {b[0], b[1], b[2], b[3]});
            return std::map<std::string, Json>{{"reversed-order", submit({r[0], r[1], r[2], r[3]})}};
          }};
}

}  // namespace rot::exercise::spec
