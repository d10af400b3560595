// Are two points the same rotation? A point of the ball is a rotation vector θu (radians, θ ≤ π), a
// point of S³ a unit quaternion (w, x, y, z). The same rotation: q and −q; πu and −πu (the ball's
// antipodal boundary points); θu and (cos θ/2, sin θ/2 u). Different: q and q* (the inverse), θu
// and −θu inside the ball (the inverse), θu and (cos θ, sin θ u). Half the pairs are the same, so
// always answering one way scores half. Mistakes: q and −q called different, the antipodes of the
// ball's boundary called different, an inverse called the same, θ taken for θ/2 in the quaternion.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
Value ballPoint(const Vec3& u, double theta) { return vectorValue(theta * u); }
Value s3Point(const Vec3& u, double half) {
  return quaternionValue(
      quat(std::cos(half), std::sin(half) * u.x, std::sin(half) * u.y, std::sin(half) * u.z));
}

class SamePoint : public Kind {
 public:
  std::string name() const override { return "same-point"; }
  std::vector<std::string> misconceptions() const override {
    return {"q-minus-q-different", "antipodal-half-turn", "angle-sign", "half-angle"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Vec3 u = glm::normalize(niceDirection(rng));
    const double theta = niceTurnDeg(rng, intParam(p, "angleStepDeg")) * kDeg;
    static const std::vector<std::string> kSame = {"antipodes-s3", "antipodes-ball", "ball-and-s3"};
    static const std::vector<std::string> kDifferent = {"inverse-s3", "inverse-ball", "full-angle"};
    const bool same = rng.integer(0, 1) == 1;
    const std::string pair = rng.pick(same ? kSame : kDifferent);
    Value first, second;
    if (pair == "antipodes-s3") first = s3Point(u, theta / 2), second = s3Point(-u, kPi - theta / 2);
    if (pair == "antipodes-ball") first = ballPoint(u, kPi), second = ballPoint(-u, kPi);
    if (pair == "ball-and-s3") first = ballPoint(u, theta), second = s3Point(u, theta / 2);
    if (pair == "inverse-s3") first = s3Point(u, theta / 2), second = s3Point(-u, theta / 2);
    if (pair == "inverse-ball") first = ballPoint(u, theta), second = ballPoint(-u, theta);
    if (pair == "full-angle") first = ballPoint(u, theta), second = s3Point(u, theta);
    if (rng.integer(0, 1)) std::swap(first, second);
    return {{{"first", first}, {"second", second}},
            {{"type", "choice"}, {"options", {"same", "different"}}},
            {{"choice", same ? "same" : "different"}},
            {{"same", same}, {"pair", pair}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const bool same = v.hidden["same"].get<bool>();
    if (a.choice == (same ? "same" : "different")) return {true, ""};
    const std::string pair = v.hidden["pair"].str();
    if (pair == "antipodes-s3") return {false, "q-minus-q-different"};
    if (pair == "antipodes-ball") return {false, "antipodal-half-turn"};
    if (pair == "full-angle") return {false, "half-angle"};
    if (!same) return {false, "angle-sign"};  // an inverse taken for the rotation
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeSamePoint() { return std::make_unique<SamePoint>(); }
}  // namespace rot::exercise
