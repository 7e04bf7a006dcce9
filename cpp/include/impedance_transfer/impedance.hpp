// Impedance of a plant (Sec. III-A, eqs. 14-17): equilibrium position q0 by
// safeguarded Newton-Raphson, stiffness K = -d tau / d q, and the Jacobians
// J_q0 = d q0 / du, J_k = d vec(K) / du, P_q0 = d q0 / dx, P_k = d vec(K) / dx
// by the implicit function theorem on exact derivatives. Everything is fixed
// size and allocation free, so it can run inside a real-time loop.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "impedance_transfer/plant.hpp"
#include "impedance_transfer/small_cholesky.hpp"
#include "impedance_transfer/small_linalg.hpp"

namespace impedance_transfer {

enum class SolveStatus {
  Converged = 0,      // residual below tolerance
  MaxIterations = 1,  // iteration budget spent (result is the best iterate)
  Stalled = 2,        // line search could not reduce the residual further
  Singular = 3,       // stiffness singular at the solution (Jacobians regularised)
  NonFinite = 4,      // torque evaluated to NaN/inf
};

inline const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::MaxIterations:
      return "max_iterations";
    case SolveStatus::Stalled:
      return "stalled";
    case SolveStatus::Singular:
      return "singular";
    case SolveStatus::NonFinite:
      return "non_finite";
  }
  return "unknown";
}

struct NewtonSettings {
  int max_iterations = 50;      // hard bound on Newton iterations
  double residual_tol = 1e-13;  // |tau + tau_ext|_inf [N m] for convergence
  double step_tol = 1e-15;      // |dq|_inf [rad] below which progress has stalled
  double max_step = 0.5;        // trust radius on |dq|_inf per iteration [rad]
  int max_backtracks = 30;      // line-search halvings per iteration (0: plain Newton)
  double singular_tol = 1e-12;  // smallest stiffness eigenvalue treated as nonsingular

  void validate() const {
    if (!(max_iterations >= 0 && max_iterations <= 100000))
      throw InvalidArgument("max_iterations must be in [0, 100000], got " +
                            std::to_string(max_iterations));
    if (!(max_backtracks >= 0 && max_backtracks <= 1000))
      throw InvalidArgument("max_backtracks must be in [0, 1000], got " +
                            std::to_string(max_backtracks));
    require_positive("residual_tol", residual_tol);
    require_nonnegative("step_tol", step_tol);
    require_positive("max_step", max_step);
    require_nonnegative("singular_tol", singular_tol);
  }
};

template <int P>
struct EquilibriumResult {
  Vec<double, P> q0;
  SolveStatus status = SolveStatus::MaxIterations;
  int iterations = 0;
  double residual = std::numeric_limits<double>::infinity();  // |tau(q0) + tau_ext|_inf
};

namespace detail {

// Solve K dq = r for a stiffness-like matrix. Uses Cholesky when K is
// positive definite; otherwise Levenberg-Marquardt shifts toward gradient
// flow dq ~ r, which moves toward a stable equilibrium (tau points to it).
template <int P>
Vec<double, P> newton_direction(const Mat<double, P, P>& K, const Vec<double, P>& r, double tol) {
  if constexpr (P == 1) {
    // Scalar fast path: Newton where the slope is stable, gradient flow otherwise.
    const double k = K(0, 0);
    return Vec<double, 1>(k > tol ? r[0] / k : r[0] / std::max(std::abs(k) + 1e-6, 1.0));
  } else {
    const Mat<double, P, P> Ks = 0.5 * (K + K.transpose());
    SmallCholesky<P> llt;  // K = L D L': every pivot d_j > tol (as diag(L L') > sqrt(tol))
    if (llt.compute(Ks) && *std::min_element(llt.d, llt.d + P) > tol) return llt.solve(r);
    const double scale = std::max(Ks.diagonal().cwiseAbs().maxCoeff(), 1.0);
    double mu = 1e-6 * scale;
    for (int i = 0; i < 60; ++i, mu *= 10) {
      if (llt.compute(Mat<double, P, P>(Ks + mu * Mat<double, P, P>::Identity())))
        return llt.solve(r);
    }
    return r / scale;
  }
}

// Least-squares solve K X = Y that stays finite when K is singular
// (minimum-norm via Tikhonov regularisation of the smallest eigenvalues).
template <int P, int C>
Mat<double, P, C> stiffness_solve(const Mat<double, P, P>& K, const Mat<double, P, C>& Y,
                                  double tol, bool* singular) {
  if constexpr (P == 1) {
    const double k = K(0, 0);
    *singular = !(std::abs(k) > tol);
    if (!*singular) return Y / k;
    return Y * (k / (k * k + tol * tol));  // Tikhonov: finite as k -> 0
  } else {
    SmallLU<P> lu;
    lu.compute(K);
    const double scale = std::max(K.cwiseAbs().maxCoeff(), 1e-300);
    if (std::abs(lu.det) > std::pow(tol * scale, P)) {
      *singular = false;
      return lu.template solve<C>(Y);
    }
    *singular = true;
    // (K'K + eps^2 I)^-1 K' Y, the minimum-norm solution where tol = 0.
    const double eps = tol * std::max(scale, 1.0);
    SymmetricEigen<P> es;
    es.compute(Mat<double, P, P>(K.transpose() * K));
    const double floor = 1e-14 * std::max(es.values[P - 1], 1e-300);
    Vec<double, P> d;
    for (int i = 0; i < P; ++i) {
      const double e = std::max(es.values[i], 0.0) + eps * eps;
      d[i] = e > (eps > 0.0 ? 0.0 : floor) ? 1.0 / e : 0.0;
    }
    // Right to left: the explicit inverse would carry entries of 1 / eps^2.
    const Mat<double, P, C> Z = es.vectors.transpose() * (K.transpose() * Y);
    return es.vectors * (d.asDiagonal() * Z);
  }
}

}  // namespace detail

