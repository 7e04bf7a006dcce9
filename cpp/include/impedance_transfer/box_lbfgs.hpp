// Projected L-BFGS for  min f(x)  s.t.  lo <= x <= hi,  for objectives whose
// value and gradient are expensive and stateful (each trial point becomes the
// objective's current point until it is rejected): ILQG's direct minimisation
// of the expected cost (ilqg.hpp, minimise_phi).
//
// The search direction is the two-loop recursion (Nocedal 1980) on the
// variables not held at a bound, held meaning at a bound with the gradient
// pointing out of the box (Bertsekas 1982); the step is a backtracking search
// along the projected path x(alpha) = clamp(x + alpha d) with the Armijo test
// on g . (x(alpha) - x). Without curvature pairs, or when the recursion gives
// no descent, the step is steepest descent scaled to at most first_step.
// Converged: || x - clamp(x - g) ||_inf <= gradient_tolerance; there is no
// test on the change of f, which near the minimum falls below any sensible
// tolerance long before the gradient does. Not templated, so it compiles once
// per translation unit whatever the problem's sizes.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace impedance_transfer {

struct BoxLbfgsSettings {
  int max_iterations = 100;
  double gradient_tolerance = 1e-9;  // projected gradient inf-norm
  double armijo = 1e-4;              // sufficient decrease along the projected path
  double step_factor = 0.5;          // backtracking factor
  int search_steps = 30;             // trials per iteration
  int memory = 10;                   // curvature pairs kept
  double first_step = 0.1;           // largest move of a steepest-descent step
};

enum class BoxLbfgsStatus {
  Converged = 0,      // projected gradient below tolerance
  MaxIterations = 1,  // iteration budget spent
  Stalled = 2,        // not even a short steepest-descent step lowers f
};

// The objective. trial() makes x the current point and returns false where f is
// not defined there; accept() keeps the trial, reject() restores the point
// before it. gradient() is at the current (accepted) point.
class BoxLbfgsObjective {
 public:
  virtual ~BoxLbfgsObjective() = default;
  virtual bool trial(const std::vector<double>& x, double* f) = 0;
  virtual void accept() = 0;
  virtual void reject() = 0;
  virtual void gradient(std::vector<double>* g) = 0;
  // One iteration done: f after it, the projected gradient at its start and the
  // step taken (0 if none).
  virtual void record(double f, double projected_gradient, double alpha) {}
};

