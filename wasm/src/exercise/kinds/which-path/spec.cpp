// The native tests' specification of "which-path": from the shown q0 and q1, SLERP's samples are recomputed
// as the fractions ¼, ½, ¾ of the rotation angle (read from the trace of R0ᵀR1) with norm 1, and NLERP's as
// the angle of the normalised chord point (reference maths); each row is identified by them (a norm below 1
// is LERP, a unit row that is neither SLERP nor NLERP the Euler-angle path), and choosing each wrong row must
// name its path's mistake.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
ref::Q4 shown(const Json& v, const char* name) {
  const auto a = v["values"][name]["value"].get<std::vector<double>>();
  return {a[0], a[1], a[2], a[3]};
}
double angleBetween(const ref::Q4& a, const ref::Q4& b) {
  const ref::M3 D = ref::mul(ref::transpose(ref::matrixOfQuat(a)), ref::matrixOfQuat(b));
  return std::acos(std::max(-1.0, std::min(1.0, (D[0][0] + D[1][1] + D[2][2] - 1) / 2))) / kDegToRad;
}
bool rowIs(const Json& v, const std::string& label, const std::vector<double>& angles, double norm) {
  const auto a = v["values"]["angles" + label]["value"].get<std::vector<double>>();
  const auto n = v["values"]["norms" + label]["value"].get<std::vector<double>>();
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - angles[k]) > 6e-4 || (norm > 0 && std::abs(n[k] - norm) > 1e-9))
      return false;  // shown to 3 decimals
  return true;
}
}  // namespace

KindSpec specWhichPath() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const ref::Q4 q0 = shown(v, "q0");
            ref::Q4 q1 = shown(v, "q1");
            if (q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3] < 0)
              for (double& x : q1) x = -x;
            const double theta = angleBetween(q0, q1);
            std::vector<double> slerpAngles, nlerpAngles;
            for (double t : {0.25, 0.5, 0.75}) {
              slerpAngles.push_back(t * theta);
              ref::Q4 c;
              for (int i = 0; i < 4; ++i) c[i] = (1 - t) * q0[i] + t * q1[i];
              const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
              for (double& x : c) x /= n;
              nlerpAngles.push_back(angleBetween(q0, c));
            }
            std::map<std::string, Json> m;
            int slerps = 0;
            for (const std::string label : {"A", "B", "C"}) {
              const std::string option = "path-" + std::string(1, static_cast<char>(label[0] - 'A' + 'a'));
              const auto n = v["values"]["norms" + label]["value"].get<std::vector<double>>();
              if (rowIs(v, label, slerpAngles, 1.0)) {
                ++slerps;
                EXPECT_EQ(v["expected"]["choice"], option) << v.dump();
              } else if (n[1] < 1 - 1e-6) {
                m["lerp-unnormalized"] = Json{{"choice", option}};
              } else if (rowIs(v, label, nlerpAngles, 1.0)) {
                m["nlerp-speed"] = Json{{"choice", option}};
              } else {
                m["euler-interpolation"] = Json{{"choice", option}};
              }
            }
            EXPECT_EQ(slerps, 1) << v.dump();
            return m;
          }};
}

}  // namespace rot::exercise::spec