// q0(u): solve tau(q0, qdot, u) + tau_ext = 0 for q0 (eq. 14, footnote 7).
template <class Plant>
EquilibriumResult<Plant::P> equilibrium(const Plant& plant, const Vec<double, Plant::S>& u,
                                        const Vec<double, Plant::P>& q_init,
                                        const Vec<double, Plant::P>& qdot,
                                        const Vec<double, Plant::P>& tau_ext,
                                        const NewtonSettings& settings = {}) {
  constexpr int P = Plant::P;
  EquilibriumResult<P> res;
  Vec<double, P> q = q_init;
  auto jac = torque_slope(plant, q, qdot, u);
  Vec<double, P> r = jac.tau + tau_ext;
  double rnorm = r.cwiseAbs().maxCoeff();
  res.q0 = q;
  res.residual = rnorm;
  if (!std::isfinite(rnorm)) {
    res.status = SolveStatus::NonFinite;
    return res;
  }
  for (int it = 0; it < settings.max_iterations; ++it) {
    if (rnorm <= settings.residual_tol) {
      res.status = SolveStatus::Converged;
      res.iterations = it;
      return res;
    }
    const Mat<double, P, P> K = -jac.dtau_dq;
    Vec<double, P> dq = detail::newton_direction<P>(K, r, settings.singular_tol);
    const double dmax = dq.cwiseAbs().maxCoeff();
    if (dmax > settings.max_step) dq *= settings.max_step / dmax;
    // Backtracking on the residual (monotone decrease, Armijo-like).
    double alpha = 1.0;
    bool accepted = false;
    for (int bt = 0; bt <= settings.max_backtracks; ++bt, alpha *= 0.5) {
      const Vec<double, P> q_try = q + alpha * dq;
      auto jac_try = torque_slope(plant, q_try, qdot, u);
      const Vec<double, P> r_try = jac_try.tau + tau_ext;
      const double n_try = r_try.cwiseAbs().maxCoeff();
      if (settings.max_backtracks == 0 ||
          (std::isfinite(n_try) && n_try < rnorm * (1 - 1e-4 * alpha))) {
        q = q_try;
        jac = jac_try;
        r = r_try;
        rnorm = n_try;
        accepted = true;
        break;
      }
    }
    res.q0 = q;
    res.residual = rnorm;
    res.iterations = it + 1;
    if (!std::isfinite(rnorm)) {
      res.status = SolveStatus::NonFinite;
      return res;
    }
    if (!accepted || alpha * dmax <= settings.step_tol) {
      res.status = rnorm <= settings.residual_tol ? SolveStatus::Converged : SolveStatus::Stalled;
      return res;
    }
  }
  res.status = rnorm <= settings.residual_tol ? SolveStatus::Converged : SolveStatus::MaxIterations;
  return res;
}

// Convenience: zero velocity and load, plant's own starting guess.
template <class Plant>
EquilibriumResult<Plant::P> equilibrium(const Plant& plant, const Vec<double, Plant::S>& u,
                                        const NewtonSettings& settings = {}) {
  const Vec<double, Plant::P> zero = Vec<double, Plant::P>::Zero();
  return equilibrium(plant, u, plant.equilibrium_guess(u), zero, zero, settings);
}

// K = -d tau / d q at (q, qdot, u), eq. (15).
template <class Plant>
Mat<double, Plant::P, Plant::P> stiffness(
    const Plant& plant, const Vec<double, Plant::P>& q, const Vec<double, Plant::S>& u,
    const Vec<double, Plant::P>& qdot = Vec<double, Plant::P>::Zero()) {
  return -torque_slope(plant, q, qdot, u).dtau_dq;
}

