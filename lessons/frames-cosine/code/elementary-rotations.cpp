// The elementary rotations Rx, Ry, Rz as on the slide, checked against glm::rotate.
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

// GLM's dmat3 constructor takes the three COLUMNS (storage is m[col][row]),
// so each line below lists the matrix column by column, not row by row.
glm::dmat3 Rx(double t) {
  const double c = std::cos(t), s = std::sin(t);
  return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
}
glm::dmat3 Ry(double t) {  // +sin in row 0, column 2: z x x = y
  const double c = std::cos(t), s = std::sin(t);
  return glm::dmat3(glm::dvec3(c, 0, -s), glm::dvec3(0, 1, 0), glm::dvec3(s, 0, c));
}
glm::dmat3 Rz(double t) {
  const double c = std::cos(t), s = std::sin(t);
  return glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
}

// glm::rotate(M, angle, axis) returns M * R(angle, axis): from the identity, R itself.
// Angle in radians; active, counter-clockwise seen from the tip of the axis.
glm::dmat3 rotation(double t, const glm::dvec3& axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), t, axis));
}

double gap(const glm::dmat3& p, const glm::dmat3& q) {
  double g = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) g = std::fmax(g, std::fabs(p[col][row] - q[col][row]));
  return g;
}

int main() {
  const double t = glm::radians(30.0);
  std::printf("Rx: %.1e  Ry: %.1e  Rz: %.1e\n", gap(Rx(t), rotation(t, {1, 0, 0})),
              gap(Ry(t), rotation(t, {0, 1, 0})), gap(Rz(t), rotation(t, {0, 0, 1})));  // all 0

  // A first look at order, at 90 degrees: where does i0 go?
  const double q = glm::radians(90.0);
  const glm::dvec3 i0(1, 0, 0);
  const glm::dvec3 a = Rx(q) * Ry(q) * i0;                           // Ry first, then Rx
  const glm::dvec3 b = Ry(q) * Rx(q) * i0;                           // Rx first, then Ry
  auto r = [](double x) { return std::round(x) + 0.0; };             // cos(90 deg) is 6e-17, not 0
  std::printf("Rx Ry i0 = (%g, %g, %g)\n", r(a.x), r(a.y), r(a.z));  // (0, 1, 0)
  std::printf("Ry Rx i0 = (%g, %g, %g)\n", r(b.x), r(b.y), r(b.z));  // (0, 0, -1)
}
