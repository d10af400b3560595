// Compose two rotations given as quaternions: q1 first, then q2, is q2 q1.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class ComposeQuaternions : public Kind {
 public:
  std::string name() const override { return "compose-quaternions"; }
  std::vector<std::string> misconceptions() const override { return {"reversed-order"}; }
  Value defaults() const override { return {{"angleStepDeg", 90}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Quat q1, q2;
    generateDistinct<int>(
        [&] {
          const int axis1 = rng.integer(0, 2);
          const int deg1 = niceAngleDeg(rng, intParam(p, "angleStepDeg"));
          const int axis2 = rng.integer(0, 2);
          const int deg2 = niceAngleDeg(rng, intParam(p, "angleStepDeg"));
          q1 = quatAboutPrincipalAxis(axis1, deg1 * kDeg);
          q2 = quatAboutPrincipalAxis(axis2, deg2 * kDeg);
          return 0;
        },
        [&](const int&) { return quatDiffUpToSign(quatMultiply(q2, q1), quatMultiply(q1, q2)) > 0.05; });
    return {{{"q1", quaternionValue(q1)}, {"q2", quaternionValue(q2)}},
            {{"type", "quaternion"}, {"fields", 4}},
            fieldsOf(quatMultiply(q2, q1)),
            {{"q1", {q1.w, q1.x, q1.y, q1.z}}, {"q2", {q2.w, q2.x, q2.y, q2.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    auto q = [&](const char* key) {
      const Value& j = v.hidden[key];
      return quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
    };
    const Quat q1 = q("q1"), q2 = q("q2"), A = answerQuat(a);
    return judgeAgainst<Quat>(
        quatMultiply(q2, q1), {{"reversed-order", quatMultiply(q1, q2)}},
        [&](const Quat& x) { return quatDiffUpToSign(A, x) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeComposeQuaternions() { return std::make_unique<ComposeQuaternions>(); }
}  // namespace rot::exercise
