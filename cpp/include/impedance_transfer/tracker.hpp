// Resolved equilibrium & stiffness tracking, eq. (18) of Sec. III-A:
//
//   u_dot = J^+ r_dot + (I - J^+ J) u0_dot,   r_dot = kappa_p (phi_target - phi(u)),
//
// on the features phi = (q0, vech(K)) of the plant at the equilibrium of the
// current command (ranges.hpp), with J = d phi / du = (J_q0; J_k) from the
// implicit function theorem (impedance.hpp).
//
// Design choices (documented here once):
// - Normalisation. Features are normalised by the robot's admissible
//   FeatureRanges (0..1 over each range) and commands by the command box, so
//   kappa_p is a plain rate [1/s], the pseudoinverse's minimum-norm choice is
//   unit free, and singular values are comparable across plants.
// - Feature selection and priorities (Sec. III-A, "eliminating rows of J" or
//   "pushing these features into the nullspace"): each feature has a
//   priority, 0 = not tracked (row dropped), 1 = primary, 2 = secondary. The
//   secondary task is resolved in the nullspace of the primary one with the
//   strict-priority rule (Siciliano & Slotine 1991):
//     u_dot = J1^+ r1 + (J2 N1)^+ (r2 - J2 J1^+ r1) + N12 u0_dot.
// - Nullspace objective u0_dot = -nullspace_gain (u_hat - u_hat_pref): a
//   gradient step toward a preferred command (box centre by default; e.g. the
//   lower pretension end of the MACCEPA's u2).
// - Damped least squares (Maciejewski & Klein 1988, Chiaverini 1997): with
//   sigma_min the smallest of the min(rows, free commands) singular values of
//   the normalised J, lambda^2 = lambda_max^2 (1 - (sigma_min/epsilon)^2) if
//   sigma_min < epsilon, else 0, plus the Levenberg-Marquardt term
//   dls_error_gain |e|^2 of the level's normalised error (Sugihara 2011,
//   "solvability-unconcerned" IK: bounded, convergent steps toward a
//   least-squares point for unreachable targets, no effect at e = 0), and
//   J^+ = J' (J J' + lambda^2)^-1 = (J'J + lambda^2)^-1 J' by an L D L' solve
//   on the side of J whose nonzero lines carry its rank (fixed size), with
//   sigma_min by Laguerre's iteration (small_eigen.hpp).
// - Command box: a bounded active-set loop on the linearised step (as in
//   bounded-variable least squares): a free command whose step would leave
//   the box is fixed on its bound (its column removed from J, the rest
//   resolved again), a fixed one is released when the task gradient pulls it
//   inward. A target outside the admissible set is therefore approached to a
//   KKT point of the box-constrained least-squares feature error instead of
//   winding up, and the command never leaves the box.
// - Rate limits (servo speed): the whole rate vector is scaled by one factor
//   so that |u_dot_i| <= rate_limit_i, which keeps its direction.
// - Discrete integration: u_next = clamp(u + dt u_dot) (explicit Euler at the
//   control period, as a servo that receives position set points).
// - Bounded, allocation-free work: fixed-size Eigen only; the equilibrium is
//   found by at most `newton_iterations` Newton steps (each with at most
//   `newton_backtracks` halvings) warm-started from the previous step's q0.
//   A step never throws and never loops unbounded: bad inputs are reported in
//   the status flags and the command is held.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "impedance_transfer/ranges.hpp"
#include "impedance_transfer/small_cholesky.hpp"
#include "impedance_transfer/small_eigen.hpp"
#include "impedance_transfer/small_linalg.hpp"

