// Iterative LQG (Li & Todorov 2005; Todorov & Li 2005), the forward optimal
// control of Sec. III-B.3, with
//   - control box limits by a projected-Newton box QP in the backward pass
//     and zeroed clamped rows of the feedback gain (Tassa et al. 2014),
//   - Levenberg-Marquardt regularisation mu I on Q_uu with the adaptive
//     schedule of Tassa et al. 2012; the cap mu_max bounds mu, it does not
//     stop the solver (docs/models.md),
//   - backtracking line search on the actual vs predicted decrease; in iLQR
//     mode, after a full step that beat its prediction, one longer step
//     along it from a quadratic fit of J(alpha) (try_extension),
//   - optional second-order dynamics terms V_x . F_zz (full DDP),
//   - control-multiplicative (signal-dependent) noise
//       u_noisy = u + diag(sigma_add + sigma_mult .* u) eps,  eps ~ N(0, I):
//     the expected cost of the closed-loop policy to second order is
//       Phi(U; W) = J(U) + sum_t sum_k W_tk (a_k + m_k u_tk)^2,
//     W_t = 0.5 diag(Q_uu,t) from the value function of the policy at the
//     nominal U (add_noise). The solution is a fixed point (Todorov & Li
//     2005): U optimal for Phi(.; W) with W = W(U). The weights are frozen
//     while the nominal is optimised for them (a fixed objective: line search
//     and convergence tests compare values of one function) and then moved
//     towards W(U) with a relaxation (update_noise_weights); converged means
//     the projected gradient of Phi(.; W(U)) at U is below tolerance. With
//     minimise_expected_cost the solve goes on from there to a stationary
//     point of Phi(U) = Phi(U; W(U)) itself, W's dependence on U included
//     (minimise_phi). Zero noise = iLQR/DDP, untouched by all of this.
//
// Time convention: x_{t+1} = F(x_t, u_t), t = 0..N-1, running costs on
// (x_t, u_t), terminal cost on x_N (cost.hpp).
//
// Exact derivatives: the model's closed form where it has one, else
// forward-mode AD on its templated step; the quadratic cost bases are folded
// once per solve (cost.hpp). The backward step is riccati.hpp's, on plain
// arrays; all per-step storage is fixed-size, in a workspace sized once per
// horizon.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "impedance_transfer/box_lbfgs.hpp"
#include "impedance_transfer/box_qp.hpp"
#include "impedance_transfer/cost.hpp"
#include "impedance_transfer/ilqg_models.hpp"
#include "impedance_transfer/inline.hpp"
#include "impedance_transfer/jet2.hpp"
#include "impedance_transfer/parallel.hpp"
#include "impedance_transfer/riccati.hpp"
#include "impedance_transfer/step_derivatives.hpp"

namespace impedance_transfer {

enum class IlqgStatus {
  Converged = 0,      // projected gradient, cost change or predicted decrease below tolerance
  MaxIterations = 1,  // iteration budget spent
  Stalled = 2,        // no acceptable step with mu at its cap for max_stall iterations
  Diverged = 3,       // the initial rollout is not finite
};

inline const char* ilqg_status_name(IlqgStatus s) {
  switch (s) {
    case IlqgStatus::Converged:
      return "converged";
    case IlqgStatus::MaxIterations:
      return "max_iterations";
    case IlqgStatus::Stalled:
      return "stalled";
    case IlqgStatus::Diverged:
      return "diverged";
  }
  return "unknown";
}

struct IlqgSettings {
  int max_iterations = 200;
  // |J_old - J_new| <= tol (1 + |J|) after a full step, or (iLQR) the predicted decrease
  // of the full step below it with mu below mu_min.
  double cost_tolerance = 1e-12;
  double gradient_tolerance = 1e-9;  // || u - clamp(u - dJ/du) ||_inf <= tol
  // Full DDP (true): add V_x . F_zz to Q_xx, Q_ux, Q_uu; iLQR (false): without.
  // Unset (the default): chosen by rule for the model and the cost
  // (uses_second_order below).
  std::optional<bool> second_order;
  double mu_init = 1e-6;   // LM regulariser on Q_uu
  double mu_min = 1e-10;   // below this mu is set to 0
  double mu_max = 1e10;    // cap (bounds mu, does not stop the solver)
  double mu_factor = 1.6;  // schedule factor (Tassa et al. 2012)
  // iLQR: a backward pass that fails at mu >= gauss_newton_mu is retried with the
  // cost's Gauss-Newton Hessian (its residuals' curvature dropped, cost.hpp).
  double gauss_newton_mu = 100.0;
  // iLQR: after a full step that did better than its model predicted, one longer
  // step along the same search direction, alpha <= max_extension; 1 turns it off.
  double max_extension = 8.0;
  int line_search_steps = 12;  // alphas 1, f, f^2, ...
  double line_search_factor = 0.5;
  double armijo = 1e-4;  // accept if actual >= armijo * predicted decrease
  int max_stall = 20;    // rejected iterations at mu_max before Stalled
  int box_qp_iterations = 50;
  // With noise: minimise Phi(U) = J(U) + sum_t W_t(U) . (a + m u_t)^2 with the
  // weights' dependence on U (central differences, 2 N NU backward passes per
  // gradient), from the fixed point on. Off: the fixed point of Todorov & Li.
  bool minimise_expected_cost = false;

