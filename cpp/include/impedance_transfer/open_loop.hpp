// Open-loop stochastic optimal control of a command sequence (docs/studies/burdet.md):
//
//   min_U  Phi(U) = (1/K) sum_k J(X^k, V^k),   lower <= u_t <= upper,
//   v^k_t = clamp(u_t + diag(a + m .* u_t) eps^k_t),   x^k_{t+1} = F(x^k_t, v^k_t),
//
// the sample average of the cost over K fixed noise draws eps^k (common random
// numbers: the same draws at every iterate, so Phi is a deterministic smooth
// function of U away from the clamp's kinks). J is the library's cost (cost.hpp)
// evaluated on the executed commands V^k. Unlike ILQG's policy, the plan has no
// feedback: what protects it against the noise is the impedance its commands set,
// which is why this objective, and not ILQG's expected cost, favours
// co-contraction in an unstable field (Burdet et al. 2001).
//
// Optionally a random hand force per step and sample (arms: force_noise), applied as
// the impulse it gives at the end of the step (Substepped::kick), for a disturbance
// that the muscles' own noise does not scale with.
//
// Gradient: exact, by an adjoint pass through every sampled rollout,
//   lambda_N = h_x(x_N),  g_t = l_v + B_t' lambda_{t+1},  lambda_t = l_x + A_t' lambda_{t+1},
//   dPhi/du_t = (1/K) sum_k (1 + m .* eps^k_t) .* g^k_t   (zero where the clamp is active),
// with (A_t, B_t) the step Jacobians of StepDerivatives<Model>::first. Samples are
// shared out over threads; each sample's gradient is kept and the sum is taken in
// sample order, so the result is the same bit for bit on any number of threads.
// Minimised by a truncated projected Gauss-Newton method (solve_open_loop).
#pragma once

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "impedance_transfer/batch.hpp"
#include "impedance_transfer/cost.hpp"
#include "impedance_transfer/ilqg_models.hpp"
#include "impedance_transfer/parallel.hpp"
#include "impedance_transfer/step_derivatives.hpp"

namespace impedance_transfer {

// A discrete model that takes `substeps` steps of a base model (built with
// dt / substeps) per step, the command held: what lets the plan be made on the
// resolution it is scored at. Its Jacobians chain the base's,
// A = A_k ... A_1, B = sum_j A_k ... A_{j+1} B_j, so a closed form of the base
// is used where StepDerivatives finds one.
template <class Base>
class Substepped {
 public:
  static constexpr int NX = Base::NX;
  static constexpr int NU = Base::NU;
  static constexpr int P = Base::P;
  static constexpr bool kHasHand = model_has_hand<Base>::value;

  Substepped(const Base& base, int substeps) : base_(base), substeps_(substeps) {
    if (substeps < 1 || substeps > 1000)
      throw InvalidArgument("substeps must be in [1, 1000], got " + std::to_string(substeps));
  }

  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    Vec<T, NX> y = x;
    for (int j = 0; j < substeps_; ++j) y = base_.template step<T>(y, u);
    return y;
  }
  // First derivatives only (the open-loop gradient needs no F_zz).
  Vec<double, NX> first(const Vec<double, NX>& x, const Vec<double, NU>& u, Mat<double, NX, NX>* A,
                        Mat<double, NX, NU>* B) const {
    using SD = StepDerivatives<Base>;
    if (substeps_ == 1) return SD::first(base_, x, u, A, B);
    Mat<double, NX, NX> Aj;
    Mat<double, NX, NU> Bj;
    Vec<double, NX> y = SD::first(base_, x, u, A, B);
    for (int j = 1; j < substeps_; ++j) {
      y = SD::first(base_, y, u, &Aj, &Bj);
      *B = Aj * (*B) + Bj;
      *A = Aj * (*A);
    }
    return y;
  }
  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return base_.template actuator_torque<T>(x, u);
  }
  template <class T>
  Vec<T, 2> hand_position(const Vec<T, NX>& x) const {
    return base_.template hand_position<T>(x);
  }
  template <class T>
  Vec<T, 2> hand_velocity(const Vec<T, NX>& x) const {
    return base_.template hand_velocity<T>(x);
  }
  void hand_kinematics(const Vec<double, NX>& x, Vec<double, 2>* xh, Mat<double, 2, 2>* J,
                       Mat<double, 2, 2> dJ[2]) const {
    base_.hand_kinematics(x, xh, J, dJ);
  }
  Vec<double, NU> command_lower() const { return base_.command_lower(); }
  Vec<double, NU> command_upper() const { return base_.command_upper(); }
  int substeps() const { return substeps_; }

  // A hand force f [N] held over a step of length h, applied to the state at its end as
  // the impulse it gives: qdot += M(q)^-1 J(q)' f h (arms: x = (q, qdot)).
  template <class T>
  Vec<T, NX> kick(const Vec<T, NX>& x, const Vec<double, 2>& f, double h) const {
    const auto& body = base_.dynamics().plant().joint();
    const Vec<T, 2> q = x.template head<2>();
    const Mat<T, 2, 2> J = body.template hand_jacobian<T>(q);
    const Vec<T, 2> tau = J.transpose() * f.template cast<T>();
    const Vec<T, 2> dv = solve_2x2<T>(body.template mass_matrix<T>(q), tau);
    Vec<T, NX> y = x;
    y[2] += dv[0] * h;
    y[3] += dv[1] * h;
    return y;
  }

 private:
  Base base_;
  int substeps_;
};

