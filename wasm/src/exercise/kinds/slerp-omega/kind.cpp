// Ω, the angle in SLERP's sin Ω: the angle between q0 and q1 on S³ along the short path, acos |q0·q1|, in
// degrees, for two orientations given as quaternions (q1's sign drawn). Mistakes: the rotation angle 2Ω given
// for Ω, and acos(q0·q1) without the absolute value when q0·q1 < 0 (180° − Ω: the long way's arc). The pairs
// keep every mistake 3° or more from the answer and from each other (the tolerance is 1°).
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
std::vector<std::pair<std::string, double>> mistakesOf(double omega, double dot) {
  std::vector<std::pair<std::string, double>> m = {{"omega-as-angle", 2 * omega}};
  if (dot < 0) m.push_back({"long-way", 180 - omega});
  return m;
}

class SlerpOmega : public Kind {
 public:
  std::string name() const override { return "slerp-omega"; }
  std::vector<std::string> misconceptions() const override { return {"omega-as-angle", "long-way"}; }
  Value defaults() const override { return {{"toleranceDeg", 1}}; }
  Variant generate(const Value&, Rng& rng) const override {
    const slerp::Pair p =
        generateDistinct<slerp::Pair>([&] { return slerp::nicePair(rng, 30, 165, true); },
                                      [&](const slerp::Pair& c) {
                                        std::vector<double> all = {c.omegaDeg};
                                        for (const auto& m : mistakesOf(c.omegaDeg, c.dot))
                                          all.push_back(m.second);
                                        return pairwiseApart(
                                            all, [](double a, double b) { return std::abs(a - b); }, 3.0);
                                      });
    return {{{"q0", quaternionValue(p.q0)}, {"q1", quaternionValue(p.q1)}},
            {{"type", "number"}, {"fields", 1}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{p.omegaDeg}),
            {{"omega", p.omegaDeg}, {"dot", p.dot}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const double omega = v.hidden["omega"].get<double>(), x = a.numbers[0];
    const double tol = numberParam(params, "toleranceDeg");
    return judgeAgainst<double>(omega, mistakesOf(omega, v.hidden["dot"].get<double>()),
                                [&](const double& y) { return std::abs(x - y) <= tol; });
  }
};
}  // namespace
std::unique_ptr<Kind> makeSlerpOmega() { return std::make_unique<SlerpOmega>(); }
}  // namespace rot::exercise
