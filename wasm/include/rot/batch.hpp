// Batch kernels: n operations over flat arrays of doubles (4 a quaternion, 9 a row-major matrix, 3 a
// vector or Euler triple, 1 a parameter). Each checks its whole input once (finite numbers, unit
// quaternions, rotation matrices; an error names the item) and then runs the unchecked kernels
// (rot/kernels.hpp) that the single-item API runs after its own checks, so both give the same bits.
// The WebAssembly batch API (bindings/batch.cpp) and the native benchmark call exactly these.
#pragma once

#include <string>

namespace rot::batch {

void quatMultiply(const double* a, const double* b, double* out, int n);
void matrixFromQuat(const double* q, double* out, int n);
void quatFromMatrix(const double* m, double* out, int n);
void matrixFromEuler(const std::string& seq, const std::string& kind, const double* angles, double* out,
                     int n);
void slerp(const double* q0, const double* q1, const double* t, double* out, int n);
void quatRotate(const double* q, const double* v, double* out, int n);

}  // namespace rot::batch
