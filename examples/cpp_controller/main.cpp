// A fixed-rate control loop running feature-tracking controllers (feature_controller.hpp)
// for the MACCEPA and the coupled VSA arm against simulated hardware, built against the
// installed impedance_transfer package only (README: "Use from C++").
//
//   cpp_controller --maccepa PROFILE --arm PROFILE [--duration S] [--rate HZ]
//                  [--fifo PRIO] [--spin US] [--kappa K] [--json FILE]
//
// The profiles are the files impedance_transfer.profiles.write_profile writes (write_profiles.py
// here). Each period, at an absolute deadline (clock_nanosleep(CLOCK_MONOTONIC,
// TIMER_ABSTIME)): the hardware is read (each simulated robot advanced one period under the
// commands it holds, joint dynamics with servo lag, RK4), every controller's update(time,
// period) runs, and the commands are written. SCHED_FIFO and locked memory are requested and
// the loop falls back to the default scheduler where they are not permitted. A late cycle is
// counted as a deadline miss and the loop moves on to the next deadline in the future.
// --spin US sleeps to US microseconds before each deadline and polls the clock for the rest,
// as a dedicated real-time core does: the step then runs on warm caches (on a shared machine a
// 1 ms sleep lets other processes evict them). Keep it below 95 % of the period under
// SCHED_FIFO, or the kernel's real-time throttling (sched_rt_runtime_us) stalls the loop.
//
// Reports (a table, and JSON with --json): per controller the tracker step's and the whole
// update's time percentiles, heap allocations inside update() (a counting operator new),
// the normalised feature errors and the joint's lag behind q0 after a 0.5 s transient; for
// the loop the wake-up jitter, the cycle's work and the deadline misses.
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "feature_controller.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/plants.hpp"

namespace {

using impedance_transfer::CoupledVsaArm;
using impedance_transfer::Maccepa;

struct Percentiles {
  double median = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
};
Percentiles percentiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto q = [&](double p) { return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))]; };
  return {q(0.5), q(0.9), q(0.99), q(0.999), v.back()};
}

timespec to_timespec(long long ns) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
  return ts;
}

// A robot simulated as the controller's hardware: joint dynamics with second-order servo lag
// on the commands, one RK4 step per control period under the commands held (zero-order hold).
template <class Plant>
class SimulatedHardware {
 public:
  using Dyn = impedance_transfer::JointDynamics<Plant, true>;
  static constexpr int P = Plant::P, S = Plant::S;

  explicit SimulatedHardware(const Plant& plant) : dyn_(plant) {
    const auto& box = plant.command_box();
    const impedance_transfer::Vec<double, S> u = 0.5 * (box.lower + box.upper);
    x_.setZero();
    x_.template head<P>() = impedance_transfer::equilibrium(plant, u).q0;  // at rest
    x_.template segment<S>(2 * P) = u;                                     // servos settled
    for (int i = 0; i < S; ++i) commands[i] = u[i];
    publish();
  }

  void read(double period) noexcept {
    impedance_transfer::Vec<double, S> u;
    for (int i = 0; i < S; ++i) u[i] = commands[i];
    x_ = dyn_.template step<double>(x_, u, period, impedance_transfer::Integrator::RK4);
    publish();
  }

  double commands[S];         // command interfaces
  double joint_positions[P];  // state interfaces

 private:
  void publish() noexcept {
    for (int j = 0; j < P; ++j) joint_positions[j] = x_[j];
  }
  Dyn dyn_;
  typename Dyn::StateVec x_;
};

struct Options {
  std::string maccepa, arm, json;
  double duration = 5, rate = 1000, kappa = 50, spin_us = 0;
  int fifo = 80;
};

