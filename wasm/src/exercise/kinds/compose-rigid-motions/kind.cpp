// The translation of the motion "B first, then A", for A = (q_a, t_a) and B = (q_b, t_b): the product
// σ_A σ_B, whose rotation is q_a q_b (given) and whose translation is R_a t_b + t_a. Mistakes: R_b t_a + t_b
// (the product the other way round: A first) and t_a + t_b (the translations added, t_b not turned by A).
#include "../kinds.hpp"
#include "../rigid_motion_tools.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

struct Pair {
  Quat qa, qb;
  Vec3 ta, tb;
};

std::vector<std::pair<std::string, Vec3>> candidates(const Pair& m) {
  return {{"", quatRotate(m.qa, m.tb) + m.ta},
          {"reversed-order", quatRotate(m.qb, m.ta) + m.tb},
          {"translation-not-rotated", m.ta + m.tb}};
}

class ComposeRigidMotions : public Kind {
 public:
  std::string name() const override { return "compose-rigid-motions"; }
  std::vector<std::string> misconceptions() const override {
    return {"reversed-order", "translation-not-rotated"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    const Pair m = generateDistinct<Pair>(
        [&] {
          Pair c;
          c.qa = niceRotation(rng);
          c.qb = niceRotation(rng);
          c.ta = niceTranslation(rng);
          c.tb = niceTranslation(rng);
          return c;
        },
        [&](const Pair& c) {
          std::vector<Vec3> all;
          for (const auto& k : candidates(c)) all.push_back(k.second);
          return pairwiseApart(
              all, [](const Vec3& a, const Vec3& b) { return maxDiff(a, b); }, 0.05);
        });
    return {{{"qa", quaternionValue(m.qa)},
             {"ta", vectorValue(m.ta)},
             {"qb", quaternionValue(m.qb)},
             {"tb", vectorValue(m.tb)},
             {"qab", quaternionValue(quatMultiply(m.qa, m.qb))}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(candidates(m)[0].second),
            {{"qa", numbers(m.qa)}, {"qb", numbers(m.qb)}, {"ta", numbers(m.ta)}, {"tb", numbers(m.tb)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Pair m{hiddenQuat(v.hidden, "qa"), hiddenQuat(v.hidden, "qb"), hiddenVec(v.hidden, "ta"),
                 hiddenVec(v.hidden, "tb")};
    const auto all = candidates(m);
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Vec3& x) { return maxDiff(A, x) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeComposeRigidMotions() { return std::make_unique<ComposeRigidMotions>(); }
}  // namespace rot::exercise
