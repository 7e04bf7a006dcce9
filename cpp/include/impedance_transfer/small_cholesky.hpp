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
  // Plain arrays, not Eigen members: the factor stays in registers where the
  // caller inlines it (riccati.hpp).
  double L[n][n] = {};   // strictly lower part used (unit diagonal implied)
  double d[n] = {};      // pivots d_j
  double inv_d[n] = {};  // 1 / d_j

  // Factors A (lower triangle read). False if A is not positive definite
  // (a pivot <= 0 or not finite); the factor is then unusable.
  inline bool compute(const Mat<double, n, n>& A) {
    return factor([&](int i, int j) { return A(i, j); });
  }
  inline bool compute(const double (&A)[n][n]) {
    return factor([&](int i, int j) { return A[i][j]; });
  }

  // Solves A x = b in place: L y = b, z = D^-1 y, L' x = z. X is any column
  // accessor x(i) (one right-hand side).
  template <class Col>
  inline void solve_column(Col&& x) const {
    for (int i = 1; i < n; ++i)
      for (int k = 0; k < i; ++k) x(i) -= L[i][k] * x(k);
    for (int i = 0; i < n; ++i) x(i) *= inv_d[i];
    for (int i = n - 2; i >= 0; --i)
      for (int k = i + 1; k < n; ++k) x(i) -= L[k][i] * x(k);
  }
  inline void solve_in_place(double (&b)[n]) const {
    solve_column([&](int i) -> double& { return b[i]; });
  }
  // Solves A X = B for m right-hand sides in place.
  template <int m>
  inline void solve_in_place(Mat<double, n, m>* B) const {
    for (int c = 0; c < m; ++c) solve_column([&](int i) -> double& { return (*B)(i, c); });
  }
  template <int m>
  Mat<double, n, m> solve(Mat<double, n, m> B) const {
    solve_in_place<m>(&B);
    return B;
  }

 private:
  template <class Get>
  inline bool factor(Get&& A) {
    if constexpr (n == 2) {
      // d_0 = a00, d_1 = det / a00: the two divisions are independent.
      const double a00 = A(0, 0), a10 = A(1, 0);
      const double det = a00 * A(1, 1) - a10 * a10;
      if (!(a00 > 0.0) || !(det > 0.0) || !std::isfinite(det)) return false;
      inv_d[0] = 1.0 / a00;
      const double inv_det = 1.0 / det;
      d[0] = a00;
      d[1] = det * inv_d[0];
      inv_d[1] = a00 * inv_det;
      L[1][0] = a10 * inv_d[0];
      return true;
    }
    for (int j = 0; j < n; ++j) {
      double dj = A(j, j);
      for (int k = 0; k < j; ++k) dj -= L[j][k] * L[j][k] * d[k];
      if (!(dj > 0.0) || !std::isfinite(dj)) return false;
      d[j] = dj;
      inv_d[j] = 1.0 / dj;
      for (int i = j + 1; i < n; ++i) {
        double t = A(i, j);
        for (int k = 0; k < j; ++k) t -= L[i][k] * L[j][k] * d[k];
        L[i][j] = t * inv_d[j];
      }
    }
    return true;
  }
};

}  // namespace impedance_transfer
