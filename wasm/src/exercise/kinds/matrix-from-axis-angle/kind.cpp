// The matrix of the rotation by θ about the direction d: Rodrigues' matrix form
// R = I + sin θ U + (1 − cos θ) U², U the cross-product matrix of the UNIT axis u = d/|d|.
// d has integer coordinates and an integer length, θ is a multiple of the step, so every entry has
// an exact form (−√3/3 + 1/9…) as well as a decimal. Mistakes: U built from d itself, sin and cos
// swapped, the sign of the U term (Rᵀ, the passive rotation), degrees fed to sin/cos as radians.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class MatrixFromAxisAngle : public Kind {
 public:
  std::string name() const override { return "matrix-from-axis-angle"; }
  std::vector<std::string> misconceptions() const override {
    return {"unnormalized", "sin-cos-swapped", "cross-term-sign", "degrees-radians"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Vec3 d;
    int deg = 0;
    generateDistinct<int>(
        [&] {
          d = niceDirection(rng);
          deg = niceTurnDeg(rng, intParam(p, "angleStepDeg"));
          return 0;
        },
        [&](const int&) {
          std::vector<Mat3> all;
          for (const auto& c : candidates(d, deg)) all.push_back(c.second);
          return pairwiseApart(all, maxEntryDiff, 0.05);
        });
    // u and U are for the worked solution; the statement shows d and θ.
    const RodriguesTerms t = rodriguesTerms(d, deg * kDeg);
    return {{{"direction", vectorValue(d)},
             {"angle", numberValue(deg, "deg")},
             {"length", numberValue(glm::length(d))},
             {"u", vectorValue(glm::normalize(d))},
             {"U", matrixValue(t.cross)},
             {"U2", matrixValue(t.crossSquared)}},
            {{"type", "matrix"}, {"fields", 9}},
            fieldsOf(candidates(d, deg)[0].second),
            {{"dir", {d.x, d.y, d.z}}, {"deg", deg}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Vec3 d(v.hidden["dir"][0].get<double>(), v.hidden["dir"][1].get<double>(),
                 v.hidden["dir"][2].get<double>());
    const auto all = candidates(d, v.hidden["deg"].get<int>());
    const Mat3 A = answerMatrix(a);
    return judgeAgainst<Mat3>(all[0].second, {all.begin() + 1, all.end()}, [&](const Mat3& m) {
      return maxEntryDiff(A, m) <= numberParam(p, "tolerance");
    });
  }

 private:
  // The right matrix first, then each mistake with its code.
  static std::vector<std::pair<std::string, Mat3>> candidates(const Vec3& d, int deg) {
    const RodriguesTerms t = rodriguesTerms(d, deg * kDeg);
    const Mat3 I(1.0), U = t.cross, U2 = t.crossSquared, D = crossMatrix(d);
    const double s = std::sin(deg * kDeg), c = std::cos(deg * kDeg);
    return {{"", t.matrix},
            {"unnormalized", I + s * D + (1 - c) * (D * D)},
            // The vector form applied to the basis with d for u: c I + s D + (1 − c) ddᵀ.
            {"unnormalized", c * I + s * D + (1 - c) * glm::outerProduct(d, d)},
            {"sin-cos-swapped", I + c * U + (1 - s) * U2},
            {"cross-term-sign", I - s * U + (1 - c) * U2},
            {"degrees-radians", I + std::sin(double(deg)) * U + (1 - std::cos(double(deg))) * U2}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeMatrixFromAxisAngle() { return std::make_unique<MatrixFromAxisAngle>(); }
}  // namespace rot::exercise