  void validate() const {
    if (max_iterations < 0)
      throw InvalidArgument("max_iterations must be >= 0, got " + std::to_string(max_iterations));
    require_nonnegative("cost_tolerance", cost_tolerance);
    require_nonnegative("gradient_tolerance", gradient_tolerance);
    require_nonnegative("mu_init", mu_init);
    require_positive("mu_min", mu_min);
    require_positive("mu_max", mu_max);
    if (!(mu_max >= mu_min))
      throw InvalidArgument("mu_max must be >= mu_min, got " + format_value(mu_max));
    require_nonnegative("gauss_newton_mu", gauss_newton_mu);
    if (!(max_extension >= 1 && std::isfinite(max_extension)))
      throw InvalidArgument("max_extension must be finite and >= 1, got " +
                            format_value(max_extension));
    require_positive("mu_factor", mu_factor);
    if (!(mu_factor > 1))
      throw InvalidArgument("mu_factor must be > 1, got " + format_value(mu_factor));
    if (line_search_steps < 1)
      throw InvalidArgument("line_search_steps must be >= 1, got " +
                            std::to_string(line_search_steps));
    require_positive("line_search_factor", line_search_factor);
    if (!(line_search_factor < 1))
      throw InvalidArgument("line_search_factor must be < 1, got " +
                            format_value(line_search_factor));
    require_nonnegative("armijo", armijo);
    if (max_stall < 1)
      throw InvalidArgument("max_stall must be >= 1, got " + std::to_string(max_stall));
    if (box_qp_iterations < 1)
      throw InvalidArgument("box_qp_iterations must be >= 1, got " +
                            std::to_string(box_qp_iterations));
  }
};

// The mode a solve runs in: IlqgSettings::second_order where set, else by rule.
//  - Constant-inertia models (the one-joint plants, the two-joint ideal VSA):
//    DDP. Their step's second derivatives cover at most eight variables and
//    cost a few steps, and the bilinear stiffness terms of VSAs make DDP cut the
//    iterations 5-10x (bench/README.md).
//  - The arms (a two-link body with a hand): iLQR where the cost puts curvature
//    on every command directly (a command_squared or command_rate_squared basis
//    with a positive weight on each command), DDP otherwise. F_zz costs tens of
//    times A, B there (step_jacobians.hpp), so DDP pays only where Gauss-Newton
//    lacks curvature: with a torque effort alone an antagonist pair's
//    co-contraction is flat in the cost, and iLQR does not converge in
//    thousands of iterations where DDP does in tens to hundreds. An iLQR the
//    rule chose that has not converged in half the iteration budget, and in at
//    least kRuleIlqrIterations, goes on in DDP mode (IlqgSolver::solve): the
//    default converges where DDP does (docs/ilqg-modes.md), and a small budget
//    (a receding-horizon re-solve) stays in the cheap mode.
inline constexpr int kRuleIlqrIterations = 100;

template <class Model, int NX, int NU>
bool uses_second_order(const IlqgSettings& s, const Cost<NX, NU>& cost) {
  if (s.second_order) return *s.second_order;
  if constexpr (!model_has_hand<Model>::value) {
    (void)cost;
    return true;
  } else {
    bool covered[NU] = {};
    for (const CostBasis& b : cost.bases) {
      if (!(b.weight > 0) ||
          (b.kind != BasisKind::CommandSquared && b.kind != BasisKind::CommandRateSquared))
        continue;
      for (int k = 0; k < NU; ++k) covered[k] = covered[k] || b.index < 0 || b.index == k;
    }
    for (int k = 0; k < NU; ++k)
      if (!covered[k]) return true;
    return false;
  }
}

// Control-multiplicative noise: the command applied is
// u + diag(additive + multiplicative .* u) eps, eps ~ N(0, I) (Todorov & Li 2005).
template <int NU>
struct NoiseModel {
  Vec<double, NU> additive = Vec<double, NU>::Zero();
  Vec<double, NU> multiplicative = Vec<double, NU>::Zero();
  bool active() const { return additive.any() || multiplicative.any(); }
  Vec<double, NU> scale(const Vec<double, NU>& u) const {
    return additive + multiplicative.cwiseProduct(u);
  }
  void validate() const {
    for (int k = 0; k < NU; ++k) {
      require_finite("noise additive", additive[k]);
      require_finite("noise multiplicative", multiplicative[k]);
    }
  }
};

template <int NX, int NU>
struct IlqgProblem {
  Vec<double, NX> x0 = Vec<double, NX>::Zero();
  int horizon = 0;  // N steps
  Cost<NX, NU> cost;
  Vec<double, NU> lower, upper;  // command box
  NoiseModel<NU> noise;
};

struct IlqgIteration {
  double cost = 0;                // (expected) cost of the nominal after this iteration
  double mu = 0;                  // regulariser used in the backward pass
  double alpha = 0;               // accepted step size, 0 if rejected
  double expected_reduction = 0;  // predicted decrease of the full step
  double gradient = 0;            // projected gradient inf-norm at the start of the iteration
  bool accepted = false;
};

struct IlqgInfo {
  IlqgStatus status = IlqgStatus::MaxIterations;
  int iterations = 0;
  double cost = 0;           // deterministic cost of the nominal trajectory
  double expected_cost = 0;  // cost + noise term (= cost without noise)
  double mu = 0;
  double projected_gradient = 0;  // || u - clamp(u - dJ/du) ||_inf at the solution
  int backward_failures = 0;
  int noise_updates = 0;  // outer updates of W (noise only), and minimise_phi's gradients
  // The mode this solve ended in: DDP (true) or iLQR (uses_second_order; the
  // rule's iLQR goes on in DDP mode after half the budget, and after at least
  // kRuleIlqrIterations).
  bool second_order = true;
  double solve_time_s = 0;
  std::vector<IlqgIteration> history;
};

template <int NX, int NU>
struct IlqgResult {
  std::vector<Vec<double, NX>> states;     // x_0..x_N
  std::vector<Vec<double, NU>> controls;   // u_0..u_{N-1}
  std::vector<Mat<double, NU, NX>> gains;  // L_t: u = u_t + L_t (x - x_t)
  std::vector<Vec<double, NU>> feedforward;
  std::vector<Vec<double, NU>> noise_weights;  // W_t of the expected cost (0 without noise)
  std::vector<double> psi;                     // per-basis values (MWAL)
  IlqgInfo info;
};

// The derivatives of the dynamics and the cost along one trajectory, what the
// backward pass reads.
template <int NX, int NU>
struct TrajectoryExpansion {
  static constexpr int NZ = NX + NU;
  std::vector<Mat<double, NX, NX>> A;
  std::vector<Mat<double, NX, NU>> B;
  std::vector<std::array<Mat<double, NZ, NZ>, NX>> Fzz;  // full DDP only
  std::vector<CostDerivatives<NX, NU>> L;
  Vec<double, NX> hx;  // terminal cost gradient and Hessian
  Mat<double, NX, NX> hxx;

  void resize(int N) {
    A.resize(N);
    B.resize(N);
    Fzz.resize(N);
    L.resize(N);
  }
};

// The part of the solver that depends on the model only through its sizes
// (NX, NU): the workspace, the backward pass with its box QPs and gains, the
// noise weights and the projected gradient. IlqgSolver<Model> derives from it,
// so a translation unit compiles this once per size, not once per model (the
// one-joint plants and the pendulum share (2, 2), and their command-rate forms
// (4, 2)). The backward pass is kept out of line for that reason; it runs once
// per iteration, so the call costs nothing measurable.
template <int NX, int NU>
class IlqgCore {
 public:
  virtual ~IlqgCore() = default;

 protected:
  static constexpr int NZ = NX + NU;
  using StateVec = Vec<double, NX>;
  using ControlVec = Vec<double, NU>;
  using Problem = IlqgProblem<NX, NU>;

  // Workspace: allocated when the horizon changes, reused across solves.
  void resize(int N) {
    if (N_ == N) return;
    N_ = N;
    X_.assign(N + 1, StateVec::Zero());
    Xn_ = X_;
    U_.assign(N, ControlVec::Zero());
    Un_ = U_;
    D_.resize(N);
    Dn_.resize(N);
    k_.resize(N);
    K_.resize(N);
    W_.resize(N);
    Wprev_.resize(N);
    G_.assign(N, ControlVec::Zero());
    R_.resize(N);
    qp_.resize(N);
  }

  void increase(double* mu, double* delta) const {
    *delta = std::max(s_->mu_factor, *delta * s_->mu_factor);
    *mu = std::min(s_->mu_max, std::max(s_->mu_min, *mu * *delta));
  }
  void decrease(double* mu, double* delta) const {
    *delta = std::min(1.0 / s_->mu_factor, *delta / s_->mu_factor);
    *mu = *mu * *delta;
    if (*mu < s_->mu_min) *mu = 0.0;
  }

  // The noise weights of the nominal, W(U) = 0.5 diag(Q_uu) of a backward pass
  // at U with the smallest regulariser of 0, mu_min, 10 mu_min, ... for which
  // Q_uu is positive definite on the free set (the same ladder as the final
  // gains): a function of U alone, so that Phi(U; W(U)) is a well-defined
  // expected cost. Leaves that pass's policy (k_, K_), pg_ and dV_.
  bool refresh_noise_weights() {
    refresh_level_ = -1;
    bool done = backward_pass<true>(0.0);
    for (double mu = s_->mu_min; !done && mu <= s_->mu_max; mu *= 10.0) {
      ++refresh_level_;
      done = backward_pass<true>(mu);
    }
    return done;
  }