namespace impedance_transfer {

// Status of one tracker step: a bit set, 0 means tracking normally.
enum TrackerFlag : unsigned {
  kTrackerOk = 0,
  kTrackerBoxActive = 1u << 0,           // a command is held on the command box
  kTrackerRateLimited = 1u << 1,         // the rate was scaled down to the rate limit
  kTrackerDamped = 1u << 2,              // damped least squares active (near-singular J)
  kTrackerNotConverged = 1u << 3,        // Newton budget spent; features from the best iterate
  kTrackerNonFiniteTarget = 1u << 4,     // target NaN/inf: command held
  kTrackerNonFiniteCommand = 1u << 5,    // input command NaN/inf: last good command returned
  kTrackerNonFiniteImpedance = 1u << 6,  // impedance evaluated non-finite: command held
  kTrackerTargetSaturated = 1u << 7,     // target beyond kMaxNormalisedError ranges: error capped
  kTrackerNonFiniteStep = 1u << 8,       // a non-finite rate or diagnostic: command held
  kTrackerNonFiniteState = 1u << 9,      // co-simulated joint state not finite (track only)
};

// Largest normalised feature error |e_f| used by a step, in units of the
// feature's range: a target further away is unreachable anyway and only its
// direction matters, while its full size would overflow r_dot and the
// error-dependent damping. The step then sets kTrackerTargetSaturated.
inline constexpr double kMaxNormalisedError = 1e3;

// Bound of the tracker's gains (kappa_p, nullspace_gain, dls_error_gain) [1/s].
inline constexpr double kMaxGain = 1e6;

// Settings of the tracker, the same struct for every plant: vectors that
// depend on the plant's size (rate limits, preferred command, feature
// selection) are resolved and checked against the plant when a Tracker is
// built. Every default lives here.
struct TrackerSettings {
  double kappa_p = 50.0;  // feedback gain of r_dot [1/s] (Sec. III-A)
  double dt = 1e-3;       // control period [s]
  // Maximum |u_dot_i| [command unit/s] (servo speed): empty = unlimited, one
  // value = the same for every command, or S values.
  std::vector<double> rate_limit;
  // Tracked features by name (feature_names<P>()); empty = all of them.
  std::vector<std::string> features;
  // Tracked features resolved only in the nullspace of the others (strict
  // priority); each must also be tracked.
  std::vector<std::string> low_priority;
  double nullspace_gain = 0.0;  // gain of u0_dot toward the preferred command [1/s]
  // Preferred command of the nullspace objective: empty = the box centre, or S values.
  std::vector<double> preferred_command;
  double dls_epsilon = 1e-2;     // singular-value threshold of the damping rule (normalised)
  double dls_lambda_max = 5e-2;  // damping at sigma_min = 0 (normalised)
  // Error-dependent Levenberg-Marquardt term lambda^2 += dls_error_gain |e|^2
  // (Sugihara 2011): keeps the steps bounded and convergent when the target
  // is unreachable, vanishes as a reachable target is approached.
  double dls_error_gain = 0.5;
  int newton_iterations = 3;  // Newton steps per control period (warm started)
  int newton_backtracks = 4;  // line-search halvings per Newton step
  double newton_tol = 1e-13;  // equilibrium residual [N m] accepted as converged
};

template <int P, int S>
struct TrackerInfo {
  static constexpr int NF = num_features<P>();
  unsigned status = kTrackerOk;
  Vec<double, NF> phi = Vec<double, NF>::Zero();    // features at the input command (robot units)
  Vec<double, NF> error = Vec<double, NF>::Zero();  // normalised target - phi (0 if not tracked)
  Vec<double, S> u_dot = Vec<double, S>::Zero();    // applied command rate [command unit/s]
  double sigma_min = 0;       // smallest relevant singular value of the normalised primary J
  double lambda = 0;          // DLS damping used on the primary task
  int newton_iterations = 0;  // Newton steps this period
  double residual = 0;        // equilibrium residual |tau(q0, u)| [N m]
};

namespace detail {

// Damped pseudoinverse of A (M x S) with k meaningful singular values (the
// others are structurally zero: dropped rows or frozen commands). Returns
// sigma_min of those k and the damping used (rule above).
//
// J^+ = (A'A + lambda^2)^+ A' = A' (A A' + lambda^2)^+. Where the k singular
// values belong to exactly the k nonzero rows (or columns) of A, the Gram
// matrix of that side is nonsingular once the zero lines get a unit diagonal
// (those lines multiply zeros of A'): Laguerre's iteration for sigma_min^2
// (small_eigen.hpp) and one L D L' solve give J^+, 0.5-0.7 us for 5 x 6
// against 1.7 us for the eigen-decomposition. Otherwise (a secondary task
// whose rank is below its nonzero lines, or an undamped nearly singular A)
// the full eigen-decomposition of A'A drops the structural zeros explicitly.
template <int M, int S>
void damped_pinv(const Mat<double, M, S>& A, int k, double epsilon, double lambda_max,
                 double lambda2_error, Mat<double, S, M>* pinv, double* sigma_min, double* lambda,
                 bool* near_singular) {
  *near_singular = false;
  if (k <= 0) {
    pinv->setZero();
    *sigma_min = 0;
    *lambda = 0;
    return;
  }
  auto damping = [&](double s2min) {
    double lambda2 = 0;
    const double smin = std::sqrt(std::max(s2min, 0.0));
    if (smin < epsilon) {
      const double ratio = smin / epsilon;
      lambda2 = lambda_max * lambda_max * (1 - ratio * ratio);
      *near_singular = lambda2 > 0;
    }
    *sigma_min = smin;
    return lambda2 + lambda2_error;
  };
  int rows = 0, cols = 0;
  for (int f = 0; f < M; ++f) rows += A.row(f).cwiseAbs().maxCoeff() > 0 ? 1 : 0;
  for (int i = 0; i < S; ++i) cols += A.col(i).cwiseAbs().maxCoeff() > 0 ? 1 : 0;
  // Gram matrix G of one side (D x D); false where the fast path does not apply.
  auto gram_side = [&](const auto& G, auto solve) {
    constexpr int D = std::decay_t<decltype(G)>::RowsAtCompileTime;
    // Zero lines of G get a diagonal above every eigenvalue (its trace + 1)
    // for sigma_min, and a unit diagonal in the factor.
    Mat<double, D, D> H = G;
    const double trace = G.trace();
    for (int i = 0; i < D; ++i)
      if (!(G.row(i).cwiseAbs().maxCoeff() > 0)) H(i, i) = trace + 1.0;
    const double s2min = smallest_eigenvalue_psd<D>(H);
    const double lambda2 = damping(s2min);
    if (!(s2min + lambda2 > 1e-8 * std::max(trace, 1e-300))) {
      *near_singular = false;  // the fallback below decides
      return false;
    }
    for (int i = 0; i < D; ++i) H(i, i) = H(i, i) > trace ? 1.0 : G(i, i) + lambda2;
    SmallCholesky<D> llt;
    if (!llt.compute(H)) {
      *near_singular = false;  // the fallback below decides
      return false;
    }
    solve(llt);
    *lambda = std::sqrt(lambda2);
    return true;
  };
  // The smaller side where both qualify (a square block of nonzero lines).
  const bool row_side = k == rows && (k != cols || M <= S);
  if (row_side) {
    const Mat<double, M, M> GM = A * A.transpose();
    if (gram_side(GM, [&](const auto& llt) { *pinv = llt.solve(A).transpose(); })) return;
  }
  // The column side's Gram matrix, also the fallback's.
  const Mat<double, S, S> G = A.transpose() * A;
  if (!row_side && k == cols && gram_side(G, [&](const auto& llt) {
        *pinv = llt.template solve<M>(Mat<double, S, M>(A.transpose()));
      }))
    return;
  SymmetricEigen<S> es;
  es.compute(G);
  const Vec<double, S>& ev = es.values;  // ascending
  const double lambda2 = damping(ev[S - k]);
  const double floor = 1e-14 * std::max(ev[S - 1], 1e-300);
  Vec<double, S> d;
  for (int i = 0; i < S; ++i) {
    const double e = std::max(ev[i], 0.0) + lambda2;
    d[i] = (i >= S - k && e > floor) ? 1.0 / e : 0.0;
  }
  // Right to left: V diag(d) V' alone would carry entries up to 1 / floor.
  const auto& V = es.vectors;
  *pinv = V * (d.asDiagonal() * (V.transpose() * A.transpose()));
  *lambda = std::sqrt(lambda2);
}

}  // namespace detail

template <class Plant>
class Tracker {
 public:
  static constexpr int P = Plant::P;
  static constexpr int S = Plant::S;
  static constexpr int NF = num_features<P>();
  using Settings = TrackerSettings;
  using Info = TrackerInfo<P, S>;
  using CommandVec = Vec<double, S>;
  using FeatureVec = Vec<double, NF>;

