// The native tests' specification of "axis-after-sequence": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specAxisAfterSequence() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const Json& e = v["values"]["euler"];
            const auto d = e["value"].get<std::vector<double>>();
            const bool intrinsic = e["kind"] == "intrinsic";
            const int axis = std::string(v["values"]["axis"]["value"])[0] - 'x';
            const ref::M3 other = ref::eulerMatrix(e["sequence"], !intrinsic, radians({d[0], d[1], d[2]}));
            const ref::M3 R = ref::eulerMatrix(e["sequence"], intrinsic, radians({d[0], d[1], d[2]}));
            return std::map<std::string, Json>{
                {"intrinsic-extrinsic", submit({other[0][axis], other[1][axis], other[2][axis]})},
                {"transposed", submit({R[axis][0], R[axis][1], R[axis][2]})}};
          }};
}

}  // namespace rot::exercise::spec
