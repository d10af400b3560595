// Back from R to theta: arc cosine of the trace (naive) against atan2 of the antisymmetric and trace parts.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

double angleByTrace(const glm::dmat3& m) {
  const double c = (m[0][0] + m[1][1] + m[2][2] - 1) / 2;  // cos(theta)
  return std::acos(std::fmin(1.0, std::fmax(-1.0, c)));    // rounding can push c just past 1
}

double angleByAtan2(const glm::dmat3& m) {
  // a = vee((R - R^T)/2) = sin(theta) u; GLM stores m[col][row], so entry (row, col) is m[col][row]
  const glm::dvec3 a(m[1][2] - m[2][1], m[2][0] - m[0][2], m[0][1] - m[1][0]);
  const double c = (m[0][0] + m[1][1] + m[2][2] - 1) / 2;
  return std::atan2(glm::length(a) / 2, c);
}

int main() {
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 2, 2));
  for (double theta : {1e-8, 1e-7, 1e-4, 1.0}) {
    const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), theta, u));
    std::printf("theta = %-6g  acos: %-22.16g atan2: %.16g\n", theta, angleByTrace(R), angleByAtan2(R));
  }
}
