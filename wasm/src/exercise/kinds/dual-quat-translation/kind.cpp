// The translation t = 2 q_d q_r* of a unit dual quaternion q_r + ε q_d. Mistakes: q_d q_r* (the factor 2
// dropped, as if q_d were t q_r) and 2 q_r* q_d (the product the other way round: Rᵀ t).
#include "../kinds.hpp"
#include "../rigid_motion_tools.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, Vec3>> candidates(const Quat& r, const Quat& d) {
  return {{"", translationOf(r, d)},
          {"half-factor-dropped", vectorPart(quatMultiply(d, quatConjugate(r)))},
          {"reversed-order", 2.0 * vectorPart(quatMultiply(quatConjugate(r), d))}};
}

class DualQuatTranslation : public Kind {
 public:
  std::string name() const override { return "dual-quat-translation"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-factor-dropped", "reversed-order"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat r, d;
    generateDistinct<int>(
        [&] {
          r = niceRotation(rng);
          d = dualPart(r, niceTranslation(rng));
          return 0;
        },
        [&](const int&) {
          std::vector<Vec3> all;
          for (const auto& c : candidates(r, d)) all.push_back(c.second);
          return pairwiseApart(
              all, [](const Vec3& a, const Vec3& b) { return maxDiff(a, b); }, 0.05);
        });
    return {{{"qr", quaternionValue(r)}, {"qd", quaternionValue(d)}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(translationOf(r, d)),
            {{"r", numbers(r)}, {"d", numbers(d)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const auto all = candidates(hiddenQuat(v.hidden, "r"), hiddenQuat(v.hidden, "d"));
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Vec3& x) { return maxDiff(A, x) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeDualQuatTranslation() { return std::make_unique<DualQuatTranslation>(); }
}  // namespace rot::exercise
