// Which sequence produced this orientation, given the three angles?
// The distractors are checked not to produce it too; choosing the reversed sequence is reading the
// product in the wrong order.
#include <algorithm>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class WhichSequence : public Kind {
 public:
  std::string name() const override { return "which-sequence"; }
  std::vector<std::string> misconceptions() const override { return {"reversed-order"}; }
  Value defaults() const override {
    return {{"sequence", "any"}, {"kind", "intrinsic"}, {"angleStepDeg", 30}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    static const std::vector<std::string> all = {"XYX", "XYZ", "XZX", "XZY", "YXY", "YXZ",
                                                 "YZX", "YZY", "ZXY", "ZXZ", "ZYX", "ZYZ"};
    const EulerSequence s = pickSequence(p, rng);
    const EulerKind k = pickKind(p, rng);
    const Vec3 deg = niceEulerDeg(rng, s, intParam(p, "angleStepDeg"));
    const Mat3 R = eulerMatrixDeg(s, k, deg);
    auto builds = [&](const std::string& name) {
      return maxEntryDiff(eulerMatrixDeg(parseEulerSequence(name), k, deg), R) < 0.05;
    };
    std::vector<std::string> options = {s.name()};
    const std::string reversed{s.name()[2], s.name()[1], s.name()[0]};
    if (reversed != s.name() && !builds(reversed)) options.push_back(reversed);
    while (options.size() < 4) {
      const std::string& o = rng.pick(all);
      if (std::find(options.begin(), options.end(), o) == options.end() && !builds(o)) options.push_back(o);
    }
    for (size_t i = options.size() - 1; i > 0; --i)
      std::swap(options[i], options[rng.integer(0, static_cast<int>(i))]);
    return {{{"R", matrixValue(R)},
             {"angles", {{"type", "angles"}, {"value", {deg.x, deg.y, deg.z}}, {"unit", "deg"}}},
             {"kind", textValue(kindName(k))}},
            {{"type", "choice"}, {"options", options}},
            {{"choice", s.name()}},
            {{"sequence", s.name()}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const std::string s = v.hidden["sequence"].str();
    if (a.choice == s) return {true, ""};
    if (a.choice == std::string{s[2], s[1], s[0]}) return {false, "reversed-order"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeWhichSequence() { return std::make_unique<WhichSequence>(); }
}  // namespace rot::exercise
