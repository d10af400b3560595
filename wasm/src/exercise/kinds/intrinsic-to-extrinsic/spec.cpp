// The native tests' specification of "intrinsic-to-extrinsic": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specIntrinsicToExtrinsic() {
  return {[](const Json& v) {
            std::vector<double> d = numbersOf(v["expected"]);
            const std::string seq = v["expected"]["choice"];
            const bool proper = seq[0] == seq[2];
            return std::vector<Json>{
                withFields(v["expected"], {d[0] + 180, proper ? -d[1] : 180 - d[1], d[2] + 180})};
          },
          [](const Json& v) {
            const Json& e = v["values"]["euler"];
            const auto d = e["value"].get<std::vector<double>>();
            const std::string seq = e["sequence"];
            const std::string rev{seq[2], seq[1], seq[0]};
            std::map<std::string, Json> m = {
                {"intrinsic-extrinsic", {{"choice", seq}, {"fields", submit(d)["fields"]}}}};
            if (rev != seq) m["reversed-triple"] = {{"choice", rev}, {"fields", submit(d)["fields"]}};
            // The right extrinsic answer typed in radians (read back as degrees, it builds another rotation).
            std::vector<double> rad = numbersOf(v["expected"]);
            for (double& x : rad) x *= kDegToRad;
            const ref::M3 R = ref::eulerMatrix(seq, true, radians({d[0], d[1], d[2]}));
            const std::string chosen = v["expected"]["choice"];
            if (ref::maxDiff(ref::eulerMatrix(chosen, false, radians({rad[0], rad[1], rad[2]})), R) > 0.05)
              m["degrees-radians"] = withFields(v["expected"], rad);
            return m;
          }};
}

}  // namespace rot::exercise::spec
