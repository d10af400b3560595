// The angle of a rotation from its trace alone: tr R = 1 + 2 cos θ, so θ = acos((tr R − 1)/2) in
// [0°, 180°]. The trace cannot tell θ from −θ (the inverse has the same trace), so both grade right,
// as does any θ + 360°k. The matrix turns about a nice skew axis by a multiple of the step, never 0°
// or 180°. Mistake: the angle given in radians.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AngleFromTrace : public Kind {
 public:
  std::string name() const override { return "angle-from-trace"; }
  std::vector<std::string> misconceptions() const override { return {"degrees-radians"}; }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"toleranceDeg", 0.5}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Vec3 d = niceDirection(rng);
    const int deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    const Mat3 R = matrixFromAxisAngle(d, deg * kDeg);
    const double trace = R[0][0] + R[1][1] + R[2][2];
    return {{{"R", matrixValue(R)}, {"trace", numberValue(trace)}, {"cosine", numberValue((trace - 1) / 2)}},
            {{"type", "number"}, {"fields", 1}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{double(deg)}),
            {{"deg", deg}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const double deg = v.hidden["deg"].get<int>(), x = a.numbers[0];
    const double tol = numberParam(p, "toleranceDeg");
    if (angleDiffDeg(x, deg) <= tol || angleDiffDeg(x, -deg) <= tol) return {true, ""};
    // Radians: θ ≥ 1 step, so θ in radians (below π) is far from θ in degrees.
    if (std::abs(std::abs(x) - deg * kDeg) <= tol * kDeg) return {false, "degrees-radians"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeAngleFromTrace() { return std::make_unique<AngleFromTrace>(); }
}  // namespace rot::exercise
