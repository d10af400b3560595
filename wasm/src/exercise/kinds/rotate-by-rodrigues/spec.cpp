// The native tests' specification of "rotate-by-rodrigues": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specRotateByRodrigues() {
  return {
      [](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const ref::V3 d = valueVector(v["values"], "direction"), x = valueVector(v["values"], "v");
        const double deg = v["values"]["angle"]["value"];
        const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const ref::V3 u = {d[0] / n, d[1] / n, d[2] / n};
        const double t = deg * kDegToRad;
        // The right image by the quaternion, p' = q p q*, to check the statement first.
        EXPECT_LT(ref::maxDiff(ref::qrotate(ref::qaxis(u, t), x), ref::rotateRodrigues(u, t, x)), 1e-12);
        // The sin-cos swap: v cos θ ↔ sin θ, (u × v) sin θ ↔ cos θ, the axial part left as it is.
        const double ux = u[0] * x[0] + u[1] * x[1] + u[2] * x[2];
        const ref::V3 uXv = {u[1] * x[2] - u[2] * x[1], u[2] * x[0] - u[0] * x[2], u[0] * x[1] - u[1] * x[0]};
        ref::V3 swapped;
        for (int i = 0; i < 3; ++i)
          swapped[i] = u[i] * ux + std::sin(t) * (x[i] - u[i] * ux) + std::cos(t) * uXv[i];
        return std::map<std::string, Json>{
            // ref::rotateRodrigues is the vector form; fed a d that is not unit, it is the mistake.
            {"unnormalized", submit({ref::rotateRodrigues(d, t, x)[0], ref::rotateRodrigues(d, t, x)[1],
                                     ref::rotateRodrigues(d, t, x)[2]})},
            {"sin-cos-swapped", submit({swapped[0], swapped[1], swapped[2]})},
            {"cross-term-sign", submit({ref::rotateRodrigues(u, -t, x)[0], ref::rotateRodrigues(u, -t, x)[1],
                                        ref::rotateRodrigues(u, -t, x)[2]})},
            {"degrees-radians",
             submit({ref::rotateRodrigues(u, deg, x)[0], ref::rotateRodrigues(u, deg, x)[1],
                     ref::rotateRodrigues(u, deg, x)[2]})}};
      }};
}

}  // namespace rot::exercise::spec
