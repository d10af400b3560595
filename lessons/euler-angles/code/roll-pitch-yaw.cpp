// Roll-pitch-yaw as in the lecture: R_xyz(Phi, Theta, Psi) = Rz(Phi) Ry(Theta) Rx(Psi).
// Psi (roll) turns about x, Theta (pitch) about y, Phi (yaw) about z.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate
#include <glm/gtx/euler_angles.hpp>      // glm::eulerAngleZYX, glm::yawPitchRoll

glm::dmat3 rot(double angle, const glm::dvec3& axis) {  // angle in radians
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, axis));
}

double gap(const glm::dmat3& p, const glm::dmat3& q) {
  double g = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) g = std::fmax(g, std::fabs(p[col][row] - q[col][row]));
  return g;
}

int main() {
  const double Phi = glm::radians(40.0), Theta = glm::radians(20.0), Psi = glm::radians(10.0);
  const glm::dmat3 R = rot(Phi, {0, 0, 1}) * rot(Theta, {0, 1, 0}) * rot(Psi, {1, 0, 0});

  // GLM's eulerAngleZYX(t1, t2, t3) = Rz(t1) Ry(t2) Rx(t3): the yaw comes FIRST in the call.
  std::printf("eulerAngleZYX: %.1e\n", gap(R, glm::dmat3(glm::eulerAngleZYX(Phi, Theta, Psi))));  // 0

  // Trap: GLM's yawPitchRoll(yaw, pitch, roll) is Ry(yaw) Rx(pitch) Rz(roll) (a y-up camera),
  // another assignment of the names to the axes. The words do not say the axes: the product does.
  std::printf("yawPitchRoll:  %.1e\n", gap(R, glm::dmat3(glm::yawPitchRoll(Phi, Theta, Psi))));  // not 0
}
