#include "rot/normalization.hpp"

#include <algorithm>
#include <cmath>

#include "rot/axis_angle.hpp"
#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/kernels.hpp"
#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
// Cyclic Jacobi eigen-decomposition of a symmetric 3×3 matrix: s = V diag(λ) Vᵀ. Converges in a
// handful of sweeps for 3×3; 50 bounds the loop on pathological input.
void symmetricEigen(const Mat3& s, Mat3& V, Vec3& lambda) {
  Mat3 a = s;
  V = Mat3(1.0);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[1][0] * a[1][0] + a[2][0] * a[2][0] + a[2][1] * a[2][1];
    if (off < 1e-30 * (a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2]) || off == 0) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a[q][p];
        if (apq == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), sn = t * c;
        Mat3 J(1.0);  // rotation in the (p, q) plane
        J[p][p] = c;
        J[q][q] = c;
        J[q][p] = sn;
        J[p][q] = -sn;
        a = glm::transpose(J) * a * J;
        V = V * J;
      }
    }
  }
  lambda = Vec3(a[0][0], a[1][1], a[2][2]);
}

}  // namespace

Mat3 symmetricPower(const Mat3& s, double p) {
  requireFinite(s, "matrix");
  Mat3 V;
  Vec3 lambda;
  symmetricEigen(s, V, lambda);
  Mat3 D(0.0);
  for (int i = 0; i < 3; ++i) {
    if (!(lambda[i] > 1e-300)) throw InvalidInput("matrix is singular: it has no nearest rotation");
    D[i][i] = std::pow(lambda[i], p);
  }
  return V * D * glm::transpose(V);
}

namespace {
// Refuses MᵀM's eigenvalues λ = σ² when σ_max/σ_min passes kMaxConditionNumber (rot/conventions.hpp).
void requireConditioned(const Vec3& lambda) {
  const double largest = std::max({lambda[0], lambda[1], lambda[2]});
  const double smallest = std::min({lambda[0], lambda[1], lambda[2]});
  if (!(largest > 0) || !(smallest * kMaxConditionNumber * kMaxConditionNumber >= largest))
    throw InvalidInput("matrix is singular or too close to it (condition number above " +
                       formatNumber(kMaxConditionNumber) + "): it has no reliable nearest rotation");
}
}  // namespace

Mat3 nearestRotation(const Mat3& m) {
  requireFinite(m, "matrix");
  const Mat3 mtm = glm::transpose(m) * m;
  Mat3 V;
  Vec3 lambda;
  symmetricEigen(mtm, V, lambda);
  // m = U Σ Vᵀ with Σ = sqrt(λ); the nearest rotation is U D Vᵀ, D = diag(1, 1, sign det m) on the
  // smallest singular value.
  requireConditioned(lambda);
  int smallest = 0;
  for (int i = 1; i < 3; ++i)
    if (lambda[i] < lambda[smallest]) smallest = i;
  Mat3 D(0.0);
  for (int i = 0; i < 3; ++i) D[i][i] = 1 / std::sqrt(lambda[i]);
  Mat3 polar = m * V * D * glm::transpose(V);  // orthogonal polar factor, det = sign det m
  if (glm::determinant(m) < 0) {
    // Flip the reflection out along the smallest singular direction: R = Q (I − 2 v vᵀ).
    const Vec3 v = V[smallest];
    polar = polar * (Mat3(1.0) - 2.0 * glm::outerProduct(v, v));
  }
  return polar;
}

Mat3 slideNormalization(const Mat3& m) {
  requireFinite(m, "matrix");
  const Mat3 mtm = glm::transpose(m) * m;
  Mat3 V;
  Vec3 lambda;
  symmetricEigen(mtm, V, lambda);
  requireConditioned(lambda);
  return m * symmetricPower(mtm, 0.5);
}

DriftReport compositionDrift(const Vec3& axis, double stepAngle, int steps) {
  requireFinite(stepAngle, "stepAngle");
  if (steps < 1 || steps > 10000000)
    throw InvalidInput("steps must be between 1 and 10000000, got " + std::to_string(steps));
  const Vec3 u = requireDirection(axis, "axis");
  const Mat3 stepD = matrixFromAxisAngle(u, stepAngle);
  const Quat qStepD = quatFromAxisAngle(u, stepAngle);
  const glm::mat3 stepF(stepD);
  const glm::quat qStepF(static_cast<float>(qStepD.w), static_cast<float>(qStepD.x),
                         static_cast<float>(qStepD.y), static_cast<float>(qStepD.z));
  Mat3 accD(1.0);
  glm::mat3 accF(1.0f);
  Quat qD = quat(1, 0, 0, 0);
  glm::quat qF(1.0f, 0.0f, 0.0f, 0.0f);
  for (int n = 0; n < steps; ++n) {
    accD = stepD * accD;
    accF = stepF * accF;
    qD = kernel::multiply(qStepD, qD);
    qF = kernel::multiply(qStepF, qF);
  }
  const Quat exact = quatFromAxisAngle(u, stepAngle * steps);
  const Quat qFd = quat(qF.w, qF.x, qF.y, qF.z);
  const Mat3 accFd(accF);
  DriftReport r;
  r.floatMatrixDefect = orthogonalityDefect(accFd);
  r.doubleMatrixDefect = orthogonalityDefect(accD);
  r.floatQuatNormError = std::abs(quatNorm(qFd) - 1);
  r.doubleQuatNormError = std::abs(quatNorm(qD) - 1);
  r.floatMatrixAngleError = geodesicAngle(quatFromMatrix(nearestRotation(accFd)), exact);
  r.doubleMatrixAngleError = geodesicAngle(quatFromMatrix(nearestRotation(accD)), exact);
  r.floatQuatAngleError = geodesicAngle(quatNormalize(qFd), exact);
  r.doubleQuatAngleError = geodesicAngle(quatNormalize(qD), exact);
  return r;
}

}  // namespace rot
