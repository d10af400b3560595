// Intrinsic ZYZ with angles (phi, theta, psi): R = Rz(phi) Ry(theta) Rz(psi).
#define GLM_ENABLE_EXPERIMENTAL
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate
#include <glm/gtx/euler_angles.hpp>      // glm::eulerAngleZYZ (experimental)

glm::dmat3 rot(double angle, const glm::dvec3& axis) {  // angle in radians
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, axis));
}

int main() {
  const glm::dvec3 Z(0, 0, 1), Y(0, 1, 0);
  const double phi = glm::radians(30.0), theta = glm::radians(45.0), psi = glm::radians(60.0);

  // The product, written as the lecture writes it.
  const glm::dmat3 R = rot(phi, Z) * rot(theta, Y) * rot(psi, Z);

  // GLM's eulerAngleZYZ(t1, t2, t3) is the same product Rz(t1) Ry(t2) Rz(t3), as a 4x4.
  const glm::dmat3 G = glm::dmat3(glm::eulerAngleZYZ(phi, theta, psi));

  // GLM is column-major: m[col][row]; print row by row.
  for (int row = 0; row < 3; ++row)
    std::printf("[% .4f % .4f % .4f]   GLM: [% .4f % .4f % .4f]\n", R[0][row], R[1][row], R[2][row],
                G[0][row], G[1][row], G[2][row]);
  // [-0.1268 -0.7803  0.6124]
  // [ 0.9268  0.1268  0.3536]
  // [-0.3536  0.6124  0.7071]
}