  Tracker(const Plant& plant, const FeatureRanges<P>& ranges, const Settings& settings = {})
      : plant_(plant), ranges_(ranges), settings_(settings) {
    resolve();
    const CommandBox<S>& box = plant_.command_box();
    box_width_ = box.upper - box.lower;
    // A feature that is constant over the box (e.g. the off-diagonal stiffness
    // of decoupled joints) has an empty range: it is kept in robot units.
    for (int f = 0; f < NF; ++f) {
      const double w = ranges_.upper[f] - ranges_.lower[f];
      range_inv_[f] = w > 1e-12 * (1.0 + std::abs(ranges_.upper[f])) ? 1.0 / w : 1.0;
    }
    preferred_hat_ = box.normalise(preferred_);
    newton_.max_iterations = settings_.newton_iterations;
    newton_.max_backtracks = settings_.newton_backtracks;
    newton_.residual_tol = settings_.newton_tol;
    last_good_u_ = box.clamp(preferred_);
  }

  const Plant& plant() const { return plant_; }
  const Settings& settings() const { return settings_; }
  // Per-feature priority: 0 = not tracked, 1 = primary, 2 = secondary.
  const Eigen::Matrix<int, NF, 1>& priority() const { return priority_; }
  const CommandVec& rate_limit() const { return rate_limit_; }
  const CommandVec& preferred_command() const { return preferred_; }
  const FeatureRanges<P>& ranges() const { return ranges_; }

