// ILQG solves from many start states with a plant-independent problem
// description and solution: what the Python layer and any batch user call.
// One solve per start state, one warm start per problem, in parallel C++
// threads (solve_batch); inputs are validated here before any thread starts.
// A cost with a command-rate basis solves on the state augmented by the
// previous command (WithPreviousCommand); its gains are split back.
#pragma once

#include <vector>

#include "impedance_transfer/batch.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/ilqg_models.hpp"

namespace impedance_transfer {

// Everything a solve needs besides the model and the start state.
struct IlqgProblemSpec {
  std::vector<CostBasis> bases;
  int horizon = 0;                // N steps
  double dt = 0.01;               // time step [s]
  bool integrate_running = true;  // running costs times dt (true) or per-step sums
  Eigen::VectorXd lower, upper;   // command box (NU,); empty = the model's
  Eigen::VectorXd noise_additive, noise_multiplicative;  // (NU,) or one value; empty = 0
  Eigen::VectorXd u_previous;  // u_{-1} for command-rate costs; empty = rate from t = 1
  IlqgSettings settings;
};

// Per-iteration history as arrays (IlqgIteration per entry).
struct IlqgHistory {
  Eigen::VectorXd cost, mu, alpha, expected_reduction, gradient;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> accepted;
};

// One solution: the closed-loop policy u = clamp(controls[t] + gains[t] (x - states[t])).
struct IlqgSolution {
  RowMatrix states;                    // (N+1, NX)
  RowMatrix controls;                  // (N, NU)
  MatrixStack gains;                   // (N, NU, NX)
  RowMatrix feedforward;               // (N, NU)
  RowMatrix noise_weights;             // (N, NU) W_t of the expected cost (0 without noise)
  MatrixStack gains_previous_command;  // (N, NU, NU) with a command-rate cost, else empty
  Eigen::VectorXd psi;                 // per-basis values (MWAL, eqs. 20-23)
  Eigen::VectorXd lower, upper;        // the command box the policy clamps to
  IlqgStatus status = IlqgStatus::MaxIterations;
  int iterations = 0;
  double cost = 0, expected_cost = 0, mu = 0, projected_gradient = 0, solve_time_s = 0;
  int backward_failures = 0;
  int noise_updates = 0;     // outer updates of the noise weights
  bool second_order = true;  // DDP (true) or iLQR: the mode the solve ended in
  double dt = 0;
  IlqgHistory history;

