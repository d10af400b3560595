// The angular speed of SLERP: t runs from 0 to 1 in T seconds, and SLERP (with its sign check) turns the body
// through θ = 2 acos |q0·q1| at a constant rate, θ/T degrees per second. q1's sign is drawn. Mistakes: Ω =
// θ/2 taken for the rotation angle (Ω/T), and the long way when q0·q1 < 0, (360° − θ)/T. The tolerance is
// 0.2°/s (the quaternions are shown exactly, so θ is exact too).
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
std::vector<std::pair<std::string, double>> mistakesOf(double theta, double seconds, double dot) {
  std::vector<std::pair<std::string, double>> m = {{"omega-as-angle", theta / 2 / seconds}};
  if (dot < 0) m.push_back({"long-way", (360 - theta) / seconds});
  return m;
}

class SlerpSpeed : public Kind {
 public:
  std::string name() const override { return "slerp-speed"; }
  std::vector<std::string> misconceptions() const override { return {"omega-as-angle", "long-way"}; }
  Value defaults() const override { return {{"tolerance", 0.2}}; }
  Variant generate(const Value&, Rng& rng) const override {
    static const std::vector<int> kSeconds = {2, 3, 4, 5};
    int seconds = 2;
    const slerp::Pair p = generateDistinct<slerp::Pair>(
        [&] {
          seconds = rng.pick(kSeconds);
          return slerp::nicePair(rng, 40, 160, true);
        },
        [&](const slerp::Pair& c) {
          std::vector<double> all = {c.thetaDeg / seconds};
          for (const auto& m : mistakesOf(c.thetaDeg, seconds, c.dot)) all.push_back(m.second);
          return pairwiseApart(
              all, [](double a, double b) { return std::abs(a - b); }, 3.0);
        });
    return {{{"q0", quaternionValue(p.q0)}, {"q1", quaternionValue(p.q1)}, {"seconds", numberValue(seconds)}},
            {{"type", "number"}, {"fields", 1}},
            fieldsOf(std::vector<double>{p.thetaDeg / seconds}),
            {{"theta", p.thetaDeg}, {"seconds", seconds}, {"dot", p.dot}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const double theta = v.hidden["theta"].get<double>(), seconds = v.hidden["seconds"].get<int>();
    const double x = a.numbers[0], tol = numberParam(params, "tolerance");
    return judgeAgainst<double>(theta / seconds, mistakesOf(theta, seconds, v.hidden["dot"].get<double>()),
                                [&](const double& y) { return std::abs(x - y) <= tol; });
  }
};
}  // namespace
std::unique_ptr<Kind> makeSlerpSpeed() { return std::make_unique<SlerpSpeed>(); }
}  // namespace rot::exercise
