// Batch entry points: one JS→wasm call for n operations (a call costs about 0.3 µs, more than the
// maths). The JS facade copies the inputs into buffers inside the module's memory and passes their
// addresses; each function checks the whole input once (finite numbers, unit quaternions,
// rotation matrices; an error names the item), then runs the unchecked kernels (rot/kernels.hpp)
// that the single-item API runs after its own checks, so both give the same bits.
#pragma once

#include <emscripten/val.h>

#include <cstdint>
#include <string>

namespace batch {

using emscripten::val;
using Address = uintptr_t;  // a byte address in the module's memory, 8-byte aligned

void quatMultiply(Address a, Address b, Address out, int n);
void matrixFromQuat(Address q, Address out, int n);
void quatFromMatrix(Address m, Address out, int n);
void matrixFromEuler(const std::string& seq, const std::string& kind, Address angles, Address out, int n);
void slerp(Address q0, Address q1, Address t, Address out, int n);
void quatRotate(Address q, Address v, Address out, int n);

val angularSpeedAlong(const std::string& method, const val& q0, const val& q1, int samples);
/// dqs: n·8 numbers (real w x y z, dual w x y z); weights: n numbers. Returns 8 numbers.
val dualQuatBlend(const val& dqs, const val& weights);

}  // namespace batch
