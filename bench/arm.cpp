// Benchmarks of the two-link arms (docs/arm.md):
//
// (a) The eq. (18) tracker step (tracker.hpp) of every robot arm on a moving
//     5-feature target (q0_0, q0_1, K_00, K_01, K_11), against a naive eq. (18) in
//     the same process: dynamic-size Eigen, features from a full Newton
//     equilibrium with K by central differences of the torque, the feature
//     Jacobian by central differences of those features, the damped
//     pseudoinverse from a JacobiSVD, and the command clamped to the box.
//     Steps timed one by one (median, p99, p99.9, max; each includes the clock
//     overhead, also reported) and in blocks of 100; heap allocations counted
//     over the timed steps (alloc_counter.hpp); the two trackers' next commands
//     compared from the same inputs.
// (b) ILQG on the arm reaching problem (arm_reach.hpp: T = 50, dt = 0.01, RK4,
//     the box of each arm, with and without a divergent field) on every
//     registered arm, and on HumanArm at T = 50 to 5000 over the same 0.5 s:
//     our solver's time per solve and optimum, with default settings (the mode
//     by rule) and in DDP mode. Built twice from this file: the plain binary's
//     baseline is our DDP mode; the peer target
//     impedance-transfer-bench-arm-crocoddyl (bench/peers) adds crocoddyl's
//     BoxFDDP and BoxDDP on the same discrete model (the library's) and uses
//     BoxFDDP at th_stop 1e-12, which reaches our optimum, as the baseline.
//
// (c) What one step's derivatives cost on each arm (time_derivatives).
// (d) With --spread N: the reaches of (b) from the box midpoint and N - 1
//     neighbours moved by 1e-12 of each command's range (the same starts for
//     every solver), one timed solve each. On the non-convex arms a solve's path
//     is chaotic, so one start says little about a solver's time or minimum.
//
// Usage: impedance-transfer-bench-arm [--json] [--steps N] [--repeats R]
//                                     [--horizons T1,T2,...] [--spread N]
//                                     [--max-extension A]
//                                     [--tracker-only | --ilqg-only |
//                                      --derivatives-only]
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "arm_reach.hpp"
#include "bench_common.hpp"
#include "impedance_transfer/tracker.hpp"

using namespace impedance_transfer;
using namespace impedance_transfer::bench;
using Clock = std::chrono::steady_clock;

namespace {

// ---------------------------------------------------------------- (a) tracker

// The moving target: the features of a command trajectory u*(t) that sweeps the
// middle 80 % of each command's range at incommensurate frequencies, so that
// every target is realisable (the bounding box of the feature ranges is not,
// for five coupled features).
template <class Plant>
std::vector<Vec<double, num_features<Plant::P>()>> moving_target(const Plant& plant, int steps,
                                                                 double dt) {
  const CommandBox<Plant::S>& box = plant.command_box();
  std::vector<Vec<double, num_features<Plant::P>()>> out(steps);
  Vec<double, Plant::P> q = plant.equilibrium_guess(box.lower);
  for (int t = 0; t < steps; ++t) {
    Vec<double, Plant::S> u;
    for (int i = 0; i < Plant::S; ++i)
      u[i] = box.lower[i] + (box.upper[i] - box.lower[i]) *
                                (0.5 + 0.4 * std::sin(2 * M_PI * (0.5 + 0.37 * i) * t * dt + i));
    const Vec<double, Plant::P> zero = Vec<double, Plant::P>::Zero();
    const auto imp = impedance_at_equilibrium(plant, u, q, zero);
    q = imp.q0;
    out[t] = features(imp);
  }
  return out;
}

// The naive eq. (18), written the textbook way on dynamic-size matrices.
template <class Plant>
class NaiveTracker {
 public:
  static constexpr int P = Plant::P, S = Plant::S, NF = num_features<P>();

  NaiveTracker(const Plant& plant, const FeatureRanges<P>& ranges, const TrackerSettings& s)
      : plant_(plant), s_(s), lower_(S), upper_(S), width_(S), range_inv_(NF) {
    for (int i = 0; i < S; ++i) {
      lower_[i] = plant.command_box().lower[i];
      upper_[i] = plant.command_box().upper[i];
      width_[i] = upper_[i] - lower_[i];
    }
    for (int f = 0; f < NF; ++f) {  // the tracker's normalisation rule
      const double w = ranges.upper[f] - ranges.lower[f];
      range_inv_[f] = w > 1e-12 * (1.0 + std::abs(ranges.upper[f])) ? 1.0 / w : 1.0;
    }
  }

  // phi(u) = (q0, vech K): q0 by a full Newton solve from the plant's guess,
  // K = -dtau/dq by central differences at q0.
  Eigen::VectorXd features_of(const Eigen::VectorXd& u) const {
    const Vec<double, S> uf = u;
    const auto eq = equilibrium(plant_, uf);
    const Eigen::VectorXd q0 = eq.q0;
    const double h = 1e-5;
    Eigen::MatrixXd K(P, P);
    for (int j = 0; j < P; ++j) {
      Eigen::VectorXd qp = q0, qm = q0;
      qp[j] += h;
      qm[j] -= h;
      const Vec<double, P> zero = Vec<double, P>::Zero();
      const Eigen::VectorXd tp = plant_.template torque<double>(Vec<double, P>(qp), zero, uf);
      const Eigen::VectorXd tm = plant_.template torque<double>(Vec<double, P>(qm), zero, uf);
      K.col(j) = -(tp - tm) / (2 * h);
    }
    Eigen::VectorXd phi(NF);
    phi.head(P) = q0;
    for (int i = 0, n = P; i < P; ++i)
      for (int j = i; j < P; ++j, ++n) phi[n] = 0.5 * (K(i, j) + K(j, i));
    return phi;
  }

