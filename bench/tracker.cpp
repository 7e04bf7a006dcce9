// Benchmark of the eq. (18) tracker step (tracker.hpp) for every robot plant.
//
//   impedance-transfer-bench-tracker [--json] [--steps N] [--check-alloc] [--plants A,B]
//       [--paced HZ [--paced-duration S] [--spin US] [--fifo PRIO]]
//
// For each plant: ns per step, timed one step at a time (median, p90, p99,
// p99.9, max; includes ~20 ns of clock overhead, which is also reported) and
// in blocks of 100 steps (median over blocks), against a baseline measured in
// the same process: the same eq. (18) written the straightforward way (full
// default Newton solve from the plant's guess, dynamic-size Eigen
// pseudoinverse by complete orthogonal decomposition, no warm start).
// --check-alloc runs the steps under a counting global operator new and exits
// 1 if any step allocated (used by tests/test_tracker.py after pip install).
//
// --paced HZ also times the step the way a control loop runs it: one step per
// period at absolute deadlines, from the box centre over the first S seconds
// of the same reference (the controller example's sweep profile), each step
// timed by the same pair of clock reads. The wait sleeps
// (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)) to US microseconds before
// the deadline and polls the clock for the rest; SCHED_FIFO PRIO when
// permitted. A step that runs once per period starts on caches and branch
// predictors that the wait and the kernel have cooled: the paced median is
// the tight loop's plus that cost, which the two figures side by side measure.
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>

#include <Eigen/QR>

#include <algorithm>
#include <cerrno>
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

struct Paced {
  double rate_hz = 0, spin_us = 0, duration_s = 0;
  int fifo = 0;
};

struct PacedRow {
  long steps = 0, late = 0;
  Tail step;
  double mean_newton = 0;
};

struct Row {
  std::string plant;
  Tail step, baseline;
  double block_median, clock_ns, mean_newton;
  long allocations;
  PacedRow paced;
};

long long monotonic_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// One tracker step per period from the box centre, each timed between two reads of
// CLOCK_MONOTONIC, as the controller example's update() times it.
template <class Plant>
PacedRow paced_steps(const Plant& plant, const FeatureRanges<Plant::P>& ranges, const Paced& p) {
  using T = Tracker<Plant>;
  typename T::Settings s;
  s.dt = 1.0 / p.rate_hz;
  T tracker(plant, ranges, s);
  const CommandBox<T::S>& box = plant.command_box();
  const long n = std::max(1L, std::lround(p.duration_s * p.rate_hz));
  std::vector<Vec<double, T::NF>> targets(n);
  for (long t = 0; t < n; ++t) targets[t] = bench::reference<Plant::P>(ranges, t * s.dt);
  Vec<double, T::S> u = 0.5 * (box.lower + box.upper), un;
  typename T::Info info;
  tracker.reset(u);
  PacedRow row;
  row.steps = n;
  std::vector<double> ns(n);
  const long long period = std::llround(1e9 / p.rate_hz);
  const long long spin = std::min(period, std::llround(1e3 * p.spin_us));
  long long deadline = monotonic_ns() + 10 * period;
  for (long t = 0; t < n; ++t) {
    const long long wake = deadline - spin;
    timespec ts;
    ts.tv_sec = static_cast<time_t>(wake / 1000000000LL);
    ts.tv_nsec = static_cast<long>(wake % 1000000000LL);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    while (monotonic_ns() < deadline) {
    }
    const long long t0 = monotonic_ns();
    tracker.step(u, targets[t], &un, &info);
    const long long t1 = monotonic_ns();
    u = un;
    ns[t] = static_cast<double>(t1 - t0);
    row.mean_newton += info.newton_iterations;
    deadline += period;
    if (t1 > deadline) {  // late: the next deadline in the future, as the loop does
      ++row.late;
      deadline += ((t1 - deadline) / period + 1) * period;
    }
  }
  row.mean_newton /= static_cast<double>(n);
  row.step = tail(ns);
  return row;
}

template <class Plant>
Row bench_plant(const Plant& plant, const char* name, int steps, const Paced& paced) {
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
  if (paced.rate_hz > 0) row.paced = paced_steps(plant, ranges, paced);
  return row;
}

