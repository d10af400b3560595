// The SLERP midpoint of two orientations: slerp(q0, q1, ½) = (q0 ± q1)/|q0 ± q1|, with −q1 when q0·q1 < 0
// (the short path); at t = ½ SLERP and NLERP agree, so the midpoint needs no sine. q1's sign is drawn, so
// half the variants need the sign check. Mistakes: the sum without the sign check (the long way's midpoint, a
// rotation 180° away from the right one) and the LERP midpoint left unnormalised (|q| = cos(Ω/2) < 1).
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
class SlerpMidpoint : public Kind {
 public:
  std::string name() const override { return "slerp-midpoint"; }
  std::vector<std::string> misconceptions() const override { return {"long-way", "lerp-unnormalized"}; }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    // Ω ≥ 30° (a rotation of 60° or more), so the unnormalised midpoint is visibly short of unit.
    const slerp::Pair p = generateDistinct<slerp::Pair>([&] { return slerp::nicePair(rng, 60, 160, true); },
                                                        [&](const slerp::Pair& c) {
                                                          std::vector<Quat> all;
                                                          for (const auto& k : candidates(c))
                                                            all.push_back(k.second);
                                                          return pairwiseApart(all, quatDiffUpToSign, 0.05);
                                                        });
    return {{{"q0", quaternionValue(p.q0)}, {"q1", quaternionValue(p.q1)}},
            {{"type", "quaternion"}, {"fields", 4}},
            fieldsOf(candidates(p)[0].second),
            {{"q0", {p.q0.w, p.q0.x, p.q0.y, p.q0.z}}, {"q1", {p.q1.w, p.q1.x, p.q1.y, p.q1.z}}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const auto q = [&](const char* k) {
      return quat(v.hidden[k][0].get<double>(), v.hidden[k][1].get<double>(), v.hidden[k][2].get<double>(),
                  v.hidden[k][3].get<double>());
    };
    const auto all = candidates(slerp::pairOf(q("q0"), q("q1")));
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()}, [&](const Quat& c) {
      return quatDiffUpToSign(A, c) <= numberParam(params, "tolerance");
    });
  }

 private:
  static std::vector<std::pair<std::string, Quat>> candidates(const slerp::Pair& p) {
    const Quat sum = p.q0 + slerp::nearSide(p);
    std::vector<std::pair<std::string, Quat>> c = {{"", glm::normalize(sum)},
                                                   {"lerp-unnormalized", sum * 0.5}};
    if (p.dot < 0) c.push_back({"long-way", glm::normalize(p.q0 + p.q1)});
    return c;
  }
};
}  // namespace
std::unique_ptr<Kind> makeSlerpMidpoint() { return std::make_unique<SlerpMidpoint>(); }
}  // namespace rot::exercise