  // Regulariser of the ladder's rung `level` (-1: 0).
  double ladder_mu(int level) const {
    double mu = level < 0 ? 0.0 : s_->mu_min;
    for (int i = 0; i < level; ++i) mu *= 10.0;
    return mu;
  }

  // refresh_noise_weights for a nominal close to one whose rung was `level`:
  // the same smallest rung, found from there (two passes where it is unchanged).
  bool refresh_noise_weights_near(int level) {
    if (level >= 0 && backward_pass<true>(ladder_mu(level - 1))) {
      for (--level; level >= 0 && backward_pass<true>(ladder_mu(level - 1));) --level;
      return backward_pass<true>(ladder_mu(level));  // leave that rung's pass
    }
    for (; ladder_mu(level) <= s_->mu_max; ++level)
      if (backward_pass<true>(ladder_mu(level))) return true;
    return false;
  }

  double noise_cost(const ControlVec& u, const ControlVec& W) const {
    if (!p_->noise.active()) return 0.0;
    return W.dot(p_->noise.scale(u).cwiseAbs2());
  }

  // Noise term of step t. The applied command u + C(u) eps, C = diag(a + m .* u), enters
  // both the running cost and the dynamics, so to second order the expected cost-to-go
  // grows by 0.5 tr(C' Q_uu C) = sum_k W_k (a_k + m_k u_k)^2 with W = 0.5 diag(Q_uu)
  // (Q_uu = l_uu + B' V_xx' B [+ V_x' . F_uu], before this step's own noise term). A
  // refreshing pass (Refresh) computes W(U) so; every other pass reads the frozen
  // W_. Either way the term's u-dependence through C(u) is added to Q_u, Q_uu
  // (Todorov & Li 2005).
  template <bool Refresh>
  void add_noise(int t, QExpansion<NX, NU>* q) {
    const auto& nz = p_->noise;
    if constexpr (Refresh)
      for (int k = 0; k < NU; ++k) W_[t][k] = 0.5 * q->Quu[k][k];
    const ControlVec g = nz.scale(U_[t]);
    for (int k = 0; k < NU; ++k) {
      q->Qu[k] += 2.0 * W_[t][k] * g[k] * nz.multiplicative[k];
      q->Quu[k][k] += 2.0 * W_[t][k] * nz.multiplicative[k] * nz.multiplicative[k];
    }
  }

  // Also computes the projected gradient of the nominal (pg_), whose adjoint
  // recursion reads the same A, B, l per step.
  // Refresh: the pass that computes the noise weights W(U) of the nominal
  // (refresh_noise_weights); otherwise the frozen W_ are read.
  template <bool Refresh = false>
  IT_NOINLINE bool backward_pass(double mu) {
    ValueExpansion<NX> V;  // at t + 1; starts from the terminal cost
    for (int i = 0; i < NX; ++i) {
      V.Vx[i] = D_.hx[i];
      for (int j = 0; j < NX; ++j) V.Vxx[i][j] = D_.hxx(i, j);
    }
    double lam[NX];  // costate of the single-shooting objective at t + 1
    for (int i = 0; i < NX; ++i) lam[i] = D_.hx[i];
    double pg = 0.0, dV0 = 0.0, dV1 = 0.0;  // accumulated in registers
    BoxQpSettings qs;
    qs.max_iterations = s_->box_qp_iterations;
    const bool noisy = p_->noise.active();
    QExpansion<NX, NU> q;
    const auto* A = D_.A.data();
    const auto* B = D_.B.data();
    const auto* L = D_.L.data();
    const auto* Fzz = ddp_ ? D_.Fzz.data() : nullptr;
    const bool hessian_per_step = quad_.per_step_hessian();  // else constant (expand_step)
    for (int t = N_ - 1; t >= 0; --t) {
      const auto& lh = hessian_per_step ? L[t] : quad_.hessian[t == 0 ? 0 : 1];
      q_expansion<NX, NU>(V, A[t], B[t], L[t], lh, Fzz ? Fzz + t : nullptr, &q);
      if (noisy) add_noise<Refresh>(t, &q);
      pg = std::max(pg, adjoint_step(t, lam));
      // The step's box QP on k: min 0.5 k'(Q_uu + mu I)k + Q_u'k, lower <= u + k <= upper.
      double H[NU][NU], lo[NU], hi[NU], k[NU];
      for (int u = 0; u < NU; ++u) {
        for (int v = 0; v < NU; ++v) H[u][v] = q.Quu[u][v] + (u == v ? mu : 0.0);
        lo[u] = p_->lower[u] - U_[t][u];
        hi[u] = p_->upper[u] - U_[t][u];
      }
      auto& ws = qp_[t];
      if (!box_qp_guess<NU>(H, q.Qu, lo, hi, k, &ws)) {
        Mat<double, NU, NU> Hm;
        ControlVec g, lom, him, km = k_[t];  // warm start: last iteration's k
        for (int u = 0; u < NU; ++u) {
          g[u] = q.Qu[u];
          lom[u] = lo[u];
          him[u] = hi[u];
          for (int v = 0; v < NU; ++v) Hm(u, v) = H[u][v];
        }
        if (!box_qp_newton<NU>(Hm, g, lom, him, &km, &ws, qs)) return false;
        for (int u = 0; u < NU; ++u) k[u] = km[u];
      }
      // K = -Q_uu,ff^-1 Q_ux,f on the free rows, 0 on the clamped ones (the
      // masked factor; not factored at all when every command is clamped).
      double K[NU][NX];
      if constexpr (Refresh) {
        if (!nominal_gains(H, q, K)) return false;
      } else {
        bool any_free = false;
        for (int u = 0; u < NU; ++u) any_free = any_free || ws.free[u] != 0.0;
        for (int j = 0; j < NX; ++j) {
          double c[NU];
          for (int u = 0; u < NU; ++u) c[u] = ws.free[u] != 0.0 ? q.Qux[u][j] : 0.0;
          if (any_free) ws.llt.solve_in_place(c);
          for (int u = 0; u < NU; ++u) K[u][j] = -c[u];
        }
      }
      for (int u = 0; u < NU; ++u) {
        k_[t][u] = k[u];
        for (int j = 0; j < NX; ++j) K_[t](u, j) = K[u][j];
      }
      if constexpr (Refresh) {
        // The value of the nominal's own policy u = u_t + K (x - x_t), without the step k:
        // then V_xx, and so W(U), is the curvature of its closed-loop cost-to-go.
        const double none[NU] = {};
        value_update<NX, NU>(q, none, K, &V, &dV0, &dV1);
      } else {
        value_update<NX, NU>(q, k, K, &V, &dV0, &dV1);
      }
    }
    pg_ = pg;
    dV_ = {dV0, dV1};
    return true;
  }