// A number argument in [lo, hi], or exit 2 naming the option.
double number_arg(const char* option, const char* v, double lo, double hi) {
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(x >= lo && x <= hi)) {
    std::fprintf(stderr, "%s must be a number in [%g, %g], got '%s'\n", option, lo, hi, v);
    std::exit(2);
  }
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false, check_alloc = false;
  int steps = 100000;
  std::string plants;  // comma-separated names; empty = every robot
  Paced paced;
  paced.duration_s = 5;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--json"))
      json = true;
    else if (!std::strcmp(argv[i], "--check-alloc"))
      check_alloc = true;
    else if (!std::strcmp(argv[i], "--steps") && has_value)
      steps = static_cast<int>(number_arg("--steps", argv[++i], 1000, 1e8));
    else if (!std::strcmp(argv[i], "--plants") && has_value)
      plants = "," + std::string(argv[++i]) + ",";
    else if (!std::strcmp(argv[i], "--paced") && has_value)
      paced.rate_hz = number_arg("--paced", argv[++i], 1, 1e5);
    else if (!std::strcmp(argv[i], "--paced-duration") && has_value)
      paced.duration_s = number_arg("--paced-duration", argv[++i], 1e-3, 3600);
    else if (!std::strcmp(argv[i], "--spin") && has_value)
      paced.spin_us = number_arg("--spin", argv[++i], 0, 1e6);
    else if (!std::strcmp(argv[i], "--fifo") && has_value)
      paced.fifo = static_cast<int>(number_arg("--fifo", argv[++i], 0, 99));
    else {
      std::fprintf(stderr,
                   "usage: %s [--json] [--steps N >= 1000] [--check-alloc] [--plants A,B] "
                   "[--paced HZ [--paced-duration S] [--spin US] [--fifo PRIO]]\n",
                   argv[0]);
      return 2;
    }
  }
  std::string sched = "SCHED_OTHER";
  if (paced.rate_hz > 0) {
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);  // as the controller example
    if (paced.fifo > 0) {
      sched_param sp{};
      sp.sched_priority = paced.fifo;
      sched =
          sched_setscheduler(0, SCHED_FIFO, &sp) == 0
              ? "SCHED_FIFO " + std::to_string(paced.fifo)
              : "SCHED_OTHER (SCHED_FIFO not permitted: " + std::string(std::strerror(errno)) + ")";
    }
  }
  std::vector<Row> rows;
  for_each_plant_type([&](auto plant) {  // every robot of the registry, or those asked for
    using Plant = decltype(plant);
    if constexpr (Plant::kRole == PlantRole::Robot)
      if (plants.empty() || plants.find("," + std::string(Plant::kName) + ",") != std::string::npos)
        rows.push_back(bench_plant(plant, Plant::kName, steps, paced));
  });
  if (rows.empty()) {
    std::fprintf(stderr, "--plants: no robot plant among '%s'\n",
                 plants.substr(1, plants.size() - 2).c_str());
    return 2;
  }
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
          "\"allocations\": %ld, \"mean_newton_iterations\": %.3f",
          i ? "," : "", r.plant.c_str(), r.step.median, r.step.p90, r.step.p99, r.step.p999,
          r.step.max, r.block_median, r.clock_ns, r.baseline.median, r.baseline.p999,
          r.baseline.median / r.block_median, r.allocations, r.mean_newton);
      if (paced.rate_hz > 0)
        std::printf(
            ",\n   \"paced\": {\"steps\": %ld, \"step\": {\"median\": %.1f, \"p90\": %.1f, "
            "\"p99\": %.1f, \"p99.9\": %.1f, \"max\": %.1f}, \"late\": %ld, "
            "\"mean_newton_iterations\": %.3f}",
            r.paced.steps, r.paced.step.median, r.paced.step.p90, r.paced.step.p99,
            r.paced.step.p999, r.paced.step.max, r.paced.late, r.paced.mean_newton);
      std::printf("}");
    }
    std::printf("\n]");
    if (paced.rate_hz > 0)
      std::printf(
          ",\n \"paced\": {\"rate_hz\": %.1f, \"duration_s\": %.3f, \"spin_us\": %.0f, "
          "\"scheduler\": \"%s\"}",
          paced.rate_hz, paced.duration_s, paced.spin_us, sched.c_str());
    std::printf("}\n");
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
    if (paced.rate_hz > 0) {
      std::printf(
          "\npaced: one step per period at %.0f Hz for %.3g s from the box centre, %s, "
          "spin %.0f us [ns]\n",
          paced.rate_hz, paced.duration_s, sched.c_str(), paced.spin_us);
      std::printf("%-14s %8s %8s %8s %8s %9s %8s %7s\n", "plant", "median", "p90", "p99", "p99.9",
                  "max", "/ tight", "newton");
      for (const auto& r : rows)
        std::printf("%-14s %8.1f %8.1f %8.1f %8.1f %9.1f %8.2f %7.2f\n", r.plant.c_str(),
                    r.paced.step.median, r.paced.step.p90, r.paced.step.p99, r.paced.step.p999,
                    r.paced.step.max, r.paced.step.median / r.step.median, r.paced.mean_newton);
    }
  }
  if (check_alloc && total_allocs != 0) {
    std::fprintf(stderr, "check-alloc: %ld heap allocations during tracker steps\n", total_allocs);
    return 1;
  }
  return 0;
}