// Minimises from x (inside the box) with value f at x; x, f end at the last
// accepted point. *iterations counts on from its value, up to s.max_iterations.
inline BoxLbfgsStatus box_lbfgs(BoxLbfgsObjective& obj, std::vector<double>* xp, double* fp,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                const BoxLbfgsSettings& s, int* iterations) {
  std::vector<double>& x = *xp;
  double& f = *fp;
  const int n = static_cast<int>(x.size());
  std::vector<double> g(n), d(n), xt(n), gt(n), a;
  std::vector<std::vector<double>> S, Y;  // curvature pairs, oldest first
  std::vector<double> rho;
  obj.gradient(&g);
  auto clamp = [&](int i, double v) { return std::min(hi[i], std::max(lo[i], v)); };
  while (*iterations < s.max_iterations) {
    ++*iterations;
    double pg = 0.0;
    for (int i = 0; i < n; ++i) pg = std::max(pg, std::abs(x[i] - clamp(i, x[i] - g[i])));
    if (pg <= s.gradient_tolerance) {
      obj.record(f, pg, 0.0);
      return BoxLbfgsStatus::Converged;
    }
    auto held = [&](int i) {
      return (x[i] <= lo[i] && g[i] > 0.0) || (x[i] >= hi[i] && g[i] < 0.0);
    };
    auto dot = [&](const std::vector<double>& u, const std::vector<double>& v) {
      double r = 0.0;
      for (int i = 0; i < n; ++i)
        if (!held(i)) r += u[i] * v[i];
      return r;
    };
    // d = -H g on the free variables, H the L-BFGS inverse Hessian.
    for (int i = 0; i < n; ++i) d[i] = held(i) ? 0.0 : -g[i];
    const int mem = static_cast<int>(S.size());
    a.assign(mem, 0.0);
    for (int j = mem - 1; j >= 0; --j) {
      a[j] = rho[j] * dot(S[j], d);
      for (int i = 0; i < n; ++i)
        if (!held(i)) d[i] -= a[j] * Y[j][i];
    }
    if (mem > 0) {
      const double gamma = 1.0 / (rho[mem - 1] * dot(Y[mem - 1], Y[mem - 1]));
      for (int i = 0; i < n; ++i) d[i] *= gamma;
    }
    for (int j = 0; j < mem; ++j) {
      const double b = rho[j] * dot(Y[j], d);
      for (int i = 0; i < n; ++i)
        if (!held(i)) d[i] += (a[j] - b) * S[j][i];
    }
    // No move out of the box from a bound, so that the projected path starts along d.
    double slope = 0.0;
    for (int i = 0; i < n; ++i) {
      if ((x[i] <= lo[i] && d[i] < 0.0) || (x[i] >= hi[i] && d[i] > 0.0)) d[i] = 0.0;
      slope += g[i] * d[i];
    }
    const bool steepest = mem == 0 || !(slope < 0.0) || !std::isfinite(slope);
    if (steepest) {
      S.clear(), Y.clear(), rho.clear();
      double dmax = 0.0;
      for (int i = 0; i < n; ++i) {
        d[i] = held(i) ? 0.0 : -g[i];
        dmax = std::max(dmax, std::abs(d[i]));
      }
      const double scale = std::min(1.0, s.first_step / dmax);
      for (int i = 0; i < n; ++i) d[i] *= scale;
    }
    // Below this f cannot resolve a decrease: such a step is taken if f does not rise
    // beyond it, and the gradient test decides convergence.
    const double roundoff = 16.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(f));
    bool accepted = false;
    double alpha = 1.0, ft = f;
    for (int ls = 0; ls < s.search_steps; ++ls, alpha *= s.step_factor) {
      double dec = 0.0;  // g . (x(alpha) - x)
      for (int i = 0; i < n; ++i) {
        xt[i] = clamp(i, x[i] + alpha * d[i]);
        dec += g[i] * (xt[i] - x[i]);
      }
      if (obj.trial(xt, &ft) && std::isfinite(ft) &&
          ((dec < 0.0 && ft <= f + s.armijo * dec) ||
           (std::abs(dec) <= roundoff && ft <= f + roundoff))) {
        accepted = true;
        break;
      }
      obj.reject();
    }
    if (!accepted) {
      obj.record(f, pg, 0.0);
      if (steepest) return BoxLbfgsStatus::Stalled;
      S.clear(), Y.clear(), rho.clear();  // the memory misled: steepest descent next
      continue;
    }
    obj.accept();
    f = ft;
    obj.record(f, pg, alpha);
    obj.gradient(&gt);
    std::vector<double> sv(n), yv(n);
    double sy = 0.0, ss = 0.0, yy = 0.0;
    for (int i = 0; i < n; ++i) {
      sv[i] = xt[i] - x[i];
      yv[i] = gt[i] - g[i];
      sy += sv[i] * yv[i];
      ss += sv[i] * sv[i];
      yy += yv[i] * yv[i];
    }
    if (sy > 1e-12 * std::sqrt(ss * yy)) {  // keeps the inverse Hessian positive definite
      if (static_cast<int>(S.size()) == s.memory) {
        S.erase(S.begin()), Y.erase(Y.begin()), rho.erase(rho.begin());
      }
      S.push_back(std::move(sv)), Y.push_back(std::move(yv)), rho.push_back(1.0 / sy);
    }
    x.swap(xt);
    g.swap(gt);
  }
  return BoxLbfgsStatus::MaxIterations;
}

}  // namespace impedance_transfer
