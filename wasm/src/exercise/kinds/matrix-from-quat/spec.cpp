// The native tests' specification of "matrix-from-quat": a nearby matrix grades right; the mistakes
// are built from the statement's q with reference.hpp's matrix of a quaternion (the images of the
// basis vectors by q p q*), never the kind's formula.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specMatrixFromQuat() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const auto q = v["values"]["q"]["value"].get<std::vector<double>>();
            const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            const ref::Q4 u{q[0] / n, q[1] / n, q[2] / n, q[3] / n};
            const ref::M3 r = ref::matrixOfQuat(u);
            // q p q* with the raw q is n² times the rotation: the homogeneous form not divided.
            ref::M3 scaled = r;
            for (auto& row : scaled)
              for (double& x : row) x *= n * n;
            return std::map<std::string, Json>{
                {"unnormalized", submit(flat(scaled))},
                {"transposed", submit(flat(ref::transpose(r)))},
                {"scalar-last", submit(flat(ref::matrixOfQuat({u[1], u[2], u[3], u[0]})))}};
          }};
}

}  // namespace rot::exercise::spec
