// The native tests' specification of "same-rotation": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::V3 unit(const ref::V3& d) {
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / n, d[1] / n, d[2] / n};
}
}  // namespace

KindSpec specSameRotation() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const Json& x = v["values"];
            const double a1 = x["angle1"]["value"].get<double>() * kDegToRad;
            const double a2 = x["angle2"]["value"].get<double>() * kDegToRad;
            // The two rotations, each as the matrix of its quaternion: the same matrix or not.
            const ref::M3 R1 = ref::matrixOfQuat(ref::qaxis(unit(valueVector(x, "direction1")), a1));
            const ref::M3 R2 = ref::matrixOfQuat(ref::qaxis(unit(valueVector(x, "direction2")), a2));
            const bool same = ref::maxDiff(R1, R2) < 1e-9;
            EXPECT_EQ(v["expected"]["choice"], same ? "same" : "different") << v.dump();
            // The wrong choice, and the belief it shows: an inverse taken for the rotation, or an
            // equivalent pair not recognized — the half turn's two axes (θ = 180° on both sides), or
            // the other equalities R(θ, u) = R(θ + 360°k, u) = R(−θ, −u).
            std::string code = "angle-sign";
            if (same)
              code =
                  std::abs(std::abs(a1) - ref::kPi) < 1e-12 ? "half-turn-one-axis" : "axis-angle-not-unique";
            return std::map<std::string, Json>{{code, Json{{"choice", same ? "different" : "same"}}}};
          }};
}

}  // namespace rot::exercise::spec
