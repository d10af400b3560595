// The course's conventions, written once. docs/conventions.md says the same in prose; every claim
// below is checked by wasm/tests/conventions_test.cpp (natively) and tests/core/conventions.test.js
// (through WebAssembly).
//
//  1. Frames are right-handed: x × y = z.
//  2. Vectors are columns and rotations act on the left: v' = R v. Rotations are active (they move
//     the vector; the frame stays).
//  3. Angles are in radians in every API; a positive angle turns counter-clockwise when the axis
//     points at the viewer (right-hand rule). Rx(θ) = [1 0 0; 0 c −s; 0 s c], as on the slide
//     "Rotation autour des axes".
//  4. Quaternions are Hamilton's (i² = j² = k² = ijk = −1), scalar first: [w, x, y, z]. A unit
//     quaternion q = [cos θ/2, sin θ/2 u] rotates p by p' = q p q*. q and −q are the same rotation.
//  5. Composition: q2 q1 (and R2 R1) means q1 first, then q2.
//  6. Matrices cross the JS boundary as 9 numbers in row-major order: m[3·row + col].
//  7. Frame matrices: the COLUMNS of ⁰R₁ are the axes i1, j1, k1 of frame 1 written in frame 0, so
//     ⁰R₁ maps coordinates in frame 1 to coordinates in frame 0: p⁰ = ⁰R₁ p¹, and ¹R₀ = ⁰R₁ᵀ.
//     The lecture's slide "Forme en Cosinus" writes ⁰R₁ with ROWS i1, j1, k1: that is ¹R₀, the
//     transpose (it maps frame-0 coordinates to frame-1 coordinates).
//  8. Euler angles always carry a sequence (one of the 12: XYX XYZ XZX XZY YXY YXZ YZX YZY ZXY ZXZ
//     ZYX ZYZ) and a kind. Intrinsic "ABC" (a, b, c) — about the moving axes — is the matrix
//     R_A(a) R_B(b) R_C(c); extrinsic "ABC" (a, b, c) — about the fixed axes, A first — is
//     R_C(c) R_B(b) R_A(a). So intrinsic ABC (a, b, c) = extrinsic CBA (c, b, a).
//     The lecture's roll–pitch–yaw R_xyz(Φ, Θ, Ψ) = Rz(Φ) Ry(Θ) Rx(Ψ) is extrinsic XYZ with angles
//     (Ψ, Θ, Φ), that is intrinsic ZYX with angles (Φ, Θ, Ψ).
//  9. Angles read back from a matrix: the middle angle is in [0, π] for proper Euler sequences
//     (ABA) and in [−π/2, π/2] for Tait–Bryan sequences (ABC); the others in (−π, π]. At gimbal
//     lock (middle angle 0 or π, resp. ±π/2, within kGimbalLockTolerance on its sine/cosine) the
//     third angle of the intrinsic product is set to 0 and the first carries the whole rotation.
#pragma once

namespace rot {

/// A sequence is at gimbal lock when the sine (proper Euler) or cosine (Tait–Bryan) of its middle
/// angle is below this; 1e-8 rad from the lock is therefore not locked.
inline constexpr double kGimbalLockTolerance = 1e-9;

/// Default tolerance of the "is it a rotation / a unit quaternion?" checks.
inline constexpr double kUnitTolerance = 1e-6;

/// The largest magnitude of a number the checked API takes (an angle, a coordinate, a parameter): within it a
/// product of three (a determinant) or a sum of squares (a norm) stays finite, so a finite input never gives
/// ±∞ or NaN out; beyond it the input is refused by name (wasm/fuzz/ found 1e308 · 1e308 = ∞ everywhere).
inline constexpr double kMaxMagnitude = 1e100;

/// The largest condition number σ_max/σ_min of a matrix that nearestRotation and slideNormalization take.
/// Their polar factor is computed from the eigenvalues σ² of MᵀM, known to about 1e-16·σ_max²; past this
/// ratio the smallest one is mostly rounding and the "nearest rotation" is not orthonormal to 1e-9
/// (wasm/fuzz/ found rank-1 matrices accepted), so such a matrix is refused as too close to singular.
inline constexpr double kMaxConditionNumber = 1e6;

}  // namespace rot
