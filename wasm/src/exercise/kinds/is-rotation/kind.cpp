// Is this matrix a rotation, and if not, why not? RRᵀ = I and det R = +1.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class IsRotation : public Kind {
 public:
  std::string name() const override { return "is-rotation"; }
  std::vector<std::string> misconceptions() const override {
    return {"determinant-ignored", "not-a-rotation"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Mat3 R = niceRotation(rng, intParam(p, "angleStepDeg"));
    const int which = rng.integer(0, 3);
    Mat3 M = R;
    std::string truth = "rotation";
    if (which == 1) {  // a mirror: flip one axis of the frame
      Mat3 flip(1.0);
      flip[rng.integer(0, 2)] *= -1.0;
      M = R * flip;
      truth = "reflection";
    } else if (which == 2) {  // a scaling
      M = R * (rng.integer(0, 1) ? 2.0 : 0.5);
      truth = "not-orthogonal";
    } else if (which == 3) {  // a shear
      Mat3 shear(1.0);
      const int i = rng.integer(0, 2), j = (i + rng.integer(1, 2)) % 3;
      shear[j][i] = rng.integer(0, 1) ? 0.5 : 1.0;
      M = R * shear;
      truth = "not-orthogonal";
    }
    const RotationDefect d = rotationDefect(M, kUnitTolerance);
    return {{{"M", matrixValue(M)},
             {"det", numberValue(d.determinant)},
             {"defect", numberValue(d.orthogonality)}},
            {{"type", "choice"}, {"options", {"rotation", "reflection", "not-orthogonal"}}},
            {{"choice", truth}},
            {{"truth", truth}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const std::string truth = v.hidden["truth"].str();
    if (a.choice == truth) return {true, ""};
    // Orthogonal but det −1: the determinant was not checked.
    if (truth == "reflection" && a.choice == "rotation") return {false, "determinant-ignored"};
    if (truth == "not-orthogonal" && a.choice == "rotation") return {false, "not-a-rotation"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeIsRotation() { return std::make_unique<IsRotation>(); }
}  // namespace rot::exercise
