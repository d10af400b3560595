// The cost step's kernels, written once over any number type T (slide "Avantages", the table of
// operation counts). The core runs them in double (the batches and the single calls) and in float
// (the drift demonstration); operation_counts.cpp runs them over a number type that counts its own
// multiplications and additions, so the counts the lesson prints are the counts of this code.
//
// Arrays, not GLM types: GLM's templates want an IEEE float type, the counting type is not one.
// Matrices are row-major (m[3 * row + col]), quaternions [w, x, y, z], as at the JS boundary.
#pragma once

namespace rot::generic {

/// The Hamilton product out = a b (b first, then a): 16 multiplications, 12 additions.
template <typename T>
inline void hamiltonProduct(const T a[4], const T b[4], T out[4]) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/// out = q p q* for a unit q, as t = 2 v × p, out = p + w t + v × t. The doubling is written as an
/// addition (c + c, the same bits as 2c): v × p 6M 3A, doubling 3A, w t 3M, v × t 6M 3A, the two
/// sums 6A, so 15 multiplications and 15 additions (the count the slide gives, for this formula).
template <typename T>
inline void rotateByCrossForm(const T q[4], const T p[3], T out[3]) {
  const T c0 = q[2] * p[2] - p[1] * q[3], c1 = q[3] * p[0] - p[2] * q[1], c2 = q[1] * p[1] - p[0] * q[2];
  const T t0 = c0 + c0, t1 = c1 + c1, t2 = c2 + c2;
  const T d0 = q[2] * t2 - t1 * q[3], d1 = q[3] * t0 - t2 * q[1], d2 = q[1] * t1 - t0 * q[2];
  out[0] = p[0] + q[0] * t0 + d0;
  out[1] = p[1] + q[0] * t1 + d1;
  out[2] = p[2] + q[0] * t2 + d2;
}

/// out = q p q* computed as the slide writes it, two full Hamilton products with p = [0, p] and
/// q* = [w, −v]: 32 multiplications, 24 additions (negations are not counted). The scalar part of
/// the result is 0 up to rounding and is dropped.
template <typename T>
inline void rotateByHamiltonProducts(const T q[4], const T p[3], T out[3]) {
  const T pure[4] = {T(0), p[0], p[1], p[2]};
  const T conj[4] = {q[0], -q[1], -q[2], -q[3]};
  T qp[4], qpq[4];
  hamiltonProduct(q, pure, qp);
  hamiltonProduct(qp, conj, qpq);
  out[0] = qpq[1], out[1] = qpq[2], out[2] = qpq[3];
}

/// out = a b for row-major 3×3 matrices: 27 multiplications, 18 additions.
template <typename T>
inline void matMultiply(const T a[9], const T b[9], T out[9]) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
}

/// out = m v for a row-major 3×3 matrix: 9 multiplications, 6 additions.
template <typename T>
inline void matApply(const T m[9], const T v[3], T out[3]) {
  for (int r = 0; r < 3; ++r) out[r] = m[3 * r] * v[0] + m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2];
}

}  // namespace rot::generic
