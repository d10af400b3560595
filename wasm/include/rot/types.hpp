// Value types of the core: GLM in double precision, named once so no caller meets GLM's traps.
//
// GLM traps settled here, never met by callers:
//  - glm::dquat's constructor takes (w, x, y, z) but stores x, y, z, w: build quaternions with
//    rot::quat(w, x, y, z) and read q.w, q.x, q.y, q.z by name.
//  - glm::dmat3 is column-major, m[col][row]: cross boundaries with fromRowMajor / toRowMajor.
//  - GLM's `v * q` is inverse(q)·v, `glm::mix` does not take the short path, glm::exp/log are the
//    quaternion exponential, `eulerAngles` knows one order: the core uses none of them for that.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#define GLM_FORCE_SILENT_WARNINGS
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rot {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Quat = glm::dquat;

inline constexpr double kPi = 3.14159265358979323846;

using Array3 = std::array<double, 3>;
using Array4 = std::array<double, 4>;  // a quaternion, [w, x, y, z]
using Array9 = std::array<double, 9>;  // a 3×3 matrix, row-major

/// Thrown for every input the maths cannot take (NaN, zero axis, unknown sequence…); the message
/// says what was wrong. The WebAssembly bindings turn it into a JS Error.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The quaternion w + xi + yj + zk (scalar first, as in the lecture).
inline Quat quat(double w, double x, double y, double z) { return Quat(w, x, y, z); }

/// The 3×3 matrix whose entry (row r, column c) is m[3r + c].
inline Mat3 fromRowMajor(const Array9& m) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[c][r] = m[3 * r + c];
  return out;
}

/// The 9 entries of m in row-major order.
inline Array9 toRowMajor(const Mat3& m) {
  Array9 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m[c][r];
  return out;
}

inline Vec3 toVec3(const Array3& v) { return Vec3(v[0], v[1], v[2]); }
inline Array3 toArray(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Quat toQuat(const Array4& q) { return quat(q[0], q[1], q[2], q[3]); }
inline Array4 toArray(const Quat& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace rot
