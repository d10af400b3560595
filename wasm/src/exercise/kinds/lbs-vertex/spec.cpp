// The native tests' specification of "lbs-vertex": the expected position nudged within the tolerance grades
// right; the positions with the weights swapped (reference matrices) and by DLB (rigid_reference.hpp) fire
// their codes.
#include "exercise_spec.hpp"
#include "rigid_reference.hpp"

namespace rot::exercise::spec {

namespace {
ref::Q4 q4(const Json& values, const char* name) {
  const auto q = values[name]["value"].get<std::vector<double>>();
  return {q[0], q[1], q[2], q[3]};
}
ref::V3 lbs(const Json& s, double w1) {
  const ref::V3 v = valueVector(s, "v"), t1 = valueVector(s, "t1"), t2 = valueVector(s, "t2");
  const ref::V3 a = ref::apply(ref::matrixOfQuat(q4(s, "q1")), v),
                b = ref::apply(ref::matrixOfQuat(q4(s, "q2")), v);
  ref::V3 r;
  for (int i = 0; i < 3; ++i) r[i] = w1 * (a[i] + t1[i]) + (1 - w1) * (b[i] + t2[i]);
  return r;
}
}  // namespace

KindSpec specLbsVertex() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const Json& s = v["values"];
            const double w1 = s["w1"]["value"].get<double>();
            const ref::Q4 q1 = q4(s, "q1");
            ref::Q4 q2 = q4(s, "q2");
            if (q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3] < 0)
              for (double& x : q2) x = -x;
            const ref::D8 sigma = ref::blend(ref::dualOf(q1, valueVector(s, "t1")), w1,
                                             ref::dualOf(q2, valueVector(s, "t2")), 1 - w1, true);
            const ref::V3 swapped = lbs(s, 1 - w1), dlb = ref::moveByDual(sigma, valueVector(s, "v"));
            return std::map<std::string, Json>{
                {"weights-swapped", submit({swapped[0], swapped[1], swapped[2]})},
                {"blend-method-swapped", submit({dlb[0], dlb[1], dlb[2]})}};
          }};
}

}  // namespace rot::exercise::spec
