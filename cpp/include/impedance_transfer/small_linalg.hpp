// Dense factorisations of small fixed-size matrices (n <= 6 here: P joints,
// S commands, NF features): LU with partial pivoting and the symmetric
// eigen-decomposition by cyclic Jacobi rotations.
//
// Eigen's PartialPivLU, LDLT and SelfAdjointEigenSolver are written for any
// size: each fixed-size instantiation brings in blocked kernels, Householder
// tridiagonalisation and triangular solvers for matrix right-hand sides. Over
// the registry's plants that code took a large share of the extension's
// compile time, for matrices of two to six rows whose loops these few lines
// cover. Jacobi is also the more accurate method for small symmetric matrices
// (eigenvalues to high relative accuracy; Demmel & Veselic 1992).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace impedance_transfer {

// A = P' L U (unit lower L, upper U, row permutation P), Doolittle with
// partial pivoting. A zero pivot leaves its column as it is: the determinant
// is then 0 and solve() must not be used.
template <int n>
struct SmallLU {
  double LU[n][n] = {};
  int perm[n] = {};  // row i of P A is row perm[i] of A
  double det = 0.0;

  bool compute(const Eigen::Matrix<double, n, n>& A) {
    double sign = 1.0;
    for (int i = 0; i < n; ++i) {
      perm[i] = i;
      for (int j = 0; j < n; ++j) LU[i][j] = A(i, j);
    }
    for (int k = 0; k < n; ++k) {
      int p = k;
      for (int i = k + 1; i < n; ++i)
        if (std::abs(LU[i][k]) > std::abs(LU[p][k])) p = i;
      if (p != k) {
        for (int j = 0; j < n; ++j) std::swap(LU[p][j], LU[k][j]);
        std::swap(perm[p], perm[k]);
        sign = -sign;
      }
      if (LU[k][k] == 0.0) continue;
      const double inv = 1.0 / LU[k][k];
      for (int i = k + 1; i < n; ++i) {
        LU[i][k] *= inv;
        for (int j = k + 1; j < n; ++j) LU[i][j] -= LU[i][k] * LU[k][j];
      }
    }
    det = sign;
    for (int k = 0; k < n; ++k) det *= LU[k][k];
    return det != 0.0 && std::isfinite(det);
  }

  // Solves A X = B (m right-hand sides).
  template <int m>
  Eigen::Matrix<double, n, m> solve(const Eigen::Matrix<double, n, m>& B) const {
    Eigen::Matrix<double, n, m> X;
    for (int c = 0; c < m; ++c) {
      double x[n];
      for (int i = 0; i < n; ++i) {
        double t = B(perm[i], c);
        for (int k = 0; k < i; ++k) t -= LU[i][k] * x[k];
        x[i] = t;
      }
      for (int i = n - 1; i >= 0; --i) {
        double t = x[i];
        for (int k = i + 1; k < n; ++k) t -= LU[i][k] * x[k];
        x[i] = t / LU[i][i];
      }
      for (int i = 0; i < n; ++i) X(i, c) = x[i];
    }
    return X;
  }
};

// Eigen-decomposition A = V diag(values) V' of the symmetric part of A by
// cyclic Jacobi rotations (Rutishauser's update). Eigenvalues ascending,
// eigenvectors in the columns of V. Each sweep annihilates every off-diagonal
// entry once; convergence is quadratic, about 4 to 8 sweeps for n = 6.
template <int n>
struct SymmetricEigen {
  Eigen::Matrix<double, n, 1> values;
  Eigen::Matrix<double, n, n> vectors;
  int sweeps = 0;

  static constexpr int kMaxSweeps = 50;  // bounded: reached only on non-finite input

  // False (values NaN) for a non-finite A or no convergence in kMaxSweeps.
  bool compute(const Eigen::Matrix<double, n, n>& A) {
    double a[n][n], v[n][n];
    double scale = 0.0;
    bool finite = true;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        a[i][j] = 0.5 * A(i, j) + 0.5 * A(j, i);  // no overflow near the largest double
        v[i][j] = i == j ? 1.0 : 0.0;
        finite = finite && std::isfinite(a[i][j]);
        scale = std::max(scale, std::abs(a[i][j]));
      }
    sweeps = 0;
    if (!finite) {
      values.setConstant(std::numeric_limits<double>::quiet_NaN());
      vectors.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    bool converged = n == 1 || scale == 0.0;
    // Work on A / max|a_ij| so that the sums of squares below cannot overflow.
    if (scale > 0.0)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a[i][j] /= scale;
    for (; !converged && sweeps < kMaxSweeps; ++sweeps) {
      double off = 0.0, diag = 0.0;
      for (int i = 0; i < n; ++i) {
        diag += a[i][i] * a[i][i];
        for (int j = i + 1; j < n; ++j) off += a[i][j] * a[i][j];
      }
      // Off-diagonal mass at the rounding level of the whole matrix.
      if (!(off > 1e-32 * (diag + 2.0 * off))) {
        converged = true;
        break;
      }
      for (int p = 0; p < n - 1; ++p)
        for (int q = p + 1; q < n; ++q) {
          const double apq = a[p][q];
          if (apq == 0.0) continue;
          // Rotation angle: t = tan(phi) of the smaller root of
          // t^2 + 2 theta t - 1 = 0, theta = (a_qq - a_pp) / (2 a_pq).
          const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
          const double t =
              std::abs(theta) > 1e150
                  ? 0.5 / theta
                  : (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
          const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c, tau = s / (1.0 + c);
          a[p][p] -= t * apq;
          a[q][q] += t * apq;
          a[p][q] = a[q][p] = 0.0;
          for (int r = 0; r < n; ++r) {
            if (r != p && r != q) {
              const double g = a[r][p], h = a[r][q];
              a[r][p] = a[p][r] = g - s * (h + g * tau);
              a[r][q] = a[q][r] = h + s * (g - h * tau);
            }
            const double g = v[r][p], h = v[r][q];
            v[r][p] = g - s * (h + g * tau);
            v[r][q] = h + s * (g - h * tau);
          }
        }
    }
    // Ascending order (selection sort: n is small).
    int order[n];
    for (int i = 0; i < n; ++i) order[i] = i;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (a[order[j]][order[j]] < a[order[i]][order[i]]) std::swap(order[i], order[j]);
    for (int i = 0; i < n; ++i) {
      values[i] = a[order[i]][order[i]] * scale;
      for (int r = 0; r < n; ++r) vectors(r, i) = v[r][order[i]];
    }
    if (!converged) values.setConstant(std::numeric_limits<double>::quiet_NaN());
    return converged;
  }

  // The smallest eigenvalue of the symmetric part of A (NaN if not finite).
  static double smallest(const Eigen::Matrix<double, n, n>& A) {
    SymmetricEigen e;
    e.compute(A);
    return e.values[0];
  }
};

}  // namespace impedance_transfer
