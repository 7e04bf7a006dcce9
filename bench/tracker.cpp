// Benchmark of the eq. (18) tracker step (tracker.hpp) for every robot plant.
//
//   impedance-transfer-bench-tracker [--json] [--steps N] [--check-alloc]
//
// For each plant: ns per step, timed one step at a time (median, p90, p99,
// p99.9, max; includes ~20 ns of clock overhead, which is also reported) and
// in blocks of 100 steps (median over blocks), against a baseline measured in
// the same process: the same eq. (18) written the straightforward way (full
// default Newton solve from the plant's guess, dynamic-size Eigen
// pseudoinverse by complete orthogonal decomposition, no warm start).
// --check-alloc runs the steps under a counting global operator new and exits
// 1 if any step allocated (used by tests/test_tracker.py after pip install).
#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "bench_common.hpp"
#include "tracker_cases.hpp"

using namespace impedance_transfer;
using Clock = std::chrono::steady_clock;

namespace {

using bench::Tail;
using bench::tail;

// The baseline: eq. (18) without warm start, fixed-size types or damping rule.
template <class Plant>
Vec<double, Plant::S> naive_step(const Plant& plant, const FeatureRanges<Plant::P>& ranges,
                                 const Vec<double, Plant::S>& u,
                                 const Vec<double, num_features<Plant::P>()>& target, double kappa,
                                 double dt) {
  constexpr int NF = num_features<Plant::P>();
  const auto imp = impedance_at_equilibrium(plant, u);
  const Eigen::VectorXd w = (ranges.upper - ranges.lower).cwiseMax(1e-12);
  const Eigen::MatrixXd J = w.cwiseInverse().asDiagonal() * feature_jacobian(imp);
  const Eigen::VectorXd e = (target - features(imp)).cwiseQuotient(w);
  const Eigen::MatrixXd Jp =
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse();
  Eigen::VectorXd ud = kappa * Jp * e;
  (void)NF;
  return plant.command_box().clamp(u + dt * Vec<double, Plant::S>(ud));
}

struct Row {
  std::string plant;
  Tail step, baseline;
  double block_median, clock_ns, mean_newton;
  long allocations;
};

template <class Plant>
Row bench_plant(const Plant& plant, const char* name, int steps) {
  using T = Tracker<Plant>;
  constexpr int S = T::S, NF = T::NF;
  const auto ranges = compute_ranges(plant);
  typename T::Settings s;
  T tracker(plant, ranges, s);
  const CommandBox<S>& box = plant.command_box();
  std::vector<Vec<double, NF>> targets(steps);
  for (int t = 0; t < steps; ++t) targets[t] = bench::reference<Plant::P>(ranges, t * s.dt);
  Vec<double, S> u = 0.5 * (box.lower + box.upper), un;
  typename T::Info info;
  tracker.reset(u);
  for (int t = 0; t < std::min(steps, 1000); ++t)
    tracker.step(u, targets[t], &u, &info);  // warm up

  Row row;
  row.plant = name;
  std::vector<double> ns(steps);
  volatile double sink = 0;
  const long a0 = alloc_counter::allocations();
  for (int t = 0; t < steps; ++t) {
    const auto t0 = Clock::now();
    tracker.step(u, targets[t], &un, &info);
    const auto t1 = Clock::now();
    u = un;
    ns[t] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  row.allocations = alloc_counter::allocations() - a0;
  row.mean_newton = 0;
  for (int t = 0; t < steps; ++t) {  // untimed pass for the Newton count
    tracker.step(u, targets[t], &un, &info);
    u = un;
    row.mean_newton += info.newton_iterations;
  }
  row.mean_newton /= steps;
  row.step = tail(ns);
  // Blocks of 100 steps: no per-step clock overhead.
  std::vector<double> blocks;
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
  // Baseline, same targets.
  const int nb = std::min(steps, 20000);
  std::vector<double> bns(nb);
  Vec<double, S> ub = 0.5 * (box.lower + box.upper);
  for (int t = 0; t < nb; ++t) {
    const auto t0 = Clock::now();
    const Vec<double, S> un2 = naive_step(plant, ranges, ub, targets[t], s.kappa_p, s.dt);
    const auto t1 = Clock::now();
    ub = un2;
    sink = sink + ub[0];
    bns[t] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  row.baseline = tail(bns);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false, check_alloc = false;
  int steps = 100000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json"))
      json = true;
    else if (!std::strcmp(argv[i], "--check-alloc"))
      check_alloc = true;
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--json] [--steps N >= 1000] [--check-alloc]\n", argv[0]);
      return 2;
    }
  }
  if (steps < 1000) {
    std::fprintf(stderr, "--steps must be >= 1000, got %d\n", steps);
    return 2;
  }
  std::vector<Row> rows;
  for_each_plant_type([&](auto plant) {  // every robot of the registry
    if constexpr (decltype(plant)::kRole == PlantRole::Robot)
      rows.push_back(bench_plant(plant, decltype(plant)::kName, steps));
  });
  long total_allocs = 0;
  for (const auto& r : rows) total_allocs += r.allocations;
  if (json) {
    std::printf("{\"bench\": \"tracker\", \"steps\": %d, \"unit\": \"ns per step\", \"plants\": [",
                steps);
    for (size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "%s\n  {\"plant\": \"%s\", \"step\": {\"median\": %.1f, \"p90\": %.1f, \"p99\": %.1f, "
          "\"p99.9\": %.1f, \"max\": %.1f}, \"block_median\": %.1f, \"clock_overhead\": %.1f, "
          "\"baseline\": {\"median\": %.1f, \"p99.9\": %.1f}, \"speedup_median\": %.2f, "
          "\"allocations\": %ld, \"mean_newton_iterations\": %.3f}",
          i ? "," : "", r.plant.c_str(), r.step.median, r.step.p90, r.step.p99, r.step.p999,
          r.step.max, r.block_median, r.clock_ns, r.baseline.median, r.baseline.p999,
          r.baseline.median / r.block_median, r.allocations, r.mean_newton);
    }
    std::printf("\n]}\n");
  } else {
    std::printf(
        "tracker step, eq. (18), %d steps per plant [ns]; baseline = naive eq. 18 (full Newton,\n"
        "dynamic pseudoinverse) in the same process\n",
        steps);
    std::printf("%-14s %8s %8s %8s %8s %9s %9s %9s %8s %6s %7s\n", "plant", "block", "median",
                "p99", "p99.9", "max", "baseline", "speedup", "clock", "alloc", "newton");
    for (const auto& r : rows)
      std::printf("%-14s %8.1f %8.1f %8.1f %8.1f %9.1f %9.1f %8.2fx %8.1f %6ld %7.2f\n",
                  r.plant.c_str(), r.block_median, r.step.median, r.step.p99, r.step.p999,
                  r.step.max, r.baseline.median, r.baseline.median / r.block_median, r.clock_ns,
                  r.allocations, r.mean_newton);
  }
  if (check_alloc && total_allocs != 0) {
    std::fprintf(stderr, "check-alloc: %ld heap allocations during tracker steps\n", total_allocs);
    return 1;
  }
  return 0;
}
