#include "rot/exercise/nice_quaternions.hpp"

#include <vector>

#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {

Quat niceIntegerQuat(Rng& rng) {
  static const std::vector<std::vector<double>> kNormIsAnInteger = {
      {1, 1, 1, 1}, {1, 2, 2, 4}, {1, 1, 3, 5}, {2, 2, 4, 5}, {2, 4, 5, 6}};
  std::vector<double> c = rng.pick(kNormIsAnInteger);
  // A random order (Fisher–Yates, one draw per statement: random.hpp) and random signs.
  for (int i = 3; i > 0; --i) {
    const int j = rng.integer(0, i);
    std::swap(c[i], c[j]);
  }
  for (double& x : c)
    if (rng.integer(0, 1)) x = -x;
  return quat(c[0], c[1], c[2], c[3]);
}

Quat niceHalfTurnQuat(Rng& rng) {
  const Vec3 u = glm::normalize(niceDirection(rng));
  return quat(0, u.x, u.y, u.z);
}

}  // namespace rot::exercise
