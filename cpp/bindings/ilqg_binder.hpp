// Shared templates of the ILQG bindings (ilqg.cpp, ilqg_servo.cpp): the solve
// arguments, result conversion and the per-model solve overloads.
#pragma once

#include "common.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bindings {


// Everything a solve needs besides the model and the start state.
struct SolveArgs {
  std::vector<CostBasis> bases;
  int horizon = 0;
  double dt = 0.01;
  bool integrate_running = true;
  std::optional<RowMatrix> u_init;
  IlqgSettings settings;
  std::optional<Eigen::VectorXd> noise_additive, noise_multiplicative, lower, upper, u_previous;
  bool command_rate = false;
};

template <int NX, int NU>
py::dict result_dict(const IlqgResult<NX, NU>& r) {
  const Eigen::Index N = static_cast<Eigen::Index>(r.controls.size());
  RowMatrix X(N + 1, NX), U(N, NU), kff(N, NU);
  auto L = new_array3(N, NU, NX);
  for (Eigen::Index t = 0; t <= N; ++t) X.row(t) = r.states[t].transpose();
  for (Eigen::Index t = 0; t < N; ++t) {
    U.row(t) = r.controls[t].transpose();
    kff.row(t) = r.feedforward[t].transpose();
    set3(L, t, r.gains[t]);
  }
  const auto& h = r.info.history;
  Eigen::VectorXd hc(h.size()), hm(h.size()), ha(h.size()), he(h.size()), hg(h.size());
  Eigen::VectorXi hacc(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    hc[i] = h[i].cost;
    hm[i] = h[i].mu;
    ha[i] = h[i].alpha;
    he[i] = h[i].expected_reduction;
    hg[i] = h[i].gradient;
    hacc[i] = h[i].accepted ? 1 : 0;
  }
  py::dict hist;
  hist["cost"] = hc;
  hist["mu"] = hm;
  hist["alpha"] = ha;
  hist["expected_reduction"] = he;
  hist["gradient"] = hg;
  hist["accepted"] = hacc;
  py::dict d;
  d["states"] = X;
  d["controls"] = U;
  d["gains"] = L;
  d["feedforward"] = kff;
  d["psi"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.psi.data(), r.psi.size()));
  d["cost"] = r.info.cost;
  d["expected_cost"] = r.info.expected_cost;
  d["iterations"] = r.info.iterations;
  d["status"] = r.info.status;
  d["mu"] = r.info.mu;
  d["projected_gradient"] = r.info.projected_gradient;
  d["backward_failures"] = r.info.backward_failures;
  d["solve_time_s"] = r.info.solve_time_s;
  d["history"] = hist;
  return d;
}

// Builds the problem for `model` (already augmented if needed) from SolveArgs.
template <class Model>
IlqgProblem<Model::NX, Model::NU> make_problem(const Model& model, const Vec<double, Model::NX>& x0,
                                               const SolveArgs& a, int prev_offset) {
  static constexpr int NU = Model::NU;
  IlqgProblem<Model::NX, NU> p;
  p.x0 = x0;
  p.horizon = a.horizon;
  p.cost.bases = a.bases;
  p.cost.dt = a.dt;
  p.cost.integrate_running = a.integrate_running;
  p.cost.previous_command_offset = prev_offset;
  p.cost.rate_from_start = prev_offset >= 0 && a.u_previous.has_value();
  p.lower = a.lower ? opt_vec<NU>(a.lower, "lower", 0) : model.command_lower();
  p.upper = a.upper ? opt_vec<NU>(a.upper, "upper", 0) : model.command_upper();
  p.noise.additive = opt_vec<NU>(a.noise_additive, "noise_additive", 0.0);
  p.noise.multiplicative = opt_vec<NU>(a.noise_multiplicative, "noise_multiplicative", 0.0);
  return p;
}

template <int NU>
std::vector<Vec<double, NU>> init_controls(const SolveArgs& a) {
  std::vector<Vec<double, NU>> u;
  if (!a.u_init) return u;
  check_batch("u_init", *a.u_init, NU, a.horizon);
  for (Eigen::Index t = 0; t < a.u_init->rows(); ++t) u.push_back(row<NU>(*a.u_init, t));
  return u;
}

