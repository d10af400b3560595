// Order the three elementary matrices of an Euler sequence, left to right
// as the product reads: intrinsic ABC (φ, θ, ψ) is R_A(φ) R_B(θ) R_C(ψ); extrinsic is the reverse.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
// An item names an axis and an angle: "Z:phi" is R_Z(φ).
std::vector<std::string> factors(const EulerSequence& s, EulerKind k) {
  const std::string n = s.name();
  std::vector<std::string> f = {std::string(1, n[0]) + ":phi", std::string(1, n[1]) + ":theta",
                                std::string(1, n[2]) + ":psi"};
  if (k == EulerKind::Extrinsic) std::swap(f[0], f[2]);
  return f;
}

class EulerProductOrder : public Kind {
 public:
  std::string name() const override { return "euler-product-order"; }
  std::vector<std::string> misconceptions() const override { return {"intrinsic-extrinsic"}; }
  Value defaults() const override { return {{"sequence", "any"}, {"kind", "any"}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    const EulerKind k = pickKind(p, rng);
    const std::vector<std::string> right = factors(s, k);
    std::vector<std::string> shuffled = right;
    while (shuffled == right)
      for (size_t i = shuffled.size() - 1; i > 0; --i)
        std::swap(shuffled[i], shuffled[rng.integer(0, static_cast<int>(i))]);
    return {{{"sequence", textValue(s.name())}, {"kind", textValue(kindName(k))}},
            {{"type", "order"}, {"items", shuffled}},
            {{"order", right}},
            {{"sequence", s.name()}, {"kind", kindName(k)}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const EulerSequence s = parseEulerSequence(v.hidden["sequence"].str());
    const EulerKind k = parseEulerKind(v.hidden["kind"].str());
    if (a.order == factors(s, k)) return {true, ""};
    if (a.order == factors(s, otherKind(k))) return {false, "intrinsic-extrinsic"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeEulerProductOrder() { return std::make_unique<EulerProductOrder>(); }
}  // namespace rot::exercise
