// The axis and angle of a rotation matrix: any (θ, u) that builds the matrix is right — (−θ, −u)
// and θ + 360°k included — judged by the rotation it builds, not by its numbers. The matrix turns
// about a nice skew axis ((1, 2, 2)/3, (2, 3, 6)/7…) by a multiple of the step; with "halfTurn" it
// is a half turn, R = 2uuᵀ − I, where u and −u are both right and the axis comes from the symmetric
// part. Mistakes: θ from acos with the axis's sign not taken from R − Rᵀ = 2 sin θ U (the inverse
// rotation; it cannot happen at a half turn, which is its own inverse), an axis that is not a unit
// vector, radians typed for degrees.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AxisAngleFromMatrix : public Kind {
 public:
  std::string name() const override { return "axis-angle-from-matrix"; }
  std::vector<std::string> misconceptions() const override {
    return {"acos-axis-sign", "unnormalized", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}, {"halfTurn", false}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const bool half = p["halfTurn"].get<bool>();
    const Vec3 d = niceDirection(rng);
    const int deg = half ? 180 : niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    const Mat3 R = matrixFromAxisAngle(d, deg * kDeg);
    const Vec3 u = glm::normalize(d);
    // For the worked solution: the trace, sin θ u from the antisymmetric part, (R + I)/2 = uuᵀ at a half
    // turn.
    const double trace = R[0][0] + R[1][1] + R[2][2];
    const Vec3 w = 0.5 * Vec3(R[1][2] - R[2][1], R[2][0] - R[0][2], R[0][1] - R[1][0]);
    return {{{"R", matrixValue(R)},
             {"trace", numberValue(trace)},
             {"cosine", numberValue((trace - 1) / 2)},
             {"w", vectorValue(w)},
             {"sine", numberValue(glm::length(w))},
             {"uuT", matrixValue(0.5 * (R + Mat3(1.0)))}},
            {{"type", "axis-angle"}, {"fields", 4}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{u.x, u.y, u.z, double(deg)}),
            {{"R", rowMajorValue(R)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Mat3 R = matrixFromValue(v.hidden["R"]);
    const Vec3 axis = answerVector(a);
    const double deg = a.numbers[3];
    const double tol = numberParam(p, "tolerance");
    const double length = glm::length(axis);
    if (!(length > 1e-9)) return {false, ""};
    // The rotation the answer means, whatever the axis's length: Rodrigues normalizes it.
    auto builds = [&](double angleRad, const Mat3& target) {
      return maxEntryDiff(matrixFromAxisAngle(axis, angleRad), target) <= tol;
    };
    if (builds(deg * kDeg, R)) {
      if (std::abs(length - 1) > 0.02) return {false, "unnormalized"};
      return {true, ""};
    }
    if (builds(deg * kDeg, glm::transpose(R))) return {false, "acos-axis-sign"};
    if (builds(deg, R)) return {false, "degrees-radians"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeAxisAngleFromMatrix() { return std::make_unique<AxisAngleFromMatrix>(); }
}  // namespace rot::exercise
