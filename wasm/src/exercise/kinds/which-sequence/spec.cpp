// The native tests' specification of "which-sequence": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specWhichSequence() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const std::string seq = v["expected"]["choice"];
            const std::string rev{seq[2], seq[1], seq[0]};
            std::map<std::string, Json> m;
            for (const Json& o : v["answer"]["options"])
              if (o == rev && rev != seq) m["reversed-order"] = {{"choice", rev}};
            return m;
          }};
}

}  // namespace rot::exercise::spec
