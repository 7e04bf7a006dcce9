// Fixed-rate real-time loop: the eq. (18) tracker drives a simulated robot
// (joint dynamics with second-order servo lag, RK4 at the control period)
// along a moving reference, with absolute-deadline sleeping
// (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)).
//
//   impedance-transfer-bench-rt_loop [--rate HZ] [--duration S] [--plant NAME]
//                                    [--no-servo] [--fifo PRIO] [--json]
//
// Reports the tracker step latency (median, p99, p99.9, max), the wake-up
// jitter (actual wake time - deadline), the whole cycle's work (wake + sim +
// step, measured from the deadline), deadline misses (cycle work past the
// next deadline) and the normalised tracking error (timer slack set to 1 ns
// with prctl, SCHED_FIFO on request); each latency is also
// given as a fraction of the period (the same-run baseline). Samples are
// preallocated: the loop itself does not allocate.
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "tracker_cases.hpp"

using namespace impedance_transfer;

namespace {

inline long long now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
inline timespec to_timespec(long long ns) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
  return ts;
}

struct Options {
  double rate = 1000, duration = 5;
  std::string plant = "maccepa";
  bool servo = true, json = false;
  int fifo = 0;
};

template <class Plant, bool kServo>
int run(const Plant& plant, const Options& o, const char* sched) {
  using T = Tracker<Plant>;
  constexpr int P = Plant::P, S = Plant::S, NF = T::NF;
  using Dyn = JointDynamics<Plant, kServo>;
  constexpr int NX = Dyn::NX;
  const double dt = 1.0 / o.rate;
  const long long period = static_cast<long long>(std::llround(1e9 / o.rate));
  const auto ranges = compute_ranges(plant);
  typename T::Settings s;
  s.dt = dt;
  T tracker(plant, ranges, s);
  const Dyn dyn(plant);
  const CommandBox<S>& box = plant.command_box();
  Vec<double, S> u = 0.5 * (box.lower + box.upper), un;
  tracker.reset(u);
  Vec<double, NX> x = Vec<double, NX>::Zero();
  x.template head<P>() = equilibrium(plant, u).q0;
  if constexpr (kServo) x.template segment<S>(2 * P) = u;
  typename T::Info info;

  const long n = std::max(1L, static_cast<long>(std::llround(o.duration * o.rate)));
  std::vector<double> latency(n), jitter(n), work(n), err(n);
  long misses = 0, skipped = 0;
  double err_q0 = 0, err_k = 0, lag_err = 0;
  long long deadline = now_ns() + 10 * period;
  for (long i = 0; i < n; ++i) {
    const timespec ts = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    const long long wake = now_ns();
    // Sense: the simulated robot advanced over the last period under u.
    x = dyn.template step<double>(x, u, dt, Integrator::RK4);
    const Vec<double, NF> target = bench::reference<P>(ranges, i * dt);
    const long long t0 = now_ns();
    tracker.step(u, target, &un, &info);
    const long long t1 = now_ns();
    u = un;
    latency[i] = static_cast<double>(t1 - t0);
    jitter[i] = static_cast<double>(wake - deadline);
    work[i] = static_cast<double>(t1 - deadline);
    const double e0 = info.error[0], ek = info.error[P];
    if (i * dt > 0.5) {  // after the initial transient
      err_q0 += e0 * e0;
      err_k += ek * ek;
      const double dq = (x[0] - info.phi[0]) / (ranges.upper[0] - ranges.lower[0]);
      lag_err += dq * dq;
    }
    deadline += period;
    if (t1 > deadline) {
      ++misses;
      // Do not burst to catch up: move to the next deadline in the future.
      const long long behind = (t1 - deadline) / period + 1;
      deadline += behind * period;
      skipped += behind;
    }
  }
  const long counted = std::max(1L, n - static_cast<long>(0.5 * o.rate));
  const bench::Tail L = bench::tail(latency), Jt = bench::tail(jitter), W = bench::tail(work);
  const double rmse_q0 = std::sqrt(err_q0 / counted), rmse_k = std::sqrt(err_k / counted),
               rmse_lag = std::sqrt(lag_err / counted);
  const double pns = static_cast<double>(period);
  if (o.json) {
    std::printf(
        "{\"bench\": \"rt_loop\", \"plant\": \"%s\", \"servo\": %s, \"rate_hz\": %.1f, "
        "\"period_ns\": %lld, \"cycles\": %ld, \"scheduler\": \"%s\",\n"
        " \"step_latency_ns\": {\"median\": %.0f, \"p99\": %.0f, \"p99.9\": %.0f, \"max\": %.0f},\n"
        " \"wake_jitter_ns\": {\"median\": %.0f, \"p99\": %.0f, \"p99.9\": %.0f, \"max\": %.0f},\n"
        " \"cycle_work_ns\": {\"median\": %.0f, \"p99\": %.0f, \"p99.9\": %.0f, \"max\": %.0f},\n"
        " \"step_latency_fraction_of_period\": {\"median\": %.2e, \"p99.9\": %.2e, \"max\": "
        "%.2e},\n"
        " \"deadline_misses\": %ld, \"skipped_periods\": %ld,\n"
        " \"tracking_rmse_normalised\": {\"q0\": %.3e, \"k\": %.3e, \"joint_vs_q0\": %.3e}}\n",
        o.plant.c_str(), kServo ? "true" : "false", o.rate, period, n, sched, L.median, L.p99,
        L.p999, L.max, Jt.median, Jt.p99, Jt.p999, Jt.max, W.median, W.p99, W.p999, W.max,
        L.median / pns, L.p999 / pns, L.max / pns, misses, skipped, rmse_q0, rmse_k, rmse_lag);
  } else {
    std::printf("rt_loop: %s%s at %.0f Hz (period %lld ns), %ld cycles, scheduler %s\n",
                o.plant.c_str(), kServo ? " + servo lag" : "", o.rate, period, n, sched);
    std::printf("%-22s %10s %10s %10s %10s\n", "[ns]", "median", "p99", "p99.9", "max");
    std::printf("%-22s %10.0f %10.0f %10.0f %10.0f\n", "tracker step", L.median, L.p99, L.p999,
                L.max);
    std::printf("%-22s %10.0f %10.0f %10.0f %10.0f\n", "wake-up jitter", Jt.median, Jt.p99, Jt.p999,
                Jt.max);
    std::printf("%-22s %10.0f %10.0f %10.0f %10.0f\n", "cycle work", W.median, W.p99, W.p999,
                W.max);
    std::printf(
        "step / period: median %.2e, p99.9 %.2e; deadline misses %ld (%ld periods skipped)\n",
        L.median / pns, L.p999 / pns, misses, skipped);
    std::printf("normalised RMSE after 0.5 s: q0 %.3e, k %.3e, joint vs q0 %.3e\n", rmse_q0, rmse_k,
                rmse_lag);
  }
  return 0;
}

