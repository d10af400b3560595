// The same orientation built two ways:
//   intrinsic ZYX, angles (a, b, c): about z, then the NEW y', then the NEW x'';
//   extrinsic XYZ, angles (c, b, a): about the FIXED x, then y, then z.
// Both equal the product Rz(a) Ry(b) Rx(c).
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

glm::dmat3 rot(double angle, const glm::dvec3& axis) {  // angle in radians, axis normalized by GLM
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, axis));
}

int main() {
  const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  const double a = glm::radians(30.0), b = glm::radians(45.0), c = glm::radians(60.0);

  // Intrinsic: each rotation turns about an axis of the moving frame, read in frame 0
  // as a column of the orientation so far (R[k] is column k). Applied on the left.
  glm::dmat3 intrinsic(1.0);
  intrinsic = rot(a, intrinsic[2]) * intrinsic;  // about z
  intrinsic = rot(b, intrinsic[1]) * intrinsic;  // about y'
  intrinsic = rot(c, intrinsic[0]) * intrinsic;  // about x''

  // Extrinsic: each rotation turns about a fixed axis of frame 0, applied on the left.
  glm::dmat3 extrinsic(1.0);
  extrinsic = rot(c, X) * extrinsic;
  extrinsic = rot(b, Y) * extrinsic;
  extrinsic = rot(a, Z) * extrinsic;

  const glm::dmat3 product = rot(a, Z) * rot(b, Y) * rot(c, X);

  double gap = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      gap = std::fmax(gap, std::fmax(std::fabs(intrinsic[col][row] - product[col][row]),
                                     std::fabs(extrinsic[col][row] - product[col][row])));
  std::printf("largest difference: %.1e\n", gap);  // 0 up to rounding
}
