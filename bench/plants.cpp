// impedance-transfer-bench-plants: ns per call of the plant computations for
// every plant of the registry, each as a ratio to a plain baseline measured in
// the same process:
//   exact derivatives (forward-mode AD)  vs  central finite differences of tau,
//   Newton equilibrium (AD Jacobian)     vs  Newton with finite-difference slope,
//   stiffness K = -dtau/dq (AD)          vs  central difference in q.
// Usage: impedance-transfer-bench-plants [--json] [--quick]
#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/plants.hpp"

using namespace impedance_transfer;
using namespace impedance_transfer::bench;

namespace {

struct Row {
  std::string plant, what, baseline;
  Stats ours, base;
};

// Baseline: central differences of the torque for all first and the mixed
// second derivatives needed for stiffness Jacobians (the plain formula a user
// would write without AD); h = eps^(1/3) for first, eps^(1/4) for second.
template <class Plant>
TorqueDerivativesOf<Plant> fd_derivatives(const Plant& p, const Vec<double, Plant::P>& q,
                                          const Vec<double, Plant::P>& qd,
                                          const Vec<double, Plant::S>& u) {
  constexpr int P = Plant::P, S = Plant::S;
  TorqueDerivativesOf<Plant> r;
  const double h = 6e-6, h2 = 1e-4;
  r.tau = torque(p, q, qd, u);
  auto dq_at = [&](const Vec<double, P>& qq, const Vec<double, S>& uu) {
    Mat<double, P, P> D;
    for (int j = 0; j < P; ++j) {
      Vec<double, P> a = qq, b = qq;
      a[j] += h;
      b[j] -= h;
      D.col(j) = (torque(p, a, qd, uu) - torque(p, b, qd, uu)) / (2 * h);
    }
    return D;
  };
  r.dtau_dq = dq_at(q, u);
  for (int j = 0; j < P; ++j) {
    Vec<double, P> a = qd, b = qd;
    a[j] += h;
    b[j] -= h;
    r.dtau_dqdot.col(j) = (torque(p, q, a, u) - torque(p, q, b, u)) / (2 * h);
  }
  for (int k = 0; k < S; ++k) {
    Vec<double, S> a = u, b = u;
    a[k] += h;
    b[k] -= h;
    r.dtau_du.col(k) = (torque(p, q, qd, a) - torque(p, q, qd, b)) / (2 * h);
    const Mat<double, P, P> Da = dq_at(q, Vec<double, S>(u + (a - u) * (h2 / h)));
    const Mat<double, P, P> Db = dq_at(q, Vec<double, S>(u + (b - u) * (h2 / h)));
    r.d2tau_dqdu.col(k) =
        Eigen::Map<const Vec<double, P * P>>(Mat<double, P, P>((Da - Db) / (2 * h2)).data());
  }
  for (int l = 0; l < P; ++l) {
    Vec<double, P> a = q, b = q;
    a[l] += h2;
    b[l] -= h2;
    r.d2tau_dq2.col(l) = Eigen::Map<const Vec<double, P * P>>(
        Mat<double, P, P>((dq_at(a, u) - dq_at(b, u)) / (2 * h2)).data());
  }
  r.d2tau_dqdqdot.setZero();
  return r;
}

// Baseline Newton: same iteration, slope by central differences.
template <class Plant>
Vec<double, Plant::P> fd_newton(const Plant& p, const Vec<double, Plant::S>& u,
                                Vec<double, Plant::P> q) {
  constexpr int P = Plant::P;
  const Vec<double, P> zero = Vec<double, P>::Zero();
  const double h = 6e-6;
  for (int it = 0; it < 50; ++it) {
    const Vec<double, P> r = torque(p, q, zero, u);
    if (r.cwiseAbs().maxCoeff() <= 1e-13) break;
    Mat<double, P, P> D;
    for (int j = 0; j < P; ++j) {
      Vec<double, P> a = q, b = q;
      a[j] += h;
      b[j] -= h;
      D.col(j) = (torque(p, a, zero, u) - torque(p, b, zero, u)) / (2 * h);
    }
    q -= D.lu().solve(r);
  }
  return q;
}

template <class Plant>
void bench_plant(std::vector<Row>& rows, int calls) {
  constexpr int P = Plant::P, S = Plant::S;
  const Plant plant;
  const auto& box = plant.command_box();
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> U(0.05, 0.95), Q(-0.3, 0.3);
  const int n = 256;
  std::vector<Vec<double, S>> us(n);
  std::vector<Vec<double, P>> qs(n), qds(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < S; ++k) us[i][k] = box.lower[k] + U(gen) * (box.upper[k] - box.lower[k]);
    qs[i] = equilibrium(plant, us[i]).q0;
    for (int j = 0; j < P; ++j) qs[i][j] += Q(gen), qds[i][j] = Q(gen);
  }
  const std::string name =
      std::string(Plant::kName) + (P > 1 ? "_" + std::to_string(P) + "dof" : "");
  auto idx = [&](int i) { return i & (n - 1); };

