// The position of a vertex by dual-quaternion linear blending with two bones: σᵢ = qᵢ + ε ½ tᵢ qᵢ, bone 2's
// sign aligned with bone 1's (q₁·q₂ ≥ 0), σ = w σ₁ + (1 − w) σ₂ divided by |r|, then r v r* + 2 d r*.
// Mistakes: σ not normalised, the sign of q₂ not aligned (only where q₁·q₂ < 0), and the LBS position.
#include "../kinds.hpp"
#include "../rigid_blend.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, Vec3>> candidates(const Bones& b) {
  std::vector<std::pair<std::string, Vec3>> all = {
      {"", dlbRight(b)},
      {"blend-not-normalized", dlbPosition(b, alignedSign(b), false)},
      {"blend-method-swapped", lbsPosition(b, b.w)}};
  if (alignedSign(b) < 0) all.push_back({"blend-sign-not-aligned", dlbPosition(b, 1, true)});
  return all;
}

class DlbVertex : public Kind {
 public:
  std::string name() const override { return "dlb-vertex"; }
  std::vector<std::string> misconceptions() const override {
    return {"blend-not-normalized", "blend-sign-not-aligned", "blend-method-swapped"};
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
std::unique_ptr<Kind> makeDlbVertex() { return std::make_unique<DlbVertex>(); }
}  // namespace rot::exercise
