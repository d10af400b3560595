// The native tests' specification of "gimbal-lock": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specGimbalLock() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const std::string truth = v["expected"]["choice"];
            std::map<std::string, Json> m;
            if (truth == "free")
              m["false-lock"] = {{"choice", "sum"}};
            else
              m["missed-lock"] = {{"choice", "free"}};
            if (truth == "sum") m["sum-difference"] = {{"choice", "difference"}};
            return m;
          }};
}

}  // namespace rot::exercise::spec
