#pragma once
// A x = b for a small symmetric positive definite matrix of fixed size by A = L D Lᵀ, with the
// loops fully unrolled (Eigen's LLT of a 6 × 6 takes several times as long). Internal header.

#include <Eigen/Core>

namespace uvms::detail {

/// Solves A x = b in place (x holds b on entry) reading only A's lower triangle; false, with x
/// left part-solved, if a pivot is not positive (A is not positive definite).
template <int N>
[[gnu::always_inline]] inline bool dense_ldlt_solve(Eigen::Matrix<double, N, N> A,
                                                    Eigen::Matrix<double, N, 1>& x) {
  // right-looking: the unscaled column j updates the trailing lower triangle, then becomes
  // column j of L; D stays on the diagonal
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) {
    const double d = A(j, j);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / d;
#pragma GCC unroll 8
    for (int k = j + 1; k < N; ++k) {
      const double l = A(k, j) * inv;
#pragma GCC unroll 8
      for (int i = k; i < N; ++i) A(i, k) -= l * A(i, j);
    }
#pragma GCC unroll 8
    for (int i = j + 1; i < N; ++i) A(i, j) *= inv;
  }
  // L y = b, then D z = y, then Lᵀ x = z
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) {
#pragma GCC unroll 8
    for (int i = j + 1; i < N; ++i) x[i] -= A(i, j) * x[j];
  }
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) x[j] /= A(j, j);
#pragma GCC unroll 8
  for (int j = N - 1; j >= 0; --j) {
#pragma GCC unroll 8
    for (int i = j + 1; i < N; ++i) x[j] -= A(i, j) * x[i];
  }
  return true;
}

}  // namespace uvms::detail