// Everything an open-loop solve needs besides the model, the start state and the draws.
struct OpenLoopSpec {
  std::vector<CostBasis> bases;
  int horizon = 0;                                       // N steps
  double dt = 0.01;                                      // time step [s]
  bool integrate_running = true;                         // running costs times dt
  Eigen::VectorXd lower, upper;                          // command box (NU,); empty = the model's
  Eigen::VectorXd noise_additive, noise_multiplicative;  // a, m: (NU,) or one value; empty = 0
  bool clamp = true;  // the executed command saturates at the box, as an actuator does
  // sigma_f [N]: a random hand force f = sigma_f w per step (w standard normal, one per
  // axis and step, its own draws), for arms; 0: none.
  double force_noise = 0.0;
  int max_iterations = 200;
  double gradient_tolerance = 1e-6;  // projected gradient inf-norm of Phi
  // Relative decrease of Phi below which three accepted steps in a row also converge:
  // with the clamp, Phi of finitely many draws has kinks (a draw's command meeting the
  // box), where the projected gradient need not vanish at the minimum.
  double cost_tolerance = 1e-7;
};

enum class OpenLoopStatus {
  Converged = 0,      // projected gradient, or three relative decreases, below tolerance
  MaxIterations = 1,  // budget spent
  Stalled = 2,        // no step lowers Phi
  Diverged = 3,       // the starting commands give a non-finite Phi
};

inline const char* open_loop_status_name(OpenLoopStatus s) {
  switch (s) {
    case OpenLoopStatus::Converged:
      return "converged";
    case OpenLoopStatus::MaxIterations:
      return "max_iterations";
    case OpenLoopStatus::Stalled:
      return "stalled";
    case OpenLoopStatus::Diverged:
      return "diverged";
  }
  return "unknown";
}

struct OpenLoopLimits {
  static constexpr int kMaxHorizon = 100000;
  static constexpr long kMaxSampleSteps = 100000000;  // K N: the work of one Phi
  static constexpr int kMaxIterations = 100000;
  static constexpr double kMaxNoise = 100.0;
  static constexpr double kMaxForceNoise = 1e4;  // [N]
};

struct OpenLoopSolution {
  RowMatrix controls;            // (N, NU) the plan
  RowMatrix states;              // (N + 1, NX) its noise-free rollout
  Eigen::VectorXd sample_costs;  // (K,) J of each sampled rollout at the plan
  double cost = 0;               // Phi at the plan (the noise-free J when K = 0)
  double nominal_cost = 0;       // J of the noise-free rollout
  double projected_gradient = 0;
  OpenLoopStatus status = OpenLoopStatus::MaxIterations;
  int iterations = 0, evaluations = 0, gradients = 0, hessian_products = 0;
  double solve_time_s = 0;
  bool converged() const { return status == OpenLoopStatus::Converged; }
};

// Phi(U) and its gradient for one model, start state and set of draws.
template <class Model>
class SampleAverageCost {
 public:
  static constexpr int NX = Model::NX, NU = Model::NU;
  using StateVec = Vec<double, NX>;
  using ControlVec = Vec<double, NU>;

  // eps: K draws of (N, NU), stored sample-major (eps[(k N + t) NU + i]); K = 0 is the
  // deterministic cost J(U) of the noise-free rollout.
  SampleAverageCost(const Model& model, const StateVec& x0, const Cost<NX, NU>& cost, int horizon,
                    const ControlVec& lower, const ControlVec& upper, const ControlVec& additive,
                    const ControlVec& multiplicative, std::vector<double> eps, bool clamp,
                    int threads, double force_noise = 0.0, std::vector<double> force_eps = {},
                    double dt = 0.0)
      : model_(model),
        x0_(x0),
        cost_(cost),
        q_(cost),
        N_(horizon),
        lo_(lower),
        hi_(upper),
        a_(additive),
        m_(multiplicative),
        eps_(std::move(eps)),
        clamp_(clamp),
        sigma_f_(force_noise),
        feps_(std::move(force_eps)),
        dt_(dt) {
    K_ = static_cast<int>(eps_.size() / (static_cast<std::size_t>(N_) * NU));
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads_ = std::max(1, std::min(threads, std::max(1, K_)));
  }

  int samples() const { return K_; }
  int horizon() const { return N_; }

