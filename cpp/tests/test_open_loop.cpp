// C++ tests of the open-loop stochastic optimal control (open_loop.hpp): the
// adjoint gradient of the sample-average cost against central differences
// (1e-6 relative) on the VSA pendulum and on the six-muscle arm in a divergent
// field (substepped, clamped and unclamped noise), the substepped Jacobians
// against AD through the whole step, the result bit for bit the same on 1 and 3
// threads, a solve that converges and lowers Phi, and the errors of bad input.
// Exit status 0 = pass.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "impedance_transfer/open_loop.hpp"
#include "impedance_transfer/plants.hpp"

#include "check.hpp"

using namespace impedance_transfer;

namespace {

using ArmDyn = JointDynamics<HumanArm, false>;
using ArmModel = Substepped<DiscreteJointModel<ArmDyn>>;
using Pendulum = Substepped<VsaPendulum>;

std::vector<double> draws(int K, int N, int NU, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> e(static_cast<std::size_t>(K) * N * NU);
  for (double& v : e) v = n(rng);
  return e;
}

template <class Model>
std::vector<Vec<double, Model::NU>> random_commands(const Model& m, int N, unsigned seed,
                                                    double margin) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<double, Model::NU>> U(N);
  const auto lo = m.command_lower(), hi = m.command_upper();
  for (auto& v : U)
    for (int i = 0; i < Model::NU; ++i)
      v[i] = lo[i] + (hi[i] - lo[i]) * (margin + (1 - 2 * margin) * u(rng));
  return U;
}

// max_j |g_j - fd_j| / max_j |g_j|, fd by central differences of step h.
template <class Model>
double gradient_error(SampleAverageCost<Model>& c, std::vector<Vec<double, Model::NU>> U,
                      double h) {
  constexpr int NU = Model::NU;
  std::vector<double> g;
  c.value_gradient(U, &g);
  double err = 0, scale = 0;
  for (std::size_t t = 0; t < U.size(); ++t)
    for (int i = 0; i < NU; ++i) {
      const double u = U[t][i];
      U[t][i] = u + h;
      const double fp = c.value(U);
      U[t][i] = u - h;
      const double fm = c.value(U);
      U[t][i] = u;
      const double fd = (fp - fm) / (2 * h);
      err = std::max(err, std::abs(fd - g[t * NU + i]));
      scale = std::max(scale, std::abs(g[t * NU + i]));
    }
  return err / scale;
}

OpenLoopSpec pendulum_spec(int N) {
  OpenLoopSpec s;
  s.horizon = N;
  s.dt = 0.01;
  s.integrate_running = false;
  s.bases = {{BasisKind::TerminalSquaredError, 0, 1.0, 100.0},
             {BasisKind::TerminalSquaredError, 1, 0.0, 10.0},
             {BasisKind::RunningSquaredError, 0, 1.0, 1.0},
             {BasisKind::CommandSquared, -1, 0.0, 0.1},
             {BasisKind::TorqueSquared, -1, 0.0, 0.01}};
  s.noise_additive = Eigen::VectorXd::Constant(1, 0.02);
  s.noise_multiplicative = Eigen::VectorXd::Constant(1, 0.2);
  return s;
}

OpenLoopSpec arm_spec(int N, double dt) {
  OpenLoopSpec s;
  s.horizon = N;
  s.dt = dt;
  s.bases = {{BasisKind::HandTerminalSquaredError, 0, 0.0, 1000.0},
             {BasisKind::HandTerminalSquaredError, 1, 0.45, 1000.0},
             {BasisKind::TerminalSquaredError, 2, 0.0, 1.0},
             {BasisKind::TerminalSquaredError, 3, 0.0, 1.0},
             {BasisKind::HandRunningSquaredError, 0, 0.0, 200.0},
             {BasisKind::CommandSquared, -1, 0.0, 0.01},
             {BasisKind::TorqueSquared, -1, 0.0, 1e-3}};
  s.noise_multiplicative = Eigen::VectorXd::Constant(1, 0.3);
  return s;
}

// A substepped model seen as one step, for AD through all of it.
struct Whole {
  static constexpr int NX = 4, NU = 6, P = 2;
  const ArmModel* m;
  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return m->template step<T>(x, u);
  }
};

ArmModel arm_model(double dt, int substeps, double beta) {
  ArmDyn dyn{HumanArm()};
  HandForceField f;
  f.stiffness(0, 0) = beta;  // across a reach along y from (0, 0.30)
  f.origin = Vec<double, 2>(0.0, 0.30);
  dyn.set_force_field(f);
  return ArmModel(DiscreteJointModel<ArmDyn>(dyn, dt / substeps, Integrator::RK4), substeps);
}

