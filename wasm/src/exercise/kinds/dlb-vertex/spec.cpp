// The native tests' specification of "dlb-vertex": the expected position nudged within the tolerance grades
// right; the blend unnormalised, the blend without the sign alignment (where q₁·q₂ < 0) and the LBS position,
// each computed with rigid_reference.hpp and reference matrices, fire their codes.
#include "exercise_spec.hpp"
#include "rigid_reference.hpp"

namespace rot::exercise::spec {

namespace {
ref::Q4 q4(const Json& values, const char* name) {
  const auto q = values[name]["value"].get<std::vector<double>>();
  return {q[0], q[1], q[2], q[3]};
}
}  // namespace

KindSpec specDlbVertex() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const Json& s = v["values"];
            const double w1 = s["w1"]["value"].get<double>();
            const ref::V3 p = valueVector(s, "v"), t1 = valueVector(s, "t1"), t2 = valueVector(s, "t2");
            const ref::Q4 q1 = q4(s, "q1"), q2 = q4(s, "q2");
            const double sign = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3] < 0 ? -1 : 1;
            const ref::D8 a = ref::dualOf(q1, t1), b = ref::dualOf(q2, t2);
            const ref::V3 raw = ref::moveByDual(ref::blend(a, w1, b, sign * (1 - w1), false), p);
            const ref::V3 r1 = ref::apply(ref::matrixOfQuat(q1), p),
                          r2 = ref::apply(ref::matrixOfQuat(q2), p);
            ref::V3 lbs;
            for (int i = 0; i < 3; ++i) lbs[i] = w1 * (r1[i] + t1[i]) + (1 - w1) * (r2[i] + t2[i]);
            std::map<std::string, Json> m{{"blend-not-normalized", submit({raw[0], raw[1], raw[2]})},
                                          {"blend-method-swapped", submit({lbs[0], lbs[1], lbs[2]})}};
            if (sign < 0) {
              const ref::V3 u = ref::moveByDual(ref::blend(a, w1, b, 1 - w1, true), p);
              m["blend-sign-not-aligned"] = submit({u[0], u[1], u[2]});
            }
            return m;
          }};
}

}  // namespace rot::exercise::spec