  // Phi(U) (+inf where a rollout is not finite); per-sample costs if asked.
  double value(const std::vector<ControlVec>& U, std::vector<double>* per_sample = nullptr) {
    return evaluate(U, nullptr, per_sample);
  }
  // Phi(U) and dPhi/dU (N NU, time-major); +inf and NaN where a rollout diverges.
  double value_gradient(const std::vector<ControlVec>& U, std::vector<double>* grad,
                        std::vector<double>* per_sample = nullptr) {
    return evaluate(U, grad, per_sample);
  }
  // Phi(U), dPhi/dU, and each sample's Gauss-Newton expansion in the commands
  // (kept for hessian_product and mean_expansion).
  double expand(const std::vector<ControlVec>& U, std::vector<double>* grad) {
    return evaluate(U, grad, nullptr, true);
  }
  // The Gauss-Newton Hessian of Phi at the last expand() times v (N NU, time-major):
  // per sample, forward dx_{t+1} = A dx + B v_t, then the adjoint of the cost's
  // Hessian back; averaged in sample order (the same on any number of threads).
  void hessian_product(const std::vector<double>& v, std::vector<double>* out) {
    const int S = std::max(1, K_);
    const std::size_t n = static_cast<std::size_t>(N_) * NU;
    hv_.assign(static_cast<std::size_t>(S) * n, 0.0);
    // A product costs tens of nanoseconds per sample and step, less than starting a thread
    // (parallel.hpp starts them per call): threads only for large problems.
    constexpr long kSampleStepsPerThread = 20000;
    const int shares = static_cast<int>(std::min<long>(
        std::min(threads_, S), 1 + static_cast<long>(S) * N_ / kSampleStepsPerThread));
    run_shares(shares, [&](int sh) {
      std::vector<StateVec> dx(N_ + 1);
      for (int k = sh * S / shares; k < (sh + 1) * S / shares; ++k) {
        const Expansion* E = Ex_.data() + static_cast<std::size_t>(k) * N_;
        double* o = hv_.data() + k * n;
        dx[0].setZero();
        for (int t = 0; t < N_; ++t)
          dx[t + 1] = E[t].A * dx[t] + E[t].B * Eigen::Map<const ControlVec>(&v[t * NU]);
        StateVec lam = QN_[k] * dx[N_];
        for (int t = N_ - 1; t >= 0; --t) {
          const Eigen::Map<const ControlVec> vt(&v[t * NU]);
          const ControlVec yu = E[t].luu * vt + E[t].lux * dx[t] + E[t].B.transpose() * lam;
          lam = E[t].lxx * dx[t] + E[t].lux.transpose() * vt + E[t].A.transpose() * lam;
          for (int i = 0; i < NU; ++i) o[t * NU + i] = yu[i];
        }
      }
    });
    out->assign(n, 0.0);
    for (int k = 0; k < S; ++k)
      for (std::size_t j = 0; j < n; ++j) (*out)[j] += hv_[k * n + j];
    for (double& x : *out) x /= S;
  }
  // The sample mean of the expansion per step (A, B in u, cost blocks) and of the
  // terminal Hessian: one Riccati model of the average, the preconditioner.
  void mean_expansion(std::vector<Mat<double, NX, NX>>* A, std::vector<Mat<double, NX, NU>>* B,
                      std::vector<CostDerivatives<NX, NU>>* Q, Mat<double, NX, NX>* QN) const {
    const int S = std::max(1, K_);
    A->assign(N_, Mat<double, NX, NX>::Zero());
    B->assign(N_, Mat<double, NX, NU>::Zero());
    Q->resize(N_);
    for (auto& q : *Q) {
      q.lxx.setZero();
      q.luu.setZero();
      q.lux.setZero();
    }
    QN->setZero();
    for (int k = 0; k < S; ++k) {
      *QN += QN_[k] / S;
      for (int t = 0; t < N_; ++t) {
        const Expansion& e = Ex_[static_cast<std::size_t>(k) * N_ + t];
        (*A)[t] += e.A / S;
        (*B)[t] += e.B / S;
        (*Q)[t].lxx += e.lxx / S;
        (*Q)[t].luu += e.luu / S;
        (*Q)[t].lux += e.lux / S;
      }
    }
  }

  // The noise-free rollout of U and its cost J.
  double nominal(const std::vector<ControlVec>& U, std::vector<StateVec>* X) const {
    X->assign(N_ + 1, x0_);
    double J = 0;
    for (int t = 0; t < N_; ++t) {
      J += running_cost(model_, cost_, (*X)[t], U[t], t);
      (*X)[t + 1] = model_.template step<double>((*X)[t], U[t]);
    }
    J += terminal_cost(model_, cost_, (*X)[N_]);
    return std::isfinite(J) ? J : std::numeric_limits<double>::infinity();
  }

 private:
  struct Expansion {  // one sample's step, in the commands u
    Mat<double, NX, NX> A, lxx;
    Mat<double, NX, NU> B;
    Mat<double, NU, NU> luu;
    Mat<double, NU, NX> lux;
  };
  struct Work {  // one thread's buffers
    std::vector<StateVec> X;
    std::vector<ControlVec> V;
    std::vector<Mat<double, NX, NX>> A;
    std::vector<Mat<double, NX, NU>> B;
    std::vector<unsigned char> free;  // per (t, i): the clamp is not active
  };

