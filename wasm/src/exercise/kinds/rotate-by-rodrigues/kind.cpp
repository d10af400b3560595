// The image of a vector v by the rotation of θ about the direction d, with Rodrigues' vector formula
// R v = u(uᵀv) + cos θ (v − u(uᵀv)) + sin θ u × v, u = d/|d|. v has small integer coordinates and is
// neither along the axis nor across it, so all three pieces count. Mistakes: d used for u, sin and
// cos swapped, v × u for u × v (the sign of the U term: Rᵀv), degrees fed to sin/cos as radians.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class RotateByRodrigues : public Kind {
 public:
  std::string name() const override { return "rotate-by-rodrigues"; }
  std::vector<std::string> misconceptions() const override {
    return {"unnormalized", "sin-cos-swapped", "cross-term-sign", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Vec3 d, v;
    int deg = 0;
    generateDistinct<int>(
        [&] {
          d = niceDirection(rng);
          deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
          for (int i = 0; i < 3; ++i) v[i] = rng.integer(-3, 3);
          return 0;
        },
        [&](const int&) {
          // Not along the axis, not across it: the part that stays and the part that turns both matter.
          const RodriguesParts parts = rodriguesParts(d, 0.0, v);
          if (glm::length(parts.along) < 0.5 || glm::length(parts.across) < 0.5) return false;
          std::vector<Vec3> all;
          for (const auto& c : candidates(d, deg, v)) all.push_back(c.second);
          return pairwiseApart(
              all, [](const Vec3& a, const Vec3& b) { return maxDiff(a, b); }, 0.05);
        });
    // The pieces are for the worked solution; the statement shows d, θ and v.
    const RodriguesParts parts = rodriguesParts(d, deg * kDeg, v);
    return {{{"direction", vectorValue(d)},
             {"angle", numberValue(deg, "deg")},
             {"v", vectorValue(v)},
             {"length", numberValue(glm::length(d))},
             {"u", vectorValue(glm::normalize(d))},
             {"along", vectorValue(parts.along)},
             {"across", vectorValue(parts.across)},
             {"turned", vectorValue(parts.turned)}},
            {{"type", "vector"}, {"fields", 3}},
            fieldsOf(candidates(d, deg, v)[0].second),
            {{"dir", {d.x, d.y, d.z}}, {"deg", deg}, {"v", {v.x, v.y, v.z}}}};
  }
  Judgement judge(const Value& p, const Variant& var, const Answer& a) const override {
    auto vec = [&](const char* key) {
      return Vec3(var.hidden[key][0].get<double>(), var.hidden[key][1].get<double>(),
                  var.hidden[key][2].get<double>());
    };
    const auto all = candidates(vec("dir"), var.hidden["deg"].get<int>(), vec("v"));
    const Vec3 A = answerVector(a);
    return judgeAgainst<Vec3>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Vec3& x) { return maxDiff(A, x) <= numberParam(p, "tolerance"); });
  }

 private:
  // The right image first, then each mistake with its code.
  static std::vector<std::pair<std::string, Vec3>> candidates(const Vec3& d, int deg, const Vec3& v) {
    const RodriguesParts r = rodriguesParts(d, deg * kDeg, v);
    const double s = std::sin(deg * kDeg), c = std::cos(deg * kDeg);
    const Vec3 alongD = glm::dot(d, v) * d;  // the "projection" on a d that is not unit
    return {
        {"", r.image},
        {"unnormalized", alongD + c * (v - alongD) + s * glm::cross(d, v)},
        {"sin-cos-swapped", r.along + s * r.across + c * r.turned},
        {"cross-term-sign", r.along + c * r.across - s * r.turned},
        {"degrees-radians", r.along + std::cos(double(deg)) * r.across + std::sin(double(deg)) * r.turned}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeRotateByRodrigues() { return std::make_unique<RotateByRodrigues>(); }
}  // namespace rot::exercise
