// Frame 1 shares its origin with frame 0. Its axes, expressed in frame 0,
// become the COLUMNS of 0R1 (the course's convention, as in robotics).
#include <cstdio>
#include <glm/glm.hpp>

// GLM is column-major: m[col][row]. Print row by row, as the lesson does.
void print(const char* name, const glm::dmat3& m) {
  std::printf("%s =\n", name);
  for (int row = 0; row < 3; ++row) std::printf("  [% .4f % .4f % .4f]\n", m[0][row], m[1][row], m[2][row]);
}

int main() {
  // Axes of frame 1 in frame 0 coordinates (a right-handed frame: i1 x j1 = k1).
  const glm::dvec3 i1(0.0, 1.0, 0.0);
  const glm::dvec3 j1(0.0, 0.0, 1.0);
  const glm::dvec3 k1(1.0, 0.0, 0.0);

  // The dmat3 constructor takes COLUMNS: this is 0R1.
  const glm::dmat3 R01(i1, j1, k1);
  print("0R1", R01);

  // The lecture's slide stacks i1, j1, k1 as ROWS: that is the transpose, 1R0.
  print("slide (= 1R0)", glm::transpose(R01));

  // Sanity check: frame 1 is right-handed, so det(0R1) = +1.
  std::printf("det = %.1f\n", glm::determinant(R01));
}
