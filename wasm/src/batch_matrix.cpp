#include "rot/batch_matrix.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/generic_kernels.hpp"
#include "rot/types.hpp"

namespace rot::batch {

namespace {

void requireCount(int n) {
  if (n < 0) throw InvalidInput("the number of items must not be negative");
}

// The exact check, run only once the fused pass has seen a bad number: names the first one.
void requireFiniteItems(const double* p, int n, int stride, const char* what) {
  for (int i = 0; i < n * stride; ++i)
    if (!(std::abs(p[i]) <= kMaxMagnitude))
      throw InvalidInput(std::string(what) + ", item " + std::to_string(i / stride) +
                         ": must hold finite numbers of at most " + formatNumber(kMaxMagnitude) + ", got " +
                         formatNumber(p[i]));
}

// Within ±kMaxMagnitude (the single-item API's range); NaN fails the comparison.
template <int N>
bool finiteAll(const double* p) {
  bool ok = true;
  for (int k = 0; k < N; ++k) ok &= std::abs(p[k]) <= kMaxMagnitude;
  return ok;
}

template <bool Checked>
bool matMulLoop(const double* a, const double* b, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    if constexpr (Checked) {
      ok &= finiteAll<9>(a + 9 * i);
      ok &= finiteAll<9>(b + 9 * i);
    }
    generic::matMultiply(a + 9 * i, b + 9 * i, out + 9 * i);
  }
  return ok;
}

template <bool Checked>
bool matApplyLoop(const double* m, const double* v, double* out, int n) {
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    if constexpr (Checked) {
      ok &= finiteAll<9>(m + 9 * i);
      ok &= finiteAll<3>(v + 3 * i);
    }
    generic::matApply(m + 9 * i, v + 3 * i, out + 3 * i);
  }
  return ok;
}

}  // namespace

void matMul(const double* a, const double* b, double* out, int n) {
  requireCount(n);
  if (!matMulLoop<true>(a, b, out, n)) {
    requireFiniteItems(a, n, 9, "a");
    requireFiniteItems(b, n, 9, "b");
  }
}

void matApply(const double* m, const double* v, double* out, int n) {
  requireCount(n);
  if (!matApplyLoop<true>(m, v, out, n)) {
    requireFiniteItems(m, n, 9, "m");
    requireFiniteItems(v, n, 3, "v");
  }
}

namespace unchecked {
void matMul(const double* a, const double* b, double* out, int n) {
  requireCount(n);
  matMulLoop<false>(a, b, out, n);
}
void matApply(const double* m, const double* v, double* out, int n) {
  requireCount(n);
  matApplyLoop<false>(m, v, out, n);
}
}  // namespace unchecked

}  // namespace rot::batch
