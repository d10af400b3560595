// Gimbal lock of ZYZ: at theta = 0, Rz(phi) Ry(0) Rz(psi) = Rz(phi + psi).
// Quaternions compose rotations without three angles, so no such singularity.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate
#include <glm/gtc/quaternion.hpp>        // glm::dquat, glm::angleAxis, glm::mat3_cast
#include <glm/gtx/euler_angles.hpp>      // glm::eulerAngleZYZ

double gap(const glm::dmat3& p, const glm::dmat3& q) {
  double g = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) g = std::fmax(g, std::fabs(p[col][row] - q[col][row]));
  return g;
}

int main() {
  const glm::dvec3 Z(0, 0, 1);
  const double phi = glm::radians(30.0), psi = glm::radians(40.0);

  // Locked: only phi + psi = 70 degrees matters.
  const glm::dmat3 locked(glm::eulerAngleZYZ(phi, 0.0, psi));
  const glm::dmat3 Rz70(glm::rotate(glm::dmat4(1.0), phi + psi, Z));
  std::printf("ZYZ(30, 0, 40) vs Rz(70): %.1e\n", gap(locked, Rz70));  // 0
  const glm::dmat3 other(glm::eulerAngleZYZ(glm::radians(50.0), 0.0, glm::radians(20.0)));
  std::printf("ZYZ(50, 0, 20) vs Rz(70): %.1e\n", gap(other, Rz70));  // 0 too

  // With a quaternion the orientation is one unit 4-vector, [w, x, y, z] (GLM's dquat(w, x, y, z)).
  // angleAxis wants a UNIT axis: normalize it first (the lecture's slide passes (1, 1, 0) as is).
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  const glm::dquat q0 = glm::angleAxis(glm::radians(90.0), axis);
  const glm::dquat q1 = glm::angleAxis(phi + psi, Z);
  const glm::dquat q = q0 * q1;  // q1 first, then q0: like the matrices R0 R1
  std::printf("|q0| = %.4f, |q| = %.4f\n", glm::length(q0), glm::length(q));  // 1, 1
  std::printf("|angleAxis(90, (1,1,0))| = %.4f\n",
              glm::length(glm::angleAxis(glm::radians(90.0), glm::dvec3(1, 1, 0))));  // 1.2247: not unit

  // Back to a matrix when one is needed (mat3_cast), e.g. to draw.
  const glm::dmat3 M = glm::mat3_cast(q);
  const glm::dmat3 check = glm::mat3_cast(q0) * Rz70;
  std::printf("mat3_cast(q0 q1) vs R0 R1: %.1e\n", gap(M, check));  // 0
}
