// C++ unit test of the core (no Python): for every plant of the registry,
// AD derivatives vs central differences, Newton equilibrium residual, K > 0,
// the wrist's closed form (eq. 31) and RK4 step Jacobians vs differences.
#include <cmath>
#include <cstdio>
#include <random>

#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/plants.hpp"

#include "check.hpp"

using namespace impedance_transfer;

template <class Plant>
void check_plant() {
  constexpr int P = Plant::P, S = Plant::S;
  const Plant plant;
  const auto& box = plant.command_box();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(0.02, 0.98), Q(-0.3, 0.3);
  const Vec<double, P> zero = Vec<double, P>::Zero();
  for (int trial = 0; trial < 50; ++trial) {
    Vec<double, S> u;
    for (int k = 0; k < S; ++k) u[k] = box.lower[k] + U(gen) * (box.upper[k] - box.lower[k]);
    const auto eq = equilibrium(plant, u);
    CHECK(eq.status == SolveStatus::Converged, "%s: equilibrium status %s", Plant::kName,
          to_string(eq.status));
    CHECK(torque(plant, eq.q0, zero, u).cwiseAbs().maxCoeff() < 1e-12, "%s: residual",
          Plant::kName);
    const auto imp = impedance_at_equilibrium(plant, u);
    CHECK(imp.K.determinant() > 0 && imp.K(0, 0) > 0, "%s: K > 0", Plant::kName);

    Vec<double, P> q = eq.q0, qd;
    for (int j = 0; j < P; ++j) q[j] += Q(gen), qd[j] = Q(gen);
    const auto d = torque_derivatives(plant, q, qd, u);
    const double h = 1e-6;
    for (int j = 0; j < P; ++j) {
      Vec<double, P> a = q, b = q;
      a[j] += h;
      b[j] -= h;
      const Vec<double, P> fd = (torque(plant, a, qd, u) - torque(plant, b, qd, u)) / (2 * h);
      CHECK((fd - d.dtau_dq.col(j)).norm() < 1e-6 * (1 + fd.norm()), "%s: dtau/dq", Plant::kName);
    }
    for (int k = 0; k < S; ++k) {
      Vec<double, S> a = u, b = u;
      a[k] += h;
      b[k] -= h;
      const Vec<double, P> fd = (torque(plant, q, qd, a) - torque(plant, q, qd, b)) / (2 * h);
      CHECK((fd - d.dtau_du.col(k)).norm() < 1e-6 * (1 + fd.norm()), "%s: dtau/du", Plant::kName);
      const Mat<double, P, P> Da = torque_jacobians(plant, q, qd, a).dtau_dq;
      const Mat<double, P, P> Db = torque_jacobians(plant, q, qd, b).dtau_dq;
      const Mat<double, P, P> fd2 = (Da - Db) / (2 * h);
      const Mat<double, P, P> ad2 = Eigen::Map<const Mat<double, P, P>>(d.d2tau_dqdu.col(k).data());
      CHECK((fd2 - ad2).norm() < 1e-5 * (1 + fd2.norm()), "%s: d2tau/dqdu", Plant::kName);
    }
    for (int l = 0; l < P; ++l) {
      Vec<double, P> a = q, b = q;
      a[l] += h;
      b[l] -= h;
      const Mat<double, P, P> fd2 =
          (torque_jacobians(plant, a, qd, u).dtau_dq - torque_jacobians(plant, b, qd, u).dtau_dq) /
          (2 * h);
      const Mat<double, P, P> ad2 = Eigen::Map<const Mat<double, P, P>>(d.d2tau_dq2.col(l).data());
      CHECK((fd2 - ad2).norm() < 1e-5 * (1 + fd2.norm()), "%s: d2tau/dq2", Plant::kName);
    }
    if constexpr (has_closed_torque_derivatives<Plant>::value) {  // closed form vs nested duals
      const auto ad = torque_derivatives_ad(plant, q, qd, u);
      auto close = [](const auto& x, const auto& y) {
        return (x - y).cwiseAbs().maxCoeff() <= 1e-12 * (1 + y.cwiseAbs().maxCoeff());
      };
      CHECK(close(d.tau, ad.tau) && close(d.dtau_dq, ad.dtau_dq) &&
                close(d.dtau_dqdot, ad.dtau_dqdot) && close(d.dtau_du, ad.dtau_du) &&
                close(d.d2tau_dq2, ad.d2tau_dq2) && close(d.d2tau_dqdqdot, ad.d2tau_dqdqdot) &&
                close(d.d2tau_dqdu, ad.d2tau_dqdu),
            "%s: closed-form torque derivatives vs AD", Plant::kName);
    }
    // RK4 step Jacobian vs differences.
    const JointDynamics<Plant> dyn(plant);
    Vec<double, 2 * P> x;
    x.template head<P>() = q;
    x.template tail<P>() = qd;
    Vec<double, 2 * P> xn;
    Mat<double, 2 * P, 2 * P> A;
    Mat<double, 2 * P, S> B;
    dyn.step_jacobians(x, u, 0.01, Integrator::RK4, &xn, &A, &B);
    for (int j = 0; j < 2 * P; ++j) {
      Vec<double, 2 * P> a = x, b = x;
      a[j] += h;
      b[j] -= h;
      const Vec<double, 2 * P> fd = (dyn.template step<double>(a, u, 0.01, Integrator::RK4) -
                                     dyn.template step<double>(b, u, 0.01, Integrator::RK4)) /
                                    (2 * h);
      CHECK((fd - A.col(j)).norm() < 1e-6 * (1 + fd.norm()), "%s: RK4 dx'/dx", Plant::kName);
    }
  }
}

int main() {
  static_assert(has_closed_torque_derivatives<CoupledVsaArm>::value,
                "the coupled arm's closed-form derivatives are checked above");
  for_each_plant_type([](auto p) { check_plant<decltype(p)>(); });
  const HumanWrist wrist;
  for (double u1 = 0; u1 <= 1.0; u1 += 0.125)
    for (double u2 = 0; u2 <= 1.0; u2 += 0.125) {
      const Vec<double, 2> u(u1, u2);
      const double err =
          std::abs(equilibrium(wrist, u).q0[0] - wrist.closed_form_equilibrium(u)[0]);
      CHECK(err < 1e-12, "wrist eq. (31): error %g at u = (%g, %g)", err, u1, u2);
    }
  // Invalid parameters throw InvalidArgument, never abort.
  bool threw = false;
  try {
    Maccepa::Params p;
    p.C = 0.01;
    Maccepa m(p);
  } catch (const InvalidArgument&) {
    threw = true;
  }
  CHECK(threw, "MACCEPA with C <= B must throw");
  return impedance_transfer_test::report();
}
