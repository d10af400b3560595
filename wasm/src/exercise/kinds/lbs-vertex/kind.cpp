// The position of a vertex by linear blend skinning with two bones: w (R₁ v + t₁) + (1 − w)(R₂ v + t₂).
// Mistakes: the weights swapped, and the DLB position given for the LBS one.
#include "../kinds.hpp"
#include "../rigid_blend.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, Vec3>> candidates(const Bones& b) {
  return {{"", lbsPosition(b, b.w)},
          {"weights-swapped", lbsPosition(b, 1 - b.w)},
          {"blend-method-swapped", dlbRight(b)}};
}

class LbsVertex : public Kind {
 public:
  std::string name() const override { return "lbs-vertex"; }
  std::vector<std::string> misconceptions() const override {
    return {"weights-swapped", "blend-method-swapped"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    const Bones b = generateDistinct<Bones>(
        [&] { return drawBones(rng); },
        [&](const Bones& c) {
          std::vector<Vec3> all;
          for (const auto& k : candidates(c)) all.push_back(k.second);
          return blendIsClear(c) &&
                 pairwiseApart(
                     all, [](const Vec3& x, const Vec3& y) { return maxDiff(x, y); }, 0.05);
        });
    return {bonesValues(b),
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(candidates(b)[0].second),
            bonesHidden(b)};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const auto all = candidates(hiddenBones(v.hidden));
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Vec3& x) { return maxDiff(A, x) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeLbsVertex() { return std::make_unique<LbsVertex>(); }
}  // namespace rot::exercise
