// The first-order optimality (KKT) conditions of the discrete problem ILQG
// solves, as columns linear in the cost weights: what inverse KKT (Englert,
// Vien & Toussaint, IJRR 2017; Johnson, Aghasadeghi & Bretl, CDC 2013) fits.
//
// A demonstration's commands U = (u_0 .. u_{N-1}) and its start x_0 fix the
// states x_{t+1} = F(x_t, u_t). Its cost J(U; w) = sum_i w_i psi_i(U) has the
// gradient dJ/dU = G w, column i of G being dpsi_i/dU from one adjoint pass
// (lam_N = h_x; dpsi/du_t = l_u + B_t' lam_{t+1}; lam_t = l_x + A_t' lam_{t+1}).
//
// With control-multiplicative noise the planner's solution is a fixed point
// of Phi(U; W) = J(U) + sum_tk W_tk (a_k + m_k u_tk)^2 with W = W(U; w) =
// 0.5 diag(Q_uu) of the policy u_t + K_t (x - x_t) (ilqg.hpp): its gradient at
// fixed W adds 2 W_tk (a_k + m_k u_tk) m_k. For fixed gains K the value
// recursion (V_xx = Q_xx + K'Q_uu K + K'Q_ux + Q_ux'K, riccati.hpp) is linear
// in the cost, so W = sum_i w_i W_i with W_i the recursion on basis i alone:
// with K from a weight vector w, the noise columns N(w) make (G + N(w)) w the
// planner's gradient at w exactly.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "impedance_transfer/batch.hpp"
#include "impedance_transfer/cost.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/ilqg_rows.hpp"
#include "impedance_transfer/riccati.hpp"
#include "impedance_transfer/small_cholesky.hpp"
#include "impedance_transfer/step_derivatives.hpp"

namespace impedance_transfer {

// The KKT columns of one demonstration.
struct KktColumns {
  RowMatrix states;         // (N + 1, NX): the rollout of U from x_0
  RowMatrix gradient;       // (N NU, I): dpsi_i/dU, row t NU + k
  RowMatrix noise;          // (N NU, I): the noise term's columns at the gains of w (0 without)
  RowMatrix noise_weights;  // (N, NU): W(U; w) (0 without noise)
  Eigen::VectorXd psi;      // (I,): the per-basis values of the rollout
  bool noise_ok = true;     // Q_uu of the policy positive definite at some rung of the ladder
  double mu = 0;            // that rung's regulariser
};

namespace kkt_detail {

// Basis i alone, with weight 1, in c's discretisation.
template <int NX, int NU>
Cost<NX, NU> single_basis(const Cost<NX, NU>& c, std::size_t i) {
  Cost<NX, NU> s = c;
  s.bases = {c.bases[i]};
  s.bases[0].weight = 1.0;
  return s;
}

template <int NX, int NU>
void add_scaled(double w, const QExpansion<NX, NU>& q, QExpansion<NX, NU>* sum) {
  for (int i = 0; i < NX; ++i) {
    sum->Qx[i] += w * q.Qx[i];
    for (int j = 0; j < NX; ++j) sum->Qxx[i][j] += w * q.Qxx[i][j];
  }
  for (int u = 0; u < NU; ++u) {
    sum->Qu[u] += w * q.Qu[u];
    for (int v = 0; v < NU; ++v) sum->Quu[u][v] += w * q.Quu[u][v];
    for (int j = 0; j < NX; ++j) sum->Qux[u][j] += w * q.Qux[u][j];
  }
}

}  // namespace kkt_detail

// The expansion of one demonstration that its KKT columns need: the rollout
// of U from x_0, the step derivatives, and each basis's cost derivatives. It
// depends on U only, so the noise columns of many weight vectors (the learner's
// fixed point on the gains) reuse it. The base class is what a binding holds.
class KktExpansionBase {
 public:
  virtual ~KktExpansionBase() = default;
  // The columns; `weights` (one per basis) gives the gains of the noise columns
  // and is read only with noise.
  virtual KktColumns columns(const Eigen::VectorXd& weights) const = 0;
};

// For problem p (its bases, box and noise; the weights of p's bases are
// ignored). With second_order the value recursion carries the DDP terms
// V_x . F_zz, as the planner does in DDP mode (uses_second_order, ilqg.hpp). The
// regulariser ladder of the gains is the planner's (0, mu_min, 10 mu_min, ...
// <= mu_max).
template <class Model>
class KktExpansion final : public KktExpansionBase {
 public:
  static constexpr int NX = Model::NX, NU = Model::NU, NZ = NX + NU;