  Eigen::VectorXd step(const Eigen::VectorXd& u, const Eigen::VectorXd& target) const {
    const Eigen::VectorXd phi = features_of(u);
    Eigen::MatrixXd J(NF, S);
    for (int i = 0; i < S; ++i) {  // central differences of phi(u)
      const double h = 1e-5 * width_[i];
      Eigen::VectorXd up = u, um = u;
      up[i] += h;
      um[i] -= h;
      J.col(i) = (features_of(up) - features_of(um)) / (2 * h);
    }
    // Normalised task and the damped least-squares rule of tracker.hpp.
    const Eigen::MatrixXd Jh = range_inv_.asDiagonal() * J * width_.asDiagonal();
    const Eigen::VectorXd r = s_.kappa_p * range_inv_.cwiseProduct(target - phi);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jh, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    const double smin = sigma.minCoeff();
    double lambda2 = 0;
    if (smin < s_.dls_epsilon) {
      const double ratio = smin / s_.dls_epsilon;
      lambda2 = s_.dls_lambda_max * s_.dls_lambda_max * (1 - ratio * ratio);
    }
    lambda2 += s_.dls_error_gain / (s_.kappa_p * s_.kappa_p) * r.squaredNorm();
    Eigen::VectorXd d(sigma.size());
    for (int i = 0; i < sigma.size(); ++i) d[i] = sigma[i] / (sigma[i] * sigma[i] + lambda2);
    const Eigen::MatrixXd Jp = svd.matrixV() * d.asDiagonal() * svd.matrixU().transpose();
    Eigen::VectorXd uh_dot = Jp * r;
    if (s_.nullspace_gain > 0) {  // (I - J^+ J) u0_dot toward the box centre
      const Eigen::VectorXd u_hat = (u - lower_).cwiseQuotient(width_);
      const Eigen::VectorXd u0_dot = -s_.nullspace_gain * (u_hat.array() - 0.5).matrix();
      uh_dot += (Eigen::MatrixXd::Identity(S, S) - Jp * Jh) * u0_dot;
    }
    const Eigen::VectorXd un = u + s_.dt * width_.cwiseProduct(uh_dot);
    return un.cwiseMax(lower_).cwiseMin(upper_);
  }

 private:
  Plant plant_;
  TrackerSettings s_;
  Eigen::VectorXd lower_, upper_, width_, range_inv_;
};

struct TrackerRow {
  std::string plant;
  int S = 0;
  Tail step, baseline;
  // A constant-work payload calibrated to the step's median and timed between
  // the steps: the tail the machine itself adds (interrupts, preemption).
  Tail reference;
  double block_median = 0, baseline_block = 0, clock_ns = 0, mean_newton = 0;
  double box_active = 0, damped = 0, not_converged = 0;  // fractions of steps
  double rms_error = 0, baseline_rms_error = 0;          // normalised feature error
  double max_command_gap = 0;  // max |u_ours - u_naive| / box width, same inputs
  long allocations = 0;
};

// A dependent chain of multiply-adds: constant work, no memory traffic.
inline double payload_sink = 0;
inline void payload(int n) {
  double x = payload_sink;
  for (int i = 0; i < n; ++i) x = x * 0.9999999 + 1e-9;
  payload_sink = x;
}
// The payload length whose median time is target_ns.
inline int calibrate_payload(double target_ns) {
  int n = 64;
  for (int round = 0; round < 6; ++round) {
    std::vector<double> t(2000);
    for (auto& x : t) {
      const auto t0 = Clock::now();
      payload(n);
      x = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    }
    const double med = tail(t).median;
    n = std::max(1, static_cast<int>(n * target_ns / std::max(med, 1.0)));
  }
  return n;
}

// Single-step times of ns->size() tracker steps from u0 on the targets, with
// after(t) run untimed after step t; the tracker is reset to u0 before and
// after. Allocation free (ns is sized by the caller).
template <class T, class Targets, class After>
void time_steps(T* tracker, const Targets& targets, const typename T::CommandVec& u0,
                std::vector<double>* ns, After&& after) {
  typename T::Info info;
  typename T::CommandVec u = u0, un;
  tracker->reset(u);
  for (std::size_t t = 0; t < ns->size(); ++t) {
    const auto t0 = Clock::now();
    tracker->step(u, targets[t], &un, &info);
    (*ns)[t] = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    u = un;
    after(t);
  }
  tracker->reset(u0);
}

template <class Plant>
TrackerRow bench_tracker(const Plant& plant, int steps, double nullspace_gain = 0.0) {
  using T = Tracker<Plant>;
  constexpr int S = T::S, NF = T::NF;
  const auto ranges = compute_ranges(plant);
  TrackerSettings s;
  s.nullspace_gain = nullspace_gain;
  const auto targets = moving_target(plant, steps, s.dt);
  const CommandBox<S>& box = plant.command_box();
  const Vec<double, S> u_start = 0.5 * (box.lower + box.upper);
  TrackerRow row;
  row.plant = Plant::kName;
  if (nullspace_gain > 0) row.plant += " ns=" + std::to_string(static_cast<int>(nullspace_gain));
  row.S = S;

  T tracker(plant, ranges, s);
  typename T::Info info;
  Vec<double, S> u = u_start, un;
  tracker.reset(u);
  for (int t = 0; t < std::min(steps, 1000); ++t) tracker.step(u, targets[t], &u, &info);
  std::vector<double> ns(steps), ref(steps), calibration(std::min(steps, 2000));
  time_steps(&tracker, targets, u_start, &calibration, [](std::size_t) {});
  const int work = calibrate_payload(tail(calibration).median);
  const long a0 = alloc_counter::allocations();
  time_steps(&tracker, targets, u_start, &ns, [&](std::size_t t) {
    const auto t0 = Clock::now();
    payload(work);
    ref[t] = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
  });
  row.allocations = alloc_counter::allocations() - a0;
  row.step = tail(ns);
  row.reference = tail(ref);
  // Untimed pass from the same start: status flags, Newton count, tracking error.
  u = u_start;
  tracker.reset(u);
  double se = 0;
  int counted = 0;
  for (int t = 0; t < steps; ++t) {
    const unsigned st = tracker.step(u, targets[t], &un, &info);
    u = un;
    row.mean_newton += info.newton_iterations;
    row.box_active += (st & kTrackerBoxActive) != 0;
    row.damped += (st & kTrackerDamped) != 0;
    row.not_converged += (st & kTrackerNotConverged) != 0;
    if (t >= 500) se += info.error.squaredNorm() / NF, ++counted;  // after the initial transient
  }
  row.mean_newton /= steps;
  row.box_active /= steps;
  row.damped /= steps;
  row.not_converged /= steps;
  row.rms_error = std::sqrt(se / std::max(1, counted));
  // Blocks of 100 steps (no per-step clock overhead).
  std::vector<double> blocks;
  u = u_start;
  tracker.reset(u);
  for (int b = 0; b + 100 <= steps; b += 100) {
    const auto t0 = Clock::now();
    for (int t = b; t < b + 100; ++t) {
      tracker.step(u, targets[t], &un, &info);
      u = un;
    }
    blocks.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / 100);
  }
  row.block_median = tail(blocks).median;
  row.clock_ns = bench::clock_overhead_ns();

