// Admissible impedance ranges over the command box and the normalisation
// maps of the transfer routes (Sec. IV-A, Fig. 7 caption).
//
// The feature vector is phi = (q0, vech(K)): the P equilibrium positions and
// the P(P+1)/2 independent elements of the symmetric stiffness (upper
// triangle, row by row; for P = 1 simply (q0, k)).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "impedance_transfer/impedance.hpp"

namespace impedance_transfer {

template <int P>
constexpr int num_stiffness_elements() {
  return P * (P + 1) / 2;
}
template <int P>
constexpr int num_features() {
  return P + num_stiffness_elements<P>();
}

// Index into vec(K) (column-major) of the e-th independent element.
template <int P>
constexpr int vech_index(int e) {
  for (int i = 0, n = 0; i < P; ++i)
    for (int j = i; j < P; ++j, ++n)
      if (n == e) return i + P * j;
  return -1;
}

// Names of phi = (q0, vech K): ("q0", "k") for one joint, else q0_i and K_ij (i <= j).
template <int P>
std::vector<std::string> feature_names() {
  if (P == 1) return {"q0", "k"};
  std::vector<std::string> n;
  for (int i = 0; i < P; ++i) n.push_back("q0_" + std::to_string(i));
  for (int i = 0; i < P; ++i)
    for (int j = i; j < P; ++j) n.push_back("K_" + std::to_string(i) + std::to_string(j));
  return n;
}

// phi = (q0, vech(K)) and its Jacobian d phi / du from an Impedance.
template <int P, int S>
Vec<double, num_features<P>()> features(const Impedance<P, S>& imp) {
  Vec<double, num_features<P>()> phi;
  phi.template head<P>() = imp.q0;
  for (int e = 0; e < num_stiffness_elements<P>(); ++e) {
    const int idx = vech_index<P>(e);
    phi[P + e] = imp.K(idx % P, idx / P);
  }
  return phi;
}
template <int P, int S>
Mat<double, num_features<P>(), S> feature_jacobian(const Impedance<P, S>& imp) {
  Mat<double, num_features<P>(), S> J;
  J.template topRows<P>() = imp.J_q0;
  for (int e = 0; e < num_stiffness_elements<P>(); ++e)
    J.row(P + e) = imp.J_k.row(vech_index<P>(e));
  return J;
}

// Lower and upper admissible value of each feature over the command box.
template <int P>
struct FeatureRanges {
  static constexpr int NF = num_features<P>();
  Vec<double, NF> lower;
  Vec<double, NF> upper;

  // 0 at the lower bound, 1 at the upper bound; a degenerate feature (zero
  // span: no command changes it) maps to 0.
  Vec<double, NF> normalise(const Vec<double, NF>& phi) const {
    Vec<double, NF> out;
    for (int i = 0; i < NF; ++i) {
      const double span = upper[i] - lower[i];
      out[i] = span > 0 ? (phi[i] - lower[i]) / span : 0.0;
    }
    return out;
  }
  Vec<double, NF> denormalise(const Vec<double, NF>& phi_hat) const {
    return lower + phi_hat.cwiseProduct(upper - lower);
  }
  // Map a feature of a plant with `from` ranges onto this plant's ranges.
  Vec<double, NF> map_from(const FeatureRanges& from, const Vec<double, NF>& phi) const {
    return denormalise(from.normalise(phi));
  }
};

struct RangeSettings {
  int grid_points = 0;         // per command dimension; 0 picks ~20000 samples in all
  int refine_iterations = 60;  // projected-gradient refinement of each extreme

  // Bounds on the work: grid_points is 0 or >= 2 with at most kMaxSamples
  // grid samples in all (grid_points^S); refine_iterations in [0, 10000].
  static constexpr long kMaxSamples = 1000000;
  static constexpr int kMaxRefineIterations = 10000;

