// The tracking loop: the eq. (18) tracker run over a whole reference, and
// optionally the co-simulation of the robot's joint dynamics (eq. 30, with
// the servo lag of docs/models.md) driven by its commands. The tracker feeds back
// the model features of its own commands, as the paper's controller does;
// the simulation shows what the joint does under them.
#pragma once

#include "impedance_transfer/batch.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/tracker.hpp"

namespace impedance_transfer {

struct TrackOptions {
  bool simulate = false;      // co-simulate the joint dynamics
  bool servo = false;         // with servo lag (plants with kHasServo only)
  double servo_alpha = 25.0;  // servo bandwidth alpha [1/s]
  Integrator method = Integrator::RK4;
  Eigen::VectorXd x0;  // start state (NX,); empty = at rest at the equilibrium of u_init
};

// A tracked trajectory: u[t] is the command held over period t, phi[t] its
// features; u[0] = u_init and u[t + 1] = step(u[t], phi_target[t]);
// x[t + 1] is the state after period t under u[t].
struct TrackerResult {
  RowMatrix u;      // (T, S)
  RowMatrix phi;    // (T, NF) features at u[t], robot units
  RowMatrix error;  // (T, NF) normalised target - phi (0 where untracked)
  Eigen::Matrix<unsigned, Eigen::Dynamic, 1> status;  // (T,) TrackerFlag bits
  Eigen::VectorXi newton_iterations;                  // (T,)
  Eigen::VectorXd sigma_min;                          // (T,)
  Eigen::VectorXd u_next;                             // (S,) command after the last period
  RowMatrix x;                                        // (T+1, NX) when simulated, else (0, 0)
  double dt = 0;                                      // control period [s]
  int P = 0;
  bool servo = false;  // x includes the servo states
};

namespace detail {

template <class Plant, bool kServo>
void run_track(Tracker<Plant>& tracker, const RowMatrixRef& targets,
               const Vec<double, Plant::S>& u0, const TrackOptions& opt, TrackerResult* out) {
  constexpr int P = Plant::P, S = Plant::S, NF = num_features<P>();
  using Dyn = JointDynamics<Plant, kServo>;
  constexpr int NX = Dyn::NX;
  const Eigen::Index T = targets.rows();
  const Dyn dyn(tracker.plant(), kServo ? opt.servo_alpha : 25.0);
  Vec<double, NX> x = Vec<double, NX>::Zero();
  if (opt.simulate) {
    if (opt.x0.size() != 0) {
      if (opt.x0.size() != NX)
        throw InvalidArgument("x0 must have " + std::to_string(NX) + " elements, got " +
                              std::to_string(opt.x0.size()));
      for (int i = 0; i < NX; ++i) require_finite("x0", opt.x0[i]);
      x = opt.x0;
    } else {  // at rest at the equilibrium of u_init, servos settled
      x.template head<P>() = equilibrium(tracker.plant(), u0).q0;
      if constexpr (kServo) x.template segment<S>(2 * P) = u0;
    }
    out->x.resize(T + 1, NX);
    for (int i = 0; i < NX; ++i) out->x(0, i) = x[i];
  }
  out->u.resize(T, S);
  out->phi.resize(T, NF);
  out->error.resize(T, NF);
  out->status.resize(T);
  out->newton_iterations.resize(T);
  out->sigma_min.resize(T);
  tracker.reset(u0);
  Vec<double, S> u = tracker.plant().command_box().clamp(u0), un;
  TrackerInfo<P, S> info;
  const double dt = tracker.settings().dt;
  for (Eigen::Index t = 0; t < T; ++t) {
    tracker.step(u, row_at<NF>(targets, t), &un, &info);
    for (int i = 0; i < S; ++i) out->u(t, i) = u[i];
    for (int f = 0; f < NF; ++f) {
      out->phi(t, f) = info.phi[f];
      out->error(t, f) = info.error[f];
    }
    out->status[t] = info.status;
    out->newton_iterations[t] = info.newton_iterations;
    out->sigma_min[t] = info.sigma_min;
    if (opt.simulate) {
      x = dyn.template step<double>(x, u, dt, opt.method);
      for (int i = 0; i < NX; ++i) out->x(t + 1, i) = x[i];
      if (!x.allFinite()) out->status[t] |= kTrackerNonFiniteState;  // diverged (flagged)
    }
    u = un;
  }
  out->u_next = u;
  out->dt = dt;
  out->P = P;
  out->servo = kServo && opt.simulate;
}

}  // namespace detail

// Runs a copy of `tracker` (its warm start is untouched) over targets
// (T, NF) from u_init (S,).
template <class Plant>
TrackerResult track(const Tracker<Plant>& tracker, const RowMatrixRef& targets,
                    const Eigen::VectorXd& u_init, const TrackOptions& opt = {}) {
  constexpr int S = Plant::S, NF = num_features<Plant::P>();
  check_rows("phi_target", targets, NF, /*allow_empty=*/true);
  if (u_init.size() != S)
    throw InvalidArgument("u_init must have " + std::to_string(S) + " elements, got " +
                          std::to_string(u_init.size()));
  for (int i = 0; i < S; ++i) require_finite("u_init", u_init[i]);
  check_in_box(tracker.plant(), "u_init", RowMatrix(u_init.transpose()));
  Tracker<Plant> copy = tracker;
  TrackerResult out;
  if (opt.servo) {
    if constexpr (Plant::kHasServo) {
      require_positive("servo_alpha", opt.servo_alpha);
      if (!(opt.servo_alpha <= kMaxServoAlpha))
        throw InvalidArgument("servo_alpha must be <= " + format_value(kMaxServoAlpha) +
                              " 1/s, got " + format_value(opt.servo_alpha));
      detail::run_track<Plant, true>(copy, targets, u_init, opt, &out);
    } else {
      throw InvalidArgument(std::string(Plant::kName) + " has no servo-lag model (servo = True)");
    }
  } else {
    detail::run_track<Plant, false>(copy, targets, u_init, opt, &out);
  }
  return out;
}

}  // namespace impedance_transfer
