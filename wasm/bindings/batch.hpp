// Batch entry points: one JS→wasm call for n operations (a call costs about 0.3 µs, more than the
// maths). The JS facade's buffers live inside the module's memory (callers fill them in place, or
// the facade copies their arrays in) and it passes their addresses; each function checks the whole input once
// (finite numbers, unit quaternions, rotation matrices; an error names the item), then runs the unchecked
// kernels (rot/kernels.hpp) that the single-item API runs after its own checks, so both give the same bits.
#pragma once

#include <cstdint>
#include <string>

namespace batch {

using Address = uintptr_t;  // a byte address in the module's memory, 8-byte aligned

// `checked` false runs rot::batch::unchecked (no checks, for data the core produced itself).
void quatMultiply(Address a, Address b, Address out, int n, bool checked);
void matrixFromQuat(Address q, Address out, int n, bool checked);
void quatFromMatrix(Address m, Address out, int n, bool checked);
void matrixFromEuler(const std::string& seq, const std::string& kind, Address angles, Address out, int n,
                     bool checked);
void slerp(Address q0, Address q1, Address t, Address out, int n, bool checked);
void quatRotate(Address q, Address v, Address out, int n, bool checked);
void stereographicFromQuats(Address q, Address out, int n, bool checked);
/// Samplers: n quaternions into out (4n numbers). `seed` is a whole number from 0 to 2^53, as JS
/// numbers hold exactly.
void randomQuatsUniform(Address out, int n, double seed);
void randomQuatsEulerUniform(const std::string& seq, Address out, int n, double seed);

void matMul(Address a, Address b, Address out, int n, bool checked);
void matApply(Address m, Address v, Address out, int n, bool checked);
// The entries below take lists of numbers in the module's memory, each as its address and its count of
// numbers, and return the address of the result buffer, whose first number is how many numbers follow
// (module_numbers.hpp); the facade (web/core/module-arrays.js) copies them out at once.
/// Lesson 5's float drift (rot/operation_costs.hpp): 3k + 13 numbers for k samples: the steps, |q_n| − 1,
/// ‖R_nᵀR_n − I‖, then the last quaternion and matrix (row-major).
Address compositionDriftFloat(Address q, int qCount, int steps, int renormaliseEvery);

Address angularSpeedAlong(const std::string& method, Address q0, int q0Count, Address q1, int q1Count,
                          int samples);
/// dqs: n·8 numbers (real w x y z, dual w x y z); weights: n numbers. Returns 8 numbers.
Address dualQuatBlend(Address dqs, int dqsCount, Address weights, int weightsCount);

// Lesson 6's interpolation paths (interpolation_batch.cpp): quaternion lists of 4 numbers per item; the
// facade (web/core/interpolation-functions.js) splits the result.
/// quats 4n | norms n | angular speeds n. seq and kind are read for "euler" only.
Address interpolationPath(const std::string& method, const std::string& seq, const std::string& kind,
                          Address q0, int q0Count, Address q1, int q1Count, int n);
Address alignKeySigns(Address keys, int count);
Address squadControlPoints(Address keys, int count);
Address squad(Address keys, int keyCount, Address controls, int controlCount, double t);
Address piecewiseSlerp(Address keys, int count, double t);
/// quats 4n | ω 3n | speeds n.
Address keyframePath(const std::string& method, Address keys, int count, int n);
Address keyframeAngularVelocity(const std::string& method, Address keys, int count, double t, bool fromLeft);
/// quats 4·frames | angle to the target after each frame.
Address turnTowards(Address q, int qCount, Address target, int targetCount, double k, double dt, int frames,
                    bool naive);

}  // namespace batch