template <int NX>
std::vector<Vec<double, NX>> start_states(const RowMatrixRef& X0) {
  check_batch("x0", X0, NX);
  std::vector<Vec<double, NX>> out;
  for (Eigen::Index i = 0; i < X0.rows(); ++i) out.push_back(row<NX>(X0, i));
  return out;
}

// Solves the problems (one shared warm start) with the GIL released; a list of result dicts.
template <class Model>
py::list solve_and_collect(const Model& model,
                           const std::vector<IlqgProblem<Model::NX, Model::NU>>& problems,
                           const std::vector<Vec<double, Model::NU>>& u0, const SolveArgs& a,
                           int threads) {
  std::vector<IlqgResult<Model::NX, Model::NU>> res;
  {
    py::gil_scoped_release nogil;
    res = solve_batch(model, problems,
                      std::vector<std::vector<Vec<double, Model::NU>>>(problems.size(), u0),
                      a.settings, threads);
  }
  py::list out;
  for (const auto& r : res) out.append(result_dict(r));
  return out;
}

// Solves for every start state (rows of X0) with `threads` threads.
template <class Model>
py::list solve_rows(const Model& model, const RowMatrixRef& X0, const SolveArgs& a, int threads) {
  static constexpr int NX = Model::NX, NU = Model::NU;
  const auto x0s = start_states<NX>(X0);
  const auto u0 = init_controls<NU>(a);
  std::vector<IlqgProblem<NX, NU>> problems;
  for (const auto& x : x0s) problems.push_back(make_problem(model, x, a, -1));
  return solve_and_collect(model, problems, u0, a, threads);
}

// Same with the state augmented by the previous command (command-rate costs).
template <class Model>
py::list solve_rows_rate(const Model& base, const RowMatrixRef& X0, const SolveArgs& a, int threads) {
  using Aug = WithPreviousCommand<Model>;
  static constexpr int NXB = Model::NX, NX = Aug::NX, NU = Model::NU;
  const Aug model(base);
  const auto x0s = start_states<NXB>(X0);
  const auto u0 = init_controls<NU>(a);
  const Vec<double, NU> uprev = opt_vec<NU>(a.u_previous, "u_previous", 0.0);
  std::vector<IlqgProblem<NX, NU>> problems;
  for (const auto& x : x0s) {
    Vec<double, NX> xa;
    xa << x, uprev;
    problems.push_back(make_problem(model, xa, a, Aug::kPreviousCommandOffset));
  }
  return solve_and_collect(model, problems, u0, a, threads);
}

template <class Model>
py::list dispatch(const Model& model, const RowMatrixRef& X0, const SolveArgs& a, int threads) {
  if (a.horizon < 1)
    throw InvalidArgument("horizon must be >= 1 step, got " + std::to_string(a.horizon));
  return a.command_rate ? solve_rows_rate(model, X0, a, threads) : solve_rows(model, X0, a, threads);
}

inline const char* kSolveDoc =
    "ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with\n"
    "states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),\n"
    "feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,\n"
    "projected_gradient, backward_failures, solve_time_s, history (dict of arrays).\n"
    "With command_rate the state is augmented by the previous command (NX + NU columns).";

template <class Dyn>
void bind_dyn_solver(py::module_& m) {
  m.def(
      "ilqg_solve",
      [](const Dyn& dyn, RowMatrixRef X0, SolveArgs a, Integrator method, int threads) {
        const DiscreteJointModel<Dyn> model(dyn, a.dt, method);
        return dispatch(model, X0, a, threads);
      },
      py::arg("dynamics"), py::arg("x0"), py::arg("args"), py::arg("method") = Integrator::RK4,
      py::arg("threads") = 1, kSolveDoc);
}


// Overloads bound in the second translation unit (compiled in parallel).
void bind_ilqg_servo(py::module_& m);

}  // namespace impedance_transfer::bindings
