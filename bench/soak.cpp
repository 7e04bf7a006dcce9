// Soak benchmark: long runs of the real-time tracker step (tracker.hpp) and of
// the ILQG solver (ilqg.hpp) that report what a long-lived controller cares
// about: resident memory (RSS) at the start and the end and its peak, the
// number of heap allocations and of non-finite outputs during the run, and
// the throughput.
//
//   impedance-transfer-bench-soak [--steps N] [--solves M] [--json]
//
// Defaults: N = 10^8 tracker steps (cycled over every robot plant, each
// tracking a smooth reference and, every 1000th step, a hostile target: NaN,
// inf, +-1e300 or a command outside the box, so the fault paths soak too) and
// M = 10^5 ILQG solves of the eq. (33) hitting task for the wrist (T = 18,
// RK4) from start states spread over [-30, 10] deg, one solver object reused.
// The allocation count comes from the counting global operator new
// (alloc_counter.hpp); a tracker step must not allocate at all, an ILQG solve
// allocates its result (reported per solve).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "bench_common.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/ilqg_models.hpp"
#include "tracker_cases.hpp"

using namespace impedance_transfer;
using Clock = std::chrono::steady_clock;

namespace {

// Resident set size now and its peak [MiB] from /proc/self/status (Linux).
struct Rss {
  double now_mib = -1, peak_mib = -1;
};
Rss rss() {
  Rss r;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      long kb = 0;
      if (std::sscanf(line, "VmRSS: %ld kB", &kb) == 1) r.now_mib = kb / 1024.0;
      if (std::sscanf(line, "VmHWM: %ld kB", &kb) == 1) r.peak_mib = kb / 1024.0;
    }
    std::fclose(f);
  }
  return r;
}

long arg_long(int argc, char** argv, const char* flag, long fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) {
      char* end = nullptr;
      const long v = std::strtol(argv[i + 1], &end, 10);
      if (end == argv[i + 1] || *end != '\0' || v < 0) {
        std::fprintf(stderr, "%s needs a non-negative integer, got '%s'\n", flag, argv[i + 1]);
        std::exit(2);
      }
      return v;
    }
  return fallback;
}

struct Row {
  std::string what;
  long calls = 0;
  double seconds = 0;
  Rss before, after;
  long allocations = 0;
  long non_finite = 0;          // outputs with a NaN/inf (commands, features, costs, trajectories)
  long flagged = 0;             // steps with a fault flag / solves not converged
  long ok_with_non_finite = 0;  // a step reported ok (no fault flag) with a non-finite inside
};

constexpr unsigned kFaultFlags = kTrackerNonFiniteTarget | kTrackerNonFiniteCommand |
                                 kTrackerNonFiniteImpedance | kTrackerNonFiniteStep;

// One plant's share of the tracker soak.
template <class Plant>
void soak_tracker(long steps, Row* row) {
  using T = Tracker<Plant>;
  constexpr int S = Plant::S, NF = T::NF;
  const Plant plant;
  const auto ranges = compute_ranges(plant);
  TrackerSettings s;
  s.rate_limit = {5.0};
  T tracker(plant, ranges, s);
  const auto& box = plant.command_box();
  Vec<double, S> u = box.clamp(0.5 * (box.lower + box.upper)), un;
  TrackerInfo<Plant::P, S> info;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double hostile[] = {nan, std::numeric_limits<double>::infinity(), 1e300, -1e300};
  const long a0 = alloc_counter::allocations();
  for (long k = 0; k < steps; ++k) {
    Vec<double, NF> target = bench::reference(ranges, 1e-3 * static_cast<double>(k % 100000));
    Vec<double, S> uin = u;
    if (k % 1000 == 999) {  // the fault paths: a hostile target or command
      const int h = static_cast<int>((k / 1000) % 5);
      if (h < 4)
        target[static_cast<int>(k % NF)] = hostile[h];
      else
        uin[0] = (k / 1000) % 2 ? nan : box.upper[0] + 1.0;
    }
    const unsigned st = tracker.step(uin, target, &un, &info);
    const bool finite = un.allFinite() && info.u_dot.allFinite() && info.phi.allFinite() &&
                        info.error.allFinite() && std::isfinite(info.lambda) &&
                        std::isfinite(info.sigma_min);
    if (!finite) ++row->non_finite;
    if (st & kFaultFlags) ++row->flagged;
    if (!finite && !(st & kFaultFlags)) ++row->ok_with_non_finite;
    u = un.allFinite() ? un : u;
  }
  row->allocations += alloc_counter::allocations() - a0;
  row->calls += steps;
}