Vec<double, 4> arm_start() {
  // q for the hand at (0, 0.30) m (elbow flexed), at rest.
  const double L1 = 0.30, L2 = 0.30, x = 0.0, y = 0.30;
  const double c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2);
  const double q2 = std::acos(c2);
  const double q1 = std::atan2(y, x) - std::atan2(L2 * std::sin(q2), L1 + L2 * std::cos(q2));
  return Vec<double, 4>(q1, q2, 0.0, 0.0);
}

void check_pendulum_gradient() {
  const int N = 30, K = 8;
  const Pendulum m(VsaPendulum{}, 1);
  for (bool clamp : {false, true}) {
    OpenLoopSpec s = pendulum_spec(N);
    s.clamp = clamp;
    auto c = make_sample_average_cost(m, Vec<double, 2>(0.2, 0.0), s, draws(K, N, 2, 3), 1);
    const double e = gradient_error(c, random_commands(m, N, 5, 0.1), 1e-6);
    CHECK(e < 1e-6, "pendulum gradient (clamp %d): relative error %.3g", clamp, e);
  }
  // K = 0: the deterministic cost.
  auto c0 = make_sample_average_cost(m, Vec<double, 2>(0.2, 0.0), pendulum_spec(N), {}, 1);
  CHECK(c0.samples() == 0, "K = 0 gives %d samples", c0.samples());
  const double e0 = gradient_error(c0, random_commands(m, N, 6, 0.1), 1e-6);
  CHECK(e0 < 1e-6, "deterministic pendulum gradient: relative error %.3g", e0);
}

void check_arm_gradient() {
  const int N = 12, K = 6;
  for (int substeps : {1, 3}) {
    const ArmModel m = arm_model(0.02, substeps, 40.0);
    for (bool clamp : {false, true}) {
      OpenLoopSpec s = arm_spec(N, 0.02);
      s.clamp = clamp;
      auto c = make_sample_average_cost(m, arm_start(), s, draws(K, N, 6, 11), 2);
      const double e = gradient_error(c, random_commands(m, N, 13, 0.15), 1e-6);
      CHECK(e < 1e-6, "arm gradient (substeps %d, clamp %d): relative error %.3g", substeps, clamp,
            e);
    }
  }
}

void check_force_noise_gradient() {
  const int N = 12, K = 5;
  const ArmModel m = arm_model(0.02, 2, 40.0);
  OpenLoopSpec s = arm_spec(N, 0.02);
  s.force_noise = 3.0;
  auto c = make_sample_average_cost(m, arm_start(), s, draws(K, N, 6, 29), 2, draws(K, N, 2, 31));
  const auto U = random_commands(m, N, 37, 0.15);
  const double e = gradient_error(c, U, 1e-6);
  CHECK(e < 1e-6, "arm gradient with hand-force noise: relative error %.3g", e);
  auto c0 = make_sample_average_cost(m, arm_start(), arm_spec(N, 0.02), draws(K, N, 6, 29), 2);
  CHECK(c.value(U) != c0.value(U), "the hand force does not change Phi");
}

void check_substep_jacobians() {
  const int k = 4;
  const ArmModel m = arm_model(0.02, k, 40.0);
  const Vec<double, 4> x = arm_start() + Vec<double, 4>(0.01, -0.02, 0.3, -0.2);
  Vec<double, 6> u;
  u << 0.1, 0.5, 0.3, 0.7, 0.2, 0.4;
  Mat<double, 4, 4> A, Aad;
  Mat<double, 4, 6> B, Bad;
  const Vec<double, 4> y = m.first(x, u, &A, &B);
  // AD through all k substeps at once.
  const Vec<double, 4> yad = StepDerivatives<Whole>::first_ad(Whole{&m}, x, u, &Aad, &Bad);
  CHECK((y - yad).cwiseAbs().maxCoeff() < 1e-14, "substepped value differs by %.3g",
        (y - yad).cwiseAbs().maxCoeff());
  const double ea = (A - Aad).cwiseAbs().maxCoeff() / Aad.cwiseAbs().maxCoeff();
  const double eb = (B - Bad).cwiseAbs().maxCoeff() / Bad.cwiseAbs().maxCoeff();
  CHECK(ea < 1e-12 && eb < 1e-12, "substepped Jacobians differ from AD: A %.3g, B %.3g", ea, eb);
}

void check_threads() {
  const int N = 10, K = 7;
  const ArmModel m = arm_model(0.02, 1, 40.0);
  const auto U = random_commands(m, N, 17, 0.0);
  std::vector<double> g1, g3, p1, p3;
  auto c1 = make_sample_average_cost(m, arm_start(), arm_spec(N, 0.02), draws(K, N, 6, 19), 1);
  auto c3 = make_sample_average_cost(m, arm_start(), arm_spec(N, 0.02), draws(K, N, 6, 19), 3);
  const double f1 = c1.value_gradient(U, &g1, &p1), f3 = c3.value_gradient(U, &g3, &p3);
  CHECK(f1 == f3 && g1 == g3 && p1 == p3, "1 and 3 threads differ: %.17g vs %.17g", f1, f3);
  CHECK(static_cast<int>(p1.size()) == K, "per-sample costs: %d, expected %d",
        static_cast<int>(p1.size()), K);
}

