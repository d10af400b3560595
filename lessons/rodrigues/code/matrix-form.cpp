// Rodrigues' formula R = I + sin(theta) U + (1 - cos(theta)) U^2, written out, against GLM's own rotation.
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

// U, the cross-product matrix of u: U v = u x v. GLM's constructor takes COLUMNS: U's columns are u x e_x, ...
glm::dmat3 crossMatrix(const glm::dvec3& u) {
  return glm::dmat3(0, u.z, -u.y,   // column 1
                    -u.z, 0, u.x,   // column 2
                    u.y, -u.x, 0);  // column 3
}

glm::dmat3 rodrigues(double theta, glm::dvec3 u) {
  u = glm::normalize(u);  // the formula needs a unit axis
  const glm::dmat3 U = crossMatrix(u);
  return glm::dmat3(1.0) + std::sin(theta) * U + (1 - std::cos(theta)) * (U * U);
}

void print(const char* name, const glm::dmat3& m) {  // GLM is column-major: m[col][row]
  std::printf("%s\n", name);
  for (int row = 0; row < 3; ++row) std::printf("  [%7.4f %7.4f %7.4f]\n", m[0][row], m[1][row], m[2][row]);
}

int main() {
  const double quarter = glm::radians(90.0);
  const glm::dvec3 u(1, 2, 2);  // (1, 2, 2)/3 once normalized
  const glm::dmat3 R = rodrigues(quarter, u);
  print("I + sin U + (1 - cos) U^2:", R);  // (1/9) [1 -4 8; 8 4 1; -4 7 4]
  print("glm::rotate:", glm::dmat3(glm::rotate(glm::dmat4(1.0), quarter, u)));
  const glm::dvec3 image = R * glm::dvec3(1, 0, 0);
  std::printf("R (1, 0, 0) = (%.4f, %.4f, %.4f)  = (1, 8, -4)/9\n", image.x, image.y, image.z);
}
