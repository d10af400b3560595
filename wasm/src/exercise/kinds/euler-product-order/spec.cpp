// The native tests' specification of "euler-product-order": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specEulerProductOrder() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            std::vector<std::string> o = v["expected"]["order"];
            std::reverse(o.begin(), o.end());
            std::swap(o[0], o[2]);  // the angle names stay: swap the outer factors' axes back
            // The other kind: first and last factors exchanged.
            std::vector<std::string> right = v["expected"]["order"];
            std::swap(right[0], right[2]);
            return std::map<std::string, Json>{{"intrinsic-extrinsic", {{"order", right}}}};
          }};
}

}  // namespace rot::exercise::spec
