// The rotation vector θu (the point of the ball of radius π) of the rotation given by a unit
// quaternion q, which may have w < 0: θ = 2 atan2(|v|, |w|) ∈ [0, π] and u = sign(w) v/|v|, so that
// q and −q give the same point of the ball. The answer is in radians. Mistakes: θ/2 read as the
// angle (acos w without its 2), the point left outside the ball ((2π − θ)(−u) from −q, w < 0), and
// degrees for radians. Angles are multiples of the step strictly between 0° and 180°.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class RotationVector : public Kind {
 public:
  std::string name() const override { return "rotation-vector"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-angle", "outside-ball", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Vec3 d = niceDirection(rng);
    const int deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    // Half the points are given as −q (w < 0): the same rotation, the other point of S³.
    const double sign = rng.integer(0, 1) ? 1.0 : -1.0;
    const Vec3 u = glm::normalize(d);
    const double h = deg * kDeg / 2;
    const Quat q = quat(sign * std::cos(h), sign * std::sin(h) * u.x, sign * std::sin(h) * u.y,
                        sign * std::sin(h) * u.z);
    return {{{"q", quaternionValue(q)}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(deg * kDeg * u),
            {{"u", {u.x, u.y, u.z}}, {"deg", deg}, {"sign", sign}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Vec3 u(v.hidden["u"][0].get<double>(), v.hidden["u"][1].get<double>(),
                 v.hidden["u"][2].get<double>());
    const double theta = v.hidden["deg"].get<int>() * kDeg;
    const Vec3 A = answerVector(a);
    std::vector<std::pair<std::string, Vec3>> mistakes = {{"half-angle", theta / 2 * u},
                                                          {"degrees-radians", theta / kDeg * u}};
    // From −q, 2 acos w = 2π − θ about −u: the same rotation, but a point outside the ball.
    if (v.hidden["sign"].get<double>() < 0) mistakes.push_back({"outside-ball", -(2 * kPi - theta) * u});
    return judgeAgainst<Vec3>(theta * u, mistakes,
                              [&](const Vec3& x) { return maxDiff(A, x) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeRotationVector() { return std::make_unique<RotationVector>(); }
}  // namespace rot::exercise
