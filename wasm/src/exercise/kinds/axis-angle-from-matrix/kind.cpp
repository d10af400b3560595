// The axis and angle of a rotation matrix: any (θ, u) that builds the matrix is
// right — (−θ, −u) and θ + 360°k included — judged by the rotation it builds, not by its numbers.
// Mistakes: the inverse rotation (the angle's sign, or the transposed matrix read), an axis that is
// not a unit vector, radians typed for degrees.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AxisAngleFromMatrix : public Kind {
 public:
  std::string name() const override { return "axis-angle-from-matrix"; }
  std::vector<std::string> misconceptions() const override {
    return {"angle-sign", "unnormalized", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    // Not a half turn: there the inverse is the same rotation and the sign mistake cannot be told.
    const Mat3 R =
        generateDistinct<Mat3>([&] { return niceRotation(rng, intParam(p, "angleStepDeg")); },
                               [](const Mat3& m) { return axisAngleFromMatrix(m).angle < kPi - 0.1; });
    const AxisAngle aa = axisAngleFromMatrix(R);
    return {{{"R", matrixValue(R)}},
            {{"type", "axis-angle"}, {"fields", 4}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{aa.axis.x, aa.axis.y, aa.axis.z, aa.angle / kDeg}),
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
    if (builds(deg * kDeg, glm::transpose(R))) return {false, "angle-sign"};
    if (builds(deg, R)) return {false, "degrees-radians"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeAxisAngleFromMatrix() { return std::make_unique<AxisAngleFromMatrix>(); }
}  // namespace rot::exercise
