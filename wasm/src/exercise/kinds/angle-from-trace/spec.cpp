// The native tests' specification of "angle-from-trace": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
// θ in degrees from the trace of the matrix the statement shows (its entries to 12 digits).
double traceAngleDeg(const Json& v) {
  const ref::M3 R = valueMatrix(v["values"], "R");
  return std::acos((R[0][0] + R[1][1] + R[2][2] - 1) / 2) / kDegToRad;
}
}  // namespace

KindSpec specAngleFromTrace() {
  return {[](const Json& v) {
            // −θ (the trace cannot tell the inverse), θ + 360°, and the trace's own θ to 3 decimals.
            const double e = numbersOf(v["expected"])[0];
            const double t = std::round(traceAngleDeg(v) * 1000) / 1000;
            return std::vector<Json>{withFields(v["expected"], {-e}), withFields(v["expected"], {e + 360}),
                                     withFields(v["expected"], {t})};
          },
          [](const Json& v) {
            return std::map<std::string, Json>{
                {"degrees-radians", withFields(v["expected"], {traceAngleDeg(v) * kDegToRad})}};
          }};
}

}  // namespace rot::exercise::spec
