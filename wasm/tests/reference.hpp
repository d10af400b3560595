// Independent reference maths for the tests: written again here from the textbook formulas, in
// another form than the core's (plain arrays, products expanded, no shared helper), so that a test
// compares two computations and never the core with itself. Also the fixtures and the seeded
// random rotations every property test runs over.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rot/rot.hpp"

namespace ref {

constexpr double kPi = 3.14159265358979323846;

using M3 = std::array<std::array<double, 3>, 3>;  // M3[row][col]
using Q4 = std::array<double, 4>;                 // w, x, y, z
using V3 = std::array<double, 3>;

inline M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
inline M3 transpose(const M3& a) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}
inline V3 apply(const M3& m, const V3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// The slide "Rotation autour des axes", typed in row by row.
inline M3 Rx(double t) {
  return {{{1, 0, 0}, {0, std::cos(t), -std::sin(t)}, {0, std::sin(t), std::cos(t)}}};
}
inline M3 Ry(double t) {
  return {{{std::cos(t), 0, std::sin(t)}, {0, 1, 0}, {-std::sin(t), 0, std::cos(t)}}};
}
inline M3 Rz(double t) {
  return {{{std::cos(t), -std::sin(t), 0}, {std::sin(t), std::cos(t), 0}, {0, 0, 1}}};
}
inline M3 Raxis(char axis, double t) { return axis == 'X' ? Rx(t) : axis == 'Y' ? Ry(t) : Rz(t); }

// Rotation of v about unit u by t: v cos t + (u × v) sin t + u (u·v)(1 − cos t), the vector form
// (slide "Formule de Rodrigues", first derivation), not the matrix I + sU + (1 − c)U².
inline V3 rotateRodrigues(const V3& u, double t, const V3& v) {
  const double c = std::cos(t), s = std::sin(t), d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const V3 x = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  V3 r;
  for (int i = 0; i < 3; ++i) r[i] = v[i] * c + x[i] * s + u[i] * d * (1 - c);
  return r;
}
// Its matrix, column by column: the images of the basis vectors.
inline M3 matrixAxisAngle(const V3& u, double t) {
  M3 m{};
  for (int c = 0; c < 3; ++c) {
    V3 e{0, 0, 0};
    e[c] = 1;
    const V3 col = rotateRodrigues(u, t, e);
    for (int r = 0; r < 3; ++r) m[r][c] = col[r];
  }
  return m;
}

// The Hamilton product from the multiplication table of 1, i, j, k (i j = k, j i = −k, …),
// expanded term by term.
inline Q4 qmul(const Q4& a, const Q4& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
inline Q4 qconj(const Q4& q) { return {q[0], -q[1], -q[2], -q[3]}; }
// p' = q p q* with two full products (slide "Quaternions = Rotations").
inline V3 qrotate(const Q4& q, const V3& v) {
  const Q4 r = qmul(qmul(q, {0, v[0], v[1], v[2]}), qconj(q));
  return {r[1], r[2], r[3]};
}
inline Q4 qaxis(const V3& u, double t) {
  return {std::cos(t / 2), std::sin(t / 2) * u[0], std::sin(t / 2) * u[1], std::sin(t / 2) * u[2]};
}
// Matrix of q: the images of the basis vectors by q p q*.
inline M3 matrixOfQuat(const Q4& q) {
  M3 m{};
  for (int c = 0; c < 3; ++c) {
    V3 e{0, 0, 0};
    e[c] = 1;
    const V3 col = qrotate(q, e);
    for (int r = 0; r < 3; ++r) m[r][c] = col[r];
  }
  return m;
}

// Conversions to and from the core's types (for comparing only).
inline M3 fromCore(const rot::Mat3& m) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  return r;
}
inline rot::Mat3 toCore(const M3& m) {
  rot::Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[j][i] = m[i][j];
  return r;
}
inline Q4 fromCore(const rot::Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline rot::Quat toCore(const Q4& q) { return rot::quat(q[0], q[1], q[2], q[3]); }
inline V3 fromCore(const rot::Vec3& v) { return {v.x, v.y, v.z}; }
inline rot::Vec3 toCore(const V3& v) { return rot::Vec3(v[0], v[1], v[2]); }

inline double maxDiff(const M3& a, const M3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}
inline double maxDiff(const V3& a, const V3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
// Quaternions are compared up to sign: q and −q are the same rotation.
inline double diffUpToSign(const Q4& a, const Q4& b) {
  double plus = 0, minus = 0;
  for (int i = 0; i < 4; ++i) {
    plus = std::max(plus, std::abs(a[i] - b[i]));
    minus = std::max(minus, std::abs(a[i] + b[i]));
  }
  return std::min(plus, minus);
}

// Deterministic uniform numbers from the raw mt19937_64 stream (the standard distributions differ
// across platforms; the engine does not).
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // A uniformly distributed unit quaternion (Shoemake's subgroup algorithm).
  Q4 quaternion() {
    const double u1 = uniform(), u2 = uniform(0, 2 * kPi), u3 = uniform(0, 2 * kPi);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return {b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)};
  }
  V3 unitVector() {
    const double z = uniform(-1, 1), phi = uniform(0, 2 * kPi), r = std::sqrt(1 - z * z);
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::mt19937_64 engine_;
};

// The tricky rotations every property suite runs over, as unit quaternions, with a name.
struct Fixture {
  std::string name;
  Q4 q;
};
inline std::vector<Fixture> trickyRotations() {
  const double s = 1 / std::sqrt(3.0);
  const V3 skew = {s, -s, s};
  std::vector<Fixture> f = {
      {"identity", {1, 0, 0, 0}},
      {"pi about x", qaxis({1, 0, 0}, kPi)},
      {"pi about y", qaxis({0, 1, 0}, kPi)},
      {"pi about z", qaxis({0, 0, 1}, kPi)},
      {"pi about skew axis", qaxis(skew, kPi)},
      {"pi about (1,1,0)/sqrt2", qaxis({1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0}, kPi)},
      {"1e-8 rad about skew", qaxis(skew, 1e-8)},
      {"pi - 1e-9 about skew", qaxis(skew, kPi - 1e-9)},
      {"pi - 1e-9 about z", qaxis({0, 0, 1}, kPi - 1e-9)},
      {"w < 0 (270 deg about z)", qaxis({0, 0, 1}, 1.5 * kPi)},
      {"half turn about x then y", qmul(qaxis({0, 1, 0}, kPi / 2), qaxis({1, 0, 0}, kPi / 2))},
  };
  return f;
}

// Every rotation of the property suites: the fixtures, then `count` seeded random ones.
inline std::vector<Fixture> propertyRotations(int count, uint64_t seed = 20261212) {
  std::vector<Fixture> all = trickyRotations();
  Random rng(seed);
  for (int n = 0; n < count; ++n) all.push_back({"random #" + std::to_string(n), rng.quaternion()});
  return all;
}

inline const std::vector<std::string>& allSequences() {
  static const std::vector<std::string> s = {"XYX", "XYZ", "XZX", "XZY", "YXY", "YXZ",
                                             "YZX", "YZY", "ZXY", "ZXZ", "ZYX", "ZYZ"};
  return s;
}

// The matrix of an Euler triple written directly from the convention (conventions.hpp claim 8).
inline M3 eulerMatrix(const std::string& seq, bool intrinsic, const V3& a) {
  if (intrinsic) return mul(mul(Raxis(seq[0], a[0]), Raxis(seq[1], a[1])), Raxis(seq[2], a[2]));
  return mul(mul(Raxis(seq[2], a[2]), Raxis(seq[1], a[1])), Raxis(seq[0], a[0]));
}

}  // namespace ref