  KktExpansion(const Model& model, const IlqgProblem<NX, NU>& p,
               const std::vector<Vec<double, NU>>& U, bool second_order, double mu_min,
               double mu_max)
      : U_(U), noise_(p.noise), mu_min_(mu_min), mu_max_(mu_max) {
    const int N = static_cast<int>(U.size());
    const std::size_t I = p.cost.bases.size();
    const bool noisy = p.noise.active();
    ddp_ = noisy && second_order;  // the gradient itself needs first order only
    X_.resize(N + 1);
    A_.resize(N);
    B_.resize(N);
    Fzz_.resize(ddp_ ? N : 0);
    X_[0] = p.x0;
    for (int t = 0; t < N; ++t) {
      X_[t + 1] = ddp_
                      ? StepDerivatives<Model>::second(model, X_[t], U[t], &A_[t], &B_[t], &Fzz_[t])
                      : StepDerivatives<Model>::first(model, X_[t], U[t], &A_[t], &B_[t]);
      for (int i = 0; i < NX; ++i)
        if (!std::isfinite(X_[t + 1][i]))
          throw InvalidArgument("the rollout of the demonstration's commands diverges at step " +
                                std::to_string(t + 1) + " of " + std::to_string(N));
    }
    psi_ = basis_values(model, p.cost, X_, U);
    // Per-basis expansions: gradients always, Hessians for the noise's value recursion.
    L_.assign(I, std::vector<CostDerivatives<NX, NU>>(N));
    hx_.resize(I);
    hxx_.resize(I);
    gradient_.setZero(static_cast<Eigen::Index>(N) * NU, static_cast<Eigen::Index>(I));
    for (std::size_t i = 0; i < I; ++i) {
      const Cost<NX, NU> ci = kkt_detail::single_basis(p.cost, i);
      const QuadraticRunningCost<NX, NU> qi(ci);
      for (int t = 0; t < N; ++t) {
        CostDerivatives<NX, NU>& d = L_[i][t];
        d.lxx.setZero();
        d.luu.setZero();
        d.lux.setZero();
        running_cost_derivatives(model, ci, qi, X_[t], U[t], t, &d, /*hessian=*/noisy);
      }
      double h;
      terminal_cost_derivatives(model, ci, X_[N], &h, &hx_[i], &hxx_[i]);
      // The adjoint pass of basis i.
      Vec<double, NX> lam = hx_[i];
      for (int t = N - 1; t >= 0; --t) {
        const Vec<double, NU> g = L_[i][t].lu + B_[t].transpose() * lam;
        for (int k = 0; k < NU; ++k) gradient_(t * NU + k, static_cast<Eigen::Index>(i)) = g[k];
        lam = L_[i][t].lx + A_[t].transpose() * lam;
      }
    }
  }

  KktColumns columns(const Eigen::VectorXd& weights) const override {
    const int N = static_cast<int>(U_.size());
    const std::size_t I = L_.size();
    KktColumns out;
    out.states.resize(N + 1, NX);
    for (int t = 0; t <= N; ++t)
      for (int i = 0; i < NX; ++i) out.states(t, i) = X_[t][i];
    out.psi = Eigen::Map<const Eigen::VectorXd>(psi_.data(), static_cast<Eigen::Index>(I));
    out.gradient = gradient_;
    out.noise.setZero(static_cast<Eigen::Index>(N) * NU, static_cast<Eigen::Index>(I));
    out.noise_weights.setZero(N, NU);
    if (!noise_.active()) return out;
    if (weights.size() != static_cast<Eigen::Index>(I))
      throw InvalidArgument("weights must have one entry per basis (" + std::to_string(I) +
                            "), got " + std::to_string(weights.size()));
    for (Eigen::Index i = 0; i < weights.size(); ++i) require_finite("weights", weights[i]);
    out.mu = 0.0;
    out.noise_ok = noise_pass(weights, 0.0, &out);
    for (double mu = mu_min_; !out.noise_ok && mu <= mu_max_; mu *= 10.0) {
      out.mu = mu;
      out.noise_ok = noise_pass(weights, mu, &out);
    }
    return out;
  }

