// Where the point of S³ lands after whole turns: a body at q₀ turns continuously by k·360° about an
// axis (any axis); its point follows q(t) = (cos t/2, sin t/2 u) q₀ and ends at (−1)ᵏ q₀. The body is
// back after every turn, the point only after an even number: one turn takes q₀ to −q₀, two bring
// it home. Here the sign is the answer, so q and −q are NOT interchangeable (the statement says so).
// Mistake: the other sign (a full turn taken to bring the point back, or two turns to flip it).
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class DoubleCoverTurn : public Kind {
 public:
  std::string name() const override { return "double-cover-turn"; }
  std::vector<std::string> misconceptions() const override { return {"double-cover"}; }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"maxTurns", 3}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const int maxTurns = intParam(p, "maxTurns");
    if (maxTurns < 2 || maxTurns > 10)
      throw InvalidInput("maxTurns must be from 2 to 10, got " + std::to_string(maxTurns));
    const Vec3 u0 = glm::normalize(niceDirection(rng));
    const int deg0 = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    const Quat q0 = quatFromAxisAngle(u0, deg0 * kDeg);
    const Vec3 axis = niceDirection(rng);  // the axis of the turn: any, the answer does not depend on it
    int turns = 0;
    while (turns == 0) turns = rng.integer(-maxTurns, maxTurns);
    const Quat end = turns % 2 == 0 ? q0 : -q0;
    return {{{"q0", quaternionValue(q0)},
             {"axis", vectorValue(axis)},
             {"turn", numberValue(360.0 * turns, "deg")}},
            {{"type", "quaternion"}, {"fields", 4}, {"signMatters", true}},
            fieldsOf(end),
            {{"end", {end.w, end.x, end.y, end.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Quat end = quat(v.hidden["end"][0].get<double>(), v.hidden["end"][1].get<double>(),
                          v.hidden["end"][2].get<double>(), v.hidden["end"][3].get<double>());
    const Quat A = answerQuat(a);
    const double tol = numberParam(p, "tolerance");
    auto close = [&](const Quat& q) {
      return std::max({std::abs(A.w - q.w), std::abs(A.x - q.x), std::abs(A.y - q.y), std::abs(A.z - q.z)}) <=
             tol;
    };
    return judgeAgainst<Quat>(end, {{"double-cover", -end}}, close);
  }
};
}  // namespace
std::unique_ptr<Kind> makeDoubleCoverTurn() { return std::make_unique<DoubleCoverTurn>(); }
}  // namespace rot::exercise
