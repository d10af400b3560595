// Which elementary rotation is this matrix, and by what angle?
// Reading the matrix transposed flips the angle's sign; a calculator in radians gives θ in rad.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class IdentifyElementary : public Kind {
 public:
  std::string name() const override { return "identify-elementary"; }
  std::vector<std::string> misconceptions() const override { return {"angle-sign", "degrees-radians"}; }
  Value defaults() const override { return {{"angleStepDeg", 15}, {"toleranceDeg", 0.5}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    const int axis = rng.integer(0, 2);
    // Not 180°: there −θ and θ are the same rotation and the sign cannot be read.
    const int deg =
        generateDistinct<int>([&] { return niceAngleDeg(rng, step); }, [](const int& d) { return d != 180; });
    const Mat3 R = rotationAboutPrincipalAxis(axis, deg * kDeg);
    return {{{"R", matrixValue(R)}},
            {{"type", "principal-rotation"}, {"fields", 1}, {"unit", "deg"}, {"options", {"x", "y", "z"}}},
            {{"choice", axisName(axis)}, {"fields", {std::to_string(deg)}}},
            {{"axis", axis}, {"deg", deg}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const double tol = numberParam(p, "toleranceDeg");
    const int deg = v.hidden["deg"].get<int>();
    if (axisIndex(a.choice) != v.hidden["axis"].get<int>()) return {false, ""};
    const double given = a.numbers[0];
    if (angleDiffDeg(given, deg) <= tol) return {true, ""};
    if (angleDiffDeg(given, -deg) <= tol) return {false, "angle-sign"};
    if (std::abs(given - deg * kDeg) <= 0.01) return {false, "degrees-radians"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeIdentifyElementary() { return std::make_unique<IdentifyElementary>(); }
}  // namespace rot::exercise
