// Ry(90) Rx(90) is not Rx(90) Ry(90).
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

glm::dmat3 rot(double angle, const glm::dvec3& axis) {  // angle in radians
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, axis));
}

void print(const char* name, const glm::dmat3& m) {  // GLM is column-major: m[col][row]
  std::printf("%s\n", name);
  for (int row = 0; row < 3; ++row)  // round away the 6e-17 left by cos(90 deg)
    std::printf("  [%2g %2g %2g]\n", std::round(m[0][row]) + 0.0, std::round(m[1][row]) + 0.0,
                std::round(m[2][row]) + 0.0);
}

int main() {
  const double quarter = glm::radians(90.0);
  const glm::dmat3 Rx = rot(quarter, {1, 0, 0}), Ry = rot(quarter, {0, 1, 0});

  print("Ry(90) Rx(90)  (Rx first, then Ry):", Ry * Rx);  // [0 1 0; 0 0 -1; -1 0 0]
  print("Rx(90) Ry(90)  (Ry first, then Rx):", Rx * Ry);  // [0 0 1; 1 0 0; 0 1 0]
}
