// Reads fixtures on standard input (a count, then per fixture: w x y z of a unit quaternion and three angles
// in radians) and prints what GLM and Eigen do with them, as JSON: scripts/library-conventions.py runs it and
// merges its output into tests/site/library-conventions.json. Matrices are printed row-major (m[3*row + col])
// whatever the library stores, so that the test reads them as the core does.
#define GLM_ENABLE_EXPERIMENTAL
#include <Eigen/Geometry>
#include <cstdio>
#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Fixture {
  double w, x, y, z, a, b, c;
};

void printNumbers(const std::vector<double>& values) {
  std::printf("[");
  for (size_t i = 0; i < values.size(); ++i) std::printf("%s%.17g", i ? ", " : "", values[i]);
  std::printf("]");
}

std::vector<double> rowMajor(const glm::dmat3& m) {
  std::vector<double> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m[c][r]);  // GLM indexes m[column][row]
  return out;
}

std::vector<double> rowMajor(const Eigen::Matrix3d& m) {
  std::vector<double> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  return out;
}

void printList(const char* name, const std::vector<Fixture>& fixtures,
               const std::function<std::vector<double>(const Fixture&)>& f, bool last = false) {
  std::printf("    \"%s\": [", name);
  for (size_t i = 0; i < fixtures.size(); ++i) {
    if (i) std::printf(", ");
    printNumbers(f(fixtures[i]));
  }
  std::printf("]%s\n", last ? "" : ",");
}

const char* const kSequences[] = {"XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                                  "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

glm::dmat4 glmEuler(const std::string& s, double a, double b, double c) {
  if (s == "XYX") return glm::eulerAngleXYX(a, b, c);
  if (s == "XZX") return glm::eulerAngleXZX(a, b, c);
  if (s == "YXY") return glm::eulerAngleYXY(a, b, c);
  if (s == "YZY") return glm::eulerAngleYZY(a, b, c);
  if (s == "ZXZ") return glm::eulerAngleZXZ(a, b, c);
  if (s == "ZYZ") return glm::eulerAngleZYZ(a, b, c);
  if (s == "XYZ") return glm::eulerAngleXYZ(a, b, c);
  if (s == "XZY") return glm::eulerAngleXZY(a, b, c);
  if (s == "YXZ") return glm::eulerAngleYXZ(a, b, c);
  if (s == "YZX") return glm::eulerAngleYZX(a, b, c);
  if (s == "ZXY") return glm::eulerAngleZXY(a, b, c);
  return glm::eulerAngleZYX(a, b, c);
}

int axisIndex(char letter) { return letter - 'X'; }

}  // namespace

int main() {
  size_t count = 0;
  std::cin >> count;
  std::vector<Fixture> fixtures(count);
  for (auto& f : fixtures) std::cin >> f.w >> f.x >> f.y >> f.z >> f.a >> f.b >> f.c;
  if (!std::cin) {
    std::fprintf(stderr, "library-conventions: could not read the fixtures\n");
    return 1;
  }

  std::printf("{\n  \"glm\": {\n");
  // glm::dquat(w, x, y, z): the constructor takes the scalar first; q[0..3] is the memory order.
  printList("quatMemory", fixtures, [](const Fixture& f) {
    glm::dquat q(f.w, f.x, f.y, f.z);
    return std::vector<double>{q[0], q[1], q[2], q[3]};
  });
  printList("mat3Cast", fixtures,
            [](const Fixture& f) { return rowMajor(glm::mat3_cast(glm::dquat(f.w, f.x, f.y, f.z))); });
  printList("angleAxisWxyz", fixtures, [](const Fixture& f) {
    glm::dquat q = glm::angleAxis(f.a, glm::normalize(glm::dvec3(f.x, f.y, f.z)));
    return std::vector<double>{q.w, q.x, q.y, q.z};
  });
  std::printf("    \"eulerAngle\": {\n");
  for (size_t s = 0; s < 12; ++s) {
    std::string seq = kSequences[s];
    printList(
        kSequences[s], fixtures,
        [&](const Fixture& f) { return rowMajor(glm::dmat3(glmEuler(seq, f.a, f.b, f.c))); }, s == 11);
  }
  std::printf("    }\n  },\n  \"eigen\": {\n");
  printList("coeffs", fixtures, [](const Fixture& f) {
    Eigen::Quaterniond q(f.w, f.x, f.y, f.z);
    return std::vector<double>{q.coeffs()[0], q.coeffs()[1], q.coeffs()[2], q.coeffs()[3]};
  });
  printList("toRotationMatrix", fixtures, [](const Fixture& f) {
    return rowMajor(Eigen::Quaterniond(f.w, f.x, f.y, f.z).toRotationMatrix());
  });
  printList("angleAxisProductZYX", fixtures, [](const Fixture& f) {
    Eigen::Matrix3d m =
        (Eigen::AngleAxisd(f.a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(f.b, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(f.c, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    return rowMajor(m);
  });
  std::printf("    \"eulerAngles\": {\n");
  for (size_t s = 0; s < 12; ++s) {
    std::string seq = kSequences[s];
    printList(
        kSequences[s], fixtures,
        [&](const Fixture& f) {
          Eigen::Matrix3d m = Eigen::Quaterniond(f.w, f.x, f.y, f.z).toRotationMatrix();
          Eigen::Vector3d e = m.eulerAngles(axisIndex(seq[0]), axisIndex(seq[1]), axisIndex(seq[2]));
          return std::vector<double>{e[0], e[1], e[2]};
        },
        s == 11);
  }
  std::printf("    }\n  },\n");
  std::printf("  \"versions\": { \"glm\": \"%d.%d.%d.%d\", \"eigen\": \"%d.%d.%d\" }\n}\n", GLM_VERSION_MAJOR,
              GLM_VERSION_MINOR, GLM_VERSION_PATCH, GLM_VERSION_REVISION, EIGEN_WORLD_VERSION,
              EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  return 0;
}