  void validate(int S) const {
    if (grid_points != 0) {
      if (grid_points < 2)
        throw InvalidArgument(
            "grid_points must be 0 (the default resolution) or >= 2 (the box "
            "corners), got " +
            std::to_string(grid_points));
      double total = 1;
      for (int i = 0; i < S; ++i) total *= grid_points;
      if (total > kMaxSamples)
        throw InvalidArgument("grid_points = " + std::to_string(grid_points) + " gives " +
                              format_value(total) + " grid samples over " + std::to_string(S) +
                              " commands; at most " + std::to_string(kMaxSamples) +
                              " are allowed (grid_points^S)");
    }
    if (refine_iterations < 0 || refine_iterations > kMaxRefineIterations)
      throw InvalidArgument("refine_iterations must be in [0, " +
                            std::to_string(kMaxRefineIterations) + "], got " +
                            std::to_string(refine_iterations));
  }
};

// Extremes of q0 and of the stiffness elements over the command box: a grid
// search (corners included) refined by projected gradient steps along the
// exact feature Jacobian. Commands whose equilibrium does not converge are
// skipped.
template <class Plant>
FeatureRanges<Plant::P> compute_ranges(const Plant& plant, const RangeSettings& settings = {}) {
  constexpr int P = Plant::P, S = Plant::S, NF = num_features<P>();
  settings.validate(S);
  const CommandBox<S>& box = plant.command_box();
  int n = settings.grid_points;
  if (n <= 0) n = std::max(3, static_cast<int>(std::floor(std::pow(20000.0, 1.0 / S))));
  FeatureRanges<P> out;
  out.lower.setConstant(std::numeric_limits<double>::infinity());
  out.upper.setConstant(-std::numeric_limits<double>::infinity());
  Vec<double, S> best_lo[NF], best_hi[NF];

  auto eval = [&](const Vec<double, S>& u, Vec<double, NF>* phi, Mat<double, NF, S>* J) {
    const auto imp = impedance_at_equilibrium(plant, u);
    if (imp.info.status != SolveStatus::Converged && imp.info.status != SolveStatus::Singular)
      return false;
    *phi = features(imp);
    if (J) *J = feature_jacobian(imp);
    return phi->allFinite();
  };

  long total = 1;
  for (int i = 0; i < S; ++i) total *= n;
  for (long idx = 0; idx < total; ++idx) {
    Vec<double, S> u;
    long rem = idx;
    for (int i = 0; i < S; ++i) {
      const int k = static_cast<int>(rem % n);
      rem /= n;
      u[i] = box.lower[i] + (box.upper[i] - box.lower[i]) * k / (n - 1);
    }
    Vec<double, NF> phi;
    if (!eval(u, &phi, nullptr)) continue;
    for (int f = 0; f < NF; ++f) {
      if (phi[f] < out.lower[f]) out.lower[f] = phi[f], best_lo[f] = u;
      if (phi[f] > out.upper[f]) out.upper[f] = phi[f], best_hi[f] = u;
    }
  }
  // Refine each extreme: projected gradient with backtracking on the box.
  for (int f = 0; f < NF && std::isfinite(out.lower[f]); ++f) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vec<double, S> u = sign < 0 ? best_lo[f] : best_hi[f];
      double best = sign < 0 ? out.lower[f] : out.upper[f];
      double step = 0.1 * (box.upper - box.lower).maxCoeff();
      for (int it = 0; it < settings.refine_iterations && step > 1e-14; ++it) {
        Vec<double, NF> phi;
        Mat<double, NF, S> J;
        if (!eval(u, &phi, &J)) break;
        const Vec<double, S> g = sign * J.row(f).transpose();
        if (g.norm() == 0) break;
        const Vec<double, S> u_try = box.clamp(u + step * g / g.norm());
        Vec<double, NF> phi_try;
        if (eval(u_try, &phi_try, nullptr) && sign * phi_try[f] > sign * best) {
          u = u_try;
          best = phi_try[f];
          step *= 1.5;
        } else {
          step *= 0.3;
        }
      }
      if (sign < 0)
        out.lower[f] = best;
      else
        out.upper[f] = best;
    }
  }
  return out;
}

}  // namespace impedance_transfer