  // Start from command u: a full (default-budget, still bounded) Newton solve
  // gives the warm start of the following steps. Not needed before step():
  // the first step does it itself.
  void reset(const CommandVec& u) {
    const CommandVec uc = plant_.command_box().clamp(u);
    const auto eq = equilibrium(plant_, uc, plant_.equilibrium_guess(uc), Vec<double, P>::Zero(),
                                Vec<double, P>::Zero(), NewtonSettings{});
    warm_ = eq.q0.allFinite();
    q0_warm_ = eq.q0;
    J_q0_warm_.setZero();
    u_warm_ = uc;
    if (uc.allFinite()) last_good_u_ = uc;
  }
  void invalidate() { warm_ = false; }
  const Vec<double, P>& warm_start() const { return q0_warm_; }

  // One control period of eq. (18): current command u and target features
  // (robot units) -> next command. Allocation free, bounded, never throws.
  unsigned step(const CommandVec& u, const FeatureVec& phi_target, CommandVec* u_next, Info* info) {
    const CommandBox<S>& box = plant_.command_box();
    info->status = kTrackerOk;
    info->u_dot.setZero();
    info->error.setZero();
    if (!u.allFinite()) {
      *u_next = last_good_u_;
      info->status = kTrackerNonFiniteCommand;
      return info->status;
    }
    const CommandVec uc = box.clamp(u);
    if (!warm_) reset(uc);

    const Vec<double, P> zero = Vec<double, P>::Zero();
    // Warm start with a first-order predictor q0 + J_q0 (u - u_prev): the
    // Newton error starts at O(|du|^2), so one or two steps converge.
    Vec<double, P> q_init = q0_warm_ + J_q0_warm_ * (uc - u_warm_);
    if (!q_init.allFinite()) q_init = q0_warm_;
    const auto imp = impedance_at_equilibrium(plant_, uc, q_init, zero, newton_);
    info->newton_iterations = imp.info.iterations;
    info->residual = imp.info.residual;
    if (imp.info.status != SolveStatus::Converged && imp.info.status != SolveStatus::Singular)
      info->status |= kTrackerNotConverged;
    const FeatureVec phi = features(imp);
    const Mat<double, NF, S> J = feature_jacobian(imp);
    info->phi = phi;
    if (!phi.allFinite() || !J.allFinite() || !imp.q0.allFinite()) {
      warm_ = false;  // re-solve from the plant's guess next time
      *u_next = uc;
      info->status |= kTrackerNonFiniteImpedance;
      return info->status;
    }
    q0_warm_ = imp.q0;
    J_q0_warm_ = imp.J_q0;
    u_warm_ = uc;
    last_good_u_ = uc;
    if (!phi_target.allFinite()) {
      *u_next = uc;
      info->status |= kTrackerNonFiniteTarget;
      return info->status;
    }

    // Normalised task: J_hat = diag(1/range) J diag(box width), e = (target - phi)/range.
    const Mat<double, NF, S> Jh = range_inv_.asDiagonal() * J * box_width_.asDiagonal();
    FeatureVec e = range_inv_.cwiseProduct(phi_target - phi);
    for (int f = 0; f < NF; ++f) {
      if (priority_[f] == 0) e[f] = 0;
      if (!(std::abs(e[f]) <= kMaxNormalisedError)) {  // also a difference that overflowed
        e[f] = e[f] > 0 ? kMaxNormalisedError : -kMaxNormalisedError;
        info->status |= kTrackerTargetSaturated;
      }
    }
    info->error = e;
    const FeatureVec r_dot = settings_.kappa_p * e;
    const CommandVec u_hat = box.normalise(uc);
    const CommandVec u0_dot = -settings_.nullspace_gain * (u_hat - preferred_hat_);

    // Resolve the rate under the box: a small active-set loop (bounded) on the
    // linearised problem. A free command that would leave the box is fixed on
    // its bound; a fixed one is released when the task gradient pulls it
    // inward (KKT multiplier of the wrong sign). At a fixed point the command
    // is a KKT point of the box-constrained least-squares feature error.
    const double dt = settings_.dt;
    CommandVec free = CommandVec::Ones(), fixed_rate = CommandVec::Zero();
    FeatureVec w_tracked;
    for (int f = 0; f < NF; ++f) w_tracked[f] = priority_[f] > 0 ? 1.0 : 0.0;
    {  // start with the commands on a bound that the task gradient pushes outward
      const CommandVec g = Jh.transpose() * w_tracked.cwiseProduct(r_dot);
      for (int i = 0; i < S; ++i) {
        if ((u_hat[i] <= 1e-12 && g[i] < 0) || (u_hat[i] >= 1 - 1e-12 && g[i] > 0)) {
          free[i] = 0;
          fixed_rate[i] = ((u_hat[i] <= 0.5 ? 0.0 : 1.0) - u_hat[i]) / dt;
        }
      }
    }
    CommandVec uh_dot = CommandVec::Zero();
    bool box_active = false;
    for (int pass = 0; pass < 3 * S + 1; ++pass) {
      const CommandVec fixed = (CommandVec::Ones() - free).cwiseProduct(fixed_rate);
      uh_dot = resolve(Jh, r_dot - Jh * fixed, u0_dot, free, info) + fixed;
      // Most violating free command -> fixed on its bound.
      int worst = -1;
      double worst_v = 1e-12;
      for (int i = 0; i < S; ++i) {
        if (free[i] == 0) continue;
        const double next = u_hat[i] + dt * uh_dot[i];
        const double v = std::max(-next, next - 1.0);
        if (v > worst_v) worst_v = v, worst = i;
      }
      if (worst >= 0) {
        const double next = u_hat[worst] + dt * uh_dot[worst];
        free[worst] = 0;
        fixed_rate[worst] = ((next < 0 ? 0.0 : 1.0) - u_hat[worst]) / dt;
        continue;
      }
      // Fixed command whose multiplier has the wrong sign -> released.
      const CommandVec g = Jh.transpose() * w_tracked.cwiseProduct(r_dot - Jh * uh_dot);
      int release = -1;
      double best = 1e-12 * (1.0 + g.cwiseAbs().maxCoeff());
      for (int i = 0; i < S; ++i) {
        if (free[i] != 0) continue;
        const bool at_lower = u_hat[i] + dt * uh_dot[i] <= 0.5;
        const double pull = at_lower ? g[i] : -g[i];  // > 0: moving inward lowers the error
        if (pull > best) best = pull, release = i;
      }
      if (release < 0) break;
      free[release] = 1;
    }
    for (int i = 0; i < S; ++i) box_active = box_active || free[i] == 0;
    CommandVec u_dot = box_width_.cwiseProduct(uh_dot);
    double scale = 1.0;
    for (int i = 0; i < S; ++i) {
      const double a = std::abs(u_dot[i]);
      if (a > rate_limit_[i]) scale = std::min(scale, rate_limit_[i] / a);
    }
    if (scale < 1.0) {
      u_dot *= scale;
      info->status |= kTrackerRateLimited;
    }
    const CommandVec u_raw = uc + settings_.dt * u_dot;
    *u_next = box.clamp(u_raw);
    if (box_active || (*u_next - u_raw).cwiseAbs().maxCoeff() > 0)
      info->status |= kTrackerBoxActive;
    info->u_dot = (*u_next - uc) / settings_.dt;
    // Never report a step with a non-finite quantity inside: hold the command.
    if (!u_raw.allFinite() || !u_next->allFinite() || !info->u_dot.allFinite() ||
        !std::isfinite(info->sigma_min) || !std::isfinite(info->lambda) ||
        !std::isfinite(info->residual)) {
      *u_next = uc;
      info->u_dot.setZero();
      info->status |= kTrackerNonFiniteStep;
    }
    return info->status;
  }

