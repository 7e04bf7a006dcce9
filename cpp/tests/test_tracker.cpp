// C++ tests of the eq. (18) tracker: no heap allocation in step() (global
// operator new is counted), bounded work, convergence to a reachable target,
// saturation and NaN handling without exceptions, on every plant of the
// registry. Exit status 0 = pass.
#include <cstdio>

#include "../../bench/alloc_counter.hpp"
#include "../../bench/tracker_cases.hpp"
#include "check.hpp"

using namespace impedance_transfer;

template <class Plant>
void run_plant(const Plant& plant) {
  using T = Tracker<Plant>;
  constexpr int S = T::S, NF = T::NF;
  const auto ranges = compute_ranges(plant);
  typename T::Settings s;
  s.rate_limit = {20.0};
  T tracker(plant, ranges, s);
  const CommandBox<S>& box = plant.command_box();
  Vec<double, S> u = 0.5 * (box.lower + box.upper), un;
  typename T::Info info;
  tracker.reset(u);

  // 1. Many steps along a moving reference, a target outside the set and a
  //    NaN target: zero allocations, commands stay in the box and finite.
  const long before = alloc_counter::allocations();
  bool in_box = true, finite = true;
  for (int t = 0; t < 20000; ++t) {
    Vec<double, NF> target = bench::reference<Plant::P>(ranges, t * s.dt);
    if (t >= 10000 && t < 12000) target = ranges.upper + 0.5 * (ranges.upper - ranges.lower);
    if (t == 15000) target[0] = std::numeric_limits<double>::quiet_NaN();
    tracker.step(u, target, &un, &info);
    if (t == 15000)
      CHECK(info.status & kTrackerNonFiniteTarget, "%s: NaN target not flagged", Plant::kName);
    in_box = in_box && box.contains(un);
    finite = finite && un.allFinite();
    u = un;
  }
  const long allocs = alloc_counter::allocations() - before;
  CHECK(allocs == 0, "%s: %ld heap allocations in 20000 steps", Plant::kName, allocs);
  CHECK(in_box, "%s: command left the box", Plant::kName);
  CHECK(finite, "%s: non-finite command", Plant::kName);

  // 2. A NaN command returns the last good command, flagged.
  Vec<double, S> bad = u;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  tracker.step(bad, bench::reference<Plant::P>(ranges, 0.0), &un, &info);
  CHECK((info.status & kTrackerNonFiniteCommand) && un.allFinite(), "%s: NaN command",
        Plant::kName);

  // 3. Constant reachable target (the features of an interior command) is
  //    reached to 1e-6 (normalised).
  const Vec<double, S> u_star = box.lower + 0.3 * (box.upper - box.lower);
  const Vec<double, NF> target = features(impedance_at_equilibrium(plant, u_star));
  double err = 1;
  for (int t = 0; t < 5000; ++t) {
    tracker.step(u, target, &un, &info);
    u = un;
    err = info.error.cwiseAbs().maxCoeff();
  }
  CHECK(err < 1e-6, "%s: constant target error %.3g", Plant::kName, err);
  std::printf("%-14s allocations %ld, final error %.3g, newton iterations %d\n", Plant::kName,
              allocs, err, info.newton_iterations);
}

int main() {
  for_each_plant_type([](auto plant) { run_plant(plant); });
  return impedance_transfer_test::report();
}
