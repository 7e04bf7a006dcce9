// Benchmark of the ILQG solver (ilqg.hpp) on the "VSA pendulum" (ilqg_models.hpp) at
// T = 20, 100, 500 steps and on the hitting task of eq. (33) for the wrist, with and
// without a command-rate cost.
//
// Built twice from this file: `impedance-transfer-bench-ilqg` (ours only; the
// baseline is our own iLQR mode) and, when crocoddyl is installed,
// `impedance-transfer-bench-ilqg-crocoddyl` (bench/peers), which also solves the
// same problems with crocoddyl's BoxFDDP and BoxDDP in the same process and
// reports every figure as a ratio to BoxFDDP.
//
// Usage: impedance-transfer-bench-ilqg [--json] [--repeats R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/plants.hpp"

using namespace impedance_transfer;

namespace {

struct Timing {
  double median = 0, q25 = 0, q75 = 0;  // seconds per solve
};

Timing time_it(const std::function<void()>& f, int repeats) {
  std::vector<double> t;
  f();  // warm up (workspace, caches)
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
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
  int full_iterations = 0;  // iterations with a complete backward pass (crocoddyl's count)
  Timing time;
  double per_iteration = 0;
  double per_full_iteration = 0;
  double ratio = 0;      // time relative to the row's baseline (smaller is faster)
  std::string baseline;  // which solver the ratio refers to
  double cost_gap = 0;   // (cost - best cost) / |best cost|
  std::string status;
};

Cost<2, 2> pendulum_cost() {
  // running (q - 1)^2 + 0.1 qdot^2 + 0.01 |u|^2 (per-step sum), terminal 100 (q - 1)^2 + 10 qdot^2
  Cost<2, 2> c;
  c.integrate_running = false;
  c.dt = 0.01;
  c.bases = {{BasisKind::RunningSquaredError, 0, 1.0, 1.0},
             {BasisKind::RunningSquaredError, 1, 0.0, 0.1},
             {BasisKind::CommandSquared, -1, 0.0, 0.01},
             {BasisKind::TerminalSquaredError, 0, 1.0, 100.0},
             {BasisKind::TerminalSquaredError, 1, 0.0, 10.0}};
  return c;
}

IlqgSettings bench_settings(bool ddp) {
  IlqgSettings s;
  s.second_order = ddp;
  s.max_iterations = 500;
  s.cost_tolerance = 1e-12;
  s.gradient_tolerance = 1e-9;
  return s;
}

template <class Model>
Row run_ours(const std::string& problem, const Model& model,
             const IlqgProblem<Model::NX, Model::NU>& p,
             const std::vector<Vec<double, Model::NU>>& u0, bool ddp, int repeats,
             const std::string& suffix = "") {
  IlqgSolver<Model> solver(model);
  const IlqgSettings s = bench_settings(ddp);
  IlqgResult<Model::NX, Model::NU> r;
  Row row;
  row.time = time_it([&] { r = solver.solve(p, u0, s); }, repeats);
  row.problem = problem;
  row.solver = std::string(ddp ? "ours DDP" : "ours iLQR") + suffix;
  row.horizon = p.horizon;
  row.cost = r.info.cost;
  row.iterations = r.info.iterations;
  row.per_iteration = row.time.median / std::max(1, r.info.iterations);
  // Our iteration count includes the attempts whose backward pass met an
  // indefinite Q_uu and were retried with a larger mu; those stop within a
  // few steps of the end and cost little, so the time per complete iteration
  // is the figure comparable with crocoddyl's (which does not count them).
  row.full_iterations = r.info.iterations - r.info.backward_failures;
  row.per_full_iteration = row.time.median / std::max(1, row.full_iterations);
  row.status = ilqg_status_name(r.info.status);
  return row;
}

void finish_group(std::vector<Row>& rows, std::size_t first, const std::string& baseline) {
  double best = rows[first].cost, tb = 0;
  for (std::size_t i = first; i < rows.size(); ++i) best = std::min(best, rows[i].cost);
  for (std::size_t i = first; i < rows.size(); ++i)
    if (rows[i].solver == baseline) tb = rows[i].time.median;
  for (std::size_t i = first; i < rows.size(); ++i) {
    rows[i].cost_gap = (rows[i].cost - best) / std::max(1e-300, std::abs(best));
    rows[i].baseline = baseline;
    rows[i].ratio = tb > 0 ? rows[i].time.median / tb : 0.0;
  }
}

}  // namespace

#ifdef IT_WITH_CROCODDYL
#include "crocoddyl_pendulum.hpp"  // needs Row; peer target only
#endif

int main(int argc, char** argv) {
  bool json = false;
  int repeats = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json"))
      json = true;
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--json] [--repeats R]\n", argv[0]);
      return 2;
    }
  }
  std::vector<Row> rows;
#ifdef IT_WITH_CROCODDYL
  const std::string baseline = "crocoddyl BoxFDDP";
#else
  const std::string baseline = "ours iLQR";
