// Batch entry points over typed arrays: one JS→wasm call for n operations (a call costs about
// 0.3 µs, more than the maths). Inputs are Float64Arrays of n·k numbers; the result is a view of a
// buffer inside the module, valid until the next batch call: the JS facade copies it at once.
#pragma once

#include <emscripten/val.h>

#include <string>

namespace batch {

using emscripten::val;

val quatMultiply(const val& a, const val& b);
val matrixFromQuat(const val& q);
val quatFromMatrix(const val& m);
val matrixFromEuler(const std::string& seq, const std::string& kind, const val& angles);
val slerp(const val& q0, const val& q1, const val& t);
val quatRotate(const val& q, const val& v);
val angularSpeedAlong(const std::string& method, const val& q0, const val& q1, int samples);
/// dqs: n·8 numbers (real w x y z, dual w x y z); weights: n numbers. Returns 8 numbers.
val dualQuatBlend(const val& dqs, const val& weights);

}  // namespace batch
