// Angles back from a matrix, intrinsic ZYZ: R = Rz(phi) Ry(theta) Rz(psi).
//   theta in [0, pi], phi and psi in (-pi, pi].
//   At the lock (sin theta = 0) only phi + psi (or phi - psi) is known: the course's convention sets psi = 0.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>     // glm::pi
#include <glm/gtx/euler_angles.hpp>  // glm::eulerAngleZYZ, glm::extractEulerAngleZYZ

// The core's lock tolerance on sin(theta): 1e-8 rad from the lock is not locked, 1e-10 is.
constexpr double kGimbalLockTolerance = 1e-9;

struct Zyz {
  double phi, theta, psi;
  bool gimbalLock;
};

Zyz zyzFromMatrix(const glm::dmat3& m) {
  // r(row, col): entry (row, col) of a GLM matrix, which is stored m[col][row].
  auto r = [&](int row, int col) { return m[col][row]; };
  const double s = std::hypot(r(0, 2), r(1, 2));  // = sin(theta) >= 0
  const double theta = std::atan2(s, r(2, 2));
  if (s >= kGimbalLockTolerance) return {std::atan2(r(1, 2), r(0, 2)), theta, std::atan2(r(2, 1), -r(2, 0)), false};
  if (r(2, 2) > 0) return {std::atan2(r(1, 0), r(0, 0)), 0.0, 0.0, true};  // R = Rz(phi + psi)
  return {std::atan2(-r(1, 0), r(1, 1)), glm::pi<double>(), 0.0, true};    // R = Rz(phi - psi) Ry(pi)
}

void show(const char* label, double a, double b, double c) {
  std::printf("  %-7s (%7.2f, %7.2f, %7.2f) deg\n", label, glm::degrees(a), glm::degrees(b), glm::degrees(c));
}

int main() {
  const double inputs[3][3] = {{30, 45, 60}, {30, 0, 40}, {30, 180, 40}};  // degrees
  for (const auto& in : inputs) {
    const glm::dmat4 M = glm::eulerAngleZYZ(glm::radians(in[0]), glm::radians(in[1]), glm::radians(in[2]));
    std::printf("ZYZ(%g, %g, %g):\n", in[0], in[1], in[2]);

    const Zyz e = zyzFromMatrix(glm::dmat3(M));
    show("course", e.phi, e.theta, e.psi);  // (30, 45, 60); (70, 0, 0); (-10, 180, 0)

    // GLM's extractor agrees away from the lock. At the lock it reads phi from atan2 of two
    // entries that are 0 up to rounding (sin(pi) is 1.2e-16 in doubles), then puts the rest into
    // psi: a valid triple, but which one is decided by rounding noise. Hence the course's rule.
    double t1, t2, t3;
    glm::extractEulerAngleZYZ(M, t1, t2, t3);
    show("GLM", t1, t2, t3);
  }
  // Away from the lock the other solution is (phi + pi, -theta, psi + pi): here (-150, -45, -120).
}