  // Gains of the policy whose expected cost the noise weights W(U) describe:
  // the LQG feedback K = -Q_uu^-1 Q_ux on every command (Todorov & Li 2005),
  // the box acting on the nominal only. Gains zeroed on the commands the
  // step's box QP clamps would make W, and so the expected cost, jump with
  // every change of that active set, and the weights would never settle.
  bool nominal_gains(const double (&H)[NU][NU], const QExpansion<NX, NU>& q,
                     double (&K)[NU][NX]) const {
    SmallCholesky<NU> llt;
    if (!llt.compute(H)) return false;
    for (int j = 0; j < NX; ++j) {
      double c[NU];
      for (int u = 0; u < NU; ++u) c[u] = q.Qux[u][j];
      llt.solve_in_place(c);
      for (int u = 0; u < NU; ++u) K[u][j] = -c[u];
    }
    return true;
  }

  // One step of the adjoint (costate) recursion of the single-shooting
  // objective: lam_t = l_x + A' lam_{t+1}, dJ/du_t = l_u + B' lam_{t+1} (plus
  // the noise term with the weights W_t of this pass). Returns the step's
  // contribution || u_t - clamp(u_t - dJ/du_t) ||_inf to the projected gradient.
  inline double adjoint_step(int t, double (&lam)[NX], ControlVec* grad = nullptr) const {
    const auto& A = D_.A[t];
    const auto& B = D_.B[t];
    const auto& l = D_.L[t];
    const bool noisy = p_->noise.active();
    double pg = 0.0;
    for (int u = 0; u < NU; ++u) {
      double g = l.lu[u];
      for (int k = 0; k < NX; ++k) g += B(k, u) * lam[k];
      if (noisy) {
        const double sc = p_->noise.additive[u] + p_->noise.multiplicative[u] * U_[t][u];
        g += 2.0 * W_[t][u] * sc * p_->noise.multiplicative[u];
        if (direct_) g += G_[t][u];
      }
      if (grad) (*grad)[u] = g;
      const double ut = U_[t][u];
      const double step = ut - std::min(p_->upper[u], std::max(p_->lower[u], ut - g));
      pg = std::max(pg, std::abs(step));
    }
    double next[NX];
    for (int i = 0; i < NX; ++i) {
      double s = l.lx[i];
      for (int k = 0; k < NX; ++k) s += A(k, i) * lam[k];
      next[i] = s;
    }
    for (int i = 0; i < NX; ++i) lam[i] = next[i];
    return pg;
  }

  // || u - clamp(u - dJ/du) ||_inf of the nominal on its own (the backward pass
  // computes it on the way when it succeeds).
  double projected_gradient() const {
    double lam[NX];
    for (int i = 0; i < NX; ++i) lam[i] = D_.hx[i];
    double pg = 0;
    for (int t = N_ - 1; t >= 0; --t) pg = std::max(pg, adjoint_step(t, lam));
    return pg;
  }

  // The model's part of minimise_phi (IlqgSolver): the open-loop rollout of U_ with its
  // expansion into X_, D_ (returns J), the expansion of the steps from t on after u_t
  // changed, and Phi(U; W) of the nominal with the current weights.
  virtual double rollout_nominal() = 0;
  virtual void expand_nominal_from(int t) = 0;
  virtual double nominal_phi() const = 0;
  // A copy of the solver in its current state (the model and the workspace), for the
  // threads of weight_gradient.
  virtual std::unique_ptr<IlqgCore> clone() const = 0;

  // Minimises Phi(U) = J(U) + sum_t W_t(U) . (a + m u_t)^2, W's dependence on U
  // included, from the nominal the fixed-point iteration left, by projected
  // L-BFGS over the commands (box_lbfgs.hpp; the iteration budget shared). The
  // gradient is the adjoint's with the weights held plus G (weight_gradient).
  // Monotone in Phi, so it cannot cycle as the fixed-point iteration can.
  void minimise_phi(IlqgInfo* info) {
    direct_ = true;
    info->status = IlqgStatus::MaxIterations;
    if (!refresh_noise_weights()) return;  // no policy at any rung: the fixed point stands
    const int n = N_ * NU;
    std::vector<double> x(n), lo(n), hi(n);
    for (int t = 0; t < N_; ++t)
      for (int k = 0; k < NU; ++k) {
        x[t * NU + k] = U_[t][k];
        lo[t * NU + k] = p_->lower[k];
        hi[t * NU + k] = p_->upper[k];
      }
    double phi = nominal_phi();
    BoxLbfgsSettings b;
    b.max_iterations = s_->max_iterations;
    b.gradient_tolerance = s_->gradient_tolerance;
    b.armijo = s_->armijo;
    b.step_factor = s_->line_search_factor;
    PhiObjective objective(this, info);
    switch (box_lbfgs(objective, &x, &phi, lo, hi, b, &info->iterations)) {
      case BoxLbfgsStatus::Converged:
        info->status = IlqgStatus::Converged;
        break;
      case BoxLbfgsStatus::Stalled:
        info->status = IlqgStatus::Stalled;
        break;
      case BoxLbfgsStatus::MaxIterations:
        info->status = IlqgStatus::MaxIterations;
        break;
    }
  }

  // Phi(U) as box_lbfgs sees it: a trial is rolled out as the nominal with its own
  // weights W(U'), from the whole ladder (Phi(U') is defined by its smallest rung, and
  // where success is not monotone in mu a search from the last rung can miss it).
  class PhiObjective final : public BoxLbfgsObjective {
   public:
    PhiObjective(IlqgCore* core, IlqgInfo* info) : c_(core), info_(info) {}
    bool trial(const std::vector<double>& x, double* f) override {
      auto& c = *c_;
      W_keep_ = c.W_;
      level_keep_ = c.refresh_level_;
      for (int t = 0; t < c.N_; ++t)
        for (int k = 0; k < NU; ++k) c.Un_[t][k] = x[t * NU + k];
      std::swap(c.X_, c.Xn_);
      std::swap(c.U_, c.Un_);
      std::swap(c.D_, c.Dn_);
      if (!std::isfinite(c.rollout_nominal()) || !c.refresh_noise_weights()) return false;
      *f = c.nominal_phi();
      return true;
    }
    void accept() override {}
    void reject() override {
      auto& c = *c_;
      std::swap(c.X_, c.Xn_);
      std::swap(c.U_, c.Un_);
      std::swap(c.D_, c.Dn_);
      c.W_ = W_keep_;
      c.refresh_level_ = level_keep_;
    }
    void gradient(std::vector<double>* g) override {
      auto& c = *c_;
      c.weight_gradient();
      ++info_->noise_updates;
      double lam[NX];
      for (int i = 0; i < NX; ++i) lam[i] = c.D_.hx[i];
      ControlVec gu;
      for (int t = c.N_ - 1; t >= 0; --t) {
        c.adjoint_step(t, lam, &gu);
        for (int k = 0; k < NU; ++k) (*g)[t * NU + k] = gu[k];
      }
    }
    void record(double f, double projected_gradient, double alpha) override {
      IlqgIteration h;
      h.cost = f;
      h.gradient = projected_gradient;
      h.alpha = alpha;
      h.accepted = alpha > 0.0;
      info_->history.push_back(h);
    }

   private:
    IlqgCore* c_;
    IlqgInfo* info_;
    std::vector<ControlVec> W_keep_;
    int level_keep_ = -1;
  };

