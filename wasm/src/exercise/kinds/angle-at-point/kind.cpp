// The angle θ ∈ [0°, 180°] of the rotation at a point q of S³, which may have w < 0:
// θ = 2 atan2(|v|, |w|) = 2 acos |w|. Mistakes: acos |w| without its 2 (θ/2 for θ), 2 acos w from
// −q (360° − θ: the angle of −q's reading, beyond a half turn), and radians for degrees. The angles
// are multiples of the step strictly between 0° and 180°, so every mistake gives another number.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AngleAtPoint : public Kind {
 public:
  std::string name() const override { return "angle-at-point"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-angle", "outside-ball", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"toleranceDeg", 0.5}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Vec3 u = glm::normalize(niceDirection(rng));
    const int deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    const double sign = rng.integer(0, 1) ? 1.0 : -1.0;  // half the points are −q
    const double h = deg * kDeg / 2;
    const Quat q = quat(sign * std::cos(h), sign * std::sin(h) * u.x, sign * std::sin(h) * u.y,
                        sign * std::sin(h) * u.z);
    return {{{"q", quaternionValue(q)}},
            {{"type", "number"}, {"fields", 1}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{double(deg)}),
            {{"deg", deg}, {"sign", sign}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const double deg = v.hidden["deg"].get<int>(), x = a.numbers[0];
    const double tol = numberParam(p, "toleranceDeg");
    std::vector<std::pair<std::string, double>> mistakes = {{"half-angle", deg / 2},
                                                            {"degrees-radians", deg * kDeg}};
    if (v.hidden["sign"].get<double>() < 0) mistakes.push_back({"outside-ball", 360 - deg});
    return judgeAgainst<double>(deg, mistakes, [&](const double& y) { return std::abs(x - y) <= tol; });
  }
};
}  // namespace
std::unique_ptr<Kind> makeAngleAtPoint() { return std::make_unique<AngleAtPoint>(); }
}  // namespace rot::exercise
