// The point of S³ of a rotation by θ about a direction: q = (cos θ/2, sin θ/2 u), u = d/|d|, for any
// θ in (−360°, 360°) — past ±180° the point has w < 0, the other of the two points of the rotation.
// q and −q are both right (the same rotation). Mistakes: θ where θ/2 belongs, the direction not
// normalized, w written last.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class PointOnS3 : public Kind {
 public:
  std::string name() const override { return "point-on-s3"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-angle", "unnormalized", "scalar-last"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    if (step <= 0 || 180 % step != 0 || step >= 180)
      throw InvalidInput("angleStepDeg must divide 180 and be below it, got " + std::to_string(step));
    Vec3 dir;
    int deg = 0;
    generateDistinct<int>(
        [&] {
          dir = niceDirection(rng);
          // A multiple of the step in (−360°, 360°), never 0° nor ±180°: half the angles are past a half
          // turn.
          const int k = rng.integer(1, 360 / step - 1);
          const int sign = rng.integer(0, 1) ? 1 : -1;
          deg = k * step == 180 ? 0 : sign * k * step;
          return 0;
        },
        [&](const int&) {
          if (deg == 0) return false;
          std::vector<Quat> all;
          for (const auto& c : candidates(dir, deg)) all.push_back(c.second);
          return pairwiseApart(all, quatDiffUpToSign, 0.05);
        });
    return {{{"direction", vectorValue(dir)}, {"angle", numberValue(deg, "deg")}},
            {{"type", "quaternion"}, {"fields", 4}},
            fieldsOf(candidates(dir, deg)[0].second),
            {{"dir", {dir.x, dir.y, dir.z}}, {"deg", deg}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Vec3 dir(v.hidden["dir"][0].get<double>(), v.hidden["dir"][1].get<double>(),
                   v.hidden["dir"][2].get<double>());
    const auto all = candidates(dir, v.hidden["deg"].get<int>());
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()}, [&](const Quat& q) {
      return quatDiffUpToSign(A, q) <= numberParam(p, "tolerance");
    });
  }

 private:
  // The right point first, then each mistake with its code.
  static std::vector<std::pair<std::string, Quat>> candidates(const Vec3& dir, int deg) {
    const Vec3 u = glm::normalize(dir);
    const double h = deg * kDeg / 2;
    const Quat q = quat(std::cos(h), std::sin(h) * u.x, std::sin(h) * u.y, std::sin(h) * u.z);
    return {
        {"", q},
        {"half-angle",
         quat(std::cos(2 * h), std::sin(2 * h) * u.x, std::sin(2 * h) * u.y, std::sin(2 * h) * u.z)},
        {"unnormalized", quat(std::cos(h), std::sin(h) * dir.x, std::sin(h) * dir.y, std::sin(h) * dir.z)},
        {"scalar-last", quat(q.x, q.y, q.z, q.w)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makePointOnS3() { return std::make_unique<PointOnS3>(); }
}  // namespace rot::exercise
