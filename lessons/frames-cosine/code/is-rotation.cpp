// Is M a rotation? Two tests: M^T M = I (orthogonal) and det M = +1.
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

// Frobenius norm of M^T M - I: 0 for an orthogonal matrix.
double orthogonalityDefect(const glm::dmat3& m) {
  const glm::dmat3 p = glm::transpose(m) * m;
  double sum = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double e = p[c][r] - (r == c ? 1.0 : 0.0);
      sum += e * e;
    }
  return std::sqrt(sum);
}

bool isRotation(const glm::dmat3& m, double tol = 1e-9) {
  return orthogonalityDefect(m) < tol && std::fabs(glm::determinant(m) - 1.0) < tol;
}

int main() {
  glm::dmat3 mirror(1.0);
  mirror[2][2] = -1.0;  // z -> -z: orthogonal, det -1
  glm::dmat3 shear(1.0);
  shear[1][0] = 0.5;            // row 0, column 1: det 1, not orthogonal
  const glm::dmat3 scale(2.0);  // det 8, not orthogonal
  const glm::dmat3 turn(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0));

  const glm::dmat3* all[] = {&mirror, &shear, &scale, &turn};
  const char* names[] = {"mirror", "shear", "scale", "turn"};
  for (int k = 0; k < 4; ++k)
    std::printf("%-6s defect %.4f  det %+.1f  rotation: %s\n", names[k], orthogonalityDefect(*all[k]),
                glm::determinant(*all[k]), isRotation(*all[k]) ? "yes" : "no");
}
