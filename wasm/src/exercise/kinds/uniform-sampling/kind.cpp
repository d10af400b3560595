// Which of two ways of drawing random rotations is uniform over rotations (the Haar measure)? Uniform:
// a normalised 4-D Gaussian (its density depends only on the length, so its direction is uniform on
// S³) and Shoemake's method. Not uniform: three Euler angles each uniform in its range (the volume
// element is sin β dα dβ dγ, not dα dβ dγ: clumps near the lock), and a uniform axis with an angle
// uniform in [0, π] (the element is sin²(θ/2) dθ du: too many small rotations). The options are the
// two samplings (their words in the lesson say why), "both" and "neither"; most pairs mix one of each,
// some are two of a sort. Mistake: a sampling of uniform parameters taken for a uniform one.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
const std::vector<std::string> kUniform = {"gaussian-4d", "shoemake"};
const std::vector<std::string> kNaive = {"uniform-euler", "uniform-axis-angle"};
bool isUniform(const std::string& m) { return m == kUniform[0] || m == kUniform[1]; }

class UniformSampling : public Kind {
 public:
  std::string name() const override { return "uniform-sampling"; }
  std::vector<std::string> misconceptions() const override { return {"uniform-parameters"}; }
  Value defaults() const override { return {{"samePairProbability", 0.3}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const double twoOfASort = numberParam(p, "samePairProbability");
    if (!(twoOfASort >= 0 && twoOfASort <= 1)) throw InvalidInput("samePairProbability must be from 0 to 1");
    std::string a, b;
    if (rng.uniform() < twoOfASort) {
      const std::vector<std::string>& sort = rng.integer(0, 1) ? kUniform : kNaive;
      a = sort[0], b = sort[1];
    } else {
      a = rng.pick(kUniform), b = rng.pick(kNaive);
    }
    if (rng.integer(0, 1)) std::swap(a, b);
    const std::string right = isUniform(a) && isUniform(b) ? "both"
                              : isUniform(a)               ? a
                              : isUniform(b)               ? b
                                                           : "neither";
    return {{{"first", textValue(a)}, {"second", textValue(b)}},
            {{"type", "choice"}, {"options", {a, b, "both", "neither"}}},
            {{"choice", right}},
            {{"first", a}, {"second", b}, {"right", right}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    if (a.choice == v.hidden["right"].str()) return {true, ""};
    const std::string first = v.hidden["first"].str(), second = v.hidden["second"].str();
    // Calling a sampling of uniform parameters uniform: choosing it, or "both" when one of them is one.
    const bool naiveChosen = (a.choice == first && !isUniform(first)) ||
                             (a.choice == second && !isUniform(second)) ||
                             (a.choice == "both" && !(isUniform(first) && isUniform(second)));
    return {false, naiveChosen ? "uniform-parameters" : ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeUniformSampling() { return std::make_unique<UniformSampling>(); }
}  // namespace rot::exercise
