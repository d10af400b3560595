// The dual part q_d = ½ t q_r of the motion "rotate by q_r, then translate by t". Mistakes: t q_r (the
// factor ½ dropped) and ½ q_r t (the product the other way round: translate first, then rotate).
#include "../kinds.hpp"
#include "../rigid_motion_tools.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, Quat>> candidates(const Quat& r, const Vec3& t) {
  return {{"", dualPart(r, t)},
          {"half-factor-dropped", quatMultiply(pure(t), r)},
          {"reversed-order", scaledQuat(quatMultiply(r, pure(t)), 0.5)}};
}

class DualQuatFromMotion : public Kind {
 public:
  std::string name() const override { return "dual-quat-from-motion"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-factor-dropped", "reversed-order"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat r;
    Vec3 t;
    generateDistinct<int>(
        [&] {
          r = niceRotation(rng);
          t = niceTranslation(rng);
          return 0;
        },
        [&](const int&) {
          std::vector<Quat> all;
          for (const auto& c : candidates(r, t)) all.push_back(c.second);
          return pairwiseApart(all, signedQuatDiff, 0.05);
        });
    return {{{"qr", quaternionValue(r)}, {"t", vectorValue(t)}},
            {{"type", "quaternion"}, {"fields", 4}, {"signMatters", true}},
            fieldsOf(dualPart(r, t)),
            {{"r", numbers(r)}, {"t", numbers(t)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const auto all = candidates(hiddenQuat(v.hidden, "r"), hiddenVec(v.hidden, "t"));
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()}, [&](const Quat& x) {
      return signedQuatDiff(A, x) <= numberParam(p, "tolerance");
    });
  }
};
}  // namespace
std::unique_ptr<Kind> makeDualQuatFromMotion() { return std::make_unique<DualQuatFromMotion>(); }
}  // namespace rot::exercise
