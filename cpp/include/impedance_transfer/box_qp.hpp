// Box-constrained QP  min_x 0.5 x'Hx + g'x  s.t. lo <= x <= hi  by projected
// Newton (Bertsekas 1982), as in control-limited DDP (Tassa, Mansard, Todorov,
// ICRA 2014). Fixed size, no allocation: the free-set Hessian is factored as a
// masked n x n matrix (H on free rows/columns, identity on clamped ones), so
// the same factor gives the feedback gains with the clamped rows zero.
#pragma once

#include <Eigen/Cholesky>

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

struct BoxQpSettings {
  int max_iterations = 50;
  double min_step = 1e-12;      // projected line search: smallest step
  double armijo = 0.1;          // sufficient decrease of the projected line search
  double gradient_tolerance = 1e-13;  // relative norm of the free gradient
};

template <int n>
struct BoxQpWorkspace {
  Eigen::LLT<Mat<double, n, n>> llt;
  Vec<double, n> free;  // 1 where the variable is free, 0 where clamped
  bool factored = false;
  int iterations = 0;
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
bool box_qp(const Mat<double, n, n>& H, const Vec<double, n>& g, const Vec<double, n>& lo,
            const Vec<double, n>& hi, Vec<double, n>* x_io, BoxQpWorkspace<n>* ws,
            const BoxQpSettings& s = BoxQpSettings{}) {
  using box_qp_detail::clamped_set;
  using box_qp_detail::masked;
  Vec<double, n>& x = *x_io;
  // Fast path: the unconstrained Newton point is strictly inside the box.
  ws->llt.compute(H);
  if (ws->llt.info() == Eigen::Success) {
    const Vec<double, n> xn = -ws->llt.solve(g);
    if (((xn - lo).array() > 0).all() && ((hi - xn).array() > 0).all()) {
      x = xn;
      ws->free.setOnes();
      ws->factored = true;
      ws->iterations = 0;
      return true;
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
      ws->llt.compute(masked<n>(H, free));
      if (ws->llt.info() != Eigen::Success) return false;
      ws->factored = true;
      free_prev = free;
    }
    if (grad.cwiseProduct(free).norm() <= s.gradient_tolerance * gscale) break;
    // Newton point on the free subspace with the clamped variables held.
    const Vec<double, n> x_clamped = x.cwiseProduct(Vec<double, n>::Ones() - free);
    const Vec<double, n> g_free = (g + H * x_clamped).cwiseProduct(free);
    const Vec<double, n> search = (-ws->llt.solve(g_free) - x).cwiseProduct(free);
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
    ws->llt.compute(masked<n>(H, ws->free));
    if (ws->llt.info() != Eigen::Success) return false;
    ws->factored = true;
  }
  return true;
}

}  // namespace impedance_transfer
