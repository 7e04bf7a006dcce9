// Shared set-up of the tracker benchmarks, the real-time loop and the
// allocation test: one tracker per robot plant, with the plant's computed
// admissible ranges, and a smooth reference inside those ranges.
#pragma once

#include <cmath>

#include "impedance_transfer/plants.hpp"
#include "impedance_transfer/tracker.hpp"

namespace impedance_transfer::bench {

// A reference that sweeps every feature inside the middle 80 % of its range
// (different incommensurate frequencies per feature) at time t [s].
template <int P>
Vec<double, num_features<P>()> reference(const FeatureRanges<P>& r, double t) {
  constexpr int NF = num_features<P>();
  Vec<double, NF> phi;
  for (int f = 0; f < NF; ++f) {
    const double mid = 0.5 * (r.lower[f] + r.upper[f]), half = 0.5 * (r.upper[f] - r.lower[f]);
    phi[f] = mid + 0.8 * half * std::sin(2 * M_PI * (0.5 + 0.37 * f) * t + f);
  }
  return phi;
}

}  // namespace impedance_transfer::bench
