// The rotation matrix of a quaternion given NOT unit (integer components, integer norm n:
// nice_quaternions.hpp): the rotation of q/n, entries k/n². Mistakes: the unit formula
// 1 − 2(y² + z²)… fed the raw components, or the homogeneous form w² + x² − y² − z²… not divided
// by n² (both: forgetting to normalise); the matrix of q* (the transpose); q read as [x, y, z, w].
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"
#include "rot/exercise/nice_quaternions.hpp"

namespace rot::exercise {
namespace {

// The unit-quaternion formula applied to whatever it is given (kernels.hpp's, without the unit).
Mat3 unitFormula(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return fromRowMajor({1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
                       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),  //
                       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
}

class MatrixFromQuat : public Kind {
 public:
  std::string name() const override { return "matrix-from-quat"; }
  std::vector<std::string> misconceptions() const override {
    return {"unnormalized", "transposed", "scalar-last"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat q;
    generateDistinct<int>(
        [&] {
          q = niceIntegerQuat(rng);
          return 0;
        },
        [&](const int&) {
          std::vector<Mat3> all;
          for (const auto& c : candidates(q)) all.push_back(c.second);
          return pairwiseApart(all, maxEntryDiff, 0.05);
        });
    const double n = quatNorm(q);
    return {
        {{"q", quaternionValue(q)}, {"norm", numberValue(n)}, {"unit", quaternionValue(quatNormalize(q))}},
        {{"type", "matrix"}, {"fields", 9}},
        fieldsOf(matrixFromQuat(quatNormalize(q))),
        {{"q", {q.w, q.x, q.y, q.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Value& j = v.hidden["q"];
    const auto all =
        candidates(quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()));
    const Mat3 A = answerMatrix(a);
    return judgeAgainst<Mat3>(all[0].second, {all.begin() + 1, all.end()}, [&](const Mat3& m) {
      return maxEntryDiff(A, m) <= numberParam(p, "tolerance");
    });
  }

 private:
  static std::vector<std::pair<std::string, Mat3>> candidates(const Quat& q) {
    const Quat u = quatNormalize(q);
    const double n = quatNorm(q), n2 = n * n;
    const Mat3 r = matrixFromQuat(u);
    // The homogeneous form (w² + x² − y² − z², 2(xy − wz), …) equals n² R.
    return {{"", r},
            {"unnormalized", unitFormula(q)},
            {"unnormalized", n2 * r},
            {"transposed", glm::transpose(r)},
            {"scalar-last", matrixFromQuat(quat(u.x, u.y, u.z, u.w))}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeMatrixFromQuat() { return std::make_unique<MatrixFromQuat>(); }
}  // namespace rot::exercise
