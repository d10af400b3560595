// What the core's own kernels cost (slide "Avantages", its table of operation counts, corrected in
// NOTES.md): each count is taken by running the kernel of generic_kernels.hpp, the one the batches
// and the single calls run, over a number type that counts its own operations. Nothing here is a
// number typed in by hand.
//
// And the lecture's point about drift (slide "Normalisation"): composing many small rotations in
// float, the quaternion's norm and the matrix's orthogonality wander away.
#pragma once

#include <array>
#include <vector>

#include "rot/types.hpp"

namespace rot {

/// Multiplications and additions (a subtraction is an addition; negations are free) of one call.
struct OperationCount {
  int multiplications;
  int additions;
};

/// One row of the cost table: what is done, in which form, by which batch entry point, at what cost.
/// Names are string literals (no std::string here: this module is the one every page loads, and each
/// string built costs code).
struct OperationCountRow {
  const char* operation;  ///< "compose" or "rotate"
  const char* form;       ///< "matrix", "quaternion", "cross-form" (t = 2 v × p), "hamilton-products"
  const char* batch;      ///< the batch function that runs this kernel ("" for none)
  OperationCount count;
};

/// The rows, in this order: compose matrix (batch.matMul), compose quaternion (batch.quatMultiply),
/// rotate matrix (batch.matApply), rotate cross-form (batch.quatRotate, quatRotate), rotate
/// hamilton-products (q p q* as two full products, no batch). Each count is taken by running the
/// kernel once over the counting number type.
std::array<OperationCountRow, 5> operationCounts();

/// The float composition's wandering, sampled at about 100 steps (every step for 100 or fewer).
struct FloatDrift {
  std::vector<int> steps;             ///< the step numbers n sampled, increasing, the last one included
  std::vector<double> quatNormError;  ///< |q_n| − 1 (signed) after step n
  std::vector<double> matrixDefect;   ///< ‖R_nᵀR_n − I‖_F after step n
  Quat quat;                          ///< q after the last step (its float components)
  Mat3 matrix;                        ///< R after the last step (its float entries)
};

/// Composes the rotation of the unit quaternion q with itself `steps` times in float (32-bit), as a
/// quaternion (q_n = q q_{n−1}, the Hamilton product in float) and as a matrix (R_n = R R_{n−1},
/// R the matrix of q rounded to float). Every `renormaliseEvery` steps (0: never) q_n is divided by
/// its norm in float and R_n replaced by its nearest rotation R(RᵀR)^(−1/2) (computed in double,
/// rounded to float: the best a float program can do). The errors are
/// measured in double, after the renormalisation of that step, at the steps n that are multiples of
/// ⌈steps/100⌉ and at the last. steps from 1 to 1000000.
FloatDrift compositionDriftFloat(const Quat& q, int steps, int renormaliseEvery);

}  // namespace rot