  Row r1{name, "torque + all derivatives", "central differences", {}, {}};
  r1.ours = time_per_call(
      [&](int i) {
        const auto d = torque_derivatives(plant, qs[idx(i)], qds[idx(i)], us[idx(i)]);
        consume(d.d2tau_dqdu(0, 0) + d.dtau_dq(0, 0));
      },
      calls);
  r1.base = time_per_call(
      [&](int i) {
        const auto d = fd_derivatives(plant, qs[idx(i)], qds[idx(i)], us[idx(i)]);
        consume(d.d2tau_dqdu(0, 0) + d.dtau_dq(0, 0));
      },
      calls);
  rows.push_back(r1);

  Row r2{name, "equilibrium (Newton)", "Newton, FD slope", {}, {}};
  const Vec<double, P> zero = Vec<double, P>::Zero();
  r2.ours = time_per_call(
      [&](int i) { consume(equilibrium(plant, us[idx(i)], zero, zero, zero).q0[0]); }, calls);
  r2.base = time_per_call([&](int i) { consume(fd_newton(plant, us[idx(i)], zero)[0]); }, calls);
  rows.push_back(r2);

  Row r3{name, "stiffness K at q", "central difference", {}, {}};
  r3.ours =
      time_per_call([&](int i) { consume(stiffness(plant, qs[idx(i)], us[idx(i)])(0, 0)); }, calls);
  r3.base = time_per_call(
      [&](int i) {
        const auto& q = qs[idx(i)];
        Mat<double, P, P> D;
        for (int j = 0; j < P; ++j) {
          Vec<double, P> a = q, b = q;
          a[j] += 6e-6;
          b[j] -= 6e-6;
          D.col(j) =
              (torque(plant, b, zero, us[idx(i)]) - torque(plant, a, zero, us[idx(i)])) / 1.2e-5;
        }
        consume(D(0, 0));
      },
      calls);
  rows.push_back(r3);

  Row r4{name, "impedance q0,K,J_q0,J_k", "FD Newton + FD Jacobians", {}, {}};
  r4.ours = time_per_call(
      [&](int i) {
        const auto imp = impedance_at_equilibrium(plant, us[idx(i)], zero, zero);
        consume(imp.J_k(0, 0) + imp.J_q0(0, 0));
      },
      calls);
  r4.base = time_per_call(
      [&](int i) {
        // Plain route: q0 by FD Newton, then central differences of q0(u) and k(u).
        const auto& u = us[idx(i)];
        Mat<double, P, S> Jq;
        Mat<double, 1, S> Jk;
        for (int k = 0; k < S; ++k) {
          Vec<double, S> a = u, b = u;
          a[k] += 1e-6;
          b[k] -= 1e-6;
          const Vec<double, P> qa = fd_newton(plant, a, zero), qb = fd_newton(plant, b, zero);
          Jq.col(k) = (qa - qb) / 2e-6;
          Vec<double, P> e = Vec<double, P>::Zero();
          e[0] = 6e-6;
          const double ka = (torque(plant, Vec<double, P>(qa - e), zero, a)[0] -
                             torque(plant, Vec<double, P>(qa + e), zero, a)[0]) /
                            1.2e-5;
          const double kb = (torque(plant, Vec<double, P>(qb - e), zero, b)[0] -
                             torque(plant, Vec<double, P>(qb + e), zero, b)[0]) /
                            1.2e-5;
          Jk(0, k) = (ka - kb) / 2e-6;
        }
        consume(Jq(0, 0) + Jk(0, 0) + fd_newton(plant, u, zero)[0]);
      },
      calls);
  rows.push_back(r4);
}

}  // namespace

int main(int argc, char** argv) {
  const bool json = has_flag(argc, argv, "--json");
  const int calls = has_flag(argc, argv, "--quick") ? 2000 : 20000;
  std::vector<Row> rows;
  for_each_plant_type([&](auto plant) { bench_plant<decltype(plant)>(rows, calls); });
  if (json) {
    std::printf("{\"benchmark\": \"plants\", \"calls_per_repeat\": %d, \"results\": [\n", calls);
    for (size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      std::printf(
          "  {\"plant\": \"%s\", \"what\": \"%s\", \"baseline\": \"%s\", \"ours\": %s, "
          "\"baseline_stats\": %s, \"speedup\": %.3f}%s\n",
          r.plant.c_str(), r.what.c_str(), r.baseline.c_str(), stats_json(r.ours).c_str(),
          stats_json(r.base).c_str(), r.base.median_ns / r.ours.median_ns,
          i + 1 < rows.size() ? "," : "");
    }
    std::printf("]}\n");
  } else {
    std::printf("%-18s %-26s %12s %16s %12s %-24s %8s\n", "plant", "computation", "ours [ns]",
                "p10-p90 [ns]", "base [ns]", "baseline", "speedup");
    for (const auto& r : rows) {
      char spread[40];
      std::snprintf(spread, sizeof spread, "%.0f-%.0f", r.ours.p10_ns, r.ours.p90_ns);
      std::printf("%-18s %-26s %12.1f %16s %12.1f %-24s %7.2fx\n", r.plant.c_str(), r.what.c_str(),
                  r.ours.median_ns, spread, r.base.median_ns, r.baseline.c_str(),
                  r.base.median_ns / r.ours.median_ns);
    }
  }
  return 0;
}