void soak_ilqg(long solves, Row* row) {
  using Dyn = JointDynamics<HumanWrist>;
  using Model = DiscreteJointModel<Dyn>;
  const HumanWrist wrist;
  const Model model(Dyn(wrist), 0.01, Integrator::RK4);
  Cost<2, 2> c;  // eq. (33) with the weights of the hitting study
  c.dt = 0.01;
  c.bases = {{BasisKind::TerminalSquaredError, 0, 30.0 * M_PI / 180.0, 0.9970},
             {BasisKind::TerminalNegative, 1, 0.0, 0.0025},
             {BasisKind::TorqueSquared, -1, 0.0, 0.0005}};
  IlqgSolver<Model> solver(model);
  IlqgSettings s;
  s.max_iterations = 200;
  const std::vector<Vec<double, 2>> u0(18, Vec<double, 2>(0.5, 0.5));
  const long a0 = alloc_counter::allocations();
  for (long k = 0; k < solves; ++k) {
    const double q0 = (-30.0 + 40.0 * static_cast<double>(k % 1000) / 999.0) * M_PI / 180.0;
    const auto p = solver.make_problem(Vec<double, 2>(q0, 0.0), 18, c);
    const auto r = solver.solve(p, u0, s);
    bool finite = std::isfinite(r.info.cost) && std::isfinite(r.info.expected_cost);
    for (const auto& x : r.states) finite = finite && x.allFinite();
    for (const auto& u : r.controls) finite = finite && u.allFinite();
    if (!finite) ++row->non_finite;
    if (r.info.status != IlqgStatus::Converged) ++row->flagged;
    if (!finite && r.info.status == IlqgStatus::Converged) ++row->ok_with_non_finite;
  }
  row->allocations += alloc_counter::allocations() - a0;
  row->calls += solves;
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = arg_long(argc, argv, "--steps", 100000000L);
  const long solves = arg_long(argc, argv, "--solves", 100000L);
  const bool json = bench::has_flag(argc, argv, "--json");

  std::vector<Row> rows;
  {
    Row r;
    r.what = "tracker step (all robot plants)";
    r.before = rss();
    const auto t0 = Clock::now();
    int n_plants = 0;
    for_each_plant_type([&](auto p) {
      if (decltype(p)::kRole == PlantRole::Robot) ++n_plants;
    });
    long done = 0;
    int i = 0;
    for_each_plant_type([&](auto p) {
      using Plant = decltype(p);
      if constexpr (Plant::kRole == PlantRole::Robot) {
        const long share = (++i == n_plants) ? steps - done : steps / n_plants;
        soak_tracker<Plant>(share, &r);
        done += share;
      }
    });
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.after = rss();
    rows.push_back(r);
  }
  {
    Row r;
    r.what = "ILQG solve (wrist hitting, T = 18)";
    r.before = rss();
    const auto t0 = Clock::now();
    soak_ilqg(solves, &r);
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.after = rss();
    rows.push_back(r);
  }

  if (json) {
    std::printf("{\"benchmark\": \"soak\", \"rows\": [\n");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "  {\"what\": \"%s\", \"calls\": %ld, \"seconds\": %.3f, \"ns_per_call\": %.1f, "
          "\"rss_start_mib\": %.2f, \"rss_end_mib\": %.2f, \"rss_peak_mib\": %.2f, "
          "\"allocations\": %ld, \"allocations_per_call\": %.3f, \"non_finite\": %ld, "
          "\"flagged\": %ld, \"ok_with_non_finite\": %ld}%s\n",
          r.what.c_str(), r.calls, r.seconds, r.calls ? 1e9 * r.seconds / r.calls : 0.0,
          r.before.now_mib, r.after.now_mib, r.after.peak_mib, r.allocations,
          r.calls ? static_cast<double>(r.allocations) / r.calls : 0.0, r.non_finite, r.flagged,
          r.ok_with_non_finite, i + 1 < rows.size() ? "," : "");
    }
    std::printf("]}\n");
  } else {
    std::printf("%-36s %12s %9s %10s %9s %9s %9s %12s %10s %9s %8s\n", "what", "calls", "time [s]",
                "ns/call", "RSS0 MiB", "RSS1 MiB", "peak MiB", "allocations", "non-finite",
                "flagged", "ok+NaN");
    for (const Row& r : rows)
      std::printf("%-36s %12ld %9.1f %10.1f %9.2f %9.2f %9.2f %12ld %10ld %9ld %8ld\n",
                  r.what.c_str(), r.calls, r.seconds, r.calls ? 1e9 * r.seconds / r.calls : 0.0,
                  r.before.now_mib, r.after.now_mib, r.after.peak_mib, r.allocations, r.non_finite,
                  r.flagged, r.ok_with_non_finite);
  }
  // A non-finite quantity reported as fine, or a tracker step that allocated, fails the run.
  const bool bad = rows[0].allocations != 0 || rows[0].ok_with_non_finite != 0 ||
                   rows[1].ok_with_non_finite != 0;
  return bad ? 1 : 0;
}
