// The inverse q⁻¹ = q*/|q|² of a quaternion that is NOT unit (integer components, integer norm:
// nice_quaternions.hpp), where the conjugate alone is not the inverse. Mistakes: q* for q⁻¹ (right
// only for a unit q), q*/|q| (the norm not squared), and the answer written [x, y, z, w]. The sign
// matters: −q⁻¹ is not the inverse of q.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"
#include "rot/exercise/nice_quaternions.hpp"

namespace rot::exercise {
namespace {

double maxDiff4(const Quat& a, const Quat& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

class QuatInverse : public Kind {
 public:
  std::string name() const override { return "quat-inverse"; }
  std::vector<std::string> misconceptions() const override {
    return {"conjugate-for-inverse", "norm-not-squared", "scalar-last"};
  }
  Value defaults() const override { return {{"tolerance", 0.005}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat q;
    generateDistinct<int>(
        [&] {
          q = niceIntegerQuat(rng);
          return 0;
        },
        [&](const int&) {
          // [x, y, z, w] of the inverse may be the inverse itself ((1, −1, −1, −1) gives (1, 1, 1, 1)/4).
          std::vector<Quat> all;
          for (const auto& c : candidates(q)) all.push_back(c.second);
          return pairwiseApart(all, maxDiff4, 0.05);
        });
    const double n = quatNorm(q);
    return {{{"q", quaternionValue(q)},
             {"conjugate", quaternionValue(quatConjugate(q))},
             {"norm", numberValue(n)},
             {"normSquared", numberValue(n * n)}},
            {{"type", "quaternion"}, {"fields", 4}, {"signMatters", true}},
            fieldsOf(quatInverse(q)),
            {{"q", {q.w, q.x, q.y, q.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Value& j = v.hidden["q"];
    const auto all =
        candidates(quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()));
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Quat& x) { return maxDiff4(A, x) <= numberParam(p, "tolerance"); });
  }

 private:
  // The inverse first, then each mistake with its code.
  static std::vector<std::pair<std::string, Quat>> candidates(const Quat& q) {
    const Quat inv = quatInverse(q), conj = quatConjugate(q);
    const double n = quatNorm(q);
    return {{"", inv},
            {"conjugate-for-inverse", conj},
            {"norm-not-squared", quat(conj.w / n, conj.x / n, conj.y / n, conj.z / n)},
            {"scalar-last", quat(inv.x, inv.y, inv.z, inv.w)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeQuatInverse() { return std::make_unique<QuatInverse>(); }
}  // namespace rot::exercise