  // G_t = d/du_t sum_s W_s(U) . c_s with c_s = (a + m u_s)^2 of the nominal held: central
  // differences of the refreshed weights, each perturbation of u_t re-expanding the steps
  // from t on. Leaves the nominal, its weights W(U) and its refresh's policy as they were.
  // The 2 N NU perturbations are independent: with gradient_threads_ > 1 they are shared
  // out among copies of the solver. Each starts from the nominal's box-QP guesses, so that
  // G does not depend on the number of threads.
  void weight_gradient() {
    c_.resize(N_);
    for (int t = 0; t < N_; ++t) c_[t] = p_->noise.scale(U_[t]).cwiseAbs2();
    Xfd_ = X_;
    Dfd_ = D_;
    Wfd_ = W_;
    kfd_ = k_;
    Kfd_ = K_;
    qpfd_ = qp_;
    const double pg = pg_;
    const auto dV = dV_;
    const int n = N_ * NU;
    const int workers = std::max(1, std::min(gradient_threads_, n));
    std::vector<std::unique_ptr<IlqgCore>> copies;  // share 0 runs on this solver
    for (int w = 1; w < workers; ++w) copies.push_back(clone());
    run_shares(workers, [&](int w) {
      IlqgCore* c = w == 0 ? this : copies[w - 1].get();
      for (int i = w; i < n; i += workers)
        G_[i / NU][i % NU] = c->weight_difference(i / NU, i % NU);
    });
    W_ = Wfd_;
    k_ = kfd_;
    K_ = Kfd_;
    qp_ = qpfd_;
    pg_ = pg;
    dV_ = dV;
  }