  // The executed command of sample k at step t, and which components are inside the box.
  ControlVec executed(int k, int t, const ControlVec& u, unsigned char* free) const {
    ControlVec v = u;
    if (K_ > 0) {
      const double* e = eps_.data() + (static_cast<std::size_t>(k) * N_ + t) * NU;
      for (int i = 0; i < NU; ++i) v[i] += (a_[i] + m_[i] * u[i]) * e[i];
    }
    for (int i = 0; i < NU; ++i) {
      free[i] = 1;
      if (clamp_ && (v[i] < lo_[i] || v[i] > hi_[i])) {
        v[i] = std::min(hi_[i], std::max(lo_[i], v[i]));
        free[i] = 0;
      }
    }
    return v;
  }

  // J of sample k; with g, adds dJ/dU into g (N NU).
  double sample(int k, const std::vector<ControlVec>& U, Work* w, double* g, bool expand) {
    w->X.resize(N_ + 1);
    w->V.resize(N_);
    w->free.resize(static_cast<std::size_t>(N_) * NU);
    if (g) {
      w->A.resize(N_);
      w->B.resize(N_);
    }
    w->X[0] = x0_;
    double J = 0;
    for (int t = 0; t < N_; ++t) {
      w->V[t] = executed(k, t, U[t], &w->free[static_cast<std::size_t>(t) * NU]);
      J += running_cost(model_, cost_, w->X[t], w->V[t], t);
      if (g)
        w->X[t + 1] = model_.first(w->X[t], w->V[t], &w->A[t], &w->B[t]);
      else
        w->X[t + 1] = model_.template step<double>(w->X[t], w->V[t]);
      if constexpr (model_has_hand<Model>::value) {
        if (sigma_f_ > 0 && K_ > 0) perturb(k, t, w, g != nullptr);
      }
    }
    J += terminal_cost(model_, cost_, w->X[N_]);
    if (!std::isfinite(J)) return std::numeric_limits<double>::infinity();
    if (!g) return J;
    double h;
    StateVec lam;
    Mat<double, NX, NX> hxx;
    terminal_cost_derivatives(model_, cost_, w->X[N_], &h, &lam, &hxx);
    if (expand) QN_[k] = hxx;
    CostDerivatives<NX, NU> d;
    for (int t = N_ - 1; t >= 0; --t) {
      running_cost_derivatives(model_, cost_, q_, w->X[t], w->V[t], t, &d, expand);
      const ControlVec gv = d.lu + w->B[t].transpose() * lam;
      lam = d.lx + w->A[t].transpose() * lam;
      const unsigned char* fr = &w->free[static_cast<std::size_t>(t) * NU];
      const double* e =
          K_ > 0 ? eps_.data() + (static_cast<std::size_t>(k) * N_ + t) * NU : nullptr;
      ControlVec D;  // dv_t / du_t (diagonal)
      for (int i = 0; i < NU; ++i) {
        D[i] = fr[i] ? (e ? 1.0 + m_[i] * e[i] : 1.0) : 0.0;
        g[t * NU + i] = gv[i] * D[i];
      }
      if (expand) {  // the Gauss-Newton blocks in the commands u (dv = D du)
        const std::size_t j = static_cast<std::size_t>(k) * N_ + t;
        Ex_[j].A = w->A[t];
        Ex_[j].B = w->B[t] * D.asDiagonal();
        Ex_[j].lxx = d.lxx;
        Ex_[j].luu = D.asDiagonal() * d.luu * D.asDiagonal();
        Ex_[j].lux = D.asDiagonal() * d.lux;
      }
    }
    return J;
  }

  // The hand-force impulse of sample k at step t on x_{t+1}; with jac, its Jacobian
  // chained into (A_t, B_t).
  void perturb(int k, int t, Work* w, bool jac) const {
    const double* e = feps_.data() + (static_cast<std::size_t>(k) * N_ + t) * 2;
    const Vec<double, 2> f(sigma_f_ * e[0], sigma_f_ * e[1]);
    StateVec& x = w->X[t + 1];
    if (!jac) {
      x = model_.template kick<double>(x, f, dt_);
      return;
    }
    using D = Dual<double, NX>;
    Vec<D, NX> xd;
    for (int i = 0; i < NX; ++i) xd[i] = D::variable(x[i], i);
    const Vec<D, NX> y = model_.template kick<D>(xd, f, dt_);
    Mat<double, NX, NX> Kx;
    for (int i = 0; i < NX; ++i) {
      x[i] = y[i].v;
      for (int j = 0; j < NX; ++j) Kx(i, j) = y[i].d[j];
    }
    w->A[t] = Kx * w->A[t];
    w->B[t] = Kx * w->B[t];
  }

