#include "rot/operation_costs.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/generic_kernels.hpp"
#include "rot/kernels.hpp"
#include "rot/matrix.hpp"
#include "rot/normalization.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {

// A number that counts what is done with it: every binary + or − one addition, every * one
// multiplication (unary minus, a sign flip, is free, as in the slide's table).
struct Tally {
  int multiplications = 0, additions = 0;
};
Tally* tally = nullptr;  // the count in progress (one at a time: the core is single-threaded)

struct Counted {
  double value = 0;
  Counted() = default;
  explicit Counted(double v) : value(v) {}
};
Counted operator+(Counted a, Counted b) { return ++tally->additions, Counted(a.value + b.value); }
Counted operator-(Counted a, Counted b) { return ++tally->additions, Counted(a.value - b.value); }
Counted operator*(Counted a, Counted b) { return ++tally->multiplications, Counted(a.value * b.value); }
Counted operator-(Counted a) { return Counted(-a.value); }

// Arbitrary non-trivial inputs: the kernels have no branches, so any numbers give the same count.
template <int N>
void fill(Counted (&a)[N], double start) {
  for (int i = 0; i < N; ++i) a[i] = Counted(start + 0.1 * i);
}

template <typename Run>
OperationCount count(Run run) {
  Tally t;
  tally = &t;
  run();
  tally = nullptr;
  return {t.multiplications, t.additions};
}

}  // namespace

std::array<OperationCountRow, 5> operationCounts() {
  Counted a9[9], b9[9], out9[9], q[4], r[4], out4[4], p[3], out3[3];
  fill(a9, 0.3), fill(b9, -0.7), fill(q, 0.5), fill(r, 0.2), fill(p, 1.5);
  return {
      {{"compose", "matrix", "matMul", count([&] { generic::matMultiply(a9, b9, out9); })},
       {"compose", "quaternion", "quatMultiply", count([&] { generic::hamiltonProduct(q, r, out4); })},
       {"rotate", "matrix", "matApply", count([&] { generic::matApply(a9, p, out3); })},
       {"rotate", "cross-form", "quatRotate", count([&] { generic::rotateByCrossForm(q, p, out3); })},
       {"rotate", "hamilton-products", "", count([&] { generic::rotateByHamiltonProducts(q, p, out3); })}}};
}

namespace {
double normError(const glm::quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return std::sqrt(w * w + x * x + y * y + z * z) - 1;
}
}  // namespace

FloatDrift compositionDriftFloat(const Quat& qIn, int steps, int renormaliseEvery) {
  requireUnit(qIn, "q");
  if (steps < 1 || steps > 1000000)
    throw InvalidInput("steps must be between 1 and 1000000, got " + std::to_string(steps));
  if (renormaliseEvery < 0)
    throw InvalidInput("renormaliseEvery must be 0 (never) or a positive number of steps, got " +
                       std::to_string(renormaliseEvery));
  const Quat unit = quatNormalize(qIn);
  const glm::quat stepQ(static_cast<float>(unit.w), static_cast<float>(unit.x), static_cast<float>(unit.y),
                        static_cast<float>(unit.z));
  const glm::mat3 stepR(matrixFromQuat(unit));
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  glm::mat3 r(1.0f);
  const int stride = (steps + 99) / 100;
  FloatDrift d;
  for (int n = 1; n <= steps; ++n) {
    q = kernel::multiply(stepQ, q);
    r = stepR * r;
    if (renormaliseEvery > 0 && n % renormaliseEvery == 0) {
      const float norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      q = glm::quat(q.w / norm, q.x / norm, q.y / norm, q.z / norm);
      // The polar factor computed in double and rounded back: what a float program gets at best.
      r = glm::mat3(nearestRotation(Mat3(r)));
    }
    if (n % stride == 0 || n == steps) {
      d.steps.push_back(n);
      d.quatNormError.push_back(normError(q));
      d.matrixDefect.push_back(orthogonalityDefect(Mat3(r)));
    }
  }
  d.quat = rot::quat(q.w, q.x, q.y, q.z);
  d.matrix = Mat3(r);
  return d;
}

}  // namespace rot