  bool converged() const { return status == IlqgStatus::Converged; }
};

// Bounds on the work of one call (each limit far above any task here): the
// horizon, the number of start states and the iteration budgets of the
// settings. IlqgSettings::validate checks the lower bounds and the rest.
struct IlqgLimits {
  static constexpr int kMaxHorizon = 1000000;   // steps
  static constexpr long kMaxProblems = 100000;  // start states per call
  static constexpr int kMaxIterations = 100000;
  static constexpr int kMaxLineSearchSteps = 64;
  static constexpr int kMaxStall = 100000;
  static constexpr int kMaxBoxQpIterations = 10000;
};
// Bound of the noise standard deviations (additive in command units, multiplicative per unit
// command).
inline constexpr double kMaxNoise = 100.0;

namespace detail {

inline void check_limit(const char* name, long value, long lo, long hi) {
  if (value < lo || value > hi)
    throw InvalidArgument(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::to_string(value));
}

inline void check_budgets(const IlqgProblemSpec& a, Eigen::Index problems) {
  using L = IlqgLimits;
  check_limit("horizon (steps)", a.horizon, 1, L::kMaxHorizon);
  check_limit("number of start states", static_cast<long>(problems), 0, L::kMaxProblems);
  const IlqgSettings& s = a.settings;
  check_limit("max_iterations", s.max_iterations, 0, L::kMaxIterations);
  check_limit("line_search_steps", s.line_search_steps, 1, L::kMaxLineSearchSteps);
  check_limit("max_stall", s.max_stall, 1, L::kMaxStall);
  check_limit("box_qp_iterations", s.box_qp_iterations, 1, L::kMaxBoxQpIterations);
}

inline bool has_command_rate(const std::vector<CostBasis>& bases) {
  for (const auto& b : bases)
    if (b.kind == BasisKind::CommandRateSquared) return true;
  return false;
}

template <int N>
Vec<double, N> optional_vector(const Eigen::VectorXd& v, const char* name,
                               const Vec<double, N>& fallback, bool allow_scalar = false) {
  if (v.size() == 0) return fallback;
  if (allow_scalar && v.size() == 1) {
    require_finite(name, v[0]);
    return Vec<double, N>::Constant(v[0]);
  }
  if (v.size() != N)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(N) +
                          " elements, got " + std::to_string(v.size()));
  for (int k = 0; k < N; ++k) require_finite(name, v[k]);
  return v;
}

template <class Model>
IlqgProblem<Model::NX, Model::NU> make_problem(const Model& model, const Vec<double, Model::NX>& x0,
                                               const IlqgProblemSpec& a, int prev_offset) {
  constexpr int NU = Model::NU;
  IlqgProblem<Model::NX, NU> p;
  p.x0 = x0;
  p.horizon = a.horizon;
  p.cost.bases = a.bases;
  p.cost.dt = a.dt;
  p.cost.integrate_running = a.integrate_running;
  p.cost.previous_command_offset = prev_offset;
  p.cost.rate_from_start = prev_offset >= 0 && a.u_previous.size() != 0;
  p.lower = optional_vector<NU>(a.lower, "lower", model.command_lower());
  p.upper = optional_vector<NU>(a.upper, "upper", model.command_upper());
  const Vec<double, NU> zero = Vec<double, NU>::Zero();
  p.noise.additive = optional_vector<NU>(a.noise_additive, "noise_additive", zero, true);
  p.noise.multiplicative =
      optional_vector<NU>(a.noise_multiplicative, "noise_multiplicative", zero, true);
  for (int k = 0; k < NU; ++k)  // standard deviations (per unit command for multiplicative)
    if (!(p.noise.additive[k] >= 0 && p.noise.additive[k] <= kMaxNoise &&
          p.noise.multiplicative[k] >= 0 && p.noise.multiplicative[k] <= kMaxNoise))
      throw InvalidArgument("noise standard deviations must be in [0, " + format_value(kMaxNoise) +
                            "], got additive " + format_value(p.noise.additive[k]) +
                            " and multiplicative " + format_value(p.noise.multiplicative[k]) +
                            " for command " + std::to_string(k));
  return p;
}

// Warm starts: none, one (N, NU) shared by every problem, or one per problem.
template <int NU>
std::vector<std::vector<Vec<double, NU>>> warm_starts(const std::vector<RowMatrix>& u_init,
                                                      std::size_t problems, int horizon) {
  if (u_init.empty()) return {};
  if (u_init.size() != 1 && u_init.size() != problems)
    throw InvalidArgument("u_init must hold one (N, NU) warm start or one per start state (" +
                          std::to_string(problems) + "), got " + std::to_string(u_init.size()));
  std::vector<std::vector<Vec<double, NU>>> out(problems);
  for (std::size_t i = 0; i < problems; ++i) {
    const RowMatrix& U = u_init[u_init.size() == 1 ? 0 : i];
    const std::string name = "u_init[" + std::to_string(i) + "]";
    check_rows(name.c_str(), U, NU);
    if (U.rows() != horizon)
      throw InvalidArgument(name + " must have horizon = " + std::to_string(horizon) +
                            " rows, got " + std::to_string(U.rows()));
    for (Eigen::Index t = 0; t < U.rows(); ++t) out[i].push_back(row_at<NU>(U, t));
  }
  return out;
}

template <int NX, int NU>
IlqgSolution to_solution(const IlqgResult<NX, NU>& r, const IlqgProblem<NX, NU>& p, int nx_base) {
  const Eigen::Index N = static_cast<Eigen::Index>(r.controls.size());
  IlqgSolution s;
  s.states.resize(N + 1, nx_base);
  s.controls.resize(N, NU);
  s.feedforward.resize(N, NU);
  s.noise_weights.resize(N, NU);
  s.gains = MatrixStack(N, NU, nx_base);
  if (nx_base < NX) s.gains_previous_command = MatrixStack(N, NU, NX - nx_base);
  for (Eigen::Index t = 0; t <= N; ++t)
    for (int i = 0; i < nx_base; ++i) s.states(t, i) = r.states[t][i];
  for (Eigen::Index t = 0; t < N; ++t) {
    for (int k = 0; k < NU; ++k) {
      s.controls(t, k) = r.controls[t][k];
      s.feedforward(t, k) = r.feedforward[t][k];
      s.noise_weights(t, k) = r.noise_weights[t][k];
    }
    s.gains.set(t, r.gains[t].leftCols(nx_base));
    if (nx_base < NX) s.gains_previous_command.set(t, r.gains[t].rightCols(NX - nx_base));
  }
  s.psi = Eigen::Map<const Eigen::VectorXd>(r.psi.data(), static_cast<Eigen::Index>(r.psi.size()));
  s.lower = p.lower;
  s.upper = p.upper;
  s.status = r.info.status;
  s.iterations = r.info.iterations;
  s.cost = r.info.cost;
  s.expected_cost = r.info.expected_cost;
  s.mu = r.info.mu;
  s.projected_gradient = r.info.projected_gradient;
  s.backward_failures = r.info.backward_failures;
  s.noise_updates = r.info.noise_updates;
  s.second_order = r.info.second_order;
  s.solve_time_s = r.info.solve_time_s;
  s.dt = p.cost.dt;
  const auto& h = r.info.history;
  const Eigen::Index H = static_cast<Eigen::Index>(h.size());
  s.history.cost.resize(H);
  s.history.mu.resize(H);
  s.history.alpha.resize(H);
  s.history.expected_reduction.resize(H);
  s.history.gradient.resize(H);
  s.history.accepted.resize(H);
  for (Eigen::Index i = 0; i < H; ++i) {
    s.history.cost[i] = h[i].cost;
    s.history.mu[i] = h[i].mu;
    s.history.alpha[i] = h[i].alpha;
    s.history.expected_reduction[i] = h[i].expected_reduction;
    s.history.gradient[i] = h[i].gradient;
    s.history.accepted[i] = h[i].accepted;
  }
  return s;
}

template <class Model>
std::vector<IlqgSolution> solve_problems(
    const Model& model, const std::vector<IlqgProblem<Model::NX, Model::NU>>& problems,
    const std::vector<RowMatrix>& u_init, const IlqgProblemSpec& a, int threads, int nx_base) {
  const auto u0 = warm_starts<Model::NU>(u_init, problems.size(), a.horizon);
  const auto res = solve_batch(model, problems, u0, a.settings, threads);
  std::vector<IlqgSolution> out;
  out.reserve(res.size());
  for (std::size_t i = 0; i < res.size(); ++i)
    out.push_back(to_solution(res[i], problems[i], nx_base));
  return out;
}

}  // namespace detail

