// Build ⁰R₁ from frame 1's axes given in frame 0. The classic mistake is
// to write the axes as rows, as the lecture's slide does: that is ¹R₀, the transpose.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class FrameMatrix : public Kind {
 public:
  std::string name() const override { return "frame-matrix"; }
  std::vector<std::string> misconceptions() const override { return {"transposed", "not-a-rotation"}; }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    const Mat3 R = niceAsymmetricRotation(rng, step);
    return {{{"i1", vectorValue(R[0])}, {"j1", vectorValue(R[1])}, {"k1", vectorValue(R[2])}},
            {{"type", "matrix"}, {"fields", 9}},
            fieldsOf(R),
            {{"R", rowMajorValue(R)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Mat3 R = matrixFromValue(v.hidden["R"]), A = answerMatrix(a);
    const double tol = numberParam(p, "tolerance");
    Judgement j = judgeAgainst<Mat3>(R, {{"transposed", glm::transpose(R)}},
                                     [&](const Mat3& m) { return maxEntryDiff(A, m) <= tol; });
    if (!j.correct && j.misconception.empty() && !rotationDefect(A, 0.05).isRotation)
      j.misconception = "not-a-rotation";
    return j;
  }
};
}  // namespace
std::unique_ptr<Kind> makeFrameMatrix() { return std::make_unique<FrameMatrix>(); }
}  // namespace rot::exercise
