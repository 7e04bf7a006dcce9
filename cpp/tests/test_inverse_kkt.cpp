// C++ unit test of inverse_kkt.hpp: the per-basis command gradients of the
// adjoint pass against central differences of basis_values over the rollout,
// on the wrist (hitting bases) and the human arm (hand bases, a divergent
// field); and at a converged noisy ILQG plan, the noise columns' weights
// sum_i w_i W_i against the solver's own W(U), and the planner's projected
// gradient from (G + N) w.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "check.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/inverse_kkt.hpp"
#include "impedance_transfer/plants.hpp"

using namespace impedance_transfer;

template <class Model>
std::vector<double> rollout_values(const Model& m, const IlqgProblem<Model::NX, Model::NU>& p,
                                   const std::vector<Vec<double, Model::NU>>& U) {
  std::vector<Vec<double, Model::NX>> X(U.size() + 1);
  X[0] = p.x0;
  for (std::size_t t = 0; t < U.size(); ++t) X[t + 1] = m.template step<double>(X[t], U[t]);
  return basis_values(m, p.cost, X, U);
}

template <class Model>
void check_gradient(const char* name, const Model& m, IlqgProblem<Model::NX, Model::NU> p,
                    std::mt19937* rng) {
  constexpr int NU = Model::NU;
  std::uniform_real_distribution<double> uni(0.15, 0.85);
  std::vector<Vec<double, NU>> U(p.horizon);
  for (auto& u : U)
    for (int k = 0; k < NU; ++k) u[k] = p.lower[k] + uni(*rng) * (p.upper[k] - p.lower[k]);
  const KktColumns c = kkt_columns(m, p, U, Eigen::VectorXd(), false, 1e-10, 1e10);
  const std::size_t I = p.cost.bases.size();
  const double h = 1e-6;
  for (int t = 0; t < p.horizon; ++t)
    for (int k = 0; k < NU; ++k) {
      auto Up = U, Um = U;
      Up[t][k] += h;
      Um[t][k] -= h;
      const auto fp = rollout_values(m, p, Up), fm = rollout_values(m, p, Um);
      for (std::size_t i = 0; i < I; ++i) {
        const double fd = (fp[i] - fm[i]) / (2 * h);
        const double g = c.gradient(t * NU + k, static_cast<Eigen::Index>(i));
        const double col = c.gradient.col(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff();
        CHECK(std::abs(g - fd) <= 1e-6 * (col + 1e-12), "%s: dpsi_%zu/du[%d][%d] = %.10g, FD %.10g",
              name, i, t, k, g, fd);
      }
    }
}

int main() {
  std::mt19937 rng(3);

  // The wrist with eq. (33)'s bases.
  {
    using Dyn = JointDynamics<HumanWrist, false>;
    const DiscreteJointModel<Dyn> m(Dyn(HumanWrist()), 0.01, Integrator::RK4);
    IlqgSolver<DiscreteJointModel<Dyn>> solver(m);
    Cost<2, 2> cost;
    cost.bases = {{BasisKind::TerminalSquaredError, 0, 0.5, 0.997},
                  {BasisKind::TerminalNegative, 1, 0.0, 0.0025},
                  {BasisKind::TorqueSquared, -1, 0.0, 0.0005}};
    cost.dt = 0.01;
    check_gradient("wrist", m, solver.make_problem(Vec<double, 2>(-0.2, 0.0), 18, cost), &rng);
  }

  // The human arm reaching through a divergent field, hand bases.
  using ArmDyn = JointDynamics<HumanArm, false>;
  Cost<4, 6> reach;
  reach.bases = {{BasisKind::HandTerminalSquaredError, 0, 0.0, 1000.0},
                 {BasisKind::HandTerminalSquaredError, 1, 0.45, 1000.0},
                 {BasisKind::TerminalSquaredError, 2, 0.0, 1.0},
                 {BasisKind::TerminalSquaredError, 3, 0.0, 1.0},
                 {BasisKind::HandRunningSquaredError, 0, 0.0, 200.0},
                 {BasisKind::TorqueSquared, -1, 0.0, 1e-3}};
  reach.dt = 0.02;
  const Vec<double, 4> x0(0.6, 1.9, 0.0, 0.0);
  {
    ArmDyn dyn{HumanArm()};
    HandForceField field;  // divergent across the reach along y (Burdet et al. 2001)
    field.stiffness << 50.0, 0.0, 0.0, 0.0;
    field.origin << 0.0, 0.30;
    dyn.set_force_field(field);
    const DiscreteJointModel<ArmDyn> m(dyn, 0.02, Integrator::RK4);
    IlqgSolver<DiscreteJointModel<ArmDyn>> solver(m);
    check_gradient("arm in a field", m, solver.make_problem(x0, 25, reach), &rng);
  }

  // A converged noisy plan of the arm: the noise columns reproduce the planner.
  {
    const DiscreteJointModel<ArmDyn> m(ArmDyn{HumanArm()}, 0.02, Integrator::RK4);
    IlqgSolver<DiscreteJointModel<ArmDyn>> solver(m);
    auto p = solver.make_problem(x0, 25, reach);
    p.noise.multiplicative.setConstant(0.2);
    IlqgSettings s;
    s.max_iterations = 5000;
    const auto r = solver.solve(p, {}, s);
    CHECK(r.info.status == IlqgStatus::Converged, "noisy arm plan did not converge");
    Eigen::VectorXd w(reach.bases.size());
    for (std::size_t i = 0; i < reach.bases.size(); ++i)
      w[static_cast<Eigen::Index>(i)] = reach.bases[i].weight;
    const KktColumns c = kkt_columns(m, p, r.controls, w, uses_second_order<decltype(m)>(s, p.cost),
                                     s.mu_min, s.mu_max);
    CHECK(c.noise_ok, "noise columns: no positive definite Q_uu");
    double dw = 0.0, wmax = 0.0;
    for (int t = 0; t < p.horizon; ++t)
      for (int k = 0; k < 6; ++k) {
        dw = std::max(dw, std::abs(c.noise_weights(t, k) - r.noise_weights[t][k]));
        wmax = std::max(wmax, std::abs(r.noise_weights[t][k]));
      }
    CHECK(dw <= 1e-7 * wmax, "noise weights differ from the planner's by %.3g (of %.3g)", dw, wmax);
    const Eigen::VectorXd g = (c.gradient + c.noise) * w;
    double pg = 0.0;
    for (int t = 0; t < p.horizon; ++t)
      for (int k = 0; k < 6; ++k) {
        const double u = r.controls[t][k];
        const double step = u - std::min(p.upper[k], std::max(p.lower[k], u - g[t * 6 + k]));
        pg = std::max(pg, std::abs(step));
      }
    CHECK(pg <= 10 * s.gradient_tolerance, "projected gradient from the KKT columns %.3g", pg);
  }
  return impedance_transfer_test::report();
}