 private:
  // The value recursion of every basis under the gains of the weighted total,
  // regularised by mu; false where Q_uu + mu I is not positive definite.
  bool noise_pass(const Eigen::VectorXd& weights, double mu, KktColumns* out) const {
    const int N = static_cast<int>(U_.size());
    const std::size_t I = L_.size();
    std::vector<ValueExpansion<NX>> V(I);
    std::vector<QExpansion<NX, NU>> q(I);
    std::vector<Vec<double, NU>> Wi(I);
    for (std::size_t i = 0; i < I; ++i)
      for (int a = 0; a < NX; ++a) {
        V[i].Vx[a] = hx_[i][a];
        for (int b = 0; b < NX; ++b) V[i].Vxx[a][b] = hxx_[i](a, b);
      }
    for (int t = N - 1; t >= 0; --t) {
      const Vec<double, NU> g = noise_.scale(U_[t]);
      QExpansion<NX, NU> qw{};
      for (std::size_t i = 0; i < I; ++i) {
        q_expansion<NX, NU>(V[i], A_[t], B_[t], L_[i][t], L_[i][t], ddp_ ? &Fzz_[t] : nullptr,
                            &q[i]);
        for (int k = 0; k < NU; ++k) {  // add_noise of ilqg.hpp, on basis i
          Wi[i][k] = 0.5 * q[i].Quu[k][k];
          q[i].Qu[k] += 2.0 * Wi[i][k] * g[k] * noise_.multiplicative[k];
          q[i].Quu[k][k] += 2.0 * Wi[i][k] * noise_.multiplicative[k] * noise_.multiplicative[k];
          out->noise(t * NU + k, static_cast<Eigen::Index>(i)) =
              2.0 * Wi[i][k] * g[k] * noise_.multiplicative[k];
        }
        kkt_detail::add_scaled<NX, NU>(weights[static_cast<Eigen::Index>(i)], q[i], &qw);
      }
      for (int k = 0; k < NU; ++k) {
        double w = 0.0;
        for (std::size_t i = 0; i < I; ++i) w += weights[static_cast<Eigen::Index>(i)] * Wi[i][k];
        out->noise_weights(t, k) = w;
      }
      // The policy's gains K = -(Q_uu + mu I)^-1 Q_ux on every command (nominal_gains).
      double H[NU][NU];
      for (int u = 0; u < NU; ++u)
        for (int v = 0; v < NU; ++v) H[u][v] = qw.Quu[u][v] + (u == v ? mu : 0.0);
      SmallCholesky<NU> llt;
      if (!llt.compute(H)) return false;
      double K[NU][NX];
      for (int j = 0; j < NX; ++j) {
        double c[NU];
        for (int u = 0; u < NU; ++u) c[u] = qw.Qux[u][j];
        llt.solve_in_place(c);
        for (int u = 0; u < NU; ++u) K[u][j] = -c[u];
      }
      const double none[NU] = {};
      double d0 = 0.0, d1 = 0.0;
      for (std::size_t i = 0; i < I; ++i) value_update<NX, NU>(q[i], none, K, &V[i], &d0, &d1);
    }
    return true;
  }

  std::vector<Vec<double, NU>> U_;
  NoiseModel<NU> noise_;
  double mu_min_, mu_max_;
  bool ddp_ = false;
  std::vector<Vec<double, NX>> X_;
  std::vector<Mat<double, NX, NX>> A_;
  std::vector<Mat<double, NX, NU>> B_;
  std::vector<std::array<Mat<double, NZ, NZ>, NX>> Fzz_;
  std::vector<std::vector<CostDerivatives<NX, NU>>> L_;
  std::vector<Vec<double, NX>> hx_;
  std::vector<Mat<double, NX, NX>> hxx_;
  std::vector<double> psi_;
  RowMatrix gradient_;
};

// The KKT columns of commands U from x_0 under problem p, in one call.
template <class Model>
KktColumns kkt_columns(const Model& model, const IlqgProblem<Model::NX, Model::NU>& p,
                       const std::vector<Vec<double, Model::NU>>& U, const Eigen::VectorXd& weights,
                       bool second_order, double mu_min, double mu_max) {
  return KktExpansion<Model>(model, p, U, second_order, mu_min, mu_max).columns(weights);
}

// The expansion of one demonstration from the plant-independent problem
// description of ILQG (ilqg_rows.hpp): x0 (NX,) and U (N, NU), N = a.horizon.
// Costs with a command-rate basis are not supported (their problem carries
// u_{t-1} in the state).
template <class Model>
std::unique_ptr<KktExpansionBase> kkt_expansion_rows(const Model& model, const Eigen::VectorXd& x0,
                                                     const RowMatrixRef& U,
                                                     const IlqgProblemSpec& a) {
  constexpr int NX = Model::NX, NU = Model::NU;
  detail::check_budgets(a, 1);
  check_time_step(a.dt);
  if (detail::has_command_rate(a.bases))
    throw InvalidArgument(
        "inverse KKT does not support command_rate_squared bases (their problem carries "
        "u_{t-1} in the state)");
  if (x0.size() != NX)
    throw InvalidArgument("x0 must have " + std::to_string(NX) + " elements, got " +
                          std::to_string(x0.size()));
  for (int i = 0; i < NX; ++i) require_finite("x0", x0[i]);
  check_rows("U", U, NU);
  if (U.rows() != a.horizon)
    throw InvalidArgument("U must have horizon = " + std::to_string(a.horizon) + " rows, got " +
                          std::to_string(U.rows()));
  const IlqgProblem<NX, NU> p = detail::make_problem(model, Vec<double, NX>(x0), a, -1);
  p.cost.validate(Model::P, model_has_hand<Model>::value);
  p.noise.validate();
  std::vector<Vec<double, NU>> Uv;
  Uv.reserve(static_cast<std::size_t>(U.rows()));
  for (Eigen::Index t = 0; t < U.rows(); ++t) Uv.push_back(row_at<NU>(U, t));
  const IlqgSettings& s = a.settings;
  return std::make_unique<KktExpansion<Model>>(model, p, Uv, uses_second_order<Model>(s, p.cost),
                                               s.mu_min, s.mu_max);
}

}  // namespace impedance_transfer
