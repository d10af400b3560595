// The native tests' specification of "slerp-midpoint": the midpoint recomputed from the shown q0 and q1 as
// the fraction ½ of the relative rotation q0* q1' about its axis (q1' = ±q1 on q0's side), with the reference
// maths; the mistakes built from the shown quaternions.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::Q4 shown(const Json& v, const char* name) {
  const auto a = v["values"][name]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2], a[3]};
}
double dot4(const ref::Q4& a, const ref::Q4& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}
// q0 followed by half of the rotation q0* q1 (its axis and angle read with atan2).
ref::Q4 halfWay(const ref::Q4& q0, const ref::Q4& q1) {
  const ref::Q4 r = ref::qmul(ref::qconj(q0), q1);
  const double s = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  const double angle = 2 * std::atan2(s, r[0]);
  return ref::qmul(q0, ref::qaxis({r[1] / s, r[2] / s, r[3] / s}, angle / 2));
}
}  // namespace

KindSpec specSlerpMidpoint() {
  return {[](const Json& v) {
            const ref::Q4 q0 = shown(v, "q0"), q1 = shown(v, "q1");
            const ref::Q4 near = dot4(q0, q1) < 0 ? ref::Q4{-q1[0], -q1[1], -q1[2], -q1[3]} : q1;
            const ref::Q4 m = halfWay(q0, near);
            return std::vector<Json>{submit({m[0], m[1], m[2], m[3]}), submit({-m[0], -m[1], -m[2], -m[3]})};
          },
          [](const Json& v) {
            const ref::Q4 q0 = shown(v, "q0"), q1 = shown(v, "q1");
            const double d = dot4(q0, q1);
            const double s = d < 0 ? -1 : 1;
            std::map<std::string, Json> m = {
                {"lerp-unnormalized", submit({(q0[0] + s * q1[0]) / 2, (q0[1] + s * q1[1]) / 2,
                                              (q0[2] + s * q1[2]) / 2, (q0[3] + s * q1[3]) / 2})}};
            if (d < 0) {
              const ref::Q4 longWay = halfWay(q0, q1);  // towards q1 as given: the long way's midpoint
              m["long-way"] = submit({longWay[0], longWay[1], longWay[2], longWay[3]});
            }
            return m;
          }};
}

}  // namespace rot::exercise::spec