  // G_t,k by central differences (weight_gradient), from the nominal and back to it.
  double weight_difference(int t, int k) {
    const double u0 = U_[t][k];
    const double h = kWeightStep * (1.0 + std::abs(u0));
    double v[2] = {0.0, 0.0};
    for (int side = 0; side < 2; ++side) {
      U_[t][k] = u0 + (side == 0 ? h : -h);
      qp_ = qpfd_;
      expand_nominal_from(t);
      if (refresh_noise_weights_near(refresh_level_)) {
        for (int j = 0; j < N_; ++j) v[side] += c_[j].dot(W_[j]);
      } else {
        v[side] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    U_[t][k] = u0;
    for (int j = t + 1; j <= N_; ++j) X_[j] = Xfd_[j];
    D_ = Dfd_;
    const double g = (v[0] - v[1]) / (2.0 * h);
    return std::isfinite(g) ? g : 0.0;  // no policy beside U: the fixed-point term
  }

  const Problem* p_ = nullptr;
  const IlqgSettings* s_ = nullptr;
  bool ddp_ = true;  // this solve's mode (uses_second_order)
  int N_ = -1;
  double J_ = 0;
  double pg_ = 0;  // projected gradient from the last backward pass
  std::array<double, 2> dV_{{0.0, 0.0}};
  std::vector<StateVec> X_, Xn_;
  std::vector<ControlVec> U_, Un_;
  QuadraticRunningCost<NX, NU> quad_;  // the problem's quadratic running bases
  TrajectoryExpansion<NX, NU> D_;      // along the nominal X_, U_
  TrajectoryExpansion<NX, NU> Dn_;     // along the candidate Xn_, Un_ of a full step
  std::vector<ControlVec> k_;
  std::vector<Mat<double, NU, NX>> K_;
  std::vector<ControlVec> W_;          // noise weights 0.5 diag(Q_uu) per step
  std::vector<ControlVec> Wprev_, R_;  // weights before the refresh, residual W(U) - W
  // Minimising Phi(U): G_t = d/du_t sum_s W_s(U) . (a + m u_s)^2 at the nominal
  // (the factors (a + m u)^2 held), the gradient through the weights.
  std::vector<ControlVec> G_;
  bool direct_ = false;
  int refresh_level_ = -1;  // ladder rung of the last refresh_noise_weights
  double beta_ = 1.0, rr_prev_ = 0.0, J_fixed_ = 0.0;
  bool have_residual_ = false;
  static constexpr double kBetaMin = 0.05;
  // The weights are refreshed once the gradient for the frozen ones is below
  // this fraction of the fixed-point residual (an inexact outer iteration).
  static constexpr double kInnerFraction = 0.1;
  std::vector<BoxQpWorkspace<NU>> qp_;
  int gradient_threads_ = 1;  // threads of weight_gradient
  // weight_gradient's workspace and step (relative to 1 + |u|). With it the projected
  // gradient of Phi falls to 1e-10..1e-12 on the wrist and the pendulum, below the
  // default tolerance (docs/noisy-ilqg.md).
  static constexpr double kWeightStep = 1e-5;
  std::vector<ControlVec> c_, Wfd_, kfd_;
  std::vector<StateVec> Xfd_;
  std::vector<Mat<double, NU, NX>> Kfd_;
  std::vector<BoxQpWorkspace<NU>> qpfd_;
  TrajectoryExpansion<NX, NU> Dfd_;
};

template <class Model>
class IlqgSolver : private IlqgCore<Model::NX, Model::NU> {
  using Core = IlqgCore<Model::NX, Model::NU>;

 public:
  static constexpr int NX = Model::NX, NU = Model::NU, NZ = NX + NU;
  using StateVec = Vec<double, NX>;
  using ControlVec = Vec<double, NU>;
  using Problem = IlqgProblem<NX, NU>;
  // Whether the line search's full step expands along its rollout (solve).
  static constexpr bool kExpandInRollout = cheap_step_derivatives<Model>::value;
  static constexpr bool kExpandSecondInRollout = cheap_second_derivatives<Model>::value;
  using Result = IlqgResult<NX, NU>;

  explicit IlqgSolver(const Model& model) : model_(model) {}

  // Threads for the gradient of minimise_expected_cost (2 N NU perturbed backward passes);
  // the result does not depend on it.
  void set_gradient_threads(int threads) { this->gradient_threads_ = std::max(1, threads); }

  // A problem with the model's own command box.
  Problem make_problem(const StateVec& x0, int horizon, const Cost<NX, NU>& cost) const {
    Problem p;
    p.x0 = x0;
    p.horizon = horizon;
    p.cost = cost;
    p.lower = model_.command_lower();
    p.upper = model_.command_upper();
    return p;
  }

  void validate(const Problem& p, const IlqgSettings& s) const {
    s.validate();
    if (p.horizon < 1)
      throw InvalidArgument("horizon must be >= 1 step, got " + std::to_string(p.horizon));
    for (int i = 0; i < NX; ++i)
      if (!std::isfinite(p.x0[i]))
        throw InvalidArgument("x0[" + std::to_string(i) + "] must be finite, got " +
                              format_value(p.x0[i]));
    CommandBox<NU> box{p.lower, p.upper};
    box.validate();
    p.cost.validate(Model::P, model_has_hand<Model>::value);
    p.noise.validate();
    // A differenced gradient of Phi(U) costs 2 N NU backward passes, each re-expanding up
    // to N steps: bounded so that one iteration stays within minutes.
    if (s.minimise_expected_cost && p.noise.active() &&
        static_cast<long long>(p.horizon) * NU > kMaxDirectCommands)
      throw InvalidArgument("minimise_expected_cost needs horizon x commands <= " +
                            std::to_string(kMaxDirectCommands) + ", got " +
                            std::to_string(p.horizon) + " x " + std::to_string(NU));
  }

  // minimise_expected_cost: most commands N NU of one problem.
  static constexpr long long kMaxDirectCommands = 1000;

  // Solves from u_init (N commands, clamped into the box; empty: box midpoint).
  Result solve(const Problem& p, const std::vector<ControlVec>& u_init, const IlqgSettings& s) {
    validate(p, s);
    const int N = p.horizon;
    if (!u_init.empty() && static_cast<int>(u_init.size()) != N)
      throw InvalidArgument("u_init must have horizon = " + std::to_string(N) + " rows, got " +
                            std::to_string(u_init.size()));
    for (const auto& u : u_init)
      for (int k = 0; k < NU; ++k)
        if (!std::isfinite(u[k])) throw InvalidArgument("u_init contains a non-finite value");
    const auto t_start = std::chrono::steady_clock::now();
    resize(N);
    Result r;
    r.info.history.reserve(static_cast<std::size_t>(s.max_iterations) + 1);
    p_ = &p;
    quad_ = QuadraticRunningCost<NX, NU>(p.cost);
    s_ = &s;
    this->ddp_ = uses_second_order<Model>(s, p.cost);
    r.info.second_order = this->ddp_;
    const ControlVec mid = 0.5 * (p.lower + p.upper);
    for (int t = 0; t < N; ++t) {
      U_[t] = u_init.empty() ? mid : ControlVec(u_init[t].cwiseMax(p.lower).cwiseMin(p.upper));
      k_[t].setZero();
      K_[t].setZero();
      W_[t].setZero();
      G_[t].setZero();
      qp_[t].reset();  // no active-set guess carried over from another problem
    }
    IlqgInfo& info = r.info;
    direct_ = false;
    J_ = rollout_open_loop();
    if (!std::isfinite(J_)) {
      info.status = IlqgStatus::Diverged;
      finish(&r, t_start, false);
      return r;
    }
    const bool noisy = p.noise.active();
    // With noise the objective is the expected cost Phi(U; W) with the weights
    // W = W(U) of the nominal (add_noise); W is frozen between refreshes.
    double pg_fixed = 0.0;     // projected gradient of Phi(.; W(U)) at U (noise only)
    bool inner_small = false;  // the last step was full and changed Phi(.; W) by round-off
    if (noisy) {
      beta_ = 1.0;
      have_residual_ = false;
      pg_fixed = update_noise_weights();
      J_ = nominal_cost();
    }
    double mu = s.mu_init, delta = 1.0;
    int stall = 0;
    bool full_step_taken = true;  // by the last accepted iteration
    bool extended = false;        // the last iteration took a longer step
    info.status = IlqgStatus::MaxIterations;
    // With minimise_expected_cost the fixed point is a warm start: half the budget.
    const bool direct = noisy && s.minimise_expected_cost;
    const int budget = direct ? s.max_iterations / 2 : s.max_iterations;
    // The rule's iLQR is a bet on Gauss-Newton curvature being enough: where it
    // has not converged in half the budget (large residuals, ill-conditioned
    // commands), the rest of the solve runs in DDP mode from its nominal. Not
    // before kRuleIlqrIterations: a budget of tens of iterations (a warm-started
    // re-solve) would otherwise spend half of it in DDP iterations, which cost
    // more than ten iLQR iterations on an arm (bench/README.md), where a
    // converging iLQR needs 50-130.
    const int switch_at = !s.second_order && !this->ddp_
                              ? std::max(budget / 2, std::min(budget, kRuleIlqrIterations))
                              : -1;
    for (int iter = 0; iter < budget; ++iter) {
      if (iter == switch_at) {
        this->ddp_ = true;
        compute_derivatives();
        mu = s.mu_init;
        delta = 1.0;
        info.second_order = true;
      }
      IlqgIteration h;
      h.mu = mu;
      info.iterations = iter + 1;
      bool ok = backward_pass(mu);
      if (!ok && !this->ddp_ && mu >= s.gauss_newton_mu) {
        // Far from the optimum the task-space residuals' curvature can make Q_uu
        // indefinite at any moderate mu, and at a large mu the steps shrink to
        // gradient steps (the qbmove arm's field reach, docs/ilqg-modes.md): the
        // Gauss-Newton model is positive semidefinite at every mu.
        expand_costs(true);
        ok = backward_pass(mu);
        // The step (k, K, dV) is the Gauss-Newton model's; the expansion goes back to
        // the exact one, which the next pass, the noise weights and the final gains read
        // (the line search reads none of it).
        expand_costs(false);
      }
      if (!ok) {  // Q_uu not positive definite on the free set
        ++info.backward_failures;
        increase(&mu, &delta);
        h.cost = J_;
        info.history.push_back(h);
        if (mu >= s.mu_max && ++stall >= s.max_stall) {
          info.status = IlqgStatus::Stalled;
          break;
        }
        continue;
      }
      h.gradient = pg_;
      h.expected_reduction = -(dV_[0] + dV_[1]);
      if (noisy) {
        // Outer step on the weights once the nominal is (nearly) optimal for
        // the frozen ones: a solution when it is stationary for its own
        // weights W(U) too, or when neither the last full step nor the
        // refresh changes Phi.
        if (inner_small || h.gradient <= s.gradient_tolerance ||
            h.gradient <= kInnerFraction * pg_fixed) {
          ++info.noise_updates;
          const double J_frozen = J_;
          pg_fixed = update_noise_weights(&J_fixed_);
          J_ = nominal_cost();
          h.cost = J_;
          info.history.push_back(h);
          if (pg_fixed <= s.gradient_tolerance ||
              (inner_small &&
               std::abs(J_fixed_ - J_frozen) <= s.cost_tolerance * (1.0 + std::abs(J_)))) {
            info.status = IlqgStatus::Converged;
            break;
          }
          inner_small = false;
          continue;
        }
      } else if (h.gradient <= s.gradient_tolerance ||
                 (!this->ddp_ && mu <= s.mu_min &&
                  h.expected_reduction <= s.cost_tolerance * (1.0 + std::abs(J_)))) {
        // Stationary, or (iLQR) the unregularised quadratic model promises less than
        // the cost tolerance from its full step: without this test steps at round-off
        // level go on being accepted at alpha < 1. DDP takes that step: its last full
        // step squares the error, and the inverse problems read the demonstration's
        // stationarity.
        h.cost = J_;
        info.history.push_back(h);
        info.status = IlqgStatus::Converged;
        break;
      }
      bool accepted = false;
      double alpha = 1.0, J_new = J_;
      // Below this the cost cannot resolve a decrease: a step whose predicted
      // and actual changes are both at round-off level is taken (the gradient
      // test then decides convergence) instead of rejected for noise, which
      // would stall the solver a hair away from the optimum.
      const double roundoff = 16.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(J_));
      // With closed-form step derivatives, which share their expensive terms
      // with the step (the pendulum's sin q), and where the last iteration took
      // the full step, this one's full step also expands the dynamics and cost
      // along its rollout (into Dn_) for the next backward pass: one model
      // evaluation instead of two when it is taken again, which near
      // convergence it always is. Other trials roll out alone and are expanded
      // once accepted. AD derivatives cost many steps (the hitting task's RK4
      // jets: 18x its rollout), so there an expansion of a rejected trial
      // would cost more than all the shared steps save.
      bool expanded = false;
      for (int ls = 0; ls < s.line_search_steps; ++ls, alpha *= s.line_search_factor) {
        expanded =
            (this->ddp_ ? kExpandSecondInRollout : kExpandInRollout) && ls == 0 && full_step_taken;
        J_new = expanded ? forward_pass<true>(alpha) : forward_pass<false>(alpha);
        if (!std::isfinite(J_new)) continue;
        const double predicted = -(alpha * dV_[0] + alpha * alpha * dV_[1]);
        const double actual = J_ - J_new;
        const double z = predicted > 0 ? actual / predicted : (actual > 0 ? 1.0 : -1.0);
        if (z > s.armijo || (std::abs(predicted) <= roundoff && actual >= -roundoff)) {
          accepted = true;
          break;
        }
      }
      // Not right after a longer step: this full step corrects the directions the
      // Gauss-Newton model gets right, which that step overshot (try_extension).
      if (accepted && alpha == 1.0 && !this->ddp_ && !noisy && !extended && s.max_extension > 1.0) {
        alpha = try_extension(&J_new, &expanded);
        extended = alpha > 1.0;
      } else {
        extended = false;
      }
      if (accepted) {
        const double change = J_ - J_new;
        std::swap(X_, Xn_);
        std::swap(U_, Un_);
        J_ = J_new;
        if (expanded)
          std::swap(D_, Dn_);
        else
          compute_derivatives();
        full_step_taken = alpha >= 1.0;
        decrease(&mu, &delta);
        stall = 0;
        h.alpha = alpha;
        h.accepted = true;
        h.cost = J_;
        info.history.push_back(h);
        const bool small = std::abs(change) <= s.cost_tolerance * (1.0 + std::abs(J_));
        if (!noisy && alpha >= 1.0 && small) {
          info.status = IlqgStatus::Converged;
          break;
        }
        inner_small = alpha >= 1.0 && small;
      } else {
        increase(&mu, &delta);
        h.cost = J_;
        info.history.push_back(h);
        if (mu >= s.mu_max && ++stall >= s.max_stall) {
          info.status = IlqgStatus::Stalled;
          break;
        }
      }
    }
    if (direct && info.status != IlqgStatus::Stalled) minimise_phi(&info);
    info.mu = mu;
    finish(&r, t_start, true);
    return r;
  }

  const Model& model() const { return model_; }

 private:
  using Core::backward_pass;
  using Core::beta_;
  using Core::D_;
  using Core::decrease;
  using Core::direct_;
  using Core::Dn_;
  using Core::dV_;
  using Core::G_;
  using Core::have_residual_;
  using Core::increase;
  using Core::J_;
  using Core::J_fixed_;
  using Core::k_;
  using Core::K_;
  using Core::kBetaMin;
  using Core::kInnerFraction;
  using Core::minimise_phi;
  using Core::N_;
  using Core::noise_cost;
  using Core::p_;
  using Core::pg_;
  using Core::projected_gradient;
  using Core::qp_;
  using Core::quad_;
  using Core::R_;
  using Core::refresh_noise_weights;
  using Core::resize;
  using Core::rr_prev_;
  using Core::s_;
  using Core::U_;
  using Core::Un_;
  using Core::W_;
  using Core::Wprev_;
  using Core::X_;
  using Core::Xn_;

  // One step of the fixed-point iteration on the weights: W <- W + beta (W(U) - W),
  // with the relaxation beta from the last two residuals r = W(U) - W (in the
  // metric of their effect on Phi, weights g^2 = (a + m u)^2): along r the
  // damped map multiplies it by rho = 1 - beta + beta lambda, so lambda, the
  // undamped map's factor, follows from the observed rho, and beta = 1 / (1 -
  // lambda) removes that component (Irons & Tuck 1969, Aitken's delta^2 for
  // vectors). It turns the period-2 oscillation of plain refreshes (lambda
  // near -1 where the gains and the noise weights of neighbouring steps
  // react to each other) into convergence. Returns the projected gradient of
  // Phi(.; W(U)) at U, the residual of the fixed point; *J_fixed = Phi(U; W(U)).
  double update_noise_weights(double* J_fixed = nullptr) {
    for (int t = 0; t < N_; ++t) Wprev_[t] = W_[t];
    refresh_noise_weights();
    const double pg_fixed = pg_;
    if (J_fixed) *J_fixed = nominal_cost();
    double rr = 0.0, rp = 0.0;
    for (int t = 0; t < N_; ++t) {
      const ControlVec g2 = p_->noise.scale(U_[t]).cwiseAbs2();
      const ControlVec r = W_[t] - Wprev_[t];
      rr += g2.dot(r.cwiseAbs2());
      rp += g2.dot(r.cwiseProduct(R_[t]));
      R_[t] = r;
    }
    if (have_residual_ && rr_prev_ > 0.0) {
      const double rho = rp / rr_prev_;
      const double lambda = (rho - 1.0 + beta_) / beta_;
      beta_ = lambda < 0.0 ? std::max(kBetaMin, 1.0 / (1.0 - lambda)) : 1.0;
    }
    have_residual_ = true;
    rr_prev_ = rr;
    for (int t = 0; t < N_; ++t) W_[t] = Wprev_[t] + beta_ * R_[t];
    return pg_fixed;
  }

  double rollout_nominal() override { return rollout_open_loop(); }
  void expand_nominal_from(int t) override {
    for (int j = t; j < N_; ++j) X_[j + 1] = expand_step(j, X_[j], U_[j], &D_);
    expand_terminal(X_[N_], &D_);
  }
  double nominal_phi() const override { return nominal_cost(); }
  std::unique_ptr<Core> clone() const override {
    Core* copy = new IlqgSolver(*this);  // the private base is accessible here only
    return std::unique_ptr<Core>(copy);
  }

  // Open-loop rollout of U_ into X_, with the expansion along it into D_.
  double rollout_open_loop() {
    const auto& c = p_->cost;
    X_[0] = p_->x0;
    double J = 0;
    for (int t = 0; t < N_; ++t) {
      J += running_cost(model_, c, X_[t], U_[t], t);
      X_[t + 1] = expand_step(t, X_[t], U_[t], &D_);
    }
    J += terminal_cost(model_, c, X_[N_]);
    expand_terminal(X_[N_], &D_);
    return J;
  }

  // Cost of the nominal with the current noise weights W (expected cost).
  double nominal_cost() const {
    const auto& c = p_->cost;
    double J = 0;
    for (int t = 0; t < N_; ++t)
      J += running_cost(model_, c, X_[t], U_[t], t) + noise_cost(U_[t], W_[t]);
    return J + terminal_cost(model_, c, X_[N_]);
  }

  // Expands step t's dynamics and running cost at (x, u) into D; returns
  // the next state F(x, u).
  inline StateVec expand_step(int t, const StateVec& x, const ControlVec& u,
                              TrajectoryExpansion<NX, NU>* D) const {
    // The Hessian only where it varies (backward_pass reads quad_'s otherwise).
    running_cost_derivatives(model_, p_->cost, quad_, x, u, t, &D->L[t], quad_.per_step_hessian());
    if (this->ddp_)
      return StepDerivatives<Model>::second(model_, x, u, &D->A[t], &D->B[t], &D->Fzz[t]);
    return StepDerivatives<Model>::first(model_, x, u, &D->A[t], &D->B[t]);
  }
  void expand_terminal(const StateVec& x, TrajectoryExpansion<NX, NU>* D) const {
    double h;
    terminal_cost_derivatives(model_, p_->cost, x, &h, &D->hx, &D->hxx);
  }

  // The cost's expansion along the nominal into D_ (the dynamics' kept), with the
  // Gauss-Newton Hessians where asked.
  void expand_costs(bool gauss_newton) {
    for (int t = 0; t < N_; ++t)
      running_cost_derivatives(model_, p_->cost, quad_, X_[t], U_[t], t, &D_.L[t],
                               quad_.per_step_hessian(), gauss_newton);
    double h;
    terminal_cost_derivatives(model_, p_->cost, X_[N_], &h, &D_.hx, &D_.hxx, gauss_newton);
  }
  // Expansion along the nominal X_, U_ into D_.
  void compute_derivatives() {
    for (int t = 0; t < N_; ++t) expand_step(t, X_[t], U_[t], &D_);
    expand_terminal(X_[N_], &D_);
  }

  // iLQR's model lacks V_x . F_zz. Where that term is negative along the search
  // direction (a destabilising field: the human arm's field reach,
  // docs/ilqg-modes.md) the model overestimates the curvature, every full step
  // falls short by a similar factor and the solve ends in a slow linear tail.
  // A full step that beats its prediction shows it: the quadratic in alpha
  // through J(0), its slope dV_0 and J(1) = *J_full has its minimum at
  // alpha* = -dV_0 / (2 c), c = J(1) - J(0) - dV_0. One rollout at alpha*
  // (at most max_extension) replaces the full step's candidate if it does
  // better; otherwise the full step is rolled out again (the candidate buffers
  // are not doubled for it: on the benchmark's problems few trials fail,
  // docs/ilqg-modes.md). Below kMinExtension the gain would not pay for the
  // rollout. Returns the step size taken; *J_full and *expanded follow the
  // candidate in Xn_, Un_ (and Dn_).
  IT_NOINLINE double try_extension(double* J_full, bool* expanded) {
    constexpr double kMinExtension = 1.5;
    const double c = *J_full - J_ - dV_[0];
    const double a = c > 0 ? std::min(-dV_[0] / (2.0 * c), s_->max_extension) : s_->max_extension;
    if (!(a >= kMinExtension)) return 1.0;
    double alpha = a;
    // One call site for both rollouts: one more inlined copy of forward_pass,
    // not two, in units that instantiate many solvers (inline.hpp).
    for (int trial = 0; trial < 2; ++trial) {
      const double J = forward_pass<kExpandInRollout>(alpha);
      if (alpha == 1.0 || (std::isfinite(J) && J < *J_full)) {
        *J_full = J;
        *expanded = kExpandInRollout;
        return alpha;
      }
      alpha = 1.0;
    }
    return 1.0;  // not reached
  }

  // Closed-loop rollout u = clamp(u_t + alpha k_t + K_t (x - x_t)) into Xn_, Un_;
  // with Expand also the expansion along it into Dn_ (the step's value then
  // comes from the derivative evaluation: no second model evaluation).
  template <bool Expand>
  double forward_pass(double alpha) {
    const auto& c = p_->cost;
    Xn_[0] = p_->x0;
    double J = 0;
    for (int t = 0; t < N_; ++t) {
      Un_[t] = (U_[t] + alpha * k_[t] + K_[t] * (Xn_[t] - X_[t]))
                   .cwiseMax(p_->lower)
                   .cwiseMin(p_->upper);
      J += running_cost(model_, c, Xn_[t], Un_[t], t) + noise_cost(Un_[t], W_[t]);
      if constexpr (Expand)
        Xn_[t + 1] = expand_step(t, Xn_[t], Un_[t], &Dn_);
      else
        Xn_[t + 1] = model_.template step<double>(Xn_[t], Un_[t]);
    }
    J += terminal_cost(model_, c, Xn_[N_]);
    if constexpr (Expand) expand_terminal(Xn_[N_], &Dn_);
    return J;
  }

  void finish(Result* r, std::chrono::steady_clock::time_point t0, bool ok) {
    const int N = N_;
    IlqgInfo& info = r->info;
    if (ok) {
      // Gains at the final nominal: unregularised when Q_uu allows (the exact
      // sensitivity of the optimal control in DDP mode), else the smallest mu that works.
      double mu = 0.0;
      bool done;
      if (p_->noise.active()) {
        // The weights W(U) of the final nominal, with its gains (with minimise_phi, G_
        // is already at this nominal).
        done = refresh_noise_weights();
      } else {
        done = backward_pass(mu);
        for (mu = s_->mu_min; !done && mu <= s_->mu_max; mu *= 10.0) done = backward_pass(mu);
      }
      if (!done) {
        for (int t = 0; t < N; ++t) K_[t].setZero();
      }
      info.projected_gradient = done ? pg_ : projected_gradient();
    }
    double J = 0, Jn = 0;
    for (int t = 0; t < N; ++t) {
      J += running_cost(model_, p_->cost, X_[t], U_[t], t);
      Jn += noise_cost(U_[t], W_[t]);
    }
    J += terminal_cost(model_, p_->cost, X_[N]);
    info.cost = J;
    info.expected_cost = J + Jn;
    r->states = X_;
    r->controls = U_;
    r->gains = std::vector<Mat<double, NU, NX>>(K_.begin(), K_.end());
    r->feedforward = std::vector<ControlVec>(k_.begin(), k_.end());
    r->noise_weights = std::vector<ControlVec>(W_.begin(), W_.end());
    r->psi = basis_values(model_, p_->cost, X_, U_);
    info.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  Model model_;
};

// Solves many problems (e.g. start states) in parallel threads; each thread
// owns a solver, so results are bitwise identical to serial solves.
template <class Model>
std::vector<IlqgResult<Model::NX, Model::NU>> solve_batch(
    const Model& model, const std::vector<IlqgProblem<Model::NX, Model::NU>>& problems,
    const std::vector<std::vector<Vec<double, Model::NU>>>& u_init, const IlqgSettings& s,
    int threads) {
  const int n = static_cast<int>(problems.size());
  if (!u_init.empty() && static_cast<int>(u_init.size()) != n)
    throw InvalidArgument("u_init must be empty or hold one sequence per problem, got " +
                          std::to_string(u_init.size()) + " for " + std::to_string(n) +
                          " problems");
  {
    IlqgSolver<Model> check(model);
    for (int i = 0; i < n; ++i) {  // throw before any thread starts
      check.validate(problems[i], s);
      if (!u_init.empty() && !u_init[i].empty() &&
          static_cast<int>(u_init[i].size()) != problems[i].horizon)
        throw InvalidArgument("u_init[" + std::to_string(i) +
                              "] must have horizon = " + std::to_string(problems[i].horizon) +
                              " rows, got " + std::to_string(u_init[i].size()));
    }
  }
  std::vector<IlqgResult<Model::NX, Model::NU>> out(n);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Threads beyond one per problem go to each solve's gradient of minimise_expected_cost.
  const int gradient_threads = std::max(1, threads / std::max(1, n));
  threads = std::max(1, std::min(threads, n));
  static const std::vector<Vec<double, Model::NU>> none;
  run_shares(threads, [&](int first) {
    IlqgSolver<Model> solver(model);
    solver.set_gradient_threads(gradient_threads);
    for (int i = first; i < n; i += threads)
      out[i] = solver.solve(problems[i], u_init.empty() ? none : u_init[i], s);
  });
  return out;
}

}  // namespace impedance_transfer
