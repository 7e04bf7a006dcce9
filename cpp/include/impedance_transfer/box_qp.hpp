// Box-constrained QP  min_x 0.5 x'Hx + g'x  s.t. lo <= x <= hi  by projected
// Newton (Bertsekas 1982), as in control-limited DDP (Tassa, Mansard, Todorov,
// ICRA 2014). Fixed size, no allocation: the free-set Hessian is factored as a
// masked n x n matrix (H on free rows/columns, identity on clamped ones), so
// the same factor gives the feedback gains with the clamped rows zero. Each
// call first runs a few primal-dual active-set steps from the active set of
// the previous call on the same workspace (the same time step one ILQG
// iteration earlier), which near convergence is almost always right at once
// and costs one factorisation; projected Newton decides where they do not.
#pragma once

#include <array>

#include "impedance_transfer/inline.hpp"
#include "impedance_transfer/plant.hpp"
#include "impedance_transfer/small_cholesky.hpp"

namespace impedance_transfer {

struct BoxQpSettings {
  int max_iterations = 50;
  double min_step = 1e-12;            // projected line search: smallest step
  double armijo = 0.1;                // sufficient decrease of the projected line search
  double gradient_tolerance = 1e-13;  // relative norm of the free gradient
};

template <int n>
struct BoxQpWorkspace {
  SmallCholesky<n> llt;                          // factor of H on the free set (masked)
  Vec<double, n> free = Vec<double, n>::Ones();  // 1 where the variable is free, 0 where clamped
  // Active set of the last solution: -1 at the lower bound, +1 at the upper,
  // 0 free. The next call (next ILQG iteration, same time step) tries it first.
  std::array<int, n> side{};
  int attempts =
      0;  // active-set attempts of the fast path (1: the guess held; 0: Newton solved it)
  int iterations = 0;  // projected-Newton iterations (0: the fast path solved it)
  void reset() { side.fill(0); }
};

namespace box_qp_detail {
template <int n>
Mat<double, n, n> masked(const Mat<double, n, n>& H, const Vec<double, n>& free) {
  Mat<double, n, n> M;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = H(i, j) * free[i] * free[j];
  for (int i = 0; i < n; ++i)
    if (free[i] == 0.0) M(i, i) = 1.0;
  return M;
}
template <int n>
Vec<double, n> clamped_set(const Vec<double, n>& x, const Vec<double, n>& grad,
                           const Vec<double, n>& lo, const Vec<double, n>& hi) {
  Vec<double, n> free;
  for (int k = 0; k < n; ++k) {
    const bool c = (x[k] <= lo[k] && grad[k] > 0) || (x[k] >= hi[k] && grad[k] < 0);
    free[k] = c ? 0.0 : 1.0;
  }
  return free;
}
}  // namespace box_qp_detail

// Fast path, a primal-dual active-set method (Hintermueller, Ito & Kunisch,
// SIAM J. Optim. 2002): starts from the active set of the previous solve on
// this workspace (all free at first), solves the equality-constrained QP on
// it and accepts it if it satisfies the KKT conditions (free variables inside
// the box, clamped ones pushed outward): for a strictly convex QP that is the
// solution. Otherwise it clamps the free variables that left the box at the
// bound they crossed, frees the clamped ones pulled inward, and tries again,
// at most `attempts` times (it can cycle on general H). False when that runs
// out or a free-set Hessian is not positive definite (then box_qp_newton
// decides). Plain arrays so that an inlining caller keeps them in registers, and
// always inlined for it (inline.hpp).
template <int n>
IT_ALWAYS_INLINE bool box_qp_guess(const double (&H)[n][n], const double (&g)[n],
                                   const double (&lo)[n], const double (&hi)[n], double (&x)[n],
                                   BoxQpWorkspace<n>* ws, int attempts = n + 2) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    double xg[n], M[n][n];
    bool fr[n];
    for (int k = 0; k < n; ++k) {
      fr[k] = ws->side[k] == 0;
      xg[k] = ws->side[k] < 0 ? lo[k] : (ws->side[k] > 0 ? hi[k] : 0.0);
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M[i][j] = fr[i] && fr[j] ? H[i][j] : (i == j ? 1.0 : 0.0);
    if (!ws->llt.compute(M)) return false;
    // H_ff x_f = -(g + H x_c)_f; the masked factor leaves clamped rows at 0.
    double r[n];
    for (int i = 0; i < n; ++i) {
      double s = g[i];
      for (int j = 0; j < n; ++j) s += H[i][j] * xg[j];
      r[i] = fr[i] ? -s : 0.0;
    }
    ws->llt.solve_in_place(r);
    for (int i = 0; i < n; ++i) xg[i] += r[i];
    bool kkt = true;
    std::array<int, n> next = ws->side;
    for (int k = 0; k < n; ++k) {
      if (fr[k]) {
        if (!(xg[k] > lo[k]))
          next[k] = -1;
        else if (!(xg[k] < hi[k]))
          next[k] = 1;
        else
          continue;
      } else {
        double grad = g[k];
        for (int j = 0; j < n; ++j) grad += H[k][j] * xg[j];
        if (ws->side[k] < 0 ? grad > 0 : grad < 0) continue;
        next[k] = 0;
      }
      kkt = false;
    }
    if (kkt) {
      for (int k = 0; k < n; ++k) {
        x[k] = xg[k];
        ws->free[k] = fr[k] ? 1.0 : 0.0;
      }
      ws->attempts = attempt + 1;
      ws->iterations = 0;
      return true;
    }
    ws->side = next;
  }
  return false;
}

