// The cross-product matrix U of the unit axis u = d/|d|: the matrix with U v = u × v for every v,
// [0 −u₃ u₂; u₃ 0 −u₁; −u₂ u₁ 0]. Mistakes: U of d itself (not unit), and −U = Uᵀ, the matrix
// of v × u (which flips the sign of Rodrigues' sin θ U term).
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class CrossMatrix : public Kind {
 public:
  std::string name() const override { return "cross-matrix"; }
  std::vector<std::string> misconceptions() const override { return {"unnormalized", "cross-term-sign"}; }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    // Every niceDirection has |d| ≥ 3 and non-zero coordinates: U, U of d and −U are far apart.
    const Vec3 d = niceDirection(rng);
    return {{{"direction", vectorValue(d)}},
            {{"type", "matrix"}, {"fields", 9}},
            fieldsOf(crossMatrix(glm::normalize(d))),
            {{"dir", {d.x, d.y, d.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Vec3 d(v.hidden["dir"][0].get<double>(), v.hidden["dir"][1].get<double>(),
                 v.hidden["dir"][2].get<double>());
    const Mat3 U = crossMatrix(glm::normalize(d));
    const Mat3 A = answerMatrix(a);
    return judgeAgainst<Mat3>(
        U, {{"unnormalized", crossMatrix(d)}, {"cross-term-sign", -U}},
        [&](const Mat3& m) { return maxEntryDiff(A, m) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeCrossMatrix() { return std::make_unique<CrossMatrix>(); }
}  // namespace rot::exercise
