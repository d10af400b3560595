// The native tests' specification of "identify-elementary": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specIdentifyElementary() {
  return {[](const Json& v) {
            const double deg = numbersOf(v["expected"])[0];
            return std::vector<Json>{withFields(v["expected"], {deg + 360}),
                                     withFields(v["expected"], {deg - 360})};
          },
          [](const Json& v) {
            const double deg = numbersOf(v["expected"])[0];
            return std::map<std::string, Json>{
                {"angle-sign", withFields(v["expected"], {-deg})},
                {"degrees-radians", withFields(v["expected"], {deg * kDegToRad})}};
          }};
}

}  // namespace rot::exercise::spec
