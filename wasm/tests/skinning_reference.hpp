// Independent skinning references for skinning_test.cpp, on reference.hpp's plain arrays (no GLM, no
// core code): LBS by 4×4 homogeneous matrices, DLB by quaternion products of the blended dual quaternion.
#pragma once

#include <array>
#include <vector>

#include "reference.hpp"

namespace ref {

using M4 = std::array<std::array<double, 4>, 4>;  // M4[row][col], last row 0 0 0 1

/// A bone's rigid motion: rotate by q, then translate by t.
struct Bone {
  Q4 q;
  V3 t;
};

inline M4 homogeneous(const Bone& b) {
  const M3 r = matrixOfQuat(b.q);
  M4 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j];
    m[i][3] = b.t[i];
  }
  m[3][3] = 1;
  return m;
}

/// Σ wᵢ Mᵢ applied to (v, 1).
inline V3 lbsVertex(const std::vector<Bone>& bones, const std::vector<int>& idx, const std::vector<double>& w,
                    const V3& v) {
  M4 sum{};
  for (size_t j = 0; j < idx.size(); ++j) {
    const M4 m = homogeneous(bones[idx[j]]);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) sum[r][c] += w[j] * m[r][c];
  }
  const std::array<double, 4> h = {v[0], v[1], v[2], 1};
  V3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out[r] += sum[r][c] * h[c];
  return out;
}

/// The dual quaternion (q, ½ t q) of a bone, by quaternion products.
inline std::array<Q4, 2> dualOf(const Bone& b) {
  const Q4 d = qmul({0, b.t[0], b.t[1], b.t[2]}, b.q);
  return {b.q, Q4{d[0] / 2, d[1] / 2, d[2] / 2, d[3] / 2}};
}

/// DLB: Σ ±wᵢ σᵢ (on the first bone's side), divided by |real|; the point goes to r v r* + 2 d r*.
inline V3 dlbVertex(const std::vector<Bone>& bones, const std::vector<int>& idx, const std::vector<double>& w,
                    const V3& v) {
  Q4 r{}, d{};
  const Q4 first = bones[idx[0]].q;
  for (size_t j = 0; j < idx.size(); ++j) {
    const auto s = dualOf(bones[idx[j]]);
    const double dot = s[0][0] * first[0] + s[0][1] * first[1] + s[0][2] * first[2] + s[0][3] * first[3];
    const double wj = dot < 0 ? -w[j] : w[j];
    for (int c = 0; c < 4; ++c) r[c] += wj * s[0][c], d[c] += wj * s[1][c];
  }
  const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (int c = 0; c < 4; ++c) r[c] /= n, d[c] /= n;
  const V3 rotated = qrotate(r, v);
  const Q4 t = qmul(d, qconj(r));
  return {rotated[0] + 2 * t[1], rotated[1] + 2 * t[2], rotated[2] + 2 * t[3]};
}

}  // namespace ref