[[noreturn]] void usage(const char* argv0, const std::string& error) {
  std::fprintf(stderr,
               "%s: %s\nusage: %s --maccepa PROFILE --arm PROFILE [--duration S] [--rate HZ] "
               "[--fifo PRIO (0: default scheduler)] [--spin US] [--kappa K] [--json FILE]\n",
               argv0, error.c_str(), argv0);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(argv[0], a + " needs a value");
      return argv[++i];
    };
    auto number = [&](double lo, double hi) {
      const std::string v = next();
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(x >= lo && x <= hi))
        usage(argv[0], a + " must be a number in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got '" + v + "'");
      return x;
    };
    if (a == "--maccepa")
      o.maccepa = next();
    else if (a == "--arm")
      o.arm = next();
    else if (a == "--json")
      o.json = next();
    else if (a == "--duration")
      o.duration = number(1e-3, 3600);
    else if (a == "--rate")
      o.rate = number(1, 1e5);
    else if (a == "--kappa")
      o.kappa = number(1e-6, 1e6);
    else if (a == "--spin")
      o.spin_us = number(0, 1e6);
    else if (a == "--fifo")
      o.fifo = static_cast<int>(number(0, 99));
    else
      usage(argv[0], "unknown argument '" + a + "'");
  }
  if (o.maccepa.empty() && o.arm.empty()) usage(argv[0], "give a profile: --maccepa and/or --arm");
  return o;
}

// One controller with its hardware, and what the report needs of it.
struct Entry {
  std::string plant, profile;
  controller::ControllerInterface* controller = nullptr;
  const controller::UpdateLog* log = nullptr;
  std::vector<std::string> feature_names;
  long allocations = 0;
};

// The real-time contract, checked at compile time: update() is noexcept (and, at run time,
// the allocation counter sees no allocation inside it).
static_assert(noexcept(std::declval<controller::FeatureTrackingController<Maccepa>&>().update(0.0,
                                                                                              0.0)),
              "update() must not throw");

template <class Plant>
struct Robot {
  Robot(const std::string& path, const impedance_transfer::TrackerSettings& s, std::size_t cap)
      : hardware(Plant{}),
        controller(Plant{},
                   controller::TargetProfile<impedance_transfer::num_features<Plant::P>()>::load(
                       path, Plant::kName, impedance_transfer::feature_names<Plant::P>()),
                   s, cap) {
    controller.assign_interfaces(hardware.commands, hardware.joint_positions);
  }
  SimulatedHardware<Plant> hardware;
  controller::FeatureTrackingController<Plant> controller;
};

// A string as a JSON string literal (the profile paths).
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20)
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