  double evaluate(const std::vector<ControlVec>& U, std::vector<double>* grad,
                  std::vector<double>* per_sample, bool expand = false) {
    const int S = std::max(1, K_);  // K = 0: one noise-free rollout
    const std::size_t n = static_cast<std::size_t>(N_) * NU;
    costs_.assign(S, 0.0);
    if (grad) grads_.assign(static_cast<std::size_t>(S) * n, 0.0);
    if (expand) {
      Ex_.resize(static_cast<std::size_t>(S) * N_);
      QN_.resize(S);
    }
    const int shares = std::min(threads_, S);
    if (static_cast<int>(work_.size()) < shares) work_.resize(shares);
    run_shares(shares, [&](int s) {
      for (int k = s * S / shares; k < (s + 1) * S / shares; ++k)
        costs_[k] = sample(k, U, &work_[s], grad ? grads_.data() + k * n : nullptr, expand);
    });
    double phi = 0;
    for (int k = 0; k < S; ++k) phi += costs_[k];
    phi /= S;
    if (per_sample) *per_sample = costs_;
    if (!std::isfinite(phi)) {  // a rollout diverged: no gradient
      if (grad) grad->assign(n, std::numeric_limits<double>::quiet_NaN());
      return std::numeric_limits<double>::infinity();
    }
    if (grad) {
      grad->assign(n, 0.0);
      for (int k = 0; k < S; ++k)
        for (std::size_t j = 0; j < n; ++j) (*grad)[j] += grads_[k * n + j];
      for (double& v : *grad) v /= S;
    }
    return phi;
  }

  Model model_;
  StateVec x0_;
  Cost<NX, NU> cost_;
  QuadraticRunningCost<NX, NU> q_;
  int N_, K_ = 0, threads_ = 1;
  ControlVec lo_, hi_, a_, m_;
  std::vector<double> eps_;
  bool clamp_;
  double sigma_f_ = 0.0;      // hand-force perturbation [N]
  std::vector<double> feps_;  // its draws, (K, N, 2) sample-major
  double dt_ = 0.0;           // the step the force is held over
  std::vector<double> costs_, grads_, hv_;
  std::vector<Work> work_;
  std::vector<Expansion> Ex_;  // (S N) of the last expand()
  std::vector<Mat<double, NX, NX>> QN_;
};

namespace detail {

template <int N>
Vec<double, N> spec_vector(const Eigen::VectorXd& v, const char* name,
                           const Vec<double, N>& fallback) {
  if (v.size() == 0) return fallback;
  if (v.size() == 1) {
    require_finite(name, v[0]);
    return Vec<double, N>::Constant(v[0]);
  }
  if (v.size() != N)
    throw InvalidArgument(std::string(name) + " must have 1 or " + std::to_string(N) +
                          " elements, got " + std::to_string(v.size()));
  for (int k = 0; k < N; ++k) require_finite(name, v[k]);
  return v;
}

}  // namespace detail

// Builds the sample-average cost of a spec: the checks of every input, the box and
// the noise. eps: K (N, NU) draws sample-major (K N NU values; none for K = 0).
template <class Model>
SampleAverageCost<Model> make_sample_average_cost(const Model& model,
                                                  const Vec<double, Model::NX>& x0,
                                                  const OpenLoopSpec& s, std::vector<double> eps,
                                                  int threads, std::vector<double> force_eps = {}) {
  constexpr int NX = Model::NX, NU = Model::NU;
  if (s.horizon < 1 || s.horizon > OpenLoopLimits::kMaxHorizon)
    throw InvalidArgument("horizon (steps) must be in [1, " +
                          std::to_string(OpenLoopLimits::kMaxHorizon) + "], got " +
                          std::to_string(s.horizon));
  require_positive("dt", s.dt);
  for (int i = 0; i < NX; ++i) require_finite("x0", x0[i]);
  const std::size_t per = static_cast<std::size_t>(s.horizon) * NU;
  if (eps.size() % per != 0)
    throw InvalidArgument("noise draws must hold K (N, NU) = K x (" + std::to_string(s.horizon) +
                          ", " + std::to_string(NU) + ") values, got " +
                          std::to_string(eps.size()));
  if (static_cast<double>(eps.size() / NU) > static_cast<double>(OpenLoopLimits::kMaxSampleSteps))
    throw InvalidArgument("samples x horizon must be <= " +
                          std::to_string(OpenLoopLimits::kMaxSampleSteps));
  for (double e : eps)
    if (!std::isfinite(e)) throw InvalidArgument("noise draws must be finite");
  for (const auto& b : s.bases)
    if (b.kind == BasisKind::CommandRateSquared)
      throw InvalidArgument(
          "the open-loop solver does not take a command_rate_squared basis (its state does not "
          "carry the previous command)");
  Cost<NX, NU> cost;
  cost.bases = s.bases;
  cost.dt = s.dt;
  cost.integrate_running = s.integrate_running;
  cost.validate(Model::P, model_has_hand<Model>::value);
  const Vec<double, NU> lo = detail::spec_vector<NU>(s.lower, "lower", model.command_lower());
  const Vec<double, NU> hi = detail::spec_vector<NU>(s.upper, "upper", model.command_upper());
  CommandBox<NU>{lo, hi}.validate();
  const Vec<double, NU> zero = Vec<double, NU>::Zero();
  const Vec<double, NU> a = detail::spec_vector<NU>(s.noise_additive, "noise_additive", zero);
  const Vec<double, NU> m =
      detail::spec_vector<NU>(s.noise_multiplicative, "noise_multiplicative", zero);
  for (int k = 0; k < NU; ++k)
    if (!(a[k] >= 0 && a[k] <= OpenLoopLimits::kMaxNoise && m[k] >= 0 &&
          m[k] <= OpenLoopLimits::kMaxNoise))
      throw InvalidArgument("noise standard deviations must be in [0, " +
                            format_value(OpenLoopLimits::kMaxNoise) + "], got additive " +
                            format_value(a[k]) + " and multiplicative " + format_value(m[k]) +
                            " for command " + std::to_string(k));
  if (!(s.force_noise >= 0 && s.force_noise <= OpenLoopLimits::kMaxForceNoise))
    throw InvalidArgument("force_noise must be in [0, " +
                          format_value(OpenLoopLimits::kMaxForceNoise) + "] N, got " +
                          format_value(s.force_noise));
  if (s.force_noise > 0) {
    if (!model_has_hand<Model>::value)
      throw InvalidArgument("force_noise needs an arm (a hand the force acts on)");
    if (force_eps.size() != eps.size() / NU * 2)
      throw InvalidArgument("force draws must hold K (N, 2) = " + std::to_string(eps.size() / NU) +
                            " x 2 values, got " + std::to_string(force_eps.size()));
    for (double e : force_eps)
      if (!std::isfinite(e)) throw InvalidArgument("force draws must be finite");
  } else {
    force_eps.clear();
  }
  return SampleAverageCost<Model>(model, x0, cost, s.horizon, lo, hi, a, m, std::move(eps), s.clamp,
                                  threads, s.force_noise, std::move(force_eps), s.dt);
}

