// The native tests' specification of "euler-to-matrix": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specEulerToMatrix() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const Json& e = v["values"]["euler"];
            const std::string seq = e["sequence"];
            const bool intrinsic = e["kind"] == "intrinsic";
            const auto d = e["value"].get<std::vector<double>>();
            const ref::V3 deg{d[0], d[1], d[2]};
            const ref::M3 R = ref::eulerMatrix(seq, intrinsic, radians(deg));
            return std::map<std::string, Json>{
                {"intrinsic-extrinsic", submit(flat(ref::eulerMatrix(seq, !intrinsic, radians(deg))))},
                {"transposed", submit(flat(ref::transpose(R)))},
                {"degrees-radians", submit(flat(ref::eulerMatrix(seq, intrinsic, deg)))},
                {"not-a-rotation", submit({1, 2, 3, 4, 5, 6, 7, 8, 10})}};
          }};
}

}  // namespace rot::exercise::spec
