// Smallest eigenvalue of a small fixed-size symmetric positive semidefinite
// matrix G, by Laguerre's iteration on its characteristic polynomial
// p(x) = det(G - x I) from x = 0.
//
// p has only real roots (the eigenvalues mu_1 <= ... <= mu_n), and from below
// the smallest one Laguerre's step never overshoots it and converges to it
// monotonically, cubically for a simple root (Parlett, "Laguerre's method
// applied to the matrix eigenvalue problem", Math. Comp. 1964). The step needs
//   g = -p'/p = sum 1/(mu_i - x) = tr R,   h = g^2 - p''/p = sum 1/(mu_i - x)^2 = |R|_F^2
// with R = (G - x I)^-1, both from one L D L' factor (small_cholesky.hpp), and
// the factor's success certifies x < mu_1. The tracker needs only sigma_min^2
// of its Gram matrix at every control period, where a full tridiagonal QR of a
// 5 x 5 matrix (Eigen's SelfAdjointEigenSolver) costs about 1.3 us.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "impedance_transfer/small_cholesky.hpp"

namespace impedance_transfer {

// mu_1 of a symmetric PSD G (lower triangle read). 0 where G is singular to
// working precision, NaN where G is not finite. At most `max_iterations`
// Laguerre steps: typically three to five from x = 0, also for a double or
// triple mu_1, up to about a dozen where mu_1 and mu_2 form a close pair
// (cpp/tests/test_small_eigen.cpp); `iterations` returns the number taken.
// The error is of the order of the rounding in G, eps |G|, as for a QR
// eigen-solver, and at most about 1e-10 mu_1 at a close pair.
template <int n>
double smallest_eigenvalue_psd(const Mat<double, n, n>& G, int max_iterations = 40,
                               int* iterations = nullptr) {
  if (iterations) *iterations = 0;
  if (!G.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  SmallCholesky<n> f;
  if (!f.compute(G)) return 0.0;  // not positive definite: mu_1 <= 0 to working precision
  Mat<double, n, n> shifted = G;
  auto factor_at = [&](double x) {
    for (int i = 0; i < n; ++i) shifted(i, i) = G(i, i) - x;
    return f.compute(shifted);
  };
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, G(i, i));  // >= |G| / n
  double x = 0.0;
  bool multiple = true;  // multiplicity-corrected step (off for one step after an overshoot)
  for (int it = 0; it < max_iterations; ++it) {
    if (iterations) *iterations = it + 1;
    // W = L^-1 (unit lower triangular), R = W' D^-1 W = (G - x I)^-1.
    double W[n][n] = {};
    for (int j = 0; j < n; ++j) {
      W[j][j] = 1.0;
      for (int i = j + 1; i < n; ++i) {
        double t = 0.0;
        for (int k = j; k < i; ++k) t -= f.L[i][k] * W[k][j];
        W[i][j] = t;
      }
    }
    double g = 0.0, h = 0.0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b <= a; ++b) {
        double r = 0.0;
        for (int j = a; j < n; ++j) r += W[j][a] * W[j][b] * f.inv_d[j];
        g += a == b ? r : 0.0;
        h += (a == b ? 1.0 : 2.0) * r * r;
      }
    const double spread = std::max(n * h - g * g, 0.0);
    // Plain Laguerre converges only linearly to a root of multiplicity m > 1
    // (two like joints give close or double eigenvalues). Near such a root
    // g^2 / h tends to m from above, and the step with m in place of 1 is exact
    // there; it may overshoot a close pair of simple roots, which the factor
    // at its end detects (then most of the step, or the plain step from x).
    const double m =
        multiple ? std::min(std::max(std::floor(g * g / h), 1.0), static_cast<double>(n)) : 1.0;
    const double step = n / (g + std::sqrt((n - m) / m * spread));
    if (!(step > 0.0) || !std::isfinite(step)) return x;
    const double next = x + step;
    // Converged: a step's error is third order in its length, or the step is
    // at the level of the rounding in G.
    if (step <= 1e-10 * next + 1e-15 * scale) return next;
    if (factor_at(next)) {
      x = next;
      multiple = true;
      continue;
    }
    if (m == 1.0) {
      // G - next I is not positive definite to working precision. The plain
      // step never overshoots, and its rounding is small unless next is within
      // rounding of mu_1 (it is exact for n = 2): it landed on the root.
      return next;
    }
    // The corrected step ended on or past mu_1: on it (within 1e-11) where
    // G - x I is positive definite just short of its end (a multiple root
    // hit exactly), past it otherwise.
    const double tol = 1e-11 * next + 1e-15 * scale;
    if (factor_at(next - tol)) return next;
    // Past a close pair by about half its gap: most of the step is still
    // short of mu_1 while x is far from the pair compared with its gap.
    bool moved = false;
    for (const double fraction : {0.99, 0.9}) {
      if (factor_at(x + fraction * step)) {
        x += fraction * step;
        moved = true;
        break;
      }
    }
    if (moved) continue;
    multiple = false;
    if (!factor_at(x)) return x;
  }
  return x;
}

}  // namespace impedance_transfer
