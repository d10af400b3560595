// The arithmetic of the hot conversions, with no checks: each kernel assumes its preconditions
// (finite input, unit quaternion, rotation matrix) and the checked API in quaternion.cpp,
// euler.cpp and interpolation.cpp calls it after checking them. The batch entry points check a
// whole array once and then run the kernels, so the maths exists once and per-item cost stays
// the arithmetic's.
#pragma once

#include <cmath>

#include "rot/generic_kernels.hpp"
#include "rot/types.hpp"

namespace rot::kernel {

/// The dot product of two quaternions as 4-vectors: cos of the angle between them on S³.
inline double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
/// ‖q‖² = q q* = w² + x² + y² + z².
inline double norm2(const Quat& q) { return dot(q, q); }
/// ‖q‖, the one place the quaternion norm is written (the unit checks, Shepperd, SLERP use it).
inline double norm(const Quat& q) { return std::sqrt(norm2(q)); }
/// s q, componentwise.
inline Quat scaled(const Quat& q, double s) { return quat(s * q.w, s * q.x, s * q.y, s * q.z); }

/// Hamilton product a b (slide "Opérations sur Quaternions"), written out so the order is visible
/// (generic_kernels.hpp: the same code the cost step counts). A template so that the drift
/// demonstration (normalization.cpp) runs the same formula in float.
template <typename T>
inline glm::qua<T> multiply(const glm::qua<T>& a, const glm::qua<T>& b) {
  const T a4[4] = {a.w, a.x, a.y, a.z}, b4[4] = {b.w, b.x, b.y, b.z};
  T o[4];
  generic::hamiltonProduct(a4, b4, o);
  return glm::qua<T>(o[0], o[1], o[2], o[3]);
}

/// The rotation matrix of a unit quaternion.
inline Mat3 matrixFromUnitQuat(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Mat3 m;  // m[col][row]
  m[0][0] = 1 - 2 * (y * y + z * z), m[1][0] = 2 * (x * y - w * z), m[2][0] = 2 * (x * z + w * y);
  m[0][1] = 2 * (x * y + w * z), m[1][1] = 1 - 2 * (x * x + z * z), m[2][1] = 2 * (y * z - w * x);
  m[0][2] = 2 * (x * z - w * y), m[1][2] = 2 * (y * z + w * x), m[2][2] = 1 - 2 * (x * x + y * y);
  return m;
}

/// Which of 4w², 4x², 4y², 4z² is the largest for the rotation matrix mm (0 = w, 1 = x, 2 = y,
/// 3 = z), the branch Shepperd's method takes; `largest` receives its value (1 + tr for w).
inline int shepperdBranch(const Mat3& mm, double& largest) {
  const double m00 = mm[0][0], m11 = mm[1][1], m22 = mm[2][2];
  const double t = m00 + m11 + m22;
  // The largest of the four, in scalars (an array here lives in memory in WebAssembly).
  int k = 0;
  double dk = 1 + t;
  const double d1 = 1 + 2 * m00 - t, d2 = 1 + 2 * m11 - t, d3 = 1 + 2 * m22 - t;
  if (d1 > dk) k = 1, dk = d1;
  if (d2 > dk) k = 2, dk = d2;
  if (d3 > dk) k = 3, dk = d3;
  largest = dk;
  return k;
}

/// The unit quaternion (w ≥ 0, up to the 180° tie) of a rotation matrix, by Shepperd's method:
/// divide by the largest of 4w², 4x², 4y², 4z², so no trace is a problem (unlike the slide's 4w).
/// Returns false if the matrix has no positive diagonal term (not a rotation).
inline bool quatFromRotationMatrix(const Mat3& mm, Quat& q) {
  auto m = [&](int r, int c) { return mm[c][r]; };
  double dk;
  const int k = shepperdBranch(mm, dk);
  if (!(dk > 0)) return false;
  const double s = std::sqrt(dk);  // = 2 |component k|
  const double f = 0.5 / s;
  switch (k) {
    case 0:
      q = quat(0.5 * s, (m(2, 1) - m(1, 2)) * f, (m(0, 2) - m(2, 0)) * f, (m(1, 0) - m(0, 1)) * f);
      break;
    case 1:
      q = quat((m(2, 1) - m(1, 2)) * f, 0.5 * s, (m(0, 1) + m(1, 0)) * f, (m(0, 2) + m(2, 0)) * f);
      break;
    case 2:
      q = quat((m(0, 2) - m(2, 0)) * f, (m(0, 1) + m(1, 0)) * f, 0.5 * s, (m(1, 2) + m(2, 1)) * f);
      break;
    default:
      q = quat((m(1, 0) - m(0, 1)) * f, (m(0, 2) + m(2, 0)) * f, (m(1, 2) + m(2, 1)) * f, 0.5 * s);
  }
  // Exact rotations give |q| = 1 to rounding; renormalising keeps near-rotations on S³.
  // One division, then products: a division costs several multiplications.
  const double f1 = (q.w < 0 ? -1.0 : 1.0) / norm(q);
  q = quat(f1 * q.w, f1 * q.x, f1 * q.y, f1 * q.z);
  return true;
}

/// p' = q p q* for a unit q, as t = 2 v × p, p' = p + w t + v × t (15M 15A: generic_kernels.hpp).
inline Vec3 rotate(const Quat& q, const Vec3& p) {
  const double q4[4] = {q.w, q.x, q.y, q.z}, p3[3] = {p.x, p.y, p.z};
  double o[3];
  generic::rotateByCrossForm(q4, p3, o);
  return Vec3(o[0], o[1], o[2]);
}

/// The elementary rotation about principal axis 0, 1 or 2 (x, y, z) by an angle with the given
/// cosine and sine, as on the slide "Rotation autour des axes".
inline Mat3 principal(int axis, double c, double s) {
  Mat3 m(1.0);  // m[col][row]
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m[i][i] = c, m[j][j] = c, m[i][j] = s, m[j][i] = -s;
  return m;
}

/// R_a(x) R_b(y) R_c(z) for principal axes a, b, c (the intrinsic Euler product).
inline Mat3 principalProduct(int a, int b, int c, const Vec3& angles) {
  return principal(a, std::cos(angles.x), std::sin(angles.x)) *
         principal(b, std::cos(angles.y), std::sin(angles.y)) *
         principal(c, std::cos(angles.z), std::sin(angles.z));
}

/// SLERP along the great arc from unit q0 to unit q1 as given (the caller picks the sign of q1).
/// The slide's sin((1−t)Ω)/sin Ω q0 + sin(tΩ)/sin Ω q1 rewritten on the arc's own frame:
/// q(t) = cos(tΩ) q0 + sin(tΩ) e/|e|, with e = q1 − (q0·q1) q0 the tangent at q0 towards q1 and
/// |e| = sin Ω, so one atan2 and one sin/cos pair per item instead of an atan2 and three sines.
/// It walks from the nearer end (from q1 back by 1 − t when t > ½), so t = 0 gives q0 and t = 1
/// gives q1 as exactly as the renormalisation allows, and rounding is the same at both ends.
inline Quat slerpArc(const Quat& q0, const Quat& q1, double t) {
  const bool back = t > 0.5;
  const Quat& p = back ? q1 : q0;
  const Quat& r = back ? q0 : q1;
  const double tau = back ? 1 - t : t;  // exact for t in [½, 2] (Sterbenz)
  const double d = dot(p, r);
  const Quat e = quat(r.w - d * p.w, r.x - d * p.x, r.y - d * p.y, r.z - d * p.z);
  const double s = norm(e);  // sin Ω
  const double omega = std::atan2(s, d);
  const double a = std::cos(tau * omega);
  // sin(τΩ)/sin Ω = τ (1 + (1 − τ²) Ω²/6 + O(Ω⁴)): below Ω ≈ 1e-8 the Ω² term is under rounding,
  // and at Ω = 0 (q1 = q0) the quotient is 0/0. Only on the short side: near the antipode
  // (d < 0) sin Ω is small too but the quotient is large.
  const double b = (s < 1e-8 && d > 0) ? tau : std::sin(tau * omega) / s;
  const Quat q = quat(a * p.w + b * e.w, a * p.x + b * e.x, a * p.y + b * e.y, a * p.z + b * e.z);
  const double f = 1 / norm(q);
  return quat(f * q.w, f * q.x, f * q.y, f * q.z);
}

}  // namespace rot::kernel
