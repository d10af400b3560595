#include "rot/skinning.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/matrix.hpp"
#include "rot/types.hpp"

namespace rot::skinning {

namespace {

/// A vertex's weights may sum to 1 up to this (a mesh's weights are often rounded to a few digits).
constexpr double kWeightSumTolerance = 1e-6;
/// Below this |real(Σ wᵢ sᵢ σᵢ)|² the blend has no rotation left to normalise: the weights cancel.
constexpr double kCancelledNorm2 = 1e-24;

void requireShape(int k, int boneCount, int n) {
  if (n < 0) throw InvalidInput("the number of vertices must not be negative, got " + std::to_string(n));
  if (k < 1 || k > 4) throw InvalidInput("k, the bones per vertex, must be 1 to 4, got " + std::to_string(k));
  if (boneCount < 1) throw InvalidInput("there must be at least one bone, got " + std::to_string(boneCount));
}

[[noreturn]] void boneError(const char* form, int b, const std::string& why) {
  throw InvalidInput(std::string("bone ") + std::to_string(b) + "'s " + form + ": " + why);
}

[[noreturn]] void vertexError(int i, const std::string& why) {
  throw InvalidInput("vertex " + std::to_string(i) + ": " + why);
}

void requireFiniteNumbers(const double* p, int count, const char* form, int b) {
  for (int j = 0; j < count; ++j) {
    if (!std::isfinite(p[j])) boneError(form, b, "must hold finite numbers, got " + formatNumber(p[j]));
    if (std::abs(p[j]) > kMaxMagnitude)
      boneError(form, b, "holds a number too large (" + formatNumber(p[j]) + ")");
  }
}

void requireMatrices(const double* m, int boneCount) {
  for (int b = 0; b < boneCount; ++b) {
    const double* p = m + 12 * b;
    requireFiniteNumbers(p, 12, "matrix", b);
    const Mat3 r = fromRowMajor({p[0], p[1], p[2], p[4], p[5], p[6], p[8], p[9], p[10]});
    const RotationDefect d = rotationDefect(r, kUnitTolerance);
    if (!d.isRotation)
      boneError("matrix", b,
                "its 3×3 part must be a rotation (‖RᵀR − I‖ = " + formatNumber(d.orthogonality) +
                    ", det = " + formatNumber(d.determinant) + ")");
  }
}

void requireDualQuats(const double* dq, int boneCount) {
  for (int b = 0; b < boneCount; ++b) {
    const double* p = dq + 8 * b;
    requireFiniteNumbers(p, 8, "dual quaternion", b);
    const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
    if (std::abs(norm - 1) > kUnitTolerance)
      boneError("dual quaternion", b, "its real part must be a unit quaternion, |r| = " + formatNumber(norm));
    const double orth = p[0] * p[4] + p[1] * p[5] + p[2] * p[6] + p[3] * p[7];
    if (std::abs(orth) >
        kUnitTolerance * (1 + std::abs(p[4]) + std::abs(p[5]) + std::abs(p[6]) + std::abs(p[7])))
      boneError("dual quaternion", b, "r·d must be 0 for a rigid motion, got " + formatNumber(orth));
  }
}

/// An index out of range reads bone 0: the unchecked runs never read outside the bones.
inline int boneAt(const int32_t* bones, int j, int boneCount) {
  const int32_t b = bones[j];
  return static_cast<uint32_t>(b) < static_cast<uint32_t>(boneCount) ? b : 0;
}

/// The exact per-vertex checks, in order: run only after the fused pass saw a bad vertex.
void requireVertices(const double* rest, const int32_t* bones, const double* weights, int k, int boneCount,
                     int n, const double* dualQuats) {
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double x = rest[3 * i + c];
      if (!std::isfinite(x) || std::abs(x) > kMaxMagnitude)
        vertexError(i, "its rest position must hold finite numbers (at most 1e+100), got " + formatNumber(x));
    }
    double sum = 0;
    for (int j = 0; j < k; ++j) {
      const int32_t b = bones[k * i + j];
      if (b < 0 || b >= boneCount)
        vertexError(i, "bone index " + std::to_string(b) + " is not a bone (0 to " +
                           std::to_string(boneCount - 1) + ")");
      const double w = weights[k * i + j];
      if (!std::isfinite(w) || w < 0)
        vertexError(i, "weights must be finite and ≥ 0, got " + formatNumber(w));
      sum += w;
    }
    if (std::abs(sum - 1) > kWeightSumTolerance)
      vertexError(i, "its weights must sum to 1, got " + formatNumber(sum));
    if (dualQuats) {
      const double* r0 = dualQuats + 8 * bones[k * i];
      double r[4] = {0, 0, 0, 0};
      for (int j = 0; j < k; ++j) {
        const double* s = dualQuats + 8 * bones[k * i + j];
        const double w =
            weights[k * i + j] * (s[0] * r0[0] + s[1] * r0[1] + s[2] * r0[2] + s[3] * r0[3] < 0 ? -1 : 1);
        for (int c = 0; c < 4; ++c) r[c] += w * s[c];
      }
      if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3] < kCancelledNorm2)
        vertexError(i, "its blended dual quaternion has no rotation part (the weights cancel)");
    }
  }
}

