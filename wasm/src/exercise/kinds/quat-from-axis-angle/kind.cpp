// The quaternion of a rotation by θ about a direction: [cos θ/2, sin θ/2 u]
// with u the UNIT direction. Each classic mistake gives its own wrong quaternion.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class QuatFromAxisAngle : public Kind {
 public:
  std::string name() const override { return "quat-from-axis-angle"; }
  std::vector<std::string> misconceptions() const override {
    return {"half-angle", "conjugate", "scalar-last", "unnormalized", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Vec3 dir;
    int deg = 0;
    generateDistinct<int>(
        [&] {
          // Integer coordinates and length, never along a coordinate axis: u is exact by hand and the
          // unnormalized mistake always shows.
          dir = niceDirection(rng);
          deg = std::abs(niceAngleDeg(rng, intParam(p, "angleStepDeg")));
          return 0;
        },
        [&](const int&) {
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
  // The right quaternion first, then each mistake with its code.
  static std::vector<std::pair<std::string, Quat>> candidates(const Vec3& dir, int deg) {
    const Vec3 u = glm::normalize(dir);
    const double h = deg * kDeg / 2;
    const Quat q = quat(std::cos(h), std::sin(h) * u.x, std::sin(h) * u.y, std::sin(h) * u.z);
    const double hr = deg / 2.0;  // degrees fed to cos/sin as radians
    return {
        {"", q},
        {"half-angle",
         quat(std::cos(2 * h), std::sin(2 * h) * u.x, std::sin(2 * h) * u.y, std::sin(2 * h) * u.z)},
        {"conjugate", quat(q.w, -q.x, -q.y, -q.z)},
        {"scalar-last", quat(q.x, q.y, q.z, q.w)},
        {"unnormalized", quat(std::cos(h), std::sin(h) * dir.x, std::sin(h) * dir.y, std::sin(h) * dir.z)},
        {"degrees-radians", quat(std::cos(hr), std::sin(hr) * u.x, std::sin(hr) * u.y, std::sin(hr) * u.z)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeQuatFromAxisAngle() { return std::make_unique<QuatFromAxisAngle>(); }
}  // namespace rot::exercise
