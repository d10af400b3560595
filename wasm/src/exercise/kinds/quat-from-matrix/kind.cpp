// The unit quaternion of a rotation matrix (q and −q both right). The matrix is that of a nice
// quaternion (integer components over an integer norm, entries k/n²): in a share of the variants
// (`halfTurnProbability`) an exact half turn, trace −1, where w = 0 and the trace formula's division
// by 4w is impossible; in another share (`smallWProbability`) |w| is the smallest component, trace
// near −1, where that division loses digits: the largest diagonal term must be used first
// (Shepperd). Mistakes: the slide's w = sqrt((1 + m11² + m22² + m33²)/4) (then x, y, z by 4w), the
// antisymmetric part read the other way round (q*, the inverse rotation; not a mistake a grader can
// tell at a half turn, where q* = −q), and q written [x, y, z, w].
#include <algorithm>
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"
#include "rot/exercise/nice_quaternions.hpp"

namespace rot::exercise {
namespace {
class QuatFromMatrix : public Kind {
 public:
  std::string name() const override { return "quat-from-matrix"; }
  std::vector<std::string> misconceptions() const override {
    return {"slide-w-formula", "conjugate", "scalar-last"};
  }
  Value defaults() const override {
    return {{"tolerance", 0.01}, {"halfTurnProbability", 0.25}, {"smallWProbability", 0.25}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const double half = numberParam(p, "halfTurnProbability"), small = numberParam(p, "smallWProbability");
    if (!(half >= 0 && small >= 0 && half + small <= 1))
      throw InvalidInput("halfTurnProbability and smallWProbability must be ≥ 0 with a sum ≤ 1");
    Quat q;
    generateDistinct<int>(
        [&] {
          const double mode = rng.uniform();
          if (mode < half) {
            q = niceHalfTurnQuat(rng);
          } else {
            Quat c = niceIntegerQuat(rng);
            if (mode < half + small) {
              // Move the smallest component to w: the rotation nearest a half turn this set offers.
              double parts[4] = {c.w, c.x, c.y, c.z};
              const int k = static_cast<int>(
                  std::min_element(parts, parts + 4,
                                   [](double a, double b) { return std::abs(a) < std::abs(b); }) -
                  parts);
              std::swap(parts[0], parts[k]);
              c = quat(parts[0], parts[1], parts[2], parts[3]);
            }
            q = quatNormalize(c);
          }
          q = quatCanonical(q);
          return 0;
        },
        [&](const int&) {
          std::vector<Quat> all;
          for (const auto& c : candidates(q)) all.push_back(c.second);
          return pairwiseApart(all, quatDiffUpToSign, 0.05);
        });
    const Mat3 m = matrixFromQuat(q);
    return {{{"R", matrixValue(m)},
             {"trace", numberValue(clean(m[0][0] + m[1][1] + m[2][2]))},
             {"branch", textValue(quatFromMatrixBranch(m))}},
            {{"type", "quaternion"}, {"fields", 4}},
            fieldsOf(q),
            {{"q", {q.w, q.x, q.y, q.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Value& j = v.hidden["q"];
    const auto all =
        candidates(quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()));
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()}, [&](const Quat& x) {
      return quatDiffUpToSign(A, x) <= numberParam(p, "tolerance");
    });
  }

 private:
  static std::vector<std::pair<std::string, Quat>> candidates(const Quat& q) {
    std::vector<std::pair<std::string, Quat>> c = {
        {"", q},
        {"slide-w-formula", quatFromMatrixBySlide(matrixFromQuat(q))},
        {"scalar-last", quat(q.x, q.y, q.z, q.w)}};
    // At a half turn q* = −q, the same rotation: not a mistake there.
    if (std::abs(q.w) > 1e-9) c.push_back({"conjugate", quatConjugate(q)});
    return c;
  }
};
}  // namespace
std::unique_ptr<Kind> makeQuatFromMatrix() { return std::make_unique<QuatFromMatrix>(); }
}  // namespace rot::exercise
