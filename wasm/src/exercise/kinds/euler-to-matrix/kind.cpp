// The matrix of given Euler angles in a given sequence and kind.
// Mistakes: the other kind (the product read backwards), the transpose, and trigonometry done
// with the degrees as radians.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class EulerToMatrix : public Kind {
 public:
  std::string name() const override { return "euler-to-matrix"; }
  std::vector<std::string> misconceptions() const override {
    return {"intrinsic-extrinsic", "transposed", "degrees-radians", "not-a-rotation"};
  }
  Value defaults() const override {
    return {{"sequence", "any"}, {"kind", "any"}, {"angleStepDeg", 30}, {"tolerance", 0.01}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    const EulerKind k = pickKind(p, rng);
    const int step = intParam(p, "angleStepDeg");
    const Vec3 deg = generateDistinct<Vec3>([&] { return niceEulerDeg(rng, s, step); },
                                            [&](const Vec3& d) {
                                              // A zero middle angle would leave only two rotations to
                                              // multiply: redrawn whenever the step allows another.
                                              if (d.y == 0 && step <= 45) return false;
                                              std::vector<Mat3> all = mistakes(s, k, d);
                                              all.push_back(eulerMatrixDeg(s, k, d));
                                              return pairwiseApart(all, maxEntryDiff, 0.05);
                                            });
    const Mat3 R = eulerMatrixDeg(s, k, deg);
    return {{{"euler", eulerValue(s, k, deg)},
             {"sequence", textValue(s.name())},
             {"kind", textValue(kindName(k))}},
            {{"type", "matrix"}, {"fields", 9}},
            fieldsOf(R),
            {{"sequence", s.name()}, {"kind", kindName(k)}, {"deg", {deg.x, deg.y, deg.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const EulerSequence s = parseEulerSequence(v.hidden["sequence"].str());
    const EulerKind k = parseEulerKind(v.hidden["kind"].str());
    const Vec3 deg(v.hidden["deg"][0].get<double>(), v.hidden["deg"][1].get<double>(),
                   v.hidden["deg"][2].get<double>());
    const std::vector<Mat3> m = mistakes(s, k, deg);
    const Mat3 A = answerMatrix(a);
    Judgement j =
        judgeAgainst<Mat3>(eulerMatrixDeg(s, k, deg),
                           {{"intrinsic-extrinsic", m[0]}, {"transposed", m[1]}, {"degrees-radians", m[2]}},
                           [&](const Mat3& x) { return maxEntryDiff(A, x) <= numberParam(p, "tolerance"); });
    if (!j.correct && j.misconception.empty() && !rotationDefect(A, 0.05).isRotation)
      j.misconception = "not-a-rotation";
    return j;
  }

 private:
  static std::vector<Mat3> mistakes(const EulerSequence& s, EulerKind k, const Vec3& deg) {
    return {eulerMatrixDeg(s, otherKind(k), deg), glm::transpose(eulerMatrixDeg(s, k, deg)),
            matrixFromEuler(s, k, deg)};  // the degrees fed to sin/cos as radians
  }
};
}  // namespace
std::unique_ptr<Kind> makeEulerToMatrix() { return std::make_unique<EulerToMatrix>(); }
}  // namespace rot::exercise