// Projected Newton from the warm start x (clamped into the box first); also
// records the solution's active set for the next box_qp_guess. Returns false
// when H restricted to the free set is not positive definite.
template <int n>
bool box_qp_newton(const Mat<double, n, n>& H, const Vec<double, n>& g, const Vec<double, n>& lo,
                   const Vec<double, n>& hi, Vec<double, n>* x_io, BoxQpWorkspace<n>* ws,
                   const BoxQpSettings& s = BoxQpSettings{}) {
  using box_qp_detail::clamped_set;
  using box_qp_detail::masked;
  Vec<double, n>& x = *x_io;
  ws->attempts = 0;
  x = x.cwiseMax(lo).cwiseMin(hi);
  auto value = [&](const Vec<double, n>& y) { return g.dot(y) + 0.5 * y.dot(H * y); };
  double f = value(x);
  bool factored = false;  // ws->llt holds the factor of the free set free_prev
  Vec<double, n> free_prev = Vec<double, n>::Constant(-1.0);
  const double gscale = 1.0 + g.norm();
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const Vec<double, n> grad = g + H * x;
    const Vec<double, n> free = clamped_set<n>(x, grad, lo, hi);
    if (free.sum() == 0.0) break;  // every variable at a bound pushing outward
    if (!factored || free != free_prev) {
      if (!ws->llt.compute(masked<n>(H, free))) return false;
      factored = true;
      free_prev = free;
    }
    if (grad.cwiseProduct(free).norm() <= s.gradient_tolerance * gscale) break;
    // Newton point on the free subspace with the clamped variables held.
    const Vec<double, n> x_clamped = x.cwiseProduct(Vec<double, n>::Ones() - free);
    const Vec<double, n> g_free = (g + H * x_clamped).cwiseProduct(free);
    const Vec<double, n> search = (-ws->llt.template solve<1>(g_free) - x).cwiseProduct(free);
    const double sdotg = search.dot(grad);
    if (!(sdotg < 0)) break;  // no descent direction left (round-off level)
    double step = 1.0;
    Vec<double, n> xc;
    double fc = f;
    bool found = false;
    while (step >= s.min_step) {
      xc = (x + step * search).cwiseMax(lo).cwiseMin(hi);
      fc = value(xc);
      if ((fc - f) / (step * sdotg) > s.armijo) {
        found = true;
        break;
      }
      step *= 0.6;
    }
    if (!found) break;
    x = xc;
    f = fc;
  }
  ws->iterations = it;
  // Factor at the final active set: the gains need exactly this free set.
  const Vec<double, n> grad = g + H * x;
  ws->free = clamped_set<n>(x, grad, lo, hi);
  if (ws->free.sum() > 0.0 && (!factored || ws->free != free_prev)) {
    if (!ws->llt.compute(masked<n>(H, ws->free))) return false;
  }
  for (int k = 0; k < n; ++k) ws->side[k] = ws->free[k] != 0.0 ? 0 : (x[k] <= lo[k] ? -1 : 1);
  return true;
}

// Solves in place from the warm start x: the active-set guess, else projected
// Newton. Returns false when H restricted to the free set is not positive
// definite (the caller regularises and retries).
template <int n>
bool box_qp(const Mat<double, n, n>& H, const Vec<double, n>& g, const Vec<double, n>& lo,
            const Vec<double, n>& hi, Vec<double, n>* x_io, BoxQpWorkspace<n>* ws,
            const BoxQpSettings& s = BoxQpSettings{}) {
  double Ha[n][n], ga[n], la[n], ha[n], xa[n];
  for (int i = 0; i < n; ++i) {
    ga[i] = g[i];
    la[i] = lo[i];
    ha[i] = hi[i];
    for (int j = 0; j < n; ++j) Ha[i][j] = H(i, j);
  }
  if (box_qp_guess<n>(Ha, ga, la, ha, xa, ws)) {
    for (int i = 0; i < n; ++i) (*x_io)[i] = xa[i];
    return true;
  }
  return box_qp_newton<n>(H, g, lo, hi, x_io, ws, s);
}

}  // namespace impedance_transfer
