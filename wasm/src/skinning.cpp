#include "rot/skinning.hpp"

#include <cmath>

#include "rot/conventions.hpp"
#include "skinning_checks.hpp"

namespace rot::skinning {

namespace {

using namespace detail;

/// An index out of range reads bone 0: the unchecked runs never read outside the bones.
inline int boneAt(const int32_t* bones, int j, int boneCount) {
  const int32_t b = bones[j];
  return static_cast<uint32_t>(b) < static_cast<uint32_t>(boneCount) ? b : 0;
}

/// True when the vertex fails a check (branch-free tests; the exact ones are requireVertices).
inline bool vertexBad(const double* v, const int32_t* bi, const double* wi, int k, int boneCount) {
  // |x| ≤ 1e100 is false for NaN and ±∞ too.
  bool bad = !(std::abs(v[0]) <= kMaxMagnitude) || !(std::abs(v[1]) <= kMaxMagnitude) ||
             !(std::abs(v[2]) <= kMaxMagnitude);
  double sum = 0;
  for (int j = 0; j < k; ++j) {
    bad |= static_cast<uint32_t>(bi[j]) >= static_cast<uint32_t>(boneCount);
    bad |= !(wi[j] >= 0 && wi[j] <= 1 + kWeightSumTolerance);
    sum += wi[j];
  }
  return bad | !(std::abs(sum - 1) <= kWeightSumTolerance);
}

bool linearBlendKernel(int k, bool checked, const double* rest, const int32_t* bones, const double* weights,
                       const double* matrices, int boneCount, double* out, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) {
    const double* v = rest + 3 * i;
    const int32_t* bi = bones + k * i;
    const double* wi = weights + k * i;
    if (checked) bad |= vertexBad(v, bi, wi, k, boneCount);
    // Σ wᵢ [Rᵢ | tᵢ], then applied once: 12 multiply-adds per bone and one 3×4 product.
    double m[12];
    const double* m0 = matrices + 12 * boneAt(bi, 0, boneCount);
    for (int c = 0; c < 12; ++c) m[c] = wi[0] * m0[c];
    for (int j = 1; j < k; ++j) {
      const double* mj = matrices + 12 * boneAt(bi, j, boneCount);
      for (int c = 0; c < 12; ++c) m[c] += wi[j] * mj[c];
    }
    const double x = v[0], y = v[1], z = v[2];
    out[3 * i] = m[0] * x + m[1] * y + m[2] * z + m[3];
    out[3 * i + 1] = m[4] * x + m[5] * y + m[6] * z + m[7];
    out[3 * i + 2] = m[8] * x + m[9] * y + m[10] * z + m[11];
  }
  return bad;
}

bool dualQuatBlendKernel(int k, bool checked, const double* rest, const int32_t* bones, const double* weights,
                         const double* dualQuats, int boneCount, double* out, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) {
    const double* v = rest + 3 * i;
    const int32_t* bi = bones + k * i;
    const double* wi = weights + k * i;
    if (checked) bad |= vertexBad(v, bi, wi, k, boneCount);
    const double* s0 = dualQuats + 8 * boneAt(bi, 0, boneCount);
    double s[8];
    for (int c = 0; c < 8; ++c) s[c] = wi[0] * s0[c];
    for (int j = 1; j < k; ++j) {
      const double* sj = dualQuats + 8 * boneAt(bi, j, boneCount);
      // −σ is the same motion as σ: take the one on the first bone's side, or the two cancel.
      const double side = sj[0] * s0[0] + sj[1] * s0[1] + sj[2] * s0[2] + sj[3] * s0[3];
      const double w = side < 0 ? -wi[j] : wi[j];
      for (int c = 0; c < 8; ++c) s[c] += w * sj[c];
    }
    const double norm2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
    if (checked) bad |= !(norm2 >= kCancelledNorm2);
    const double inv = 1 / std::sqrt(norm2);
    const double rw = s[0] * inv, rx = s[1] * inv, ry = s[2] * inv, rz = s[3] * inv;
    const double dw = s[4] * inv, dx = s[5] * inv, dy = s[6] * inv, dz = s[7] * inv;
    // r v r* = v + 2 r⃗ × (r⃗ × v + rw v), and the translation 2 vec(d r*) = 2 (rw d⃗ − dw r⃗ + r⃗ × d⃗):
    // the part of d along r that blending leaves only changes d r*'s scalar part, so it needs no removing.
    const double x = v[0], y = v[1], z = v[2];
    const double cx = ry * z - rz * y + rw * x, cy = rz * x - rx * z + rw * y, cz = rx * y - ry * x + rw * z;
    const double tx = rw * dx - dw * rx + (ry * dz - rz * dy);
    const double ty = rw * dy - dw * ry + (rz * dx - rx * dz);
    const double tz = rw * dz - dw * rz + (rx * dy - ry * dx);
    out[3 * i] = x + 2 * (ry * cz - rz * cy) + 2 * tx;
    out[3 * i + 1] = y + 2 * (rz * cx - rx * cz) + 2 * ty;
    out[3 * i + 2] = z + 2 * (rx * cy - ry * cx) + 2 * tz;
  }
  return bad;
}

}  // namespace

void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n) {
  requireShape(k, boneCount, n);
  requireMatrices(matrices, boneCount);
  if (linearBlendKernel(k, true, rest, bones, weights, matrices, boneCount, out, n))
    requireVertices(rest, bones, weights, k, boneCount, n, nullptr);
}

void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n) {
  requireShape(k, boneCount, n);
  requireDualQuats(dualQuats, boneCount);
  if (dualQuatBlendKernel(k, true, rest, bones, weights, dualQuats, boneCount, out, n))
    requireVertices(rest, bones, weights, k, boneCount, n, dualQuats);
}

namespace unchecked {
void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n) {
  if (n <= 0 || k < 1 || k > 4 || boneCount < 1) return;
  linearBlendKernel(k, false, rest, bones, weights, matrices, boneCount, out, n);
}
void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n) {
  if (n <= 0 || k < 1 || k > 4 || boneCount < 1) return;
  dualQuatBlendKernel(k, false, rest, bones, weights, dualQuats, boneCount, out, n);
}
}  // namespace unchecked

}  // namespace rot::skinning
