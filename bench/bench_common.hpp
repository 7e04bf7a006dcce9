// Shared timing helpers of the C++ benchmark binaries: repeated timed batches,
// median and spread in ns per call, the tail of single-call times, a text
// table and JSON on stdout.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace impedance_transfer::bench {

struct Stats {
  double median_ns = 0, p10_ns = 0, p90_ns = 0, min_ns = 0;
};

// Time `calls` invocations of f(i) per repeat, `repeats` times; ns per call.
template <class F>
Stats time_per_call(F&& f, int calls, int repeats = 31) {
  std::vector<double> per;
  per.reserve(repeats);
  for (int w = 0; w < calls; ++w) f(w);  // warm-up
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    const auto t1 = std::chrono::steady_clock::now();
    per.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / calls);
  }
  std::sort(per.begin(), per.end());
  auto q = [&](double p) { return per[static_cast<size_t>(p * (per.size() - 1) + 0.5)]; };
  return {q(0.5), q(0.1), q(0.9), per.front()};
}

// Tail of single-call times, the figures of a real-time loop: quantile p is
// the element at floor(p n) of the sorted times; zeros without samples.
struct Tail {
  double median = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
};
inline Tail tail(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto q = [&](double p) { return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))]; };
  return {q(0.5), q(0.9), q(0.99), q(0.999), v.back()};
}

// Median time of an empty pair of clock reads [ns]: the overhead inside every
// single-call figure.
inline double clock_overhead_ns(int samples = 10000) {
  std::vector<double> c(samples);
  for (auto& x : c) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto t1 = std::chrono::steady_clock::now();
    x = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  return tail(c).median;
}

// Keeps results alive so the optimiser cannot drop the timed work.
inline volatile double g_sink = 0;
inline void consume(double v) { g_sink = g_sink + v; }

inline bool has_flag(int argc, char** argv, const char* flag) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) return true;
  return false;
}

inline std::string stats_json(const Stats& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "{\"median_ns\": %.2f, \"p10_ns\": %.2f, \"p90_ns\": %.2f, \"min_ns\": %.2f}",
                s.median_ns, s.p10_ns, s.p90_ns, s.min_ns);
  return buf;
}

}  // namespace impedance_transfer::bench
