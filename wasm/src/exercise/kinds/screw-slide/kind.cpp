// The slide d of the screw of a unit dual quaternion q_r + ε q_d (q_r with w > 0, so θ ∈ (0°, 180°) about
// l = v/|v|): d = t·l with t = 2 q_d q_r*, the part of the translation along the screw axis. Mistakes: t from
// q_d q_r* (the factor 2 dropped), the whole length |t| taken for the slide, and t·v with v not unit.
#include <cmath>

#include "../kinds.hpp"
#include "../rigid_motion_tools.hpp"

namespace rot::exercise {
namespace {
using namespace rigid;

std::vector<std::pair<std::string, double>> candidates(const Quat& r, const Quat& d) {
  const Vec3 t = translationOf(r, d), v = vectorPart(r);
  const double slide = glm::dot(t, v) / glm::length(v);
  return {{"", slide},
          {"half-factor-dropped", slide / 2},
          {"slide-is-length", glm::length(t)},
          {"unnormalized", glm::dot(t, v)}};
}

class ScrewSlide : public Kind {
 public:
  std::string name() const override { return "screw-slide"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-factor-dropped", "slide-is-length", "unnormalized"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat r, d;
    generateDistinct<int>(
        [&] {
          r = niceRotation(rng);
          if (r.w < 0) r = scaledQuat(r, -1);
          d = dualPart(r, niceTranslation(rng));
          return 0;
        },
        [&](const int&) {
          std::vector<double> all;
          for (const auto& c : candidates(r, d)) all.push_back(c.second);
          return std::fabs(all[0]) >= 0.2 &&
                 pairwiseApart(
                     all, [](double a, double b) { return std::fabs(a - b); }, 0.05);
        });
    return {{{"qr", quaternionValue(r)}, {"qd", quaternionValue(d)}},
            {{"type", "number"}, {"fields", 1}},
            fieldsOf(std::vector<double>{candidates(r, d)[0].second}),
            {{"r", numbers(r)}, {"d", numbers(d)}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const auto all = candidates(hiddenQuat(v.hidden, "r"), hiddenQuat(v.hidden, "d"));
    const double x = a.numbers[0];
    return judgeAgainst<double>(all[0].second, {all.begin() + 1, all.end()},
                                [&](double y) { return std::fabs(x - y) <= numberParam(p, "tolerance"); });
  }
};
}  // namespace
std::unique_ptr<Kind> makeScrewSlide() { return std::make_unique<ScrewSlide>(); }
}  // namespace rot::exercise
