// Rotate a vector p with p' = q p q*, q a unit quaternion a student can multiply by hand: two
// quarter (or step) turns about principal axes composed, so its components are 0, ±1/2, ±√2/2, ±1.
// p has small integer coordinates and is moved by the rotation. Mistakes: q* p q (the inverse
// rotation, q and q* exchanged) and q read as [x, y, z, w].
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class RotateByQuaternion : public Kind {
 public:
  std::string name() const override { return "rotate-by-quaternion"; }
  std::vector<std::string> misconceptions() const override { return {"conjugate", "scalar-last"}; }
  Value defaults() const override { return {{"angleStepDeg", 90}, {"tolerance", 0.01}}; }
  Variant generate(const Value& params, Rng& rng) const override {
    Quat q;
    Vec3 p;
    generateDistinct<int>(
        [&] {
          const int axis1 = rng.integer(0, 2);
          const int deg1 = niceAngleDeg(rng, intParam(params, "angleStepDeg"));
          const int axis2 = (axis1 + rng.integer(1, 2)) % 3;
          const int deg2 = niceAngleDeg(rng, intParam(params, "angleStepDeg"));
          q = quatCanonical(quatMultiply(quatAboutPrincipalAxis(axis2, deg2 * kDeg),
                                         quatAboutPrincipalAxis(axis1, deg1 * kDeg)));
          const double x = rng.integer(-3, 3);
          const double y = rng.integer(-3, 3);
          const double z = rng.integer(-3, 3);
          p = Vec3(x, y, z);
          return 0;
        },
        [&](const int&) {
          std::vector<Vec3> all{p};  // the answer must move p
          for (const auto& c : candidates(q, p)) all.push_back(c.second);
          return pairwiseApart(all, maxDiff, 0.5);
        });
    return {{{"q", quaternionValue(q)}, {"p", vectorValue(p)}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(quatRotate(q, p)),
            {{"q", {q.w, q.x, q.y, q.z}}, {"p", {p.x, p.y, p.z}}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const Value& jq = v.hidden["q"];
    const Value& jp = v.hidden["p"];
    const Quat q = quat(jq[0].get<double>(), jq[1].get<double>(), jq[2].get<double>(), jq[3].get<double>());
    const Vec3 p(jp[0].get<double>(), jp[1].get<double>(), jp[2].get<double>());
    const auto all = candidates(q, p);
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()}, [&](const Vec3& x) {
      return maxDiff(A, x) <= numberParam(params, "tolerance");
    });
  }

 private:
  static std::vector<std::pair<std::string, Vec3>> candidates(const Quat& q, const Vec3& p) {
    return {{"", quatRotate(q, p)},
            {"conjugate", quatRotate(quatConjugate(q), p)},
            {"scalar-last", quatRotate(quat(q.x, q.y, q.z, q.w), p)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeRotateByQuaternion() { return std::make_unique<RotateByQuaternion>(); }
}  // namespace rot::exercise