 private:
  // Eq. (18) with two strict priority levels, on the free commands.
  CommandVec resolve(const Mat<double, NF, S>& Jh, const FeatureVec& r_dot,
                     const CommandVec& u0_dot, const CommandVec& free, Info* info) const {
    info->status &= ~static_cast<unsigned>(kTrackerDamped);
    Mat<double, NF, S> J1 = Jh * free.asDiagonal(), J2 = J1;
    FeatureVec r1 = r_dot, r2 = r_dot;
    int m1 = 0, m2 = 0;
    for (int f = 0; f < NF; ++f) {
      const int pr = priority_[f];
      if (pr != 1)
        J1.row(f).setZero(), r1[f] = 0;
      else
        ++m1;
      if (pr != 2)
        J2.row(f).setZero(), r2[f] = 0;
      else
        ++m2;
    }
    const int nfree = static_cast<int>(free.sum());
    const int k1 = std::min(m1, nfree), k2 = std::min(m2, nfree - k1);
    Mat<double, S, NF> J1p;
    double smin = 0, lambda = 0;
    bool near_singular = false;
    const double eg = settings_.dls_error_gain / (settings_.kappa_p * settings_.kappa_p);
    detail::damped_pinv<NF, S>(J1, k1, settings_.dls_epsilon, settings_.dls_lambda_max,
                               eg * r1.squaredNorm(), &J1p, &smin, &lambda, &near_singular);
    info->sigma_min = smin;
    info->lambda = lambda;
    if (near_singular) info->status |= kTrackerDamped;
    CommandVec ud = J1p * r1;
    Mat<double, S, S> N = Mat<double, S, S>::Identity() - J1p * J1;
    if (k2 > 0) {
      const Mat<double, NF, S> J2t = J2 * N;
      Mat<double, S, NF> J2tp;
      double s2 = 0, l2 = 0;
      bool ns2 = false;
      const FeatureVec r2_res = r2 - J2 * ud;
      detail::damped_pinv<NF, S>(J2t, k2, settings_.dls_epsilon, settings_.dls_lambda_max,
                                 eg * r2_res.squaredNorm(), &J2tp, &s2, &l2, &ns2);
      ud += J2tp * r2_res;
      N -= J2tp * J2t;
    }
    ud += N * free.cwiseProduct(u0_dot);
    return free.cwiseProduct(ud);
  }

