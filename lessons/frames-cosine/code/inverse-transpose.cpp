// The inverse of a rotation matrix is its transpose: R^T R = I,
// because the columns are orthonormal (Vi . Vj = delta_ij).
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

int main() {
  // 0R1 for frame 1 turned by 30 degrees about k0: columns i1, j1, k1.
  const double t = glm::radians(30.0);
  const glm::dmat3 R01(glm::dvec3(std::cos(t), std::sin(t), 0.0),   // i1
                       glm::dvec3(-std::sin(t), std::cos(t), 0.0),  // j1
                       glm::dvec3(0.0, 0.0, 1.0));                  // k1

  const glm::dmat3 R10 = glm::transpose(R01);  // swap the roles of the frames
  const glm::dmat3 P = R10 * R01;              // entry (r, c) = column r . column c

  // Largest gap to the identity, and to the general inverse.
  double gapI = 0.0, gapInv = 0.0;
  const glm::dmat3 inv = glm::inverse(R01);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      gapI = std::fmax(gapI, std::fabs(P[c][r] - (r == c ? 1.0 : 0.0)));
      gapInv = std::fmax(gapInv, std::fabs(inv[c][r] - R10[c][r]));
    }
  std::printf("max |R^T R - I| = %.1e\n", gapI);     // 0 up to rounding
  std::printf("max |R^-1 - R^T| = %.1e\n", gapInv);  // 0 up to rounding
}
