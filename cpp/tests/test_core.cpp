// C++ unit test of the core (no Python): for every plant of the registry,
// AD derivatives vs central differences, Newton equilibrium residual, K > 0,
// the wrist's closed form (eq. 31), RK4 step Jacobians vs differences, and the
// doubles' sin_cos (sincos.hpp) against the standard library.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/plants.hpp"
#include "impedance_transfer/sincos.hpp"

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

// The impedance solves' small linear algebra (impedance.hpp): the Newton
// direction and the stiffness solve J = K^-1 Y, with its regularised and
// minimum-norm forms where K is singular, against Eigen's general solvers.
void check_impedance_solves() {
  std::mt19937 gen(5);
  std::normal_distribution<double> N01;
  double worst_regular = 0, worst_singular = 0, worst_min_norm = 0, worst_newton = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Mat<double, 2, 2> K;
    Mat<double, 2, 3> Y;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) K(i, j) = N01(gen);
      for (int j = 0; j < 3; ++j) Y(i, j) = N01(gen);
    }
    bool singular = true;
    const Mat<double, 2, 3> X = detail::stiffness_solve<2, 3>(K, Y, 1e-9, &singular);
    const Mat<double, 2, 3> X_ref = K.fullPivLu().solve(Y);
    CHECK(!singular, "stiffness_solve: a random K reported singular");
    worst_regular = std::max(worst_regular,
                             (X - X_ref).cwiseAbs().maxCoeff() / (1 + X_ref.cwiseAbs().maxCoeff()));
    // Rank one: (K'K + eps^2 I)^-1 K' Y with eps = tol max(|K|, 1).
    const Vec<double, 2> a(N01(gen), N01(gen)), b(N01(gen), N01(gen));
    const Mat<double, 2, 2> K1 = a * b.transpose();
    const double tol = 1e-6, eps = tol * std::max(K1.cwiseAbs().maxCoeff(), 1.0);
    const Mat<double, 2, 3> X1 = detail::stiffness_solve<2, 3>(K1, Y, tol, &singular);
    // The regularised normal equations (K'K + eps^2 I) X = K' Y, as a backward error: their
    // condition number is about |K|^2 / eps^2, so solutions agree only to about 1e-4.
    const Mat<double, 2, 2> KtK = K1.transpose() * K1 + eps * eps * Mat<double, 2, 2>::Identity();
    CHECK(singular, "stiffness_solve: a rank-one K not reported singular");
    const Mat<double, 2, 3> rhs = K1.transpose() * Y;
    worst_singular = std::max(
        worst_singular,
        (KtK * X1 - rhs).cwiseAbs().maxCoeff() /
            (KtK.cwiseAbs().maxCoeff() * X1.cwiseAbs().maxCoeff() + rhs.cwiseAbs().maxCoeff()));
    // tol = 0 and an exactly singular K (integer rank one, det = 0 in floating point): the
    // minimum-norm least-squares solution K^+ Y.
    std::uniform_int_distribution<int> small(1, 4);
    const Vec<double, 2> ai(small(gen), -small(gen)), bi(small(gen), small(gen));
    const Mat<double, 2, 2> K0 = ai * bi.transpose();
    const Mat<double, 2, 3> X0 = detail::stiffness_solve<2, 3>(K0, Y, 0.0, &singular);
    CHECK(singular, "stiffness_solve: an exactly singular K with tol = 0 not reported singular");
    const Eigen::JacobiSVD<Mat<double, 2, 2>> svd(K0, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat<double, 2, 3> X0_ref = svd.solve(Y);
    worst_min_norm = std::max(
        worst_min_norm, (X0 - X0_ref).cwiseAbs().maxCoeff() / (1 + X0_ref.cwiseAbs().maxCoeff()));
    // Newton direction: K^-1 r for a positive definite K, else a finite step
    // towards lower residual along the gradient flow (r' dq > 0).
    const Mat<double, 2, 2> Kpd = K * K.transpose() + 0.1 * Mat<double, 2, 2>::Identity();
    const Vec<double, 2> r(N01(gen), N01(gen));
    const Vec<double, 2> dq = detail::newton_direction<2>(Kpd, r, 1e-9);
    worst_newton = std::max(worst_newton, (dq - Kpd.llt().solve(r)).cwiseAbs().maxCoeff() /
                                              (1 + dq.cwiseAbs().maxCoeff()));
    const Mat<double, 2, 2> Kin = -Kpd;  // negative definite: an unstable equilibrium
    const Vec<double, 2> dq_in = detail::newton_direction<2>(Kin, r, 1e-9);
    CHECK(dq_in.allFinite() && r.dot(dq_in) > 0,
          "newton_direction: the step at a negative definite K must follow the residual");
  }
  CHECK(worst_regular < 1e-10, "stiffness_solve vs FullPivLU: error %.3g", worst_regular);
  CHECK(worst_singular < 1e-13, "stiffness_solve, singular K: backward error %.3g", worst_singular);
  CHECK(worst_min_norm < 1e-12, "stiffness_solve, tol = 0 vs the SVD: error %.3g", worst_min_norm);
  CHECK(worst_newton < 1e-12, "newton_direction vs LLT: error %.3g", worst_newton);
  std::printf(
      "impedance solves: regular %.2e, singular (backward) %.2e, minimum norm %.2e, Newton %.2e\n",
      worst_regular, worst_singular, worst_min_norm, worst_newton);
}

// sincos_reduced against std::sin and std::cos (correctly rounded to within
// an ulp in glibc): at most 2 ulp of the value apart over |x| <= 1e5, from
// tiny angles (where sin x = x matters relatively) up; the standard library's
// own values beyond that and for inf and NaN.
void check_sincos() {
  std::mt19937_64 gen(11);
  double worst_ulp = 0.0;
  for (double range : {1e-9, 1e-3, 0.8, 4.0, 100.0, 1e5}) {
    std::uniform_real_distribution<double> X(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = X(gen);
      double s, c;
      sincos_reduced(x, &s, &c);
      const double rs = std::sin(x), rc = std::cos(x);
      const double us = std::nextafter(std::abs(rs), INFINITY) - std::abs(rs);
      const double uc = std::nextafter(std::abs(rc), INFINITY) - std::abs(rc);
      worst_ulp = std::max(worst_ulp, std::max(std::abs(s - rs) / us, std::abs(c - rc) / uc));
    }
  }
  CHECK(worst_ulp <= 2.0, "sincos_reduced: %g ulp from std::sin/cos", worst_ulp);
  for (double x : {1e6, -3e7, 1e300}) {
    double s, c;
    sincos_reduced(x, &s, &c);
    CHECK(s == std::sin(x) && c == std::cos(x), "sincos_reduced(%g) is the library's", x);
  }
  double s, c;
  sincos_reduced(NAN, &s, &c);
  CHECK(std::isnan(s) && std::isnan(c), "sincos_reduced(NaN) is NaN");
  sincos_reduced(INFINITY, &s, &c);
  CHECK(std::isnan(s) && std::isnan(c), "sincos_reduced(inf) is NaN");
  std::printf("sincos_reduced: at most %g ulp from std::sin, std::cos\n", worst_ulp);
}

int main() {
  check_sincos();
  static_assert(has_closed_torque_derivatives<CoupledVsaArm>::value,
                "the coupled arm's closed-form derivatives are checked above");
  for_each_plant_type([](auto p) { check_plant<decltype(p)>(); });
  check_impedance_solves();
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
