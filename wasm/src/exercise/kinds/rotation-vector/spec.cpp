// The native tests' specification of "rotation-vector": the answers that must grade right besides the
// expected one, and the mistakes (built from the quaternion the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
// θ ∈ [0, π] and u of the rotation of q by the half-angle formulas: w = cos θ/2 taken on the sign
// of q with w > 0.
struct Reading {
  double theta;
  ref::V3 u;
  double w;  // the shown w, with its sign
};
Reading read(const Json& v) {
  const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
  const double s = q[0] < 0 ? -1 : 1;
  const double vn = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {2 * std::acos(std::min(1.0, s * q[0])), {s * q[1] / vn, s * q[2] / vn, s * q[3] / vn}, q[0]};
}
std::vector<double> scaled(const ref::V3& u, double k) { return {k * u[0], k * u[1], k * u[2]}; }
}  // namespace

KindSpec specRotationVector() {
  return {[](const Json& v) {
            const Reading r = read(v);
            // The vector typed as π-fractions of the unit axis components is read by the number reader.
            return std::vector<Json>{submit(scaled(r.u, r.theta)), nearby(v)};
          },
          [](const Json& v) {
            const Reading r = read(v);
            std::map<std::string, Json> m = {{"half-angle", submit(scaled(r.u, r.theta / 2))},
                                             {"degrees-radians", submit(scaled(r.u, r.theta / kDegToRad))}};
            // 2 acos w of the shown −q, about the shown vector part: (2π − θ)(−u).
            if (r.w < 0) m["outside-ball"] = submit(scaled(r.u, -(2 * ref::kPi - r.theta)));
            return m;
          }};
}

}  // namespace rot::exercise::spec
