// The axis and angle of a unit quaternion with w < 0 ("deconstruction"): q = [cos θ/2, sin θ/2 u]
// with θ strictly between 180° and 360°. Any (θ', u') that builds the same rotation is right
// ((θ, u), (360° − θ, −u), …): judged by the rotation it builds. Mistakes: the slide's
// θ = acos(w² − |v|²) with u = v/|v| (it gives 360° − θ about u: the inverse rotation), acos w taken
// for θ (the half angle), and the vector part v given as the axis without normalising it.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class AxisAngleFromQuat : public Kind {
 public:
  std::string name() const override { return "axis-angle-from-quat"; }
  std::vector<std::string> misconceptions() const override {
    return {"slide-angle-formula", "half-angle", "unnormalized"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Vec3 u;
    int deg = 0;
    generateDistinct<int>(
        [&] {
          u = glm::normalize(niceDirection(rng));
          // θ = 360° − t, t strictly between 0° and 180°: w = cos(θ/2) < 0.
          deg = 360 - niceTurnDeg(rng, intParam(p, "angleStepDeg"));
          return 0;
        },
        [&](const int&) {
          // Every mistake another rotation (at θ = 240° acos w and acos(w² − |v|²) are both 120°), and
          // |v| = sin(θ/2) far enough from 1 for the unnormalized axis to show.
          const Quat q = quatFromAxisAngle(u, deg * kDeg);
          std::vector<Quat> all = {q};
          for (const auto& c : mistakes(q)) all.push_back(c.second);
          return pairwiseApart(all, quatDiffUpToSign, 0.05) && 1 - std::sin(deg * kDeg / 2) > 0.02;
        });
    const Quat q = quatFromAxisAngle(u, deg * kDeg);
    return {{{"q", quaternionValue(q)}, {"vnorm", numberValue(std::sin(deg * kDeg / 2))}},
            {{"type", "axis-angle"}, {"fields", 4}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{u.x, u.y, u.z, double(deg)}),
            {{"q", {q.w, q.x, q.y, q.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Value& j = v.hidden["q"];
    const Quat q = quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
    const Vec3 axis = answerVector(a);
    const double length = glm::length(axis);
    if (!(length > 1e-9)) return {false, ""};
    const double tol = numberParam(p, "tolerance");
    const Quat answer = quatFromAxisAngle(axis, a.numbers[3] * kDeg);  // the axis is normalized here
    auto is = [&](const Quat& target) { return quatDiffUpToSign(answer, target) <= tol; };
    // A unit axis typed to three decimals is within 0.005 of length 1.
    if (is(q)) return {std::abs(length - 1) <= 0.005, std::abs(length - 1) <= 0.005 ? "" : "unnormalized"};
    for (const auto& [code, wrong] : mistakes(q))
      if (is(wrong)) return {false, code};
    return {false, ""};
  }

 private:
  // The rotation each wrong recipe builds, with u = v/|v|.
  static std::vector<std::pair<std::string, Quat>> mistakes(const Quat& q) {
    const Vec3 v3(q.x, q.y, q.z);
    const Vec3 u = v3 / glm::length(v3);
    return {{"slide-angle-formula", quatFromAxisAngle(u, angleFromQuatBySlide(q))},
            {"half-angle", quatFromAxisAngle(u, std::acos(q.w))}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeAxisAngleFromQuat() { return std::make_unique<AxisAngleFromQuat>(); }
}  // namespace rot::exercise
