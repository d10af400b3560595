// Are (θ₁, u₁) and (θ₂, u₂) the same rotation? R(θ, u) = R(θ + 360°k, u) = R(−θ, −u), and a half
// turn has two axes, R(180°, u) = R(180°, −u); flipping only the angle or only the axis gives the
// inverse, a different rotation unless it is a half turn. The axes are given as directions d (u =
// d/|d|), the second one sometimes a multiple of the first. Mistakes: an equivalent pair called
// different (the pair is not unique), the half turn's two axes called different, an inverse called
// the same.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class SameRotation : public Kind {
 public:
  std::string name() const override { return "same-rotation"; }
  std::vector<std::string> misconceptions() const override {
    return {"axis-angle-not-unique", "half-turn-one-axis", "angle-sign"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const Vec3 d = niceDirection(rng);
    const int deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
    const double scale = rng.pick(std::vector<double>{1, 2, 3});  // d₂ may be a multiple of d₁
    // What the second pair is, relative to the first; the judge reads it back from `hidden`.
    // Half the pairs are the same rotation, so that always answering one way scores half.
    static const std::vector<std::string> kSame = {"both-flipped", "full-turn", "complement", "half-turn"};
    static const std::vector<std::string> kDifferent = {"axis-only", "angle-only"};
    const std::string pair = rng.pick(rng.integer(0, 1) ? kSame : kDifferent);
    const int turns = rng.integer(0, 1) ? 1 : -1;
    int deg1 = deg, deg2 = deg;
    Vec3 d2 = scale * d;
    if (pair == "both-flipped") deg2 = -deg, d2 = -d2;
    if (pair == "full-turn") deg2 = deg + 360 * turns;
    if (pair == "complement") deg2 = 360 - deg, d2 = -d2;  // (360° − θ, −u) = (−θ, −u) = (θ, u)
    if (pair == "half-turn") deg1 = 180, deg2 = 180, d2 = -d2;
    if (pair == "axis-only") d2 = -d2;
    if (pair == "angle-only") deg2 = -deg;
    const Mat3 R1 = matrixFromAxisAngle(d, deg1 * kDeg), R2 = matrixFromAxisAngle(d2, deg2 * kDeg);
    const bool same = maxEntryDiff(R1, R2) < 1e-9;
    return {{{"angle1", numberValue(deg1, "deg")},
             {"direction1", vectorValue(d)},
             {"angle2", numberValue(deg2, "deg")},
             {"direction2", vectorValue(d2)},
             {"R1", matrixValue(R1)},
             {"R2", matrixValue(R2)}},
            {{"type", "choice"}, {"options", {"same", "different"}}},
            {{"choice", same ? "same" : "different"}},
            {{"same", same}, {"pair", pair}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const bool same = v.hidden["same"].get<bool>();
    if (a.choice == (same ? "same" : "different")) return {true, ""};
    if (!same) return {false, "angle-sign"};  // an inverse (θ, −u) or (−θ, u) taken for the rotation
    if (v.hidden["pair"].str() == "half-turn") return {false, "half-turn-one-axis"};
    return {false, "axis-angle-not-unique"};
  }
};
}  // namespace
std::unique_ptr<Kind> makeSameRotation() { return std::make_unique<SameRotation>(); }
}  // namespace rot::exercise
