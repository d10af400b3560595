// The inverse of a rotation is its transpose.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class InverseRotation : public Kind {
 public:
  std::string name() const override { return "inverse-rotation"; }
  std::vector<std::string> misconceptions() const override { return {"inverse-not-taken", "not-a-rotation"}; }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    const Mat3 R = niceAsymmetricRotation(rng, step);
    return {{{"R", matrixValue(R)}},
            {{"type", "matrix"}, {"fields", 9}},
            fieldsOf(glm::transpose(R)),
            {{"R", rowMajorValue(R)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Mat3 R = matrixFromValue(v.hidden["R"]), A = answerMatrix(a);
    Judgement j = judgeAgainst<Mat3>(glm::transpose(R), {{"inverse-not-taken", R}}, [&](const Mat3& m) {
      return maxEntryDiff(A, m) <= numberParam(p, "tolerance");
    });
    if (!j.correct && j.misconception.empty() && !rotationDefect(A, 0.05).isRotation)
      j.misconception = "not-a-rotation";
    return j;
  }
};
}  // namespace
std::unique_ptr<Kind> makeInverseRotation() { return std::make_unique<InverseRotation>(); }
}  // namespace rot::exercise
