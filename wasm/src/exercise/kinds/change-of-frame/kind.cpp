// Coordinates of a point in the other frame: p⁰ = ⁰R₁ p¹, and back
// p¹ = ⁰R₁ᵀ p⁰. The mistake: the matrix applied the wrong way (the transpose for the matrix).
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class ChangeOfFrame : public Kind {
 public:
  std::string name() const override { return "change-of-frame"; }
  std::vector<std::string> misconceptions() const override { return {"wrong-frame-direction"}; }
  Value defaults() const override {
    return {{"angleStepDeg", 90}, {"direction", "random"}, {"tolerance", 0.01}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    std::string dir = stringParam(p, "direction");
    if (dir == "random") dir = rng.integer(0, 1) ? "1to0" : "0to1";
    if (dir != "1to0" && dir != "0to1")
      throw InvalidInput("direction must be \"1to0\", \"0to1\" or \"random\", got \"" + dir + "\"");
    Mat3 R;
    Vec3 x;
    generateDistinct<int>(
        [&] {
          R = niceRotation(rng, step);
          for (int i = 0; i < 3; ++i) x[i] = rng.integer(-3, 3);
          return 0;
        },
        [&](const int&) { return maxDiff(R * x, glm::transpose(R) * x) > 0.1; });
    const Vec3 expected = dir == "1to0" ? R * x : glm::transpose(R) * x;
    return {{{"R", matrixValue(R)},
             {"p", vectorValue(x)},
             {"from", textValue(dir == "1to0" ? "1" : "0")},
             {"to", textValue(dir == "1to0" ? "0" : "1")}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(expected),
            {{"R", rowMajorValue(R)}, {"p", {x.x, x.y, x.z}}, {"direction", dir}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Mat3 R = matrixFromValue(v.hidden["R"]);
    const Vec3 x(v.hidden["p"][0].get<double>(), v.hidden["p"][1].get<double>(),
                 v.hidden["p"][2].get<double>());
    const bool toFrame0 = v.hidden["direction"].str() == "1to0";
    const Vec3 right = toFrame0 ? R * x : glm::transpose(R) * x;
    const Vec3 wrong = toFrame0 ? glm::transpose(R) * x : R * x;
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(right, {{"wrong-frame-direction", wrong}},
                              [&](const Vec3& u) { return maxDiff(A, u) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeChangeOfFrame() { return std::make_unique<ChangeOfFrame>(); }
}  // namespace rot::exercise