void print_json_tail(std::FILE* f, const char* key, const Percentiles& p) {
  std::fprintf(f,
               "\"%s\": {\"median\": %.1f, \"p90\": %.1f, \"p99\": %.1f, \"p99.9\": %.1f, "
               "\"max\": %.1f}",
               key, p.median, p.p90, p.p99, p.p999, p.max);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const double dt = 1.0 / o.rate;
  const long long period = std::llround(1e9 / o.rate);
  const long n = std::max(1L, std::lround(o.duration * o.rate));
  impedance_transfer::TrackerSettings settings;
  settings.dt = dt;
  settings.kappa_p = o.kappa;

  // Configure (allocates, may throw): outside the real-time loop.
  std::unique_ptr<Robot<Maccepa>> maccepa;
  std::unique_ptr<Robot<CoupledVsaArm>> arm;
  std::vector<Entry> entries;
  try {
    if (!o.maccepa.empty()) {
      maccepa = std::make_unique<Robot<Maccepa>>(o.maccepa, settings, n);
      entries.push_back({Maccepa::kName, o.maccepa, &maccepa->controller,
                         &maccepa->controller.log(), impedance_transfer::feature_names<1>()});
    }
    if (!o.arm.empty()) {
      arm = std::make_unique<Robot<CoupledVsaArm>>(o.arm, settings, n);
      entries.push_back({CoupledVsaArm::kName, o.arm, &arm->controller, &arm->controller.log(),
                         impedance_transfer::feature_names<2>()});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpp_controller: %s\n", e.what());
    return 2;
  }
  std::vector<double> jitter(n), work(n);

  // Real-time set-up, each step optional.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);  // timer expiries not rounded up by 50 us
  std::string sched = "SCHED_OTHER";
  if (o.fifo > 0) {
    sched_param sp{};
    sp.sched_priority = o.fifo;
    sched =
        sched_setscheduler(0, SCHED_FIFO, &sp) == 0
            ? "SCHED_FIFO " + std::to_string(o.fifo)
            : "SCHED_OTHER (SCHED_FIFO not permitted: " + std::string(std::strerror(errno)) + ")";
  }
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;

  for (auto& e : entries)
    if (e.controller->on_activate() != controller::return_type::OK) {
      std::fprintf(stderr, "cpp_controller: %s did not activate\n", e.plant.c_str());
      return 1;
    }

  long misses = 0, skipped = 0;
  const long long spin = std::llround(1e3 * std::min(o.spin_us, 1e6 / o.rate));
  const long long start = controller::monotonic_ns() + 10 * period;
  long long deadline = start;
  for (long i = 0; i < n; ++i) {
    const timespec ts = to_timespec(deadline - spin);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    long long wake = controller::monotonic_ns();
    while (wake < deadline) wake = controller::monotonic_ns();
    const double time = 1e-9 * static_cast<double>(deadline - start);
    if (maccepa) maccepa->hardware.read(dt);  // read
    if (arm) arm->hardware.read(dt);
    for (auto& e : entries) {  // update (the commands are written into the hardware's buffers)
      const long a0 = alloc_counter::allocations();
      e.controller->update(time, dt);
      e.allocations += alloc_counter::allocations() - a0;
    }
    const long long end = controller::monotonic_ns();
    jitter[i] = static_cast<double>(wake - deadline);
    work[i] = static_cast<double>(end - deadline);
    deadline += period;
    if (end > deadline) {  // late: no burst to catch up, the next deadline in the future
      ++misses;
      const long long behind = (end - deadline) / period + 1;
      deadline += behind * period;
      skipped += behind;
    }
  }

  // Report.
  const Percentiles J = percentiles(jitter), W = percentiles(work);
  std::printf(
      "cpp_controller: %ld cycles at %.0f Hz (period %lld ns), %s, memory %s, spin %.0f us\n", n,
      o.rate, period, sched.c_str(), locked ? "locked" : "not locked", 1e-3 * spin);
  std::printf("%-34s %9s %9s %9s %9s %9s\n", "[ns]", "median", "p90", "p99", "p99.9", "max");
  auto row = [](const std::string& what, const Percentiles& p) {
    std::printf("%-34s %9.0f %9.0f %9.0f %9.0f %9.0f\n", what.c_str(), p.median, p.p90, p.p99,
                p.p999, p.max);
  };
  row("wake-up jitter", J);
  row("cycle work (from the deadline)", W);
  std::printf("deadline misses %ld (%ld periods skipped)\n", misses, skipped);
  std::FILE* jf = nullptr;
  if (!o.json.empty() && !(jf = std::fopen(o.json.c_str(), "w"))) {
    std::fprintf(stderr, "cpp_controller: cannot write %s\n", o.json.c_str());
    return 2;
  }
  if (jf) {
    std::fprintf(jf,
                 "{\"example\": \"cpp_controller\", \"rate_hz\": %.1f, \"period_ns\": %lld, "
                 "\"cycles\": %ld, \"scheduler\": \"%s\", \"memory_locked\": %s, "
                 "\"spin_us\": %.0f,\n ",
                 o.rate, period, n, sched.c_str(), locked ? "true" : "false", 1e-3 * spin);
    print_json_tail(jf, "wake_jitter_ns", J);
    std::fprintf(jf, ",\n ");
    print_json_tail(jf, "cycle_work_ns", W);
    std::fprintf(jf, ",\n \"deadline_misses\": %ld, \"skipped_periods\": %ld,\n \"controllers\": [",
                 misses, skipped);
  }
  long total_allocations = 0, total_errors = 0;
  for (std::size_t c = 0; c < entries.size(); ++c) {
    const Entry& e = entries[c];
    const controller::UpdateLog& L = *e.log;
    const int nf = L.num_features, p = L.joints;
    std::vector<double> step(L.step_ns.begin(), L.step_ns.begin() + L.size);
    std::vector<double> update(L.update_ns.begin(), L.update_ns.begin() + L.size);
    std::vector<double> se(nf, 0.0), emax(nf, 0.0), lag(p, 0.0);
    long counted = 0, box = 0, rate_limited = 0, damped = 0, not_converged = 0;
    double newton = 0;
    for (std::size_t k = 0; k < L.size; ++k) {
      const unsigned s = L.status[k];
      newton += L.newton[k];
      box += (s & impedance_transfer::kTrackerBoxActive) != 0;
      rate_limited += (s & impedance_transfer::kTrackerRateLimited) != 0;
      damped += (s & impedance_transfer::kTrackerDamped) != 0;
      not_converged += (s & impedance_transfer::kTrackerNotConverged) != 0;
      if (L.time[k] <= 0.5) continue;  // after the initial transient
      ++counted;
      for (int f = 0; f < nf; ++f) {
        const double v = L.error[k * nf + f];
        se[f] += v * v;
        emax[f] = std::max(emax[f], std::abs(v));
      }
      for (int j = 0; j < p; ++j) lag[j] += L.joint_lag[k * p + j] * L.joint_lag[k * p + j];
    }
    for (int f = 0; f < nf; ++f) se[f] = counted ? std::sqrt(se[f] / counted) : NAN;
    for (int j = 0; j < p; ++j) lag[j] = counted ? std::sqrt(lag[j] / counted) : NAN;
    if (L.size) newton /= static_cast<double>(L.size);
    const Percentiles Ps = percentiles(step), Pu = percentiles(update);
    total_allocations += e.allocations;
    total_errors += L.errors;
    std::printf("\n%s (profile %s): %zu updates, %ld allocations in update(), %ld errors\n",
                e.plant.c_str(), e.profile.c_str(), L.size, e.allocations, L.errors);
    row("  tracker step", Ps);
    row("  update()", Pu);
    std::printf(
        "  status: box active %ld, rate limited %ld, damped %ld, Newton unconverged %ld; "
        "mean Newton steps %.3f\n",
        box, rate_limited, damped, not_converged, newton);
    std::printf("  normalised feature error after 0.5 s (RMSE / max):");
    for (int f = 0; f < nf; ++f)
      std::printf(" %s %.2e / %.2e", e.feature_names[f].c_str(), se[f], emax[f]);
    std::printf("\n  joint vs q0, normalised RMSE:");
    for (int j = 0; j < p; ++j) std::printf(" %.3e", lag[j]);
    std::printf("\n");
    if (jf) {
      std::fprintf(jf, "%s\n  {\"plant\": \"%s\", \"profile\": %s, \"updates\": %zu, ",
                   c ? "," : "", e.plant.c_str(), json_string(e.profile).c_str(), L.size);
      print_json_tail(jf, "step_ns", Ps);
      std::fprintf(jf, ", ");
      print_json_tail(jf, "update_ns", Pu);
      std::fprintf(jf,
                   ",\n   \"allocations\": %ld, \"errors\": %ld, \"status_counts\": "
                   "{\"box_active\": %ld, \"rate_limited\": %ld, \"damped\": %ld, "
                   "\"not_converged\": %ld}, \"mean_newton_iterations\": %.3f,\n"
                   "   \"feature_rmse_normalised\": {",
                   e.allocations, L.errors, box, rate_limited, damped, not_converged, newton);
      for (int f = 0; f < nf; ++f)
        std::fprintf(jf, "%s\"%s\": %.4e", f ? ", " : "", e.feature_names[f].c_str(), se[f]);
      std::fprintf(jf, "},\n   \"feature_max_error_normalised\": {");
      for (int f = 0; f < nf; ++f)
        std::fprintf(jf, "%s\"%s\": %.4e", f ? ", " : "", e.feature_names[f].c_str(), emax[f]);
      std::fprintf(jf, "},\n   \"joint_vs_q0_rmse_normalised\": [");
      for (int j = 0; j < p; ++j) std::fprintf(jf, "%s%.4e", j ? ", " : "", lag[j]);
      std::fprintf(jf, "]}");
    }
  }
  if (jf) {
    std::fprintf(jf, "\n]}\n");
    std::fclose(jf);
  }
  if (total_allocations != 0) {
    std::fprintf(stderr, "cpp_controller: %ld heap allocations inside update()\n",
                 total_allocations);
    return 1;
  }
  return total_errors == 0 ? 0 : 1;
}
