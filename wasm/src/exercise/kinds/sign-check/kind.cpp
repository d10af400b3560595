// Should q1 be negated before SLERP from q0 to it? Yes exactly when q0·q1 < 0: q1 and −q1 are the same
// rotation, and SLERP towards the one on q0's side of S³ turns by θ, towards the other by 360° − θ. The
// options are "keep" and "negate"; q1's sign is drawn. Mistake: the wrong one, either way, which sends SLERP
// the long way round.
#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
class SignCheck : public Kind {
 public:
  std::string name() const override { return "sign-check"; }
  std::vector<std::string> misconceptions() const override { return {"long-way"}; }
  Value defaults() const override { return Value::object(); }
  Variant generate(const Value&, Rng& rng) const override {
    const slerp::Pair p = slerp::nicePair(rng, 30, 165, true);
    const std::string right = p.dot < 0 ? "negate" : "keep";
    return {{{"q0", quaternionValue(p.q0)}, {"q1", quaternionValue(p.q1)}},
            {{"type", "choice"}, {"options", {"keep", "negate", "either"}}},
            {{"choice", right}},
            {{"right", right}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    if (a.choice == v.hidden["right"].str()) return {true, ""};
    return {false, "long-way"};
  }
};
}  // namespace
std::unique_ptr<Kind> makeSignCheck() { return std::make_unique<SignCheck>(); }
}  // namespace rot::exercise
