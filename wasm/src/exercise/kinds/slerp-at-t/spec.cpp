// The native tests' specification of "slerp-at-t": the answer recomputed from the shown q1 as the fraction t
// of its rotation (axis and angle read from q1 on the identity's side) with the reference maths, and checked
// against the matrix of the shown Euler angles; the mistakes from the shown angles (each scaled by t, the
// reference Euler product), the chord, the half fraction, and the long way towards q1 as shown.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::Q4 shownQ1(const Json& v) {
  const auto a = v["values"]["q1"]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2], a[3]};
}
// The fraction f of the path from the identity to q (its own way: the long one when w < 0).
ref::Q4 fractionOf(const ref::Q4& q, double f) {
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double angle = 2 * std::atan2(s, q[0]);
  return ref::qaxis({q[1] / s, q[2] / s, q[3] / s}, f * angle);
}
Json submitQ(const ref::Q4& q) { return submit({q[0], q[1], q[2], q[3]}); }
}  // namespace

KindSpec specSlerpAtT() {
  return {[](const Json& v) {
            const ref::Q4 q1 = shownQ1(v);
            const ref::Q4 near = q1[0] < 0 ? ref::Q4{-q1[0], -q1[1], -q1[2], -q1[3]} : q1;
            const auto deg = v["values"]["angles1"]["value"].get<std::vector<double>>();
            // The shown angles and the shown quaternion are the same orientation.
            EXPECT_LT(ref::maxDiff(ref::matrixOfQuat(q1),
                                   ref::eulerMatrix("ZYX", true, radians({deg[0], deg[1], deg[2]}))),
                      1e-9);
            const ref::Q4 r = fractionOf(near, v["values"]["t"]["value"].get<double>());
            return std::vector<Json>{submitQ(r), submitQ({-r[0], -r[1], -r[2], -r[3]})};
          },
          [](const Json& v) {
            const ref::Q4 q1 = shownQ1(v);
            const ref::Q4 near = q1[0] < 0 ? ref::Q4{-q1[0], -q1[1], -q1[2], -q1[3]} : q1;
            const double t = v["values"]["t"]["value"].get<double>();
            const auto deg = v["values"]["angles1"]["value"].get<std::vector<double>>();
            const ref::Q4 euler = ref::qmul(ref::qmul(ref::qaxis({0, 0, 1}, t * deg[0] * kDegToRad),
                                                      ref::qaxis({0, 1, 0}, t * deg[1] * kDegToRad)),
                                            ref::qaxis({1, 0, 0}, t * deg[2] * kDegToRad));
            std::map<std::string, Json> m = {
                {"euler-interpolation", submitQ(euler)},
                {"lerp-unnormalized", submitQ({1 - t + t * near[0], t * near[1], t * near[2], t * near[3]})},
                {"omega-as-angle", submitQ(fractionOf(near, t / 2))}};
            if (q1[0] < 0) m["long-way"] = submitQ(fractionOf(q1, t));
            return m;
          }};
}

}  // namespace rot::exercise::spec
