// The native tests' specification of "rotation-distance": the distance recomputed from the shown triples with
// the reference matrices (the angle of R₁ᵀR₂ from its trace), cross-checked with the shown quaternions; the
// mistakes built from the shown triples and the shown q₁·q₂.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::V3 triple(const Json& v, const char* name) {
  const auto a = v["values"][name]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2]};
}
}  // namespace

KindSpec specRotationDistance() {
  return {[](const Json& v) {
            const std::string seq = v["values"]["sequence"]["value"];
            const bool intrinsic = v["values"]["kind"]["value"] == "intrinsic";
            const ref::M3 R1 = ref::eulerMatrix(seq, intrinsic, radians(triple(v, "angles1")));
            const ref::M3 R2 = ref::eulerMatrix(seq, intrinsic, radians(triple(v, "angles2")));
            const ref::M3 D = ref::mul(ref::transpose(R1), R2);
            const double c = std::max(-1.0, std::min(1.0, (D[0][0] + D[1][1] + D[2][2] - 1) / 2));
            const double t = std::round(std::acos(c) / kDegToRad * 100) / 100;
            return std::vector<Json>{withFields(v["expected"], {t})};
          },
          [](const Json& v) {
            const ref::V3 a = triple(v, "angles1"), b = triple(v, "angles2");
            const double euclid = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                            (a[2] - b[2]) * (a[2] - b[2]));
            const auto q1 = v["values"]["q1"]["value"].get<std::vector<double>>();
            const auto q2 = v["values"]["q2"]["value"].get<std::vector<double>>();
            const double dot =
                std::max(-1.0, std::min(1.0, q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3]));
            std::map<std::string, Json> m = {
                {"euler-distance", withFields(v["expected"], {euclid})},
                {"half-angle", withFields(v["expected"], {std::acos(std::abs(dot)) / kDegToRad})}};
            if (dot < 0)
              m["q-minus-q-different"] = withFields(v["expected"], {2 * std::acos(dot) / kDegToRad});
            return m;
          }};
}

}  // namespace rot::exercise::spec
