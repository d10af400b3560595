// Where the unit dual quaternion q_r + ε q_d takes the point p: R p + t, with t = 2 q_d q_r*. Mistakes:
// R p + t/2 (the factor 2 of t dropped), R (p + t) (translated first, then rotated: the product order) and
// Rᵀ p + t (q_r* p q_r for q_r p q_r*).
#include "../kinds.hpp"
#include "../rigid_motion_tools.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, Vec3>> candidates(const Quat& r, const Quat& d, const Vec3& p) {
  const Vec3 t = translationOf(r, d);
  return {{"", quatRotate(r, p) + t},
          {"half-factor-dropped", quatRotate(r, p) + 0.5 * t},
          {"reversed-order", quatRotate(r, p + t)},
          {"conjugate", quatRotate(quatConjugate(r), p) + t}};
}

class DualQuatTransformPoint : public Kind {
 public:
  std::string name() const override { return "dual-quat-transform-point"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-factor-dropped", "reversed-order", "conjugate"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat r, d;
    Vec3 p;
    generateDistinct<int>(
        [&] {
          r = niceRotation(rng);
          d = dualPart(r, niceTranslation(rng));
          p = niceTranslation(rng);
          return 0;
        },
        [&](const int&) {
          std::vector<Vec3> all;
          for (const auto& c : candidates(r, d, p)) all.push_back(c.second);
          return pairwiseApart(
              all, [](const Vec3& a, const Vec3& b) { return maxDiff(a, b); }, 0.05);
        });
    return {{{"qr", quaternionValue(r)}, {"qd", quaternionValue(d)}, {"p", vectorValue(p)}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(candidates(r, d, p)[0].second),
            {{"r", numbers(r)}, {"d", numbers(d)}, {"p", numbers(p)}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const auto all =
        candidates(hiddenQuat(v.hidden, "r"), hiddenQuat(v.hidden, "d"), hiddenVec(v.hidden, "p"));
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()}, [&](const Vec3& x) {
      return maxDiff(A, x) <= numberParam(params, "tolerance");
    });
  }
};
}  // namespace
std::unique_ptr<Kind> makeDualQuatTransformPoint() { return std::make_unique<DualQuatTransformPoint>(); }
}  // namespace rot::exercise
