#include "rot/matrix.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/kernels.hpp"

namespace rot {

namespace {
// GLM's constructor takes columns; these helpers take rows, as the slides print matrices.
Mat3 fromRows(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
  return fromRowMajor({a, b, c, d, e, f, g, h, i});
}
}  // namespace

// The three elementary rotations are one formula, kernel::principal (the Euler products use it too).
Mat3 rotationAboutPrincipalAxis(int axis, double angle) {
  if (axis < 0 || axis > 2)
    throw InvalidInput("axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
  requireFinite(angle, "angle");
  return kernel::principal(axis, std::cos(angle), std::sin(angle));
}

Mat3 rotationX(double angle) { return rotationAboutPrincipalAxis(0, angle); }
Mat3 rotationY(double angle) { return rotationAboutPrincipalAxis(1, angle); }
Mat3 rotationZ(double angle) { return rotationAboutPrincipalAxis(2, angle); }

Mat3 matrixFromFrameAxes(const Vec3& i1, const Vec3& j1, const Vec3& k1) {
  requireFinite(i1, "i1");
  requireFinite(j1, "j1");
  requireFinite(k1, "k1");
  return Mat3(i1, j1, k1);  // GLM's constructor takes columns: exactly claim 7.
}

double orthogonalityDefect(const Mat3& m) {
  const Mat3 e = glm::transpose(m) * m - Mat3(1.0);
  double sum = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) sum += e[c][r] * e[c][r];
  return std::sqrt(sum);
}

RotationDefect rotationDefect(const Mat3& m, double tolerance) {
  requireFinite(m, "matrix");
  requireFinite(tolerance, "tolerance");
  RotationDefect d;
  d.orthogonality = orthogonalityDefect(m);
  d.determinant = glm::determinant(m);
  d.isRotation = d.orthogonality <= tolerance && std::abs(d.determinant - 1.0) <= tolerance;
  return d;
}

Mat3 crossMatrix(const Vec3& u) { return fromRows(0, -u.z, u.y, u.z, 0, -u.x, -u.y, u.x, 0); }

}  // namespace rot

namespace rot {
void requireRotation(const Mat3& m, const char* what) {
  const RotationDefect d = rotationDefect(m, kUnitTolerance);
  if (!d.isRotation)
    throw InvalidInput(std::string(what) +
                       " is not a rotation: |RᵀR − I| = " + formatNumber(d.orthogonality) +
                       ", det = " + formatNumber(d.determinant) + " (nearestRotation gives the closest one)");
}
}  // namespace rot