// Solves from every start state (rows of X0, (B, NX)); u_init holds no warm
// start, one shared, or one (N, NU) per start state; threads <= 0: all cores.
template <class Model>
std::vector<IlqgSolution> solve_rows(const Model& model, const RowMatrixRef& X0,
                                     const IlqgProblemSpec& a, const std::vector<RowMatrix>& u_init,
                                     int threads) {
  constexpr int NX = Model::NX, NU = Model::NU;
  detail::check_budgets(a, X0.rows());
  check_time_step(a.dt);
  check_rows("x0", X0, NX);
  if (!detail::has_command_rate(a.bases)) {
    if (a.u_previous.size() != 0)
      throw InvalidArgument("u_previous is only used by a command-rate cost basis");
    std::vector<IlqgProblem<NX, NU>> problems;
    for (Eigen::Index i = 0; i < X0.rows(); ++i)
      problems.push_back(detail::make_problem(model, row_at<NX>(X0, i), a, -1));
    return detail::solve_problems(model, problems, u_init, a, threads, NX);
  }
  using Aug = WithPreviousCommand<Model>;
  const Aug aug(model);
  const Vec<double, NU> uprev =
      detail::optional_vector<NU>(a.u_previous, "u_previous", Vec<double, NU>::Zero());
  std::vector<IlqgProblem<Aug::NX, NU>> problems;
  for (Eigen::Index i = 0; i < X0.rows(); ++i) {
    Vec<double, Aug::NX> xa;
    xa << row_at<NX>(X0, i), uprev;
    problems.push_back(detail::make_problem(aug, xa, a, Aug::kPreviousCommandOffset));
  }
  return detail::solve_problems(aug, problems, u_init, a, threads, NX);
}

}  // namespace impedance_transfer
