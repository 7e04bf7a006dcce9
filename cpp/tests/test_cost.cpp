// C++ unit test of the running-cost expansion (cost.hpp) that ILQG uses: the
// quadratic bases folded into one H z + g per problem plus the torque basis by
// second-order AD, against central differences of running_cost, which sums
// the bases one by one with no shared code. Every running basis, all-index and
// single-index forms, the command-rate basis at t = 0 (off unless
// rate_from_start) and t >= 1, on the VSA pendulum with the previous command
// carried in the state and on every plant (torque basis) under RK4, with and
// without the previous command in its state.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "check.hpp"
#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/plants.hpp"

using namespace impedance_transfer;

template <class Model>
void check_expansion(const char* name, const Model& m, const Cost<Model::NX, Model::NU>& c,
                     const Vec<double, Model::NX>& x, const Vec<double, Model::NU>& u) {
  constexpr int NX = Model::NX, NU = Model::NU, NZ = NX + NU;
  const QuadraticRunningCost<NX, NU> quad(c);
  for (int t : {0, 3}) {
    CostDerivatives<NX, NU> d;
    running_cost_derivatives(m, c, quad, x, u, t, &d);
    // The gradient-only form ILQG uses: same gradient, and without a torque
    // basis the constant Hessian of quad is the whole Hessian.
    CostDerivatives<NX, NU> dg;
    running_cost_derivatives(m, c, quad, x, u, t, &dg, false);
    CHECK(dg.lx == d.lx && dg.lu == d.lu, "%s t=%d: gradient-only expansion differs", name, t);
    if (!quad.has_torque) {
      const auto& hc = quad.hessian[t == 0 ? 0 : 1];
      CHECK(hc.lxx == d.lxx && hc.luu == d.luu && hc.lux == d.lux,
            "%s t=%d: constant Hessian differs", name, t);
    }
    Vec<double, NZ> grad;
    grad << d.lx, d.lu;
    Mat<double, NZ, NZ> hess;
    hess << d.lxx, d.lux.transpose(), d.lux, d.luu;
    auto f = [&](const Vec<double, NZ>& z) {
      return running_cost(m, c, Vec<double, NX>(z.template head<NX>()),
                          Vec<double, NU>(z.template tail<NU>()), t);
    };
    Vec<double, NZ> z;
    z << x, u;
    const double h = 1e-4;
    for (int i = 0; i < NZ; ++i) {
      Vec<double, NZ> e = Vec<double, NZ>::Zero();
      e[i] = h;
      const double g_fd = (f(z + e) - f(z - e)) / (2 * h);
      CHECK(std::abs(grad[i] - g_fd) <= 1e-6 * (1 + std::abs(g_fd)),
            "%s t=%d: l_z[%d] = %.12g, FD %.12g", name, t, i, grad[i], g_fd);
      for (int j = 0; j < NZ; ++j) {
        Vec<double, NZ> ej = Vec<double, NZ>::Zero();
        ej[j] = h;
        const double h_fd =
            (f(z + e + ej) - f(z + e - ej) - f(z - e + ej) + f(z - e - ej)) / (4 * h * h);
        CHECK(std::abs(hess(i, j) - h_fd) <= 1e-4 * (1 + std::abs(h_fd)),
              "%s t=%d: l_zz(%d,%d) = %.10g, FD %.10g", name, t, i, j, hess(i, j), h_fd);
      }
    }
  }
}

int main() {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);

  // Pendulum with u_{t-1} in the state: every basis but the torque one.
  using Rate = WithPreviousCommand<VsaPendulum>;
  const Rate rate{VsaPendulum{}};
  for (bool from_start : {false, true}) {
    Cost<Rate::NX, Rate::NU> c;
    c.dt = 0.02;
    c.previous_command_offset = Rate::kPreviousCommandOffset;
    c.rate_from_start = from_start;
    c.bases = {{BasisKind::RunningSquaredError, 0, 0.7, 1.3},
               {BasisKind::RunningSquaredError, 1, -0.2, 0.4},
               {BasisKind::CommandSquared, -1, 0.3, 0.05},
               {BasisKind::CommandSquared, 1, -0.5, 0.2},
               {BasisKind::CommandRateSquared, -1, 0.0, 1e-3},
               {BasisKind::CommandRateSquared, 0, 0.0, 2e-3},
               {BasisKind::TerminalSquaredError, 0, 1.0, 100.0},
               {BasisKind::TerminalNegative, 1, 0.0, 1.0}};
    for (int trial = 0; trial < 5; ++trial) {
      Vec<double, Rate::NX> x;
      Vec<double, Rate::NU> u;
      for (int i = 0; i < Rate::NX; ++i) x[i] = U(gen);
      for (int k = 0; k < Rate::NU; ++k) u[k] = 1.5 * U(gen);
      check_expansion(from_start ? "pendulum rate from start" : "pendulum rate", rate, c, x, u);
      c.integrate_running = !c.integrate_running;
    }
  }

  // Every plant: torque basis (eq. 33) with quadratic ones beside it.
  for_each_plant_type([&](auto p) {
    using Plant = decltype(p);
    const Plant plant;
    const DiscreteJointModel<JointDynamics<Plant>> m(JointDynamics<Plant>(plant), 0.01,
                                                     Integrator::RK4);
    using M = decltype(m);
    Cost<M::NX, M::NU> c;
    c.bases = {{BasisKind::TorqueSquared, -1, 0.0, 2.0},
               {BasisKind::RunningSquaredError, 0, 0.3, 0.5},
               {BasisKind::CommandSquared, 0, 0.1, 0.01},
               {BasisKind::TerminalSquaredError, 0, 0.5, 10.0}};
    const auto& box = plant.command_box();
    for (int trial = 0; trial < 3; ++trial) {
      Vec<double, M::NU> u;
      for (int k = 0; k < M::NU; ++k)
        u[k] = box.lower[k] + (0.5 + 0.4 * U(gen)) * (box.upper[k] - box.lower[k]);
      // Joint angles near the command's equilibrium, where the models hold (an
      // exponential spring deflected by a whole radian gives kN m torques whose
      // squares central differences cannot resolve).
      const Vec<double, Plant::P> q0 = equilibrium(plant, u).q0;
      Vec<double, M::NX> x;
      for (int i = 0; i < M::NX; ++i) x[i] = (i < Plant::P ? q0[i] : 0.0) + 0.3 * U(gen);
      check_expansion(Plant::kName, m, c, x, u);
      // With u_{t-1} in the state the torque basis differentiates the base
      // model's torque over (x, u) (cost_model): the same against differences
      // over the augmented state, beside a command-rate basis.
      using Rate = WithPreviousCommand<M>;
      Cost<Rate::NX, Rate::NU> cr;
      cr.dt = 0.01;
      cr.previous_command_offset = Rate::kPreviousCommandOffset;
      cr.bases = std::vector<CostBasis>{{BasisKind::TorqueSquared, -1, 0.0, 2.0},
                                        {BasisKind::CommandRateSquared, -1, 0.0, 1e-4},
                                        {BasisKind::RunningSquaredError, 0, 0.3, 0.5}};
      Vec<double, Rate::NX> xr;
      xr << x, u + 0.05 * Vec<double, M::NU>::Constant(U(gen));
      check_expansion((std::string(Plant::kName) + " with u_{t-1}").c_str(), Rate(m), cr, xr, u);
    }
  });
  return impedance_transfer_test::report();
}
