// Box-constrained QP  min_x 0.5 x'Hx + g'x  s.t. lo <= x <= hi  by projected
// Newton (Bertsekas 1982), as in control-limited DDP (Tassa, Mansard, Todorov,
// ICRA 2014). Fixed size, no allocation: the free-set Hessian is factored as a
// masked n x n matrix (H on free rows/columns, identity on clamped ones), so
// the same factor gives the feedback gains with the clamped rows zero. Each
// call first tries the active set of the previous call on the same workspace
// (the same time step one ILQG iteration earlier), which near convergence is
// almost always right and costs one factorisation.
#pragma once

#include <array>

#include "impedance_transfer/plant.hpp"
#include "impedance_transfer/small_cholesky.hpp"

namespace impedance_transfer {

struct BoxQpSettings {
  int max_iterations = 50;
  double min_step = 1e-12;      // projected line search: smallest step
  double armijo = 0.1;          // sufficient decrease of the projected line search
  double gradient_tolerance = 1e-13;  // relative norm of the free gradient
};

template <int n>
struct BoxQpWorkspace {
  SmallCholesky<n> llt;  // factor of H on the free set (masked)
  Vec<double, n> free = Vec<double, n>::Ones();  // 1 where the variable is free, 0 where clamped
  // Active set of the last solution: -1 at the lower bound, +1 at the upper,
  // 0 free. The next call (next ILQG iteration, same time step) tries it first.
  std::array<int, n> side{};
  bool factored = false;
  int iterations = 0;      // projected-Newton iterations (0: the active-set guess held)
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

// Solves in place from the warm start x. Returns false when H restricted to
// the free set is not positive definite (the caller regularises and retries).
template <int n>
IT_INLINE bool box_qp(const Mat<double, n, n>& H, const Vec<double, n>& g, const Vec<double, n>& lo,
            const Vec<double, n>& hi, Vec<double, n>* x_io, BoxQpWorkspace<n>* ws,
            const BoxQpSettings& s = BoxQpSettings{}) {
  using box_qp_detail::clamped_set;
  using box_qp_detail::masked;
  Vec<double, n>& x = *x_io;
  // Fast path: guess the active set of the previous solve (all free at first),
  // solve the equality-constrained QP on it and accept it if it satisfies the
  // KKT conditions (free variables strictly inside, clamped ones pushed
  // outward): for a strictly convex QP that is the solution.
  {
    Vec<double, n> xg, free;
    bool all_free = true;
    for (int k = 0; k < n; ++k) {
      free[k] = ws->side[k] == 0 ? 1.0 : 0.0;
      xg[k] = ws->side[k] < 0 ? lo[k] : (ws->side[k] > 0 ? hi[k] : 0.0);
      all_free = all_free && ws->side[k] == 0;
    }
    if (all_free ? ws->llt.compute(H) : ws->llt.compute(masked<n>(H, free))) {
      // H_ff x_f = -(g + H x_c)_f; the masked factor leaves clamped rows at 0.
      Vec<double, n> rhs = -(g + H * xg).cwiseProduct(free);
      ws->llt.template solve_in_place<1>(&rhs);
      xg += rhs;
      const Vec<double, n> grad = g + H * xg;
      bool kkt = true;
      for (int k = 0; k < n && kkt; ++k) {
        if (ws->side[k] == 0) kkt = xg[k] > lo[k] && xg[k] < hi[k];
        else kkt = ws->side[k] < 0 ? grad[k] > 0 : grad[k] < 0;
      }
      if (kkt) {
        x = xg;
        ws->free = free;
        ws->factored = true;
        ws->iterations = 0;
        return true;
      }
    }
  }
  x = x.cwiseMax(lo).cwiseMin(hi);
  auto value = [&](const Vec<double, n>& y) { return g.dot(y) + 0.5 * y.dot(H * y); };
  double f = value(x);
  ws->factored = false;
  Vec<double, n> free_prev = Vec<double, n>::Constant(-1.0);
  const double gscale = 1.0 + g.norm();
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const Vec<double, n> grad = g + H * x;
    const Vec<double, n> free = clamped_set<n>(x, grad, lo, hi);
    if (free.sum() == 0.0) break;  // every variable at a bound pushing outward
    if (!ws->factored || free != free_prev) {
      if (!ws->llt.compute(masked<n>(H, free))) return false;
      ws->factored = true;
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
  if (ws->free.sum() > 0.0 && (!ws->factored || ws->free != free_prev)) {
    if (!ws->llt.compute(masked<n>(H, ws->free))) return false;
    ws->factored = true;
  }
  for (int k = 0; k < n; ++k)
    ws->side[k] = ws->free[k] != 0.0 ? 0 : (x[k] <= lo[k] ? -1 : 1);
  return true;
}

}  // namespace impedance_transfer