  // Baseline on the same targets (fewer steps: it is ~100x slower).
  const NaiveTracker<Plant> naive(plant, ranges, s);
  const int nb = std::min(steps, 5000);
  std::vector<double> bns(nb);
  Eigen::VectorXd ub = u_start;
  double seb = 0;
  int countb = 0;
  const auto tb0 = Clock::now();
  for (int t = 0; t < nb; ++t) {
    const Eigen::VectorXd tg = targets[t];
    const auto t0 = Clock::now();
    const Eigen::VectorXd ub2 = naive.step(ub, tg);
    const auto t1 = Clock::now();
    ub = ub2;
    bns[t] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  row.baseline_block = std::chrono::duration<double, std::nano>(Clock::now() - tb0).count() / nb;
  row.baseline = tail(bns);
  // The naive tracker's own tracking error (its features at its commands).
  {
    Eigen::VectorXd ue = u_start;
    Eigen::VectorXd rinv(NF);
    for (int f = 0; f < NF; ++f) {
      const double w = ranges.upper[f] - ranges.lower[f];
      rinv[f] = w > 1e-12 * (1.0 + std::abs(ranges.upper[f])) ? 1.0 / w : 1.0;
    }
    for (int t = 0; t < nb; ++t) {
      const Eigen::VectorXd tg = targets[t];
      if (t >= 500) {
        seb += rinv.cwiseProduct(tg - naive.features_of(ue)).squaredNorm() / NF;
        ++countb;
      }
      ue = naive.step(ue, tg);
    }
  }
  row.baseline_rms_error = std::sqrt(seb / std::max(1, countb));
  // Same inputs, both trackers: the largest difference of the next command.
  {
    T tr2(plant, ranges, s);
    Vec<double, S> uc = u_start, uo;
    tr2.reset(uc);
    for (int t = 0; t < std::min(nb, 2000); ++t) {
      tr2.step(uc, targets[t], &uo, &info);
      const Eigen::VectorXd unv = naive.step(Eigen::VectorXd(uc), Eigen::VectorXd(targets[t]));
      for (int i = 0; i < S; ++i)
        row.max_command_gap =
            std::max(row.max_command_gap, std::abs(uo[i] - unv[i]) / (box.upper[i] - box.lower[i]));
      uc = uo;
    }
  }
  return row;
}

// ------------------------------------------------------------------- (b) ILQG

struct Timing {
  double median = 0, q25 = 0, q75 = 0;  // seconds per solve
};

Timing time_it(const std::function<void()>& f, int repeats) {
  std::vector<double> t;
  f();  // warm up (workspace, caches)
  for (int r = 0; r < repeats; ++r) {
    const auto a = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  auto q = [&](double p) { return t[static_cast<std::size_t>(p * (t.size() - 1))]; };
  return {q(0.5), q(0.25), q(0.75)};
}

struct Row {
  std::string problem, solver;
  int horizon = 0;
  double cost = 0;
  int iterations = 0;
  int full_iterations = 0;  // iterations with a complete backward pass
  Timing time;
  double ratio = 0;      // median time / the group baseline's median time
  std::string baseline;  // which solver the ratio refers to
  double cost_gap = 0;   // (cost - best cost of the group) / |best cost|
  std::string status;
};

// --max-extension: IlqgSettings::max_extension of our solves (1: iLQR without its
// longer steps, the same binary's A/B of that setting).
double max_extension = IlqgSettings{}.max_extension;

// Our settings: the defaults (the mode by rule, ilqg.hpp's uses_second_order, and the
// default tolerances) or DDP forced; every solver gets 2000 iterations.
IlqgSettings bench_settings(int mode) {  // -1 default, 1 DDP
  IlqgSettings s;
  if (mode >= 0) s.second_order = mode == 1;
  s.max_iterations = 2000;
  s.max_extension = max_extension;
  return s;
}

template <class Model>
Row run_ours(const Model& model, const IlqgProblem<Model::NX, Model::NU>& p,
             const std::vector<Vec<double, Model::NU>>& u0, int mode, int repeats) {
  IlqgSolver<Model> solver(model);
  const IlqgSettings s = bench_settings(mode);
  IlqgResult<Model::NX, Model::NU> r;
  Row row;
  row.time = time_it([&] { r = solver.solve(p, u0, s); }, repeats);
  const bool ddp = uses_second_order<Model>(s, p.cost);
  row.solver = mode < 0 ? (ddp ? "ours default (DDP)" : "ours default (iLQR)") : "ours DDP";
  row.horizon = p.horizon;
  row.cost = r.info.cost;
  row.iterations = r.info.iterations;
  row.full_iterations = r.info.iterations - r.info.backward_failures;
  row.status = ilqg_status_name(r.info.status);
  return row;
}

void finish_group(std::vector<Row>& rows, std::size_t first, const std::string& problem,
                  const std::string& baseline) {
  double best = rows[first].cost, tb = 0;
  for (std::size_t i = first; i < rows.size(); ++i) best = std::min(best, rows[i].cost);
  for (std::size_t i = first; i < rows.size(); ++i)
    if (rows[i].solver == baseline) tb = rows[i].time.median;
  for (std::size_t i = first; i < rows.size(); ++i) {
    rows[i].problem = problem;
    rows[i].cost_gap = (rows[i].cost - best) / std::max(1e-300, std::abs(best));
    rows[i].baseline = baseline;
    rows[i].ratio = tb > 0 ? rows[i].time.median / tb : 0.0;
  }
}

// (d) One solver's solves of one problem from the spread of warm starts.
struct SpreadRow {
  std::string problem, solver;
  std::vector<int> iterations;
  std::vector<double> times, costs;  // [s], J
  int ddp_switches = 0;              // ours: solves that ended in DDP mode
};

template <class T>
T median_of(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The box midpoint and n - 1 neighbours, each command moved by 1e-12 of its range
// times a standard normal draw (seed 17).
template <class Model>
std::vector<std::vector<Vec<double, Model::NU>>> spread_starts(const Model& model, int T, int n) {
  constexpr int NU = Model::NU;
  const Vec<double, NU> lo = model.command_lower(), hi = model.command_upper();
  const Vec<double, NU> mid = 0.5 * (lo + hi);
  std::mt19937 gen(17);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<std::vector<Vec<double, NU>>> starts(n, std::vector<Vec<double, NU>>(T, mid));
  for (int k = 1; k < n; ++k)
    for (auto& u : starts[k])
      for (int j = 0; j < NU; ++j) u[j] += 1e-12 * (hi[j] - lo[j]) * z(gen);
  return starts;
}

template <class Model>
SpreadRow spread_ours(const Model& model, const IlqgProblem<Model::NX, Model::NU>& p,
                      const std::vector<std::vector<Vec<double, Model::NU>>>& starts) {
  IlqgSolver<Model> solver(model);
  const IlqgSettings s = bench_settings(-1);
  SpreadRow row;
  row.solver = "ours default";
  solver.solve(p, starts[0], s);  // warm up
  for (const auto& u0 : starts) {
    const auto a = Clock::now();
    const auto r = solver.solve(p, u0, s);
    row.times.push_back(std::chrono::duration<double>(Clock::now() - a).count());
    row.iterations.push_back(r.info.iterations);
    row.costs.push_back(r.info.cost);
    row.ddp_switches += r.info.second_order && !uses_second_order<Model>(s, p.cost);
  }
  return row;
}

// (c) What one step's derivatives cost on an arm model, each per step (median
// of 9 blocks of n evaluations along a spread of states): the step, the
// closed-form A, B (step_jacobians.hpp), A, B by forward-mode AD through the
// step, F_zz by duals over the closed form (what DDP uses) and by second-order
// jets through the step.
struct DerivativeCosts {
  double step = 0, closed = 0, ad = 0, fzz_duals = 0, fzz_jets = 0;  // us per step
};
template <class Model>
DerivativeCosts time_derivatives(const Model& model, const V4& x0) {
  constexpr int NU = Model::NU;
  using SD = StepDerivatives<Model>;
  const Vec<double, NU> u = 0.5 * (model.command_lower() + model.command_upper());
  Mat<double, 4, 4> A;
  Mat<double, 4, NU> B;
  typename SD::Hessians H;
  double sink = 0;
  auto per_call = [&](auto&& f, int n) {
    std::vector<double> t;
    for (int b = 0; b < 9; ++b) {
      const auto a = Clock::now();
      for (int i = 0; i < n; ++i) {
        V4 x = x0;
        x[0] += 1e-3 * std::sin(0.1 * i);
        x[2] += 0.5 * std::cos(0.07 * i);
        sink += f(x);
      }
      t.push_back(std::chrono::duration<double>(Clock::now() - a).count() * 1e6 / n);
    }
    std::sort(t.begin(), t.end());
    return t[4];
  };
  DerivativeCosts c;
  c.step = per_call([&](const V4& x) { return model.template step<double>(x, u)[0]; }, 20000);
  c.closed = per_call(
      [&](const V4& x) { return model.step_derivatives(x, u, &A, &B, nullptr)[0] + A(2, 0); },
      20000);
  c.ad =
      per_call([&](const V4& x) { return SD::first_ad(model, x, u, &A, &B)[0] + A(2, 0); }, 5000);
  c.fzz_duals = per_call(
      [&](const V4& x) { return model.step_derivatives(x, u, &A, &B, &H)[0] + H[2](0, 0); }, 1000);
  c.fzz_jets = per_call(
      [&](const V4& x) { return SD::second_ad(model, x, u, &A, &B, &H)[0] + H[2](0, 0); }, 1000);
  if (sink == 0.123456789) std::printf(" ");  // keep the work
  return c;
}

}  // namespace

#ifdef IT_WITH_CROCODDYL
#include "crocoddyl_arm.hpp"  // needs Row; peer target only
#endif

int main(int argc, char** argv) {
  bool json = false, tracker_part = true, ilqg_part = true, derivative_part = true;
  int steps = 100000, repeats = 0;
  double beta = 100.0, nullspace_gain = 10.0;
  ArmReach defaults;
  double w_activation = defaults.w_activation, w_effort = defaults.w_effort;
  double th_stop_tight = 1e-12;                 // crocoddyl's th_stop of the baseline rows
  std::vector<int> horizons = {50, 500, 5000};  // the scaling rows (--horizons)
  int spread = 0;                               // warm starts of part (d); 0: off
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json"))
      json = true;
    else if (!std::strcmp(argv[i], "--tracker-only"))
      ilqg_part = derivative_part = false;
    else if (!std::strcmp(argv[i], "--ilqg-only"))
      tracker_part = derivative_part = false;
    else if (!std::strcmp(argv[i], "--derivatives-only"))
      tracker_part = ilqg_part = false;
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--beta") && i + 1 < argc)
      beta = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--nullspace-gain") && i + 1 < argc)
      nullspace_gain = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--activation-effort") && i + 1 < argc)
      w_activation = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--torque-effort") && i + 1 < argc)
      w_effort = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--spread") && i + 1 < argc)
      spread = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-extension") && i + 1 < argc)
      max_extension = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--th-stop") && i + 1 < argc)
      th_stop_tight = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--horizons") && i + 1 < argc) {
      horizons.clear();
      for (const char* c = argv[++i]; *c;) {
        char* end = nullptr;
        const long T = std::strtol(c, &end, 10);
        if (end == c || T < 1 || T > 100000) {
          std::fprintf(stderr, "--horizons takes steps in [1, 100000] separated by commas\n");
          return 2;
        }
        horizons.push_back(static_cast<int>(T));
        c = *end == ',' ? end + 1 : end;
      }
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--json] [--steps N >= 1000] [--repeats R >= 1] [--beta N/m] "
          "[--nullspace-gain 1/s] [--activation-effort W] [--torque-effort W] [--th-stop T] "
          "[--horizons T1,T2,...] [--spread N] [--max-extension A >= 1] "
          "[--tracker-only | --ilqg-only | --derivatives-only]\n",
          argv[0]);
      return 2;
    }
  }
  if (steps < 1000) {
    std::fprintf(stderr, "--steps must be >= 1000, got %d\n", steps);
    return 2;
  }
  if (spread < 0 || spread > 1000) {
    std::fprintf(stderr, "--spread must be in [0, 1000], got %d\n", spread);
    return 2;
  }
  if (repeats < 0) {
    std::fprintf(stderr, "--repeats must be >= 1, got %d\n", repeats);
    return 2;
  }
  if (!(beta > 0 && std::isfinite(beta)) ||
      !(nullspace_gain > 0 && std::isfinite(nullspace_gain))) {
    std::fprintf(stderr, "--beta and --nullspace-gain must be finite and > 0, got %g and %g\n",
                 beta, nullspace_gain);
    return 2;
  }
  try {
    bench_settings(-1).validate();  // --max-extension, by the settings' own rule
  } catch (const std::exception& e) {
    std::fprintf(stderr, "--max-extension: %s\n", e.what());
    return 2;
  }
  if (!(th_stop_tight > 0 && std::isfinite(th_stop_tight))) {
    std::fprintf(stderr, "--th-stop must be finite and > 0, got %g\n", th_stop_tight);
    return 2;
  }
  if (!(w_activation >= 0 && w_effort >= 0 && std::isfinite(w_activation + w_effort)) ||
      w_activation + w_effort == 0) {
    std::fprintf(stderr,
                 "--activation-effort and --torque-effort must be finite, >= 0 and not both 0, "
                 "got %g and %g\n",
                 w_activation, w_effort);
    return 2;
  }

  std::vector<TrackerRow> trows;
  if (tracker_part) {
    for_each_plant_type([&](auto plant) {  // every robot arm of the registry
      using Plant = decltype(plant);
      using Body = std::decay_t<decltype(plant.joint())>;
      if constexpr (Plant::kRole == PlantRole::Robot && Body::kHasKinematics)
        trows.push_back(bench_tracker(plant, steps));
    });
    // With 6 commands for 5 features the minimum-norm rate drifts along the
    // one-dimensional nullspace onto the box; a nullspace pull toward the box
    // centre keeps the coupled arm inside it (the naive tracker gets the same term).
    trows.push_back(bench_tracker(CoupledVsaArm(), steps, nullspace_gain));
  }

  std::vector<Row> rows;
  std::vector<SpreadRow> srows;  // part (d)
  double model_gap = 0;          // ArmRk4 against the library, worst relative deviation