/// True when the vertex fails a check (branch-free tests; the exact ones are requireVertices).
template <int K>
inline bool vertexBad(const double* v, const int32_t* bi, const double* wi, int boneCount) {
  bool bad = !(v[0] - v[0] == 0 && v[1] - v[1] == 0 && v[2] - v[2] == 0) ||
             !(std::abs(v[0]) <= kMaxMagnitude) || !(std::abs(v[1]) <= kMaxMagnitude) ||
             !(std::abs(v[2]) <= kMaxMagnitude);
  double sum = 0;
  for (int j = 0; j < K; ++j) {
    bad |= static_cast<uint32_t>(bi[j]) >= static_cast<uint32_t>(boneCount);
    bad |= !(wi[j] >= 0 && wi[j] - wi[j] == 0);
    sum += wi[j];
  }
  return bad | !(std::abs(sum - 1) <= kWeightSumTolerance);
}

template <int K, bool Checked>
bool linearBlendK(const double* rest, const int32_t* bones, const double* weights, const double* matrices,
                  int boneCount, double* out, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) {
    const double* v = rest + 3 * i;
    const int32_t* bi = bones + K * i;
    const double* wi = weights + K * i;
    if (Checked) bad |= vertexBad<K>(v, bi, wi, boneCount);
    // Σ wᵢ [Rᵢ | tᵢ], then applied once: 12 multiply-adds per bone and one 3×4 product.
    double m[12];
    const double* m0 = matrices + 12 * boneAt(bi, 0, boneCount);
    for (int c = 0; c < 12; ++c) m[c] = wi[0] * m0[c];
    for (int j = 1; j < K; ++j) {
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

template <int K, bool Checked>
bool dualQuatBlendK(const double* rest, const int32_t* bones, const double* weights, const double* dualQuats,
                    int boneCount, double* out, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) {
    const double* v = rest + 3 * i;
    const int32_t* bi = bones + K * i;
    const double* wi = weights + K * i;
    if (Checked) bad |= vertexBad<K>(v, bi, wi, boneCount);
    const double* s0 = dualQuats + 8 * boneAt(bi, 0, boneCount);
    double s[8];
    for (int c = 0; c < 8; ++c) s[c] = wi[0] * s0[c];
    for (int j = 1; j < K; ++j) {
      const double* sj = dualQuats + 8 * boneAt(bi, j, boneCount);
      // −σ is the same motion as σ: take the one on the first bone's side, or the two cancel.
      const double side = sj[0] * s0[0] + sj[1] * s0[1] + sj[2] * s0[2] + sj[3] * s0[3];
      const double w = side < 0 ? -wi[j] : wi[j];
      for (int c = 0; c < 8; ++c) s[c] += w * sj[c];
    }
    const double norm2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
    if (Checked) bad |= !(norm2 >= kCancelledNorm2);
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

using Kernel = bool (*)(const double*, const int32_t*, const double*, const double*, int, double*, int);

template <bool Checked>
Kernel linearBlendKernel(int k) {
  return k == 1   ? linearBlendK<1, Checked>
         : k == 2 ? linearBlendK<2, Checked>
         : k == 3 ? linearBlendK<3, Checked>
                  : linearBlendK<4, Checked>;
}
template <bool Checked>
Kernel dualQuatBlendKernel(int k) {
  return k == 1   ? dualQuatBlendK<1, Checked>
         : k == 2 ? dualQuatBlendK<2, Checked>
         : k == 3 ? dualQuatBlendK<3, Checked>
                  : dualQuatBlendK<4, Checked>;
}

}  // namespace

void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n) {
  requireShape(k, boneCount, n);
  requireMatrices(matrices, boneCount);
  if (linearBlendKernel<true>(k)(rest, bones, weights, matrices, boneCount, out, n))
    requireVertices(rest, bones, weights, k, boneCount, n, nullptr);
}

void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n) {
  requireShape(k, boneCount, n);
  requireDualQuats(dualQuats, boneCount);
  if (dualQuatBlendKernel<true>(k)(rest, bones, weights, dualQuats, boneCount, out, n))
    requireVertices(rest, bones, weights, k, boneCount, n, dualQuats);
}

namespace unchecked {
void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n) {
  if (n <= 0 || k < 1 || k > 4 || boneCount < 1) return;
  linearBlendKernel<false>(k)(rest, bones, weights, matrices, boneCount, out, n);
}
void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n) {
  if (n <= 0 || k < 1 || k > 4 || boneCount < 1) return;
  dualQuatBlendKernel<false>(k)(rest, bones, weights, dualQuats, boneCount, out, n);
}
}  // namespace unchecked

}  // namespace rot::skinning