// Equilibrium impedance as a function of the command alone: q0(u), K(u) =
// K(q0(u), u) and the total derivatives J_q0, J_k (eqs. 16-17 with xdot = 0).
template <int P, int S>
struct Impedance {
  Vec<double, P> q0;
  Mat<double, P, P> K;
  Mat<double, P, S> J_q0;     // d q0 / du
  Mat<double, P * P, S> J_k;  // d vec(K) / du (column-major vec)
  EquilibriumResult<P> info;
};

template <class Plant>
using ImpedanceOf = Impedance<Plant::P, Plant::S>;

template <class Plant>
ImpedanceOf<Plant> impedance_at_equilibrium(const Plant& plant, const Vec<double, Plant::S>& u,
                                            const Vec<double, Plant::P>& q_init,
                                            const Vec<double, Plant::P>& tau_ext,
                                            const NewtonSettings& settings = {}) {
  constexpr int P = Plant::P, S = Plant::S;
  const Vec<double, P> zero = Vec<double, P>::Zero();
  ImpedanceOf<Plant> out;
  out.info = equilibrium(plant, u, q_init, zero, tau_ext, settings);
  out.q0 = out.info.q0;
  const auto d = torque_derivatives(plant, out.q0, zero, u);
  out.K = -d.dtau_dq;
  bool singular = false;
  // tau(q0(u), u) = 0  =>  -K J_q0 + dtau/du = 0  =>  J_q0 = K^-1 dtau/du.
  out.J_q0 = detail::stiffness_solve<P, S>(out.K, d.dtau_du, settings.singular_tol, &singular);
  // vec(K(u)) = -vec(dtau/dq)(q0(u), u): total derivative through q0.
  out.J_k = -(d.d2tau_dqdu + d.d2tau_dq2 * out.J_q0);
  if (singular && out.info.status == SolveStatus::Converged)
    out.info.status = SolveStatus::Singular;
  return out;
}

template <class Plant>
ImpedanceOf<Plant> impedance_at_equilibrium(const Plant& plant, const Vec<double, Plant::S>& u,
                                            const NewtonSettings& settings = {}) {
  const Vec<double, Plant::P> zero = Vec<double, Plant::P>::Zero();
  return impedance_at_equilibrium(plant, u, plant.equilibrium_guess(u), zero, settings);
}

// Impedance along a state x = (q, qdot) as eqs. (14)-(17) define it: q0(x, u)
// solves tau(q0, qdot, u) + tau_ext = 0 with the state's velocity, K(x, u) is
// evaluated at the current q, and P_q0, P_k are the derivatives w.r.t. x.
template <int P, int S>
struct StateImpedance {
  Vec<double, P> q0;
  Mat<double, P, P> K;            // at the current state
  Mat<double, P, S> J_q0;         // d q0 / du
  Mat<double, P * P, S> J_k;      // d vec(K) / du at the current state
  Mat<double, P, 2 * P> P_q0;     // d q0 / dx
  Mat<double, P * P, 2 * P> P_k;  // d vec(K) / dx
  EquilibriumResult<P> info;
};

template <class Plant>
StateImpedance<Plant::P, Plant::S> impedance_at_state(const Plant& plant,
                                                      const Vec<double, 2 * Plant::P>& x,
                                                      const Vec<double, Plant::S>& u,
                                                      const Vec<double, Plant::P>& tau_ext,
                                                      const NewtonSettings& settings = {}) {
  constexpr int P = Plant::P, S = Plant::S;
  StateImpedance<P, S> out;
  const Vec<double, P> q = x.template head<P>();
  const Vec<double, P> qdot = x.template tail<P>();
  out.info = equilibrium(plant, u, q, qdot, tau_ext, settings);
  out.q0 = out.info.q0;
  // At the root: tau(q0, qdot, u) = -tau_ext; differentiate implicitly.
  const auto j0 = torque_jacobians(plant, out.q0, qdot, u);
  const Mat<double, P, P> K0 = -j0.dtau_dq;
  bool singular = false;
  Mat<double, P, P + S> rhs;
  rhs << j0.dtau_dqdot, j0.dtau_du;
  const Mat<double, P, P + S> sol =
      detail::stiffness_solve<P, P + S>(K0, rhs, settings.singular_tol, &singular);
  out.J_q0 = sol.template rightCols<S>();
  out.P_q0.template leftCols<P>().setZero();  // q0 does not depend on the current q
  out.P_q0.template rightCols<P>() = sol.template leftCols<P>();
  // K at the current state and its partial derivatives.
  const auto d = torque_derivatives(plant, q, qdot, u);
  out.K = -d.dtau_dq;
  out.J_k = -d.d2tau_dqdu;
  out.P_k.template leftCols<P>() = -d.d2tau_dq2;
  out.P_k.template rightCols<P>() = -d.d2tau_dqdqdot;
  if (singular && out.info.status == SolveStatus::Converged)
    out.info.status = SolveStatus::Singular;
  return out;
}

}  // namespace impedance_transfer
