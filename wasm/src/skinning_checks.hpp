// The skinning batches' exact checks and their messages (rot/skinning.hpp), apart from the kernels: the
// kernels are compiled for speed, these for size (they run once per call, or only after a bad vertex).
#pragma once

#include <cstdint>

namespace rot::skinning::detail {

/// A vertex's weights may sum to 1 up to this (a mesh's weights are often rounded to a few digits).
inline constexpr double kWeightSumTolerance = 1e-6;
/// Below this |real(Σ wᵢ sᵢ σᵢ)|² the blend has no rotation left to normalise: the weights cancel.
inline constexpr double kCancelledNorm2 = 1e-24;

/// n ≥ 0, k from 1 to 4, at least one bone.
void requireShape(int k, int boneCount, int n);
/// Finite numbers, each 3×3 part a rotation.
void requireMatrices(const double* matrices, int boneCount);
/// Finite numbers, each real part unit and orthogonal to its dual part.
void requireDualQuats(const double* dualQuats, int boneCount);
/// Every vertex in order (finite rest position, bone indices in range, weights ≥ 0 summing to 1, and with
/// dualQuats given, a blend that does not cancel): throws naming the first bad one.
void requireVertices(const double* rest, const int32_t* bones, const double* weights, int k, int boneCount,
                     int n, const double* dualQuats);

}  // namespace rot::skinning::detail