void check_solve() {
  const int N = 30, K = 16;
  const Pendulum m(VsaPendulum{}, 1);
  OpenLoopSpec s = pendulum_spec(N);
  s.max_iterations = 500;
  s.gradient_tolerance = 1e-6;
  const auto eps = draws(K, N, 2, 23);
  const OpenLoopSolution r = solve_open_loop(m, Vec<double, 2>(0.2, 0.0), s, eps, RowMatrix(), 1);
  auto c = make_sample_average_cost(m, Vec<double, 2>(0.2, 0.0), s, eps, 1);
  std::vector<Vec<double, 2>> mid(N, Vec<double, 2>(0.0, 2.5));
  const double f0 = c.value(mid);
  CHECK(r.converged(), "pendulum solve: %s after %d iterations, projected gradient %.3g",
        open_loop_status_name(r.status), r.iterations, r.projected_gradient);
  CHECK(r.cost < f0, "Phi %.6g not below the start's %.6g", r.cost, f0);
  CHECK(r.sample_costs.size() == K && std::abs(r.sample_costs.mean() - r.cost) < 1e-12,
        "sample costs do not average to Phi");
  CHECK(r.states.rows() == N + 1 && r.controls.rows() == N, "solution shapes");
  // A solve on 2 threads gives the same plan.
  const OpenLoopSolution r2 = solve_open_loop(m, Vec<double, 2>(0.2, 0.0), s, eps, RowMatrix(), 2);
  CHECK(r2.controls == r.controls && r2.cost == r.cost, "the 2-thread solve differs");
}

void check_errors() {
  const Pendulum m(VsaPendulum{}, 1);
  auto throws = [&](auto f) {
    try {
      f();
    } catch (const InvalidArgument&) {
      return true;
    }
    return false;
  };
  CHECK(throws([&] {
          make_sample_average_cost(m, Vec<double, 2>(0, 0), pendulum_spec(10), draws(1, 9, 2, 1),
                                   1);
        }),
        "draws of the wrong size accepted");
  CHECK(throws([&] {
          OpenLoopSpec s = pendulum_spec(10);
          s.bases.push_back({BasisKind::CommandRateSquared, -1, 0.0, 1.0});
          make_sample_average_cost(m, Vec<double, 2>(0, 0), s, {}, 1);
        }),
        "a command-rate basis accepted");
  CHECK(throws([&] {
          OpenLoopSpec s = pendulum_spec(10);
          s.noise_multiplicative = Eigen::VectorXd::Constant(1, -0.1);
          make_sample_average_cost(m, Vec<double, 2>(0, 0), s, {}, 1);
        }),
        "negative noise accepted");
  CHECK(throws([&] {
          std::vector<double> e = draws(1, 10, 2, 1);
          e[3] = std::nan("");
          make_sample_average_cost(m, Vec<double, 2>(0, 0), pendulum_spec(10), e, 1);
        }),
        "a NaN draw accepted");
  CHECK(throws([&] { Pendulum(VsaPendulum{}, 0); }), "substeps 0 accepted");
  CHECK(throws([&] {
          OpenLoopSpec s = pendulum_spec(10);
          s.max_iterations = -1;
          solve_open_loop(m, Vec<double, 2>(0, 0), s, {}, RowMatrix(), 1);
        }),
        "negative max_iterations accepted");
  CHECK(throws([&] {
          OpenLoopSpec s = pendulum_spec(10);
          s.cost_tolerance = -1;
          solve_open_loop(m, Vec<double, 2>(0, 0), s, {}, RowMatrix(), 1);
        }),
        "negative cost_tolerance accepted");
  CHECK(throws([&] {
          OpenLoopSpec s = pendulum_spec(10);
          s.force_noise = 1.0;
          make_sample_average_cost(m, Vec<double, 2>(0, 0), s, draws(1, 10, 2, 1), 1,
                                   draws(1, 10, 2, 2));
        }),
        "force noise on a plant without a hand accepted");
  CHECK(throws([&] {
          const ArmModel a = arm_model(0.02, 1, 0.0);
          OpenLoopSpec s = arm_spec(10, 0.02);
          s.force_noise = 1.0;
          make_sample_average_cost(a, arm_start(), s, draws(2, 10, 6, 1), 1, draws(1, 10, 2, 2));
        }),
        "force draws of the wrong size accepted");
}

}  // namespace

int main() {
  check_pendulum_gradient();
  check_arm_gradient();
  check_force_noise_gradient();
  check_substep_jacobians();
  check_threads();
  check_solve();
  check_errors();
  return impedance_transfer_test::report();
}