#ifdef IT_WITH_CROCODDYL
  char tight[48];
  std::snprintf(tight, sizeof tight, "crocoddyl BoxFDDP (%.0e)", th_stop_tight);
  const std::string baseline = tight;  // the peer at our optimum
#else
  const std::string baseline = "ours DDP";
#endif
  std::vector<std::pair<std::string, DerivativeCosts>> drows;
  if (derivative_part) {
    ArmReach reach;
    reach.beta = beta;  // field on: every term of the flow
    auto one = [&](auto plant) {
      drows.emplace_back(decltype(plant)::kName,
                         time_derivatives(reach.model(plant), reach.x0(plant.joint())));
    };
    one(HumanArm());
    one(MaccepaArm());
    one(QbMoveArm());
    one(CoupledVsaArm());
  }

  if (ilqg_part) {
    // The hand-written HumanArm model must be the library's problem: check it on a
    // spread of states and commands, with and without the field, before timing anything.
    const HumanArm human;
    for (double b : {0.0, beta}) {
      ArmReach reach;
      reach.beta = b;
      reach.w_activation = w_activation;
      reach.w_effort = w_effort;
      const ArmModel model = reach.model(human);
      const ArmRk4 rk4(human, reach);
      const V4 x0 = reach.x0(human.joint());
      for (int k = 0; k < 64; ++k) {
        const double a = 0.37 * k;
        const V4 x = x0 + V4(0.3 * std::sin(a), 0.3 * std::cos(1.3 * a), 2 * std::sin(2.1 * a),
                             2 * std::cos(0.7 * a));
        V6 u;
        for (int m = 0; m < 6; ++m) u[m] = 0.5 + 0.5 * std::sin(a + 1.1 * m);
        model_gap = std::max(model_gap, rk4.check(model, x, u));
      }
    }
    if (model_gap > 1e-9) {
      std::fprintf(stderr, "arm_reach.hpp's hand-written model deviates from the library by %g\n",
                   model_gap);
      return 1;
    }
    const int R = repeats > 0 ? repeats : 21;
    // One problem on one arm: ours (default settings, and DDP) and crocoddyl,
    // all on the library's discrete model, from the box midpoint; with all_solvers
    // and --spread also part (d), ours and the baseline from the spread of starts.
    auto group = [&](auto plant, const ArmReach& reach, const std::string& problem, int reps,
                     bool all_solvers) {
      const auto model = reach.model(plant);
      using Model = std::decay_t<decltype(model)>;
      constexpr int NU = Model::NU;
      IlqgSolver<Model> maker(model);
      const V4 x0 = reach.x0(plant.joint());
      const Cost<4, NU> cost = reach.cost<NU>();
      const IlqgProblem<4, NU> p = maker.make_problem(x0, reach.horizon, cost);
      const Vec<double, NU> mid = 0.5 * (model.command_lower() + model.command_upper());
      const std::vector<Vec<double, NU>> u0(reach.horizon, mid);
      const std::size_t first = rows.size();
      rows.push_back(run_ours(model, p, u0, -1, reps));
      if (all_solvers) rows.push_back(run_ours(model, p, u0, 1, reps));
#ifdef IT_WITH_CROCODDYL
      if (all_solvers) {
        rows.push_back(run_crocoddyl_arm(model, cost, x0, u0, false, 1e-9, reps, time_it));
        rows.push_back(run_crocoddyl_arm(model, cost, x0, u0, true, 1e-9, reps, time_it));
      }
      rows.push_back(run_crocoddyl_arm(model, cost, x0, u0, false, th_stop_tight, reps, time_it));
#endif
      const std::string name = std::string(decltype(plant)::kName) + " " + problem;
      finish_group(rows, first, name, baseline);
      if (!all_solvers || spread == 0) return;
      const auto starts = spread_starts(model, reach.horizon, spread);
      srows.push_back(spread_ours(model, p, starts));
      srows.back().problem = name;
#ifdef IT_WITH_CROCODDYL
      SpreadRow c;
      c.problem = name;
      c.solver = baseline;
      for (const auto& start : starts) {
        const Row r = run_crocoddyl_arm(model, cost, x0, start, false, th_stop_tight, 1, time_it);
        c.times.push_back(r.time.median);
        c.iterations.push_back(r.iterations);
        c.costs.push_back(r.cost);
      }
      srows.push_back(c);
#endif
    };
    for (double b : {0.0, beta}) {
      ArmReach reach;
      reach.beta = b;
      reach.w_activation = w_activation;
      reach.w_effort = w_effort;
      const std::string problem =
          b == 0.0 ? "reach" : "reach_field_" + std::to_string(static_cast<int>(b));
      group(human, reach, problem, R, true);
      group(MaccepaArm(), reach, problem, R, true);
      group(QbMoveArm(), reach, problem, R, true);
      group(CoupledVsaArm(), reach, problem, R, true);
    }
    // How a solve grows with the horizon: the same 0.5 s reach at dt = 0.5 / T.
    for (int T : horizons) {
      ArmReach reach;
      reach.w_activation = w_activation;
      reach.w_effort = w_effort;
      reach.horizon = T;
      reach.dt = 0.5 / T;
      group(human, reach, "reach_T" + std::to_string(T), std::max(3, R * 50 / T), false);
    }
  }

  // One spread row's medians and ranges and, per start, ours against the row after it
  // (the baseline, same starts): the median time ratio and the share of starts where
  // ours ends no higher (1e-9).
  struct SpreadSummary {
    int it_median, it_min, it_max;
    double time_median, cost_median, cost_min, cost_max;
    bool has_pair = false;
    double ratio = 0, lower = 0;
  };
  auto summarise = [&](std::size_t i) {
    const SpreadRow& a = srows[i];
    SpreadSummary m;
    const auto [it_lo, it_hi] = std::minmax_element(a.iterations.begin(), a.iterations.end());
    const auto [c_lo, c_hi] = std::minmax_element(a.costs.begin(), a.costs.end());
    m.it_median = median_of(a.iterations);
    m.it_min = *it_lo;
    m.it_max = *it_hi;
    m.time_median = median_of(a.times);
    m.cost_median = median_of(a.costs);
    m.cost_min = *c_lo;
    m.cost_max = *c_hi;
    if (i + 1 >= srows.size() || srows[i + 1].problem != a.problem) return m;
    const SpreadRow& b = srows[i + 1];
    std::vector<double> r;
    int n_lower = 0;
    for (std::size_t k = 0; k < a.times.size(); ++k) {
      r.push_back(a.times[k] / b.times[k]);
      n_lower += a.costs[k] <= b.costs[k] * (1 + 1e-9);
    }
    m.has_pair = true;
    m.ratio = median_of(r);
    m.lower = static_cast<double>(n_lower) / a.times.size();
    return m;
  };

  if (json) {
    std::printf(
        "{\"bench\": \"arm\", \"steps\": %d, \"beta\": %g, \"nullspace_gain\": %g, "
        "\"activation_effort\": %g, \"torque_effort\": %g, \"max_extension\": %g, "
        "\"unit_tracker\": \"ns per step\", ",
        steps, beta, nullspace_gain, w_activation, w_effort, max_extension);
    std::printf("\"tracker\": [");
    for (size_t i = 0; i < trows.size(); ++i) {
      const TrackerRow& r = trows[i];
      std::printf(
          "%s\n  {\"plant\": \"%s\", \"S\": %d, \"step\": {\"median\": %.1f, \"p99\": %.1f, "
          "\"p99.9\": %.1f, \"max\": %.1f}, \"reference_payload\": {\"median\": %.1f, \"p99\": "
          "%.1f, "
          "\"p99.9\": %.1f}, \"block_median\": %.1f, \"clock_overhead\": %.1f, "
          "\"baseline\": {\"median\": %.1f, \"p99\": %.1f, \"p99.9\": %.1f, \"mean\": %.1f}, "
          "\"speedup_median\": %.2f, \"allocations\": %ld, \"mean_newton_iterations\": %.3f, "
          "\"box_active_fraction\": %.4f, \"damped_fraction\": %.4f, "
          "\"not_converged_fraction\": %.4f, \"rms_feature_error\": %.3g, "
          "\"baseline_rms_feature_error\": %.3g, \"max_command_gap\": %.3g}",
          i ? "," : "", r.plant.c_str(), r.S, r.step.median, r.step.p99, r.step.p999, r.step.max,
          r.reference.median, r.reference.p99, r.reference.p999, r.block_median, r.clock_ns,
          r.baseline.median, r.baseline.p99, r.baseline.p999, r.baseline_block,
          r.baseline.median / r.step.median, r.allocations, r.mean_newton, r.box_active, r.damped,
          r.not_converged, r.rms_error, r.baseline_rms_error, r.max_command_gap);
    }
    std::printf("\n], \"step_derivatives_us\": [");
    for (std::size_t i = 0; i < drows.size(); ++i) {
      const DerivativeCosts& c = drows[i].second;
      std::printf(
          "%s\n  {\"plant\": \"%s\", \"step\": %.4g, \"closed_AB\": %.4g, \"ad_AB\": %.4g, "
          "\"Fzz_duals\": %.4g, \"Fzz_jets\": %.4g}",
          i ? "," : "", drows[i].first.c_str(), c.step, c.closed, c.ad, c.fzz_duals, c.fzz_jets);
    }
    std::printf("\n], \"model_check_max_relative_deviation\": %.3g, \"ilqg\": [", model_gap);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "%s\n  {\"problem\": \"%s\", \"solver\": \"%s\", \"horizon\": %d, \"cost\": %.12g, "
          "\"cost_gap\": %.3g, \"iterations\": %d, \"full_iterations\": %d, \"status\": \"%s\", "
          "\"time_s\": {\"median\": %.6g, \"q25\": %.6g, \"q75\": %.6g}, \"baseline\": \"%s\", "
          "\"time_ratio_to_baseline\": %.4g}",
          i ? "," : "", r.problem.c_str(), r.solver.c_str(), r.horizon, r.cost, r.cost_gap,
          r.iterations, r.full_iterations, r.status.c_str(), r.time.median, r.time.q25, r.time.q75,
          r.baseline.c_str(), r.ratio);
    }
    std::printf("\n], \"spread\": [");
    for (std::size_t i = 0; i < srows.size(); ++i) {
      const SpreadRow& r = srows[i];
      const SpreadSummary m = summarise(i);
      std::printf(
          "%s\n  {\"problem\": \"%s\", \"solver\": \"%s\", \"starts\": %zu, "
          "\"iterations\": {\"median\": %d, \"min\": %d, \"max\": %d}, \"time_s_median\": "
          "%.6g, \"cost\": {\"median\": %.10g, \"min\": %.10g, \"max\": %.10g}, "
          "\"ddp_switches\": %d",
          i ? "," : "", r.problem.c_str(), r.solver.c_str(), r.times.size(), m.it_median, m.it_min,
          m.it_max, m.time_median, m.cost_median, m.cost_min, m.cost_max, r.ddp_switches);
      if (m.has_pair)
        std::printf(", \"paired_time_ratio_median\": %.4g, \"share_no_higher\": %.4g", m.ratio,
                    m.lower);
      std::printf("}");
    }
    std::printf("\n]}\n");
  } else {
    if (!trows.empty()) {
      std::printf(
          "tracker step, eq. (18), %d steps per arm on a moving 5-feature target [ns]; baseline = "
          "naive eq. 18\n(full Newton, central differences, JacobiSVD) in the same process, %d "
          "steps\n",
          steps, std::min(steps, 5000));
      std::printf("%-22s %2s %7s %7s %7s %7s %8s %8s %9s %9s %8s %6s %5s %6s %5s %5s %9s %9s %8s\n",
                  "plant", "S", "block", "median", "p99", "p99.9", "max", "ref med", "ref p99.9",
                  "baseline", "speedup", "clock", "alloc", "newton", "box", "damp", "rms err",
                  "base err", "gap");
      for (const auto& r : trows)
        std::printf(
            "%-22s %2d %7.1f %7.1f %7.1f %7.1f %8.1f %8.1f %9.1f %9.1f %7.1fx %6.1f %5ld %6.2f "
            "%5.3f %5.3f %9.2e %9.2e %8.1e\n",
            r.plant.c_str(), r.S, r.block_median, r.step.median, r.step.p99, r.step.p999,
            r.step.max, r.reference.median, r.reference.p999, r.baseline.median,
            r.baseline.median / r.step.median, r.clock_ns, r.allocations, r.mean_newton,
            r.box_active, r.damped, r.rms_error, r.baseline_rms_error, r.max_command_gap);
      std::printf(
          "speedup = baseline median / single-step median; box, damp = fraction of steps with the "
          "box\nactive / damped least squares; rms err = normalised feature error after 0.5 s; gap "
          "= largest\n|u_ours - u_naive| / box width from the same inputs (2000 steps); ref = a "
          "constant-work\npayload of the step's median length timed after every step (the "
          "machine's own tail).\n\n");
    }
    if (!drows.empty()) {
      std::printf(
          "step derivatives, RK4 at dt = 0.01 s, field on [us per step; in steps]: the step, A, B "
          "closed form,\nA, B by AD through the step, F_zz by duals over the closed form (DDP), "
          "F_zz by second-order jets\n");
      std::printf("%-18s %8s %14s %14s %14s %14s\n", "plant", "step", "closed A,B", "AD A,B",
                  "F_zz duals", "F_zz jets");
      for (const auto& [name, c] : drows)
        std::printf("%-18s %8.3f %7.3f (%4.1f) %7.3f (%4.1f) %7.3f (%4.0f) %7.3f (%4.0f)\n",
                    name.c_str(), c.step, c.closed, c.closed / c.step, c.ad, c.ad / c.step,
                    c.fzz_duals, c.fzz_duals / c.step, c.fzz_jets, c.fzz_jets / c.step);
      std::printf("\n");
    }
    if (!rows.empty()) {
      std::printf(
          "ILQG, arm reach (0, 0.30) -> (0, 0.45) m, T = 50, dt = 0.01, RK4, warm start: the box "
          "midpoint,\neffort %g int |u|^2 + %g int |tau|^2; reach_field_B: divergent field of B "
          "N/m; reach_TN: T = N\nover the same 0.5 s; our max_extension %g\n",
          w_activation, w_effort, max_extension);
      std::printf("%-32s %-26s %4s %16s %9s %6s %5s %-14s %10s %9s %8s\n", "problem", "solver", "T",
                  "cost", "gap", "iters", "full", "status", "time [ms]", "IQR [ms]", "ratio");
      for (const Row& r : rows)
        std::printf("%-32s %-26s %4d %16.9f %9.1e %6d %5d %-14s %10.4f %9.4f %8.4f\n",
                    r.problem.c_str(), r.solver.c_str(), r.horizon, r.cost, r.cost_gap,
                    r.iterations, r.full_iterations, r.status.c_str(), 1e3 * r.time.median,
                    1e3 * (r.time.q75 - r.time.q25), r.ratio);
      std::printf(
          "ratio = median time / median time of %s in the same process; gap = relative cost above\n"
          "the group's best; hand-written model vs library: %.1e relative (worst of 128 points).\n",
          baseline.c_str(), model_gap);
    }
    if (!srows.empty()) {
      std::printf(
          "\nwarm-start spread: the box midpoint and %d neighbours 1e-12 of the range away, one "
          "solve each\n",
          spread - 1);
      std::printf("%-32s %-26s %16s %12s %10s %22s %5s %8s %7s\n", "problem", "solver",
                  "iters med [range]", "", "time [ms]", "cost median [range]", "DDP", "ratio",
                  "no hi");
      for (std::size_t i = 0; i < srows.size(); ++i) {
        const SpreadRow& r = srows[i];
        const SpreadSummary m = summarise(i);
        char range[32], costs[64];
        std::snprintf(range, sizeof range, "[%d, %d]", m.it_min, m.it_max);
        std::snprintf(costs, sizeof costs, "%.4g [%.4g, %.4g]", m.cost_median, m.cost_min,
                      m.cost_max);
        std::printf("%-32s %-26s %16d %12s %10.2f %22s %5d", r.problem.c_str(), r.solver.c_str(),
                    m.it_median, range, 1e3 * m.time_median, costs, r.ddp_switches);
        if (m.has_pair) std::printf(" %8.3f %7.2f", m.ratio, m.lower);
        std::printf("\n");
      }
      std::printf(
          "ratio = median over the starts of ours / the next row's time from the same start; no "
          "hi = share\nof starts where ours ends no higher than it (1e-9 relative).\n");
    }
  }
  return 0;
}