  // Checks the settings against this plant and resolves the per-command and
  // per-feature vectors; every error names the setting and the value.
  void resolve() {
    const Settings& s = settings_;
    // Documented bounds (far beyond any real controller) that keep every
    // product of a step finite: gains and the period below kMaxGain / 10 s.
    auto bounded = [](const char* name, double v, double hi) {
      if (!(v <= hi))
        throw InvalidArgument(std::string(name) + " must be <= " + format_value(hi) + ", got " +
                              format_value(v));
    };
    require_positive("kappa_p", s.kappa_p);
    bounded("kappa_p", s.kappa_p, kMaxGain);
    require_positive("dt", s.dt);
    bounded("dt", s.dt, 10.0);
    if (s.rate_limit.size() != 0 && s.rate_limit.size() != 1 &&
        s.rate_limit.size() != static_cast<std::size_t>(S))
      throw InvalidArgument("rate_limit must be empty (unlimited), one value or " +
                            std::to_string(S) + " values, got " +
                            std::to_string(s.rate_limit.size()));
    for (int i = 0; i < S; ++i) {
      const double r = s.rate_limit.empty() ? std::numeric_limits<double>::infinity()
                                            : s.rate_limit[s.rate_limit.size() == 1 ? 0 : i];
      if (std::isnan(r) || !(r > 0) || (std::isfinite(r) && r < 1e-12))
        throw InvalidArgument("rate_limit[" + std::to_string(i) +
                              "] must be >= 1e-12 (inf = unlimited), got " + format_value(r));
      rate_limit_[i] = r;
    }
    const std::vector<std::string> names = feature_names<P>();
    auto index_of = [&](const std::string& name, const char* setting) {
      for (int f = 0; f < NF; ++f)
        if (names[f] == name) return f;
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw InvalidArgument(std::string(setting) + ": unknown feature '" + name + "' of " +
                            Plant::kName + "; valid: " + valid);
    };
    priority_.setConstant(s.features.empty() ? 1 : 0);
    for (const auto& n : s.features) priority_[index_of(n, "features")] = 1;
    for (const auto& n : s.low_priority) {
      const int f = index_of(n, "low_priority");
      if (priority_[f] == 0)
        throw InvalidArgument("low_priority feature '" + n +
                              "' must also be tracked (in features)");
      priority_[f] = 2;
    }
    require_nonnegative("nullspace_gain", s.nullspace_gain);
    bounded("nullspace_gain", s.nullspace_gain, kMaxGain);
    require_positive("dls_epsilon", s.dls_epsilon);
    bounded("dls_epsilon", s.dls_epsilon, 1e3);
    require_nonnegative("dls_lambda_max", s.dls_lambda_max);
    bounded("dls_lambda_max", s.dls_lambda_max, 1e3);
    require_nonnegative("dls_error_gain", s.dls_error_gain);
    bounded("dls_error_gain", s.dls_error_gain, kMaxGain);
    require_nonnegative("newton_tol", s.newton_tol);
    bounded("newton_tol", s.newton_tol, 1e3);
    if (s.newton_iterations < 1 || s.newton_iterations > 1000)
      throw InvalidArgument("newton_iterations must be in [1, 1000], got " +
                            std::to_string(s.newton_iterations));
    if (s.newton_backtracks < 0 || s.newton_backtracks > 60)
      throw InvalidArgument("newton_backtracks must be in [0, 60], got " +
                            std::to_string(s.newton_backtracks));
    const CommandBox<S>& box = plant_.command_box();
    if (!s.preferred_command.empty() && s.preferred_command.size() != static_cast<std::size_t>(S))
      throw InvalidArgument("preferred_command must be empty (the box centre) or " +
                            std::to_string(S) + " values, got " +
                            std::to_string(s.preferred_command.size()));
    for (int i = 0; i < S; ++i) {
      if (s.preferred_command.empty()) {
        preferred_[i] = 0.5 * (box.lower[i] + box.upper[i]);
        continue;
      }
      const double v = s.preferred_command[i];
      if (!std::isfinite(v) || v < box.lower[i] || v > box.upper[i])
        throw InvalidArgument("preferred_command[" + std::to_string(i) + "] = " + format_value(v) +
                              " must lie in the command box [" + format_value(box.lower[i]) + ", " +
                              format_value(box.upper[i]) + "] of " + Plant::kName);
      preferred_[i] = v;
    }
    for (int f = 0; f < NF; ++f) {
      require_finite("ranges.lower", ranges_.lower[f]);
      require_finite("ranges.upper", ranges_.upper[f]);
      if (!(ranges_.upper[f] >= ranges_.lower[f]))
        throw InvalidArgument("ranges: upper[" + std::to_string(f) +
                              "] = " + format_value(ranges_.upper[f]) +
                              " must be >= lower = " + format_value(ranges_.lower[f]));
    }
  }

  Plant plant_;
  FeatureRanges<P> ranges_;
  Settings settings_;
  Eigen::Matrix<int, NF, 1> priority_;
  CommandVec rate_limit_;
  CommandVec preferred_;
  NewtonSettings newton_;
  CommandVec box_width_;
  FeatureVec range_inv_;
  CommandVec preferred_hat_;
  // Workspace carried between steps.
  Vec<double, P> q0_warm_ = Vec<double, P>::Zero();
  Mat<double, P, S> J_q0_warm_ = Mat<double, P, S>::Zero();
  CommandVec u_warm_ = CommandVec::Zero();
  CommandVec last_good_u_;
  bool warm_ = false;
};

}  // namespace impedance_transfer
