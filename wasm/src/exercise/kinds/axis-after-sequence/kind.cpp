// Where does a body axis go after a sequence? Axis k of the
// body ends along column k of the matrix. Mistakes: the other kind, and row k (the transpose).
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AxisAfterSequence : public Kind {
 public:
  std::string name() const override { return "axis-after-sequence"; }
  std::vector<std::string> misconceptions() const override { return {"intrinsic-extrinsic", "transposed"}; }
  Value defaults() const override {
    return {{"sequence", "any"}, {"kind", "any"}, {"angleStepDeg", 30}, {"tolerance", 0.01}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    EulerSequence s{};
    EulerKind k{};
    Vec3 deg;
    int axis = 0;
    generateDistinct<int>(
        [&] {
          s = pickSequence(p, rng);
          k = pickKind(p, rng);
          // The middle angle stays in its sequence's range, away from the lock (where the answer would
          // depend on a sum of angles only).
          deg = niceEulerDeg(rng, s, intParam(p, "angleStepDeg"));
          axis = rng.integer(0, 2);
          return 0;
        },
        [&](const int&) {
          if (deg.y == 0 && intParam(p, "angleStepDeg") <= 45) return false;  // off 0 when the step allows
          // Every angle of the triple must move the answer: the body axis that the last rotation
          // turns about would ignore that angle.
          for (int i = 0; i < 3; ++i) {
            Vec3 moved = deg;
            moved[i] += 37;
            if (maxDiff(image(s, k, moved, axis), image(s, k, deg, axis)) < 0.1) return false;
          }
          return pairwiseApart(std::vector<Vec3>{image(s, k, deg, axis), image(s, otherKind(k), deg, axis),
                                                 row(s, k, deg, axis)},
                               maxDiff, 0.1);
        });
    return {{{"euler", eulerValue(s, k, deg)},
             {"sequence", textValue(s.name())},
             {"kind", textValue(kindName(k))},
             {"axis", textValue(axisName(axis))}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(image(s, k, deg, axis)),
            {{"sequence", s.name()}, {"kind", kindName(k)}, {"deg", {deg.x, deg.y, deg.z}}, {"axis", axis}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const EulerSequence s = parseEulerSequence(v.hidden["sequence"].str());
    const EulerKind k = parseEulerKind(v.hidden["kind"].str());
    const Vec3 deg(v.hidden["deg"][0].get<double>(), v.hidden["deg"][1].get<double>(),
                   v.hidden["deg"][2].get<double>());
    const int axis = v.hidden["axis"].get<int>();
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(
        image(s, k, deg, axis),
        {{"intrinsic-extrinsic", image(s, otherKind(k), deg, axis)}, {"transposed", row(s, k, deg, axis)}},
        [&](const Vec3& u) { return maxDiff(A, u) <= numberParam(p, "tolerance"); });
  }

 private:
  static Vec3 image(const EulerSequence& s, EulerKind k, const Vec3& deg, int axis) {
    return eulerMatrixDeg(s, k, deg)[axis];  // column `axis`
  }
  static Vec3 row(const EulerSequence& s, EulerKind k, const Vec3& deg, int axis) {
    return glm::transpose(eulerMatrixDeg(s, k, deg))[axis];
  }
};
}  // namespace
std::unique_ptr<Kind> makeAxisAfterSequence() { return std::make_unique<AxisAfterSequence>(); }
}  // namespace rot::exercise