// The Newton step of one Gauss-Newton model of Phi (the samples' mean expansion:
// the preconditioner of solve_open_loop), with a given gradient g as its linear term,
//
//   min_dU  sum_t [ 0.5 dz_t' Q_t dz_t + g_t' du_t ] + 0.5 dx_N' Q_N dx_N,
//   dx_{t+1} = A_t dx_t + B_t du_t,  dx_0 = 0,   dz = (dx, du),
//
// Q_t the cost's Hessian (second derivatives of the dynamics left out, as in
// iLQR), Q_uu + mu I. Eliminating the states gives
// dU = -(H + mu I)^-1 g with H the reduced Gauss-Newton Hessian; the Riccati
// recursion solves it in O(N) without forming H. Commands held at a bound
// (gradient pointing out of the box) are fixed at du = 0. False where a Q_uu is
// not positive definite at this mu.
template <class Model>
bool newton_direction(const std::vector<Mat<double, Model::NX, Model::NX>>& A,
                      const std::vector<Mat<double, Model::NX, Model::NU>>& B,
                      const std::vector<CostDerivatives<Model::NX, Model::NU>>& Q,
                      const Mat<double, Model::NX, Model::NX>& QN, const std::vector<double>& g,
                      const std::vector<unsigned char>& held, double mu,
                      std::vector<Vec<double, Model::NU>>* k,
                      std::vector<Mat<double, Model::NU, Model::NX>>* Kfb,
                      std::vector<Vec<double, Model::NU>>* dU) {
  constexpr int NX = Model::NX, NU = Model::NU;
  const int N = static_cast<int>(A.size());
  k->resize(N);
  Kfb->resize(N);
  Mat<double, NX, NX> S = QN;
  Vec<double, NX> s = Vec<double, NX>::Zero();
  for (int t = N - 1; t >= 0; --t) {
    const Mat<double, NX, NX> SA = S * A[t];
    const Mat<double, NX, NX> Qxx = Q[t].lxx + A[t].transpose() * SA;
    Mat<double, NU, NU> Quu = Q[t].luu + B[t].transpose() * S * B[t];
    Mat<double, NU, NX> Qux = Q[t].lux + B[t].transpose() * SA;
    Vec<double, NU> qu = B[t].transpose() * s;
    const Vec<double, NX> qx = A[t].transpose() * s;
    for (int i = 0; i < NU; ++i) {
      qu[i] += g[static_cast<std::size_t>(t) * NU + i];
      Quu(i, i) += mu;
      if (held[static_cast<std::size_t>(t) * NU + i]) {  // du_i = 0: decouple it
        Quu.row(i).setZero();
        Quu.col(i).setZero();
        Quu(i, i) = 1.0;
        Qux.row(i).setZero();
        qu[i] = 0.0;
      }
    }
    const Eigen::LLT<Mat<double, NU, NU>> llt(Quu);
    if (llt.info() != Eigen::Success) return false;
    (*k)[t] = -llt.solve(qu);
    (*Kfb)[t] = -llt.solve(Qux);
    const auto& K = (*Kfb)[t];
    S = Qxx + K.transpose() * Quu * K + K.transpose() * Qux + Qux.transpose() * K;
    S = 0.5 * (S + S.transpose());
    s = qx + K.transpose() * (Quu * (*k)[t] + qu) + Qux.transpose() * (*k)[t];
    if (!S.allFinite() || !s.allFinite()) return false;
  }
  dU->resize(N);
  Vec<double, NX> dx = Vec<double, NX>::Zero();
  for (int t = 0; t < N; ++t) {
    (*dU)[t] = (*k)[t] + (*Kfb)[t] * dx;
    dx = A[t] * dx + B[t] * (*dU)[t];
  }
  return true;
}