template <class Plant>
int dispatch(const Plant& plant, const Options& o, const char* sched) {
  return o.servo ? run<Plant, true>(plant, o, sched) : run<Plant, false>(plant, o, sched);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--rate")
      o.rate = std::atof(next());
    else if (a == "--duration")
      o.duration = std::atof(next());
    else if (a == "--plant")
      o.plant = next();
    else if (a == "--no-servo")
      o.servo = false;
    else if (a == "--fifo")
      o.fifo = std::atoi(next());
    else if (a == "--json")
      o.json = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--rate HZ] [--duration S] [--plant maccepa|edinburgh_sea|ideal_vsa]"
                   " [--no-servo] [--fifo PRIO] [--json]\n",
                   argv[0]);
      return 2;
    }
  }
  if (!(o.rate >= 1 && o.rate <= 1e6)) {
    std::fprintf(stderr, "--rate must be in [1, 1e6] Hz, got %g\n", o.rate);
    return 2;
  }
  if (!(o.duration > 0 && o.duration <= 3600)) {
    std::fprintf(stderr, "--duration must be in (0, 3600] s, got %g\n", o.duration);
    return 2;
  }
  // Linux rounds SCHED_OTHER timer expiries up by the timer slack (50 us by
  // default), which would dominate the jitter: ask for 1 ns.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  const char* sched = "SCHED_OTHER";
  if (o.fifo > 0) {
    sched_param sp{};
    sp.sched_priority = o.fifo;
    sched =
        sched_setscheduler(0, SCHED_FIFO, &sp) == 0 ? "SCHED_FIFO" : "SCHED_OTHER (FIFO denied)";
  }
  int rc = -1;
  std::string robots;
  for_each_plant_type([&](auto plant) {  // the robots of the registry
    using Plant = decltype(plant);
    if constexpr (Plant::kRole == PlantRole::Robot) {
      robots += (robots.empty() ? "" : ", ") + std::string(Plant::kName);
      if (rc < 0 && o.plant == Plant::kName) {
        if (o.servo && !Plant::kHasServo) {
          std::fprintf(stderr, "%s has no servo-lag model (--servo)\n", Plant::kName);
          rc = 2;
        } else {
          rc = dispatch(plant, o, sched);
        }
      }
    }
  });
  if (rc >= 0) return rc;
  std::fprintf(stderr, "--plant must be one of %s, got %s\n", robots.c_str(), o.plant.c_str());
  return 2;
}