#endif
  for (int T : {20, 100, 500}) {
    const int R = repeats > 0 ? repeats : (T >= 500 ? 11 : 41);
    VsaPendulum model;
    IlqgSolver<VsaPendulum> solver(model);
    auto p = solver.make_problem(Vec<double, 2>::Zero(), T, pendulum_cost());
    const std::vector<Vec<double, 2>> u0(T,
                                         Vec<double, 2>::Zero());  // zero warm start (peers alike)
    const std::size_t first = rows.size();
    rows.push_back(run_ours("vsa_pendulum", model, p, u0, false, R));
    rows.push_back(run_ours("vsa_pendulum", model, p, u0, true, R));
    // The same with the step differentiated by AD (jets) instead of the
    // pendulum's closed form (crocoddyl's action model has a closed form too).
    rows.push_back(
        run_ours("vsa_pendulum", AutodiffOnly<VsaPendulum>(model), p, u0, true, R, " (AD)"));
#ifdef IT_WITH_CROCODDYL
    rows.push_back(run_crocoddyl_pendulum(model, p, u0, false, R, time_it));
    rows.push_back(run_crocoddyl_pendulum(model, p, u0, true, R, time_it));
#endif
    finish_group(rows, first, baseline);
  }
  {
    // Hitting task, eq. (33): wrist from q0 = -10 deg, T = 0.18 s, dt = 0.01, RK4.
    using Dyn = JointDynamics<HumanWrist>;
    using Model = DiscreteJointModel<Dyn>;
    const HumanWrist wrist;
    const Model model(Dyn(wrist), 0.01, Integrator::RK4);
    Cost<2, 2> c;
    c.dt = 0.01;
    c.bases = {{BasisKind::TerminalSquaredError, 0, 30.0 * M_PI / 180.0, 0.9970},
               {BasisKind::TerminalNegative, 1, 0.0, 0.0025},
               {BasisKind::TorqueSquared, -1, 0.0, 0.0005}};
    IlqgSolver<Model> solver(model);
    auto p = solver.make_problem(Vec<double, 2>(-10.0 * M_PI / 180.0, 0.0), 18, c);
    const std::vector<Vec<double, 2>> u0(18, Vec<double, 2>(0.5, 0.5));
    const std::size_t first = rows.size();
    const int R = repeats > 0 ? repeats : 201;
    rows.push_back(run_ours("hitting_wrist", model, p, u0, false, R));
    rows.push_back(run_ours("hitting_wrist", model, p, u0, true, R));
    finish_group(rows, first, "ours iLQR");

    // The same with a command-rate cost, which carries u_{t-1} in the state
    // (WithPreviousCommand): its step derivatives embedded from the wrist's
    // AD against AD through the augmented step (jets over 2 more variables).
    using Rate = WithPreviousCommand<Model>;
    const Rate rate(model);
    Cost<4, 2> cr;
    cr.dt = c.dt;
    cr.previous_command_offset = Rate::kPreviousCommandOffset;
    cr.bases = c.bases;
    cr.bases.push_back({BasisKind::CommandRateSquared, -1, 0.0, 1e-6});
    IlqgSolver<Rate> rate_solver(rate);
    auto pr = rate_solver.make_problem(Vec<double, 4>(-10.0 * M_PI / 180.0, 0.0, 0.5, 0.5), 18, cr);
    const std::size_t first_rate = rows.size();
    for (bool ddp : {false, true}) {
      rows.push_back(run_ours("hitting_rate", AutodiffOnly<Rate>(rate), pr, u0, ddp, R, " (AD)"));
      rows.push_back(run_ours("hitting_rate", rate, pr, u0, ddp, R));
    }
    finish_group(rows, first_rate, "ours iLQR (AD)");
  }

  if (json) {
    std::printf("{\"benchmark\": \"ilqg\", \"rows\": [\n");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "  {\"problem\": \"%s\", \"solver\": \"%s\", \"horizon\": %d, \"cost\": %.12g, "
          "\"cost_gap\": %.3g, \"iterations\": %d, \"full_iterations\": %d, \"status\": \"%s\", "
          "\"time_s\": {\"median\": %.6g, \"q25\": %.6g, \"q75\": %.6g}, \"time_per_iteration_s\": "
          "%.6g, "
          "\"time_per_full_iteration_s\": %.6g, \"baseline\": \"%s\", \"time_ratio_to_baseline\": "
          "%.4g}%s\n",
          r.problem.c_str(), r.solver.c_str(), r.horizon, r.cost, r.cost_gap, r.iterations,
          r.full_iterations, r.status.c_str(), r.time.median, r.time.q25, r.time.q75,
          r.per_iteration, r.per_full_iteration, r.baseline.c_str(), r.ratio,
          i + 1 < rows.size() ? "," : "");
    }
    std::printf("]}\n");
  } else {
    std::printf("%-14s %-20s %5s %16s %9s %6s %5s %-14s %10s %9s %8s %8s %8s\n", "problem",
                "solver", "T", "cost", "gap", "iters", "full", "status", "time [ms]", "IQR [ms]",
                "us/iter", "us/full", "ratio");
    for (const Row& r : rows)
      std::printf("%-14s %-20s %5d %16.9f %9.1e %6d %5d %-14s %10.4f %9.4f %8.2f %8.2f %8.3f\n",
                  r.problem.c_str(), r.solver.c_str(), r.horizon, r.cost, r.cost_gap, r.iterations,
                  r.full_iterations, r.status.c_str(), 1e3 * r.time.median,
                  1e3 * (r.time.q75 - r.time.q25), 1e6 * r.per_iteration,
                  1e6 * r.per_full_iteration, r.ratio);
    std::printf(
        "ratio = median time / median time of the group's baseline (%s; hitting: ours iLQR;\n"
        "hitting_rate: ours iLQR (AD), AD through the step with u_{t-1} in the state),\n"
        "measured in this process. gap = relative cost above the group's best. full = iterations\n"
        "with a complete backward pass (ours also counts the cheap attempts retried with a larger\n"
        "regulariser; crocoddyl does not), us/full = time per complete iteration.\n",
        baseline.c_str());
  }
  return 0;
}