// Minimises Phi from U0 ((N, NU); empty = the box midpoint), projected into the box,
// by a truncated projected Newton method: the step solves (H + mu I) dU = -g over
// the free commands by conjugate gradients, H the exact Gauss-Newton Hessian of the
// sample average (hessian_product: one forward and one adjoint pass per sample and
// product), preconditioned by the Riccati solve of the samples' mean model
// (newton_direction); commands within eps of a bound with the gradient pointing out
// are held (Bertsekas 1982). A Levenberg-Marquardt mu and a backtracking (Armijo)
// search along the projected path clamp(U + alpha dU): with mu large the step tends
// to steepest descent, so a failed search raises mu until a step is taken or mu
// reaches its cap (stalled). Converged: || U - clamp(U - g) ||_inf <= gradient_tolerance,
// or three accepted steps in a row lower Phi by less than cost_tolerance relative.
template <class Model>
OpenLoopSolution solve_open_loop(const Model& model, const Vec<double, Model::NX>& x0,
                                 const OpenLoopSpec& s, std::vector<double> eps,
                                 const RowMatrix& U0, int threads,
                                 std::vector<double> force_eps = {}) {
  constexpr int NX = Model::NX, NU = Model::NU;
  using ControlVec = Vec<double, NU>;
  if (s.max_iterations < 0 || s.max_iterations > OpenLoopLimits::kMaxIterations)
    throw InvalidArgument("max_iterations must be in [0, " +
                          std::to_string(OpenLoopLimits::kMaxIterations) + "], got " +
                          std::to_string(s.max_iterations));
  if (!(s.gradient_tolerance >= 0) || !std::isfinite(s.gradient_tolerance))
    throw InvalidArgument("gradient_tolerance must be finite and >= 0, got " +
                          format_value(s.gradient_tolerance));
  if (!(s.cost_tolerance >= 0) || !std::isfinite(s.cost_tolerance))
    throw InvalidArgument("cost_tolerance must be finite and >= 0, got " +
                          format_value(s.cost_tolerance));
  const auto t0 = std::chrono::steady_clock::now();
  SampleAverageCost<Model> c =
      make_sample_average_cost(model, x0, s, std::move(eps), threads, std::move(force_eps));
  const int N = s.horizon;
  const std::size_t n = static_cast<std::size_t>(N) * NU;
  const ControlVec lo = detail::spec_vector<NU>(s.lower, "lower", model.command_lower());
  const ControlVec hi = detail::spec_vector<NU>(s.upper, "upper", model.command_upper());
  if (U0.size() != 0 && (U0.rows() != N || U0.cols() != NU))
    throw InvalidArgument("u_init must have shape (" + std::to_string(N) + ", " +
                          std::to_string(NU) + "), got (" + std::to_string(U0.rows()) + ", " +
                          std::to_string(U0.cols()) + ")");
  std::vector<ControlVec> U(N), Ut(N), dU;
  for (int t = 0; t < N; ++t)
    for (int i = 0; i < NU; ++i) {
      const double v = U0.size() != 0 ? U0(t, i) : 0.5 * (lo[i] + hi[i]);
      if (!std::isfinite(v)) throw InvalidArgument("u_init must be finite");
      U[t][i] = std::min(hi[i], std::max(lo[i], v));
    }
  auto projected = [&](const std::vector<double>& g) {
    double pg = 0;
    for (int t = 0; t < N; ++t)
      for (int i = 0; i < NU; ++i) {
        const double u = U[t][i], gi = g[static_cast<std::size_t>(t) * NU + i];
        pg = std::max(pg, std::abs(u - std::min(hi[i], std::max(lo[i], u - gi))));
      }
    return pg;
  };
  OpenLoopSolution out;
  std::vector<double> g, per;
  double f = c.expand(U, &g);
  out.evaluations = 1;
  out.gradients = 1;
  // The Riccati model of the mean expansion (the preconditioner) and CG's vectors.
  std::vector<Mat<double, NX, NX>> A;
  std::vector<Mat<double, NX, NU>> B;
  std::vector<CostDerivatives<NX, NU>> Q;
  Mat<double, NX, NX> QN;
  std::vector<Vec<double, NU>> kff, dz;
  std::vector<Mat<double, NU, NX>> Kfb;
  std::vector<unsigned char> held(n);
  std::vector<double> d(n), r(n), z(n), p(n), Hp(n);
  constexpr double kMuMin = 1e-9, kMuMax = 1e10;
  constexpr int kCgIterations = 50;
  double mu = 1e-6;
  int small = 0;  // accepted steps in a row with a relative decrease below cost_tolerance
  // z = (M + mu I)^-1 r, M the mean model's reduced Hessian; false if not positive definite.
  auto precondition = [&](const std::vector<double>& rhs, std::vector<double>* out) {
    if (!newton_direction<Model>(A, B, Q, QN, rhs, held, mu, &kff, &Kfb, &dz)) return false;
    for (int t = 0; t < N; ++t)
      for (int i = 0; i < NU; ++i) (*out)[static_cast<std::size_t>(t) * NU + i] = -dz[t][i];
    return true;
  };
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double x = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (!held[j]) x += a[j] * b[j];
    return x;
  };
  if (!std::isfinite(f)) {
    out.status = OpenLoopStatus::Diverged;
  } else {
    out.status = OpenLoopStatus::MaxIterations;
    for (int it = 0;; ++it) {
      if (projected(g) <= s.gradient_tolerance) {
        out.status = OpenLoopStatus::Converged;
        break;
      }
      if (it >= s.max_iterations) break;
      ++out.iterations;
      // Held: within eps of a bound with the gradient pointing out (Bertsekas 1982),
      // eps shrinking with the projected gradient, so that the Newton step acts on
      // the commands that are free to move.
      const double eps_active = std::min(0.05, projected(g));
      for (int t = 0; t < N; ++t)
        for (int i = 0; i < NU; ++i) {
          const std::size_t j = static_cast<std::size_t>(t) * NU + i;
          held[j] = (U[t][i] <= lo[i] + eps_active && g[j] > 0) ||
                    (U[t][i] >= hi[i] - eps_active && g[j] < 0);
        }
      c.mean_expansion(&A, &B, &Q, &QN);
      bool accepted = false;
      double ft = f;
      while (!accepted && mu <= kMuMax) {
        // Preconditioned CG on (H + mu I) d = -g over the free commands (truncated Newton).
        for (std::size_t j = 0; j < n; ++j) {
          d[j] = 0;
          r[j] = held[j] ? 0.0 : -g[j];
        }
        if (!precondition(r, &z)) {
          mu *= 10;
          continue;
        }
        p = z;
        double rz = dot(r, z);
        const double r0 = std::sqrt(dot(r, r));
        for (int cg = 0; cg < kCgIterations; ++cg) {
          c.hessian_product(p, &Hp);
          ++out.hessian_products;
          for (std::size_t j = 0; j < n; ++j) Hp[j] = held[j] ? 0.0 : Hp[j] + mu * p[j];
          const double pHp = dot(p, Hp);
          if (!(pHp > 0)) {
            if (cg == 0) d = p;  // no curvature along it: the preconditioned gradient
            break;
          }
          const double a = rz / pHp;
          for (std::size_t j = 0; j < n; ++j) {
            d[j] += a * p[j];
            r[j] -= a * Hp[j];
          }
          if (std::sqrt(dot(r, r)) <= 1e-3 * r0) break;
          if (!precondition(r, &z)) break;
          const double rz_new = dot(r, z);
          for (std::size_t j = 0; j < n; ++j) p[j] = z[j] + (rz_new / rz) * p[j];
          rz = rz_new;
        }
        const double slope = dot(g, d);
        if (!(slope < 0)) {
          mu *= 10;
          continue;
        }
        const double roundoff = 16.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(f));
        double alpha = 1.0;
        int trials = 0;
        for (; trials < 10 && !accepted; ++trials, alpha *= 0.5) {
          double dec = 0;
          for (int t = 0; t < N; ++t)
            for (int i = 0; i < NU; ++i) {
              const std::size_t j = static_cast<std::size_t>(t) * NU + i;
              Ut[t][i] = std::min(hi[i], std::max(lo[i], U[t][i] + alpha * d[j]));
              dec += g[j] * (Ut[t][i] - U[t][i]);
            }
          ft = c.value(Ut);
          ++out.evaluations;
          accepted = std::isfinite(ft) && ((dec < 0 && ft <= f + 1e-4 * dec) ||
                                           (std::abs(dec) <= roundoff && ft <= f + roundoff));
        }
        // Levenberg-Marquardt: a full step trusts the model more, a step cut twice or
        // more trusts it less next time.
        if (!accepted || trials >= 3)
          mu *= 10;
        else if (trials == 1)
          mu = std::max(kMuMin, mu / 10);
      }
      if (!accepted) {
        out.status = OpenLoopStatus::Stalled;
        break;
      }
      U.swap(Ut);
      small = f - ft <= s.cost_tolerance * std::abs(f) ? small + 1 : 0;
      f = c.expand(U, &g);
      ++out.gradients;
      if (small >= 3) {
        out.status = OpenLoopStatus::Converged;
        break;
      }
    }
  }
  out.cost = c.value_gradient(U, &g, &per);
  out.projected_gradient =
      std::isfinite(out.cost) ? projected(g) : std::numeric_limits<double>::infinity();
  if (c.samples() > 0)
    out.sample_costs =
        Eigen::Map<const Eigen::VectorXd>(per.data(), static_cast<Eigen::Index>(per.size()));
  std::vector<Vec<double, NX>> Xn;
  out.nominal_cost = c.nominal(U, &Xn);
  out.controls.resize(N, NU);
  out.states.resize(N + 1, NX);
  for (int t = 0; t < N; ++t) out.controls.row(t) = U[t].transpose();
  for (int t = 0; t <= N; ++t) out.states.row(t) = Xn[t].transpose();
  out.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace impedance_transfer
