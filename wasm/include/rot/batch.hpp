// Batch kernels: n operations over flat arrays of doubles (4 a quaternion, 9 a row-major matrix, 3 a
// vector or Euler triple, 1 a parameter). Each runs the unchecked kernels (rot/kernels.hpp) that the
// single-item API runs after its own checks, so both give the same bits.
//
// The checked functions check every item (finite numbers, unit quaternions, rotation matrices) in
// the same pass as the arithmetic, so the input is read once; if any item fails, the whole input is
// checked again in order and the error names the first bad item, as the single-item API names its
// argument. \warning After an error the contents of `out` are unspecified.
//
// The functions of rot::batch::unchecked do the same arithmetic without the checks, for data the
// core produced itself (a quaternion it normalized, a matrix it built). On valid input they give
// the checked functions' bits; on invalid input their result is meaningless (never a crash).
//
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

namespace unchecked {
void quatMultiply(const double* a, const double* b, double* out, int n);
void matrixFromQuat(const double* q, double* out, int n);
void quatFromMatrix(const double* m, double* out, int n);
void matrixFromEuler(const std::string& seq, const std::string& kind, const double* angles, double* out,
                     int n);
void slerp(const double* q0, const double* q1, const double* t, double* out, int n);
void quatRotate(const double* q, const double* v, double* out, int n);
}  // namespace unchecked

}  // namespace rot::batch
