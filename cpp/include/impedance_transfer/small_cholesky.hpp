// Square-root-free Cholesky factorisation A = L D L' (L unit lower triangular,
// D diagonal) of a small fixed-size symmetric matrix, with loops the compiler
// unrolls completely. ILQG factors one n x n Q_uu per time step and iteration
// (n = number of commands, 2 for every plant here): there Eigen's general LLT
// and its triangular solves for a matrix right-hand side dispatch to blocked
// kernels that cost more than the arithmetic, and the square roots of LL'
// lengthen the dependency chain. Positive definite iff every pivot d_j > 0.
#pragma once

#include <cmath>

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

template <int n>
struct SmallCholesky {
  Mat<double, n, n> L = Mat<double, n, n>::Identity();  // strictly lower part used
  Vec<double, n> d = Vec<double, n>::Zero();             // pivots d_j
  Vec<double, n> inv_d = Vec<double, n>::Zero();         // 1 / d_j

  // Factors A (lower triangle read). False if A is not positive definite
  // (a pivot <= 0 or not finite); the factor is then unusable.
  IT_INLINE bool compute(const Mat<double, n, n>& A) {
    if constexpr (n == 2) {
      // d_0 = a00, d_1 = det / a00: the two divisions are independent.
      const double det = A(0, 0) * A(1, 1) - A(1, 0) * A(1, 0);
      if (!(A(0, 0) > 0.0) || !(det > 0.0) || !std::isfinite(det)) return false;
      inv_d[0] = 1.0 / A(0, 0);
      const double inv_det = 1.0 / det;
      d[0] = A(0, 0);
      d[1] = det * inv_d[0];
      inv_d[1] = A(0, 0) * inv_det;
      L(1, 0) = A(1, 0) * inv_d[0];
      return true;
    }
    for (int j = 0; j < n; ++j) {
      double dj = A(j, j);
      for (int k = 0; k < j; ++k) dj -= L(j, k) * L(j, k) * d[k];
      if (!(dj > 0.0) || !std::isfinite(dj)) return false;
      d[j] = dj;
      inv_d[j] = 1.0 / dj;
      for (int i = j + 1; i < n; ++i) {
        double t = A(i, j);
        for (int k = 0; k < j; ++k) t -= L(i, k) * L(j, k) * d[k];
        L(i, j) = t * inv_d[j];
      }
    }
    return true;
  }

  // Solves A X = B for m right-hand sides in place: L Y = B, Z = D^-1 Y, L' X = Z.
  template <int m>
  IT_INLINE void solve_in_place(Mat<double, n, m>* B) const {
    Mat<double, n, m>& X = *B;
    for (int c = 0; c < m; ++c) {
      for (int i = 1; i < n; ++i)
        for (int k = 0; k < i; ++k) X(i, c) -= L(i, k) * X(k, c);
      for (int i = 0; i < n; ++i) X(i, c) *= inv_d[i];
      for (int i = n - 2; i >= 0; --i)
        for (int k = i + 1; k < n; ++k) X(i, c) -= L(k, i) * X(k, c);
    }
  }
  template <int m>
  Mat<double, n, m> solve(Mat<double, n, m> B) const {
    solve_in_place<m>(&B);
    return B;
  }
};

}  // namespace impedance_transfer
