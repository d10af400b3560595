#include "skinning_checks.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/matrix.hpp"
#include "rot/types.hpp"

namespace rot::skinning::detail {

namespace {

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

}  // namespace

void requireShape(int k, int boneCount, int n) {
  if (n < 0) throw InvalidInput("the number of vertices must not be negative, got " + std::to_string(n));
  if (k < 1 || k > 4) throw InvalidInput("k, the bones per vertex, must be 1 to 4, got " + std::to_string(k));
  if (boneCount < 1) throw InvalidInput("there must be at least one bone, got " + std::to_string(boneCount));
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

}  // namespace rot::skinning::detail
