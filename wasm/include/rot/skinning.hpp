// Skinning: a mesh's vertices moved by the bones that hold them, n vertices per call (lesson 7).
//
// The mesh, the same for both methods:
//   rest      3n numbers, each vertex's rest position (x y z);
//   bones     k·n bone indices, k per vertex (k = 1 to 4), each from 0 to boneCount − 1;
//   weights   k·n weights, k per vertex, each ≥ 0, summing to 1 for each vertex;
//   out       3n numbers, the deformed positions.
// The bones, one rigid motion each (rest pose → posed), in one of two forms:
//   matrices  12 per bone, the 3×4 matrix [R | t] row-major (R₀₀ R₀₁ R₀₂ t₀  R₁₀ … t₁  R₂₀ … t₂);
//   dualQuats 8 per bone, the unit dual quaternion (real w x y z, dual w x y z), rot/dual_quaternion.hpp.
//
// Linear blend skinning (LBS): v′ = Σᵢ wᵢ (Rᵢ v + tᵢ). Averaging matrices is not a rotation, hence
// the volume loss and the "candy wrapper" at a twisted joint.
// Dual-quaternion linear blending (DLB, Kavan et al. 2007): σ = Σᵢ wᵢ sᵢ σᵢ with sᵢ = ±1 so that every
// σᵢ's real part is on the same side as the vertex's first bone's, σ divided by |real(σ)|, v′ = σ v
// (the rotation of σ, then its translation): a rigid motion for every vertex.
//
// The checked functions check the bones once (finite numbers; R a rotation, the real part unit) and
// every vertex in the same pass as the arithmetic (bone indices in range, finite positions, weights
// ≥ 0 summing to 1, for DLB weights that do not cancel); after a bad vertex the whole mesh is checked
// again in order and the error names the first one. \warning After an error `out` is unspecified.
// The unchecked ones skip the checks, for a mesh and bones the caller built itself; on bad input their
// output is meaningless, never a crash (an index out of range reads bone 0).
#pragma once

#include <cstdint>

namespace rot::skinning {

void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n);
void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n);

namespace unchecked {
void linearBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                 const double* matrices, int boneCount, double* out, int n);
void dualQuatBlend(const double* rest, const int32_t* bones, const double* weights, int k,
                   const double* dualQuats, int boneCount, double* out, int n);
}  // namespace unchecked

}  // namespace rot::skinning
