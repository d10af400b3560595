// The norm of the LERP point at t = ½: |(q0 + q1)/2| = √((1 + q0·q1)/2) = cos(Ω/2), below 1, which is why
// LERP must be normalised (NLERP). q1 is given on q0's side (q0·q1 > 0). Mistakes: 1 (the point taken for a
// unit quaternion: LERP not normalised and not noticed), and cos Ω = q0·q1 (the half angle Ω/2 of the chord's
// midpoint doubled: Ω and 2Ω confused). The pairs keep the three 0.03 or more apart (the tolerance is 0.01).
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
class LerpNorm : public Kind {
 public:
  std::string name() const override { return "lerp-norm"; }
  std::vector<std::string> misconceptions() const override { return {"lerp-unnormalized", "omega-as-angle"}; }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    const slerp::Pair p = generateDistinct<slerp::Pair>(
        [&] { return slerp::nicePair(rng, 60, 160, false); },
        [&](const slerp::Pair& c) {
          const std::vector<double> all = {std::sqrt((1 + c.dot) / 2), 1.0, c.dot};
          return pairwiseApart(
              all, [](double a, double b) { return std::abs(a - b); }, 0.03);
        });
    return {{{"q0", quaternionValue(p.q0)}, {"q1", quaternionValue(p.q1)}},
            {{"type", "number"}, {"fields", 1}},
            fieldsOf(std::vector<double>{std::sqrt((1 + p.dot) / 2)}),
            {{"dot", p.dot}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const double d = v.hidden["dot"].get<double>(), x = a.numbers[0], tol = numberParam(params, "tolerance");
    return judgeAgainst<double>(std::sqrt((1 + d) / 2), {{"lerp-unnormalized", 1.0}, {"omega-as-angle", d}},
                                [&](const double& y) { return std::abs(x - y) <= tol; });
  }
};
}  // namespace
std::unique_ptr<Kind> makeLerpNorm() { return std::make_unique<LerpNorm>(); }
}  // namespace rot::exercise
