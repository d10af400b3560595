// The native tests' specification of "change-of-frame": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specChangeOfFrame() {
  return {
      [](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const ref::M3 R = valueMatrix(v["values"], "R");
        const ref::V3 p = valueVector(v["values"], "p");
        const bool toFrame0 = v["values"]["to"]["value"] == "0";
        const ref::V3 wrong = ref::apply(toFrame0 ? ref::transpose(R) : R, p);
        return std::map<std::string, Json>{{"wrong-frame-direction", submit({wrong[0], wrong[1], wrong[2]})}};
      }};
}

}  // namespace rot::exercise::spec
