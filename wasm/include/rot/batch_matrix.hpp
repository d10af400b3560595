// The matrix side of the cost step's timing (lesson 5): n matrix products and n matrix–vector
// products over flat arrays (9 numbers a row-major matrix, 3 a vector), beside batch.quatMultiply
// and batch.quatRotate, so a page can time composing and rotating both ways with the kernels the
// cost table counts (generic_kernels.hpp). Same contract as rot/batch.hpp: the checked functions
// name the first item that is not finite; the unchecked ones skip the checks.
#pragma once

namespace rot::batch {

/// out_i = a_i b_i (9 + 9 → 9 numbers per item).
void matMul(const double* a, const double* b, double* out, int n);
/// out_i = m_i v_i (9 + 3 → 3 numbers per item).
void matApply(const double* m, const double* v, double* out, int n);

namespace unchecked {
void matMul(const double* a, const double* b, double* out, int n);
void matApply(const double* m, const double* v, double* out, int n);
}  // namespace unchecked

}  // namespace rot::batch
