// A point known in frame 1, expressed in frame 0, and back.
#include <cstdio>
#include <glm/glm.hpp>

int main() {
  // 0R1: columns are i1, j1, k1 expressed in frame 0.
  const glm::dmat3 R01(glm::dvec3(0.0, 1.0, 0.0),   // i1
                       glm::dvec3(0.0, 0.0, 1.0),   // j1
                       glm::dvec3(1.0, 0.0, 0.0));  // k1

  // p = 1 i1 + 2 j1 + 3 k1: its coordinates in frame 1.
  const glm::dvec3 p1(1.0, 2.0, 3.0);

  // Frame 1 -> frame 0: p0 = 0R1 p1 (GLM: matrix * column vector).
  const glm::dvec3 p0 = R01 * p1;
  std::printf("p0 = (%g, %g, %g)\n", p0.x, p0.y, p0.z);  // (3, 1, 2)

  // Frame 0 -> frame 1: p1 = 1R0 p0, with 1R0 = transpose(0R1).
  const glm::dvec3 back = glm::transpose(R01) * p0;
  std::printf("p1 = (%g, %g, %g)\n", back.x, back.y, back.z);  // (1, 2, 3)

  // Each coordinate in frame 1 is a dot product with an axis of frame 1.
  std::printf("p0 . i1 = %g\n", glm::dot(p0, R01[0]));  // 1 (R01[0] is column 0, i1)
}
