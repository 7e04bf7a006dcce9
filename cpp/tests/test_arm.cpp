// C++ unit test of the two-link arm (links.hpp, docs/arm.md): M(q) symmetric
// positive definite, energy conservation of the unforced undamped arm under RK4,
// exact discrete Jacobians against central differences (with a hand force
// field), the human arm's K_q = A' K_m A against the closed form and the
// published values, endpoint stiffness against the published eigenvalues and a
// difference of the hand force, and the task-space cost bases' expansions.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <random>

#include "impedance_transfer/cost.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/ilqg_models.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/plants.hpp"

#include "check.hpp"

using namespace impedance_transfer;

namespace {

// A torque-free arm: the rigid body alone (for energy conservation).
struct FreeArm {
  static constexpr int P = 2;
  static constexpr int S = 1;
  TwoLinkArm links;
  CommandBox<1> box{Vec<double, 1>(-1.0), Vec<double, 1>(1.0)};
  template <class T>
  Vec<T, 2> torque(const Vec<T, 2>& q, const Vec<T, 2>&, const Vec<T, 1>&) const {
    return Vec<T, 2>::Constant(q[0] * 0.0);
  }
  const CommandBox<1>& command_box() const { return box; }
  const TwoLinkArm& joint() const { return links; }
};

void check_mass_matrix() {
  const TwoLinkArm arm;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> Q(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const Vec<double, 2> q(Q(gen), Q(gen));
    const Mat<double, 2, 2> M = arm.mass_matrix<double>(q);
    CHECK(std::abs(M(0, 1) - M(1, 0)) == 0.0, "M symmetric");
    CHECK(M(0, 0) > 0 && M.determinant() > 0, "M positive definite at q = (%g, %g)", q[0], q[1]);
  }
}

void check_energy() {
  FreeArm plant;
  const JointDynamics<FreeArm> dyn(plant);
  Vec<double, 4> x(0.3, 1.2, 2.0, -1.5);
  const Vec<double, 1> u = Vec<double, 1>::Zero();
  const double E0 = plant.links.kinetic_energy(x.head<2>(), x.tail<2>());
  double worst = 0;
  for (int t = 0; t < 2000; ++t) {  // 2 s at dt = 1 ms
    x = dyn.template step<double>(x, u, 1e-3, Integrator::RK4);
    const double E = plant.links.kinetic_energy(x.head<2>(), x.tail<2>());
    worst = std::max(worst, std::abs(E - E0) / E0);
  }
  CHECK(worst < 1e-8, "energy of the free arm drifts by %.3e (relative)", worst);
}

template <class Plant>
void check_step_jacobians(bool with_field) {
  const Plant plant;
  JointDynamics<Plant> dyn(plant);
  if (with_field) {
    HandForceField f;
    f.stiffness << 0.0, 0.0, 0.0, 300.0;  // divergent along y
    f.origin << 0.0, 0.45;
    f.damping << 2.0, 0.0, 0.0, 2.0;
    dyn.set_force_field(f);
  }
  using Dyn = JointDynamics<Plant>;
  constexpr int NX = Dyn::NX, NU = Dyn::NU;
  const auto& box = plant.command_box();
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> U(0.1, 0.9), Q(-0.4, 0.4);
  for (int trial = 0; trial < 10; ++trial) {
    Vec<double, NU> u;
    for (int k = 0; k < NU; ++k) u[k] = box.lower[k] + U(gen) * (box.upper[k] - box.lower[k]);
    Vec<double, NX> x;
    x << 0.8 + Q(gen), 1.2 + Q(gen), 3 * Q(gen), 3 * Q(gen);
    for (const Integrator m : {Integrator::Euler, Integrator::RK4}) {
      Vec<double, NX> xn;
      Mat<double, NX, NX> A;
      Mat<double, NX, NU> B;
      dyn.step_jacobians(x, u, 0.01, m, &xn, &A, &B);
      const double h = 1e-6;
      double err = 0, scale = 1;
      for (int j = 0; j < NX; ++j) {
        Vec<double, NX> a = x, b = x;
        a[j] += h;
        b[j] -= h;
        const Vec<double, NX> fd =
            (dyn.template step<double>(a, u, 0.01, m) - dyn.template step<double>(b, u, 0.01, m)) /
            (2 * h);
        err = std::max(err, (fd - A.col(j)).cwiseAbs().maxCoeff());
        scale = std::max(scale, A.col(j).cwiseAbs().maxCoeff());
      }
      for (int k = 0; k < NU; ++k) {
        Vec<double, NU> a = u, b = u;
        a[k] += h;
        b[k] -= h;
        const Vec<double, NX> fd =
            (dyn.template step<double>(x, a, 0.01, m) - dyn.template step<double>(x, b, 0.01, m)) /
            (2 * h);
        err = std::max(err, (fd - B.col(k)).cwiseAbs().maxCoeff());
      }
      CHECK(err < 1e-6 * scale, "%s%s: step Jacobian vs differences %.3e", Plant::kName,
            with_field ? " (field)" : "", err);
    }
  }
}

void check_human_arm() {
  const HumanArm arm;
  const double deg = kDegree;
  // Equilibrium at u = 0 is (45, 70) deg by construction of l_m0 - l_0.
  const Vec<double, 6> u0 = Vec<double, 6>::Zero(), u1 = Vec<double, 6>::Ones();
  const auto eq = equilibrium(arm, u0);
  CHECK(std::abs(eq.q0[0] - 45 * deg) < 1e-10 && std::abs(eq.q0[1] - 70 * deg) < 1e-10,
        "human arm rest posture (%g, %g) deg", eq.q0[0] / deg, eq.q0[1] / deg);
  // Published K_q (docs/arm.md) at u = 0 and u = 1.
  const auto K0 = impedance_at_equilibrium(arm, u0).K, K1 = impedance_at_equilibrium(arm, u1).K;
  CHECK(std::abs(K0(0, 0) - 3.866) < 6e-4 && std::abs(K0(0, 1) - 1.589) < 6e-4 &&
            std::abs(K0(1, 1) - 3.000) < 6e-4,
        "K_q(u=0) = [[%g, %g], [%g, %g]]", K0(0, 0), K0(0, 1), K0(1, 0), K0(1, 1));
  CHECK(std::abs(K1(0, 0) - 11.60) < 6e-3 && std::abs(K1(0, 1) - 4.77) < 6e-3 &&
            std::abs(K1(1, 1) - 9.00) < 6e-3,
        "K_q(u=1) = [[%g, %g], [%g, %g]]", K1(0, 0), K1(0, 1), K1(1, 0), K1(1, 1));
  // Newton against the closed form (eq. 31) on random activations.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    Vec<double, 6> u;
    for (int k = 0; k < 6; ++k) u[k] = U(gen);
    const auto imp = impedance_at_equilibrium(arm, u);
    const double e = (imp.q0 - arm.closed_form_equilibrium(u)).cwiseAbs().maxCoeff();
    const double k = (imp.K - arm.closed_form_stiffness(u)).cwiseAbs().maxCoeff();
    CHECK(e < 1e-12 && k < 1e-10, "human arm closed forms: q0 %.3e, K %.3e", e, k);
  }
  // Endpoint stiffness at q = (45, 70) deg, u = 0: eigenvalues about 80.5 and 15.7 N/m,
  // major axis about 84 deg (docs/arm.md).
  const Mat<double, 2, 2> Kx = endpoint_stiffness(arm.joint(), eq.q0, K0);
  Eigen::SelfAdjointEigenSolver<Mat<double, 2, 2>> es(Kx);
  const double l1 = es.eigenvalues()[1], l2 = es.eigenvalues()[0];
  double angle = std::atan2(es.eigenvectors()(1, 1), es.eigenvectors()(0, 1)) / deg;
  angle = std::fmod(angle + 180.0, 180.0);
  CHECK(std::abs(l1 - 80.5) < 0.5 && std::abs(l2 - 15.7) < 0.2 && std::abs(angle - 84.0) < 1.5,
        "endpoint stiffness eigenvalues %g, %g N/m, major axis %g deg", l1, l2, angle);
  // K_x against a difference of the hand's restoring force: F = -J^-T tau(q(x)).
  // For a small hand displacement dx, dq = J^-1 dx and dF = -K_x dx.
  const Mat<double, 2, 2> J = arm.joint().hand_jacobian<double>(eq.q0);
  double err = 0;
  for (int j = 0; j < 2; ++j) {
    const double h = 1e-6;
    const Vec<double, 2> dx = Vec<double, 2>::Unit(j) * h;
    auto force = [&](const Vec<double, 2>& d) {
      // The joint angles whose hand is x0 + d (Newton on the kinematics).
      Vec<double, 2> q = eq.q0;
      const Vec<double, 2> target = arm.joint().hand<double>(eq.q0) + d;
      for (int it = 0; it < 20; ++it)
        q += arm.joint().hand_jacobian<double>(q).lu().solve(target - arm.joint().hand<double>(q));
      const Vec<double, 2> tau = torque(arm, q, Vec<double, 2>::Zero(), u0);
      return Vec<double, 2>(arm.joint().hand_jacobian<double>(q).transpose().lu().solve(tau));
    };
    const Vec<double, 2> dF = (force(dx) - force(-dx)) / (2 * h);
    err = std::max(err, (dF + Kx.col(j)).cwiseAbs().maxCoeff());
  }
  (void)J;
  CHECK(err < 1e-4 * Kx.cwiseAbs().maxCoeff(), "K_x vs hand-force differences %.3e", err);
}

// Task-space cost bases: value, gradient and Hessian against differences, on
// a model and on the same model with u_{t-1} in its state (whose bases
// differentiate the base model's hand, cost_model in cost.hpp).
template <class Model>
void check_hand_costs(const char* name, const Model& model, const Vec<double, Model::NX>& x) {
  constexpr int NX = Model::NX, NU = Model::NU;
  Cost<NX, NU> c;
  c.bases = {{BasisKind::HandTerminalSquaredError, 0, 0.1, 3.0},
             {BasisKind::HandTerminalSquaredError, 1, 0.5, 2.0},
             {BasisKind::HandTerminalVelocity, -1, 0.7, 1.5},
             {BasisKind::HandRunningSquaredError, 0, 0.05, 4.0},
             {BasisKind::TorqueSquared, -1, 0.0, 0.1}};
  c.validate(2, true);
  const Vec<double, NU> u = Vec<double, NU>::Constant(0.3);
  double h0;
  Vec<double, NX> hx;
  Mat<double, NX, NX> hxx;
  terminal_cost_derivatives(model, c, x, &h0, &hx, &hxx);
  CHECK(std::abs(h0 - terminal_cost(model, c, x)) < 1e-12, "%s: terminal value", name);
  const double e = 1e-5;
  double gerr = 0, herr = 0;
  for (int i = 0; i < NX; ++i) {
    Vec<double, NX> a = x, b = x;
    a[i] += e;
    b[i] -= e;
    gerr = std::max(
        gerr,
        std::abs((terminal_cost(model, c, a) - terminal_cost(model, c, b)) / (2 * e) - hx[i]));
    double ha, hb;
    Vec<double, NX> ga, gb;
    Mat<double, NX, NX> Ha, Hb;
    terminal_cost_derivatives(model, c, a, &ha, &ga, &Ha);
    terminal_cost_derivatives(model, c, b, &hb, &gb, &Hb);
    herr = std::max(herr, ((ga - gb) / (2 * e) - hxx.col(i)).cwiseAbs().maxCoeff());
  }
  CHECK(gerr < 1e-7 && herr < 1e-6, "%s: terminal hand bases: gradient %.3e, Hessian %.3e", name,
        gerr, herr);

  const QuadraticRunningCost<NX, NU> q(c);
  CostDerivatives<NX, NU> d;
  running_cost_derivatives(model, c, q, x, u, 3, &d, true);
  double rerr = 0;
  for (int i = 0; i < NX; ++i) {
    Vec<double, NX> a = x, b = x;
    a[i] += e;
    b[i] -= e;
    rerr = std::max(
        rerr,
        std::abs((running_cost(model, c, a, u, 3) - running_cost(model, c, b, u, 3)) / (2 * e) -
                 d.lx[i]));
  }
  double rherr = 0;
  for (int i = 0; i < NX; ++i) {
    Vec<double, NX> a = x, b = x;
    a[i] += e;
    b[i] -= e;
    CostDerivatives<NX, NU> da, db;
    running_cost_derivatives(model, c, q, a, u, 3, &da, true);
    running_cost_derivatives(model, c, q, b, u, 3, &db, true);
    rherr = std::max(rherr, ((da.lx - db.lx) / (2 * e) - d.lxx.col(i)).cwiseAbs().maxCoeff());
  }
  CHECK(rerr < 1e-7 && rherr < 1e-6, "%s: running hand basis: gradient %.3e, Hessian %.3e", name,
        rerr, rherr);

  // The closed-form kinematics (hand_kinematics) against second-order jets through x_h(q).
  using CM = typename cost_model<Model>::type;
  if constexpr (has_hand_kinematics<CM>::value) {
    constexpr int NC = CM::NX;
    const CM& cm = cost_model<Model>::of(model);
    const Vec<double, NC> xc = x.template head<NC>();
    Vec<Jet2<NC>, NC> xj;
    for (int i = 0; i < NC; ++i) xj[i] = Jet2<NC>::variable(xc[i], i);
    double jerr = 0;
    for (const auto& b : c.bases) {
      if (b.kind != BasisKind::HandTerminalSquaredError) continue;
      const Jet2<NC> ej = hand_basis<CM, Jet2<NC>>(cm, b, xj);
      double v = 0;
      Vec<double, NC> g = Vec<double, NC>::Zero();
      Mat<double, NC, NC> H = Mat<double, NC, NC>::Zero();
      add_hand_squared_error(cm, b, xc, 1.0, &v, &g, &H);
      jerr = std::max(jerr, std::abs(v - ej.v));
      for (int i = 0; i < NC; ++i) {
        jerr = std::max(jerr, std::abs(g[i] - ej.g[i]));
        for (int j = 0; j < NC; ++j) jerr = std::max(jerr, std::abs(H(i, j) - ej.hessian(i, j)));
      }
    }
    CHECK(jerr < 1e-13, "%s: closed-form hand bases vs jets %.3e", name, jerr);
    // Gauss-Newton: 2 J_i' J_i w from the closed form and from the jets' residual gradient.
    double gerr2 = 0;
    for (const auto& b : c.bases) {
      if (b.kind != BasisKind::HandTerminalSquaredError) continue;
      const Jet2<NC> ej = hand_basis_expansion<CM, NC>(cm, b, xj, true);
      double v = 0;
      Vec<double, NC> g = Vec<double, NC>::Zero();
      Mat<double, NC, NC> H = Mat<double, NC, NC>::Zero();
      add_hand_squared_error(cm, b, xc, 1.0, &v, &g, &H, true);
      for (int i = 0; i < NC; ++i)
        for (int j = 0; j < NC; ++j) gerr2 = std::max(gerr2, std::abs(H(i, j) - ej.hessian(i, j)));
    }
    CHECK(gerr2 < 1e-13, "%s: Gauss-Newton hand bases, closed form vs jets %.3e", name, gerr2);
  }
  // The Gauss-Newton expansions are positive semidefinite and keep the exact gradient.
  CostDerivatives<NX, NU> dg;
  running_cost_derivatives(model, c, q, x, u, 3, &dg, true, true);
  Mat<double, NX + NU, NX + NU> Hz;
  Hz << dg.lxx, dg.lux.transpose(), dg.lux, dg.luu;
  const double lmin =
      Eigen::SelfAdjointEigenSolver<Mat<double, NX + NU, NX + NU>>(Hz).eigenvalues().minCoeff();
  double h1;
  Vec<double, NX> gx1;
  Mat<double, NX, NX> H1;
  terminal_cost_derivatives(model, c, x, &h1, &gx1, &H1, true);
  const double tmin =
      Eigen::SelfAdjointEigenSolver<Mat<double, NX, NX>>(H1).eigenvalues().minCoeff();
  CHECK(lmin > -1e-10 * Hz.cwiseAbs().maxCoeff() && tmin > -1e-10 * H1.cwiseAbs().maxCoeff() &&
            (dg.lx - d.lx).cwiseAbs().maxCoeff() < 1e-14 &&
            (gx1 - hx).cwiseAbs().maxCoeff() < 1e-14 && std::abs(h1 - h0) < 1e-14,
        "%s: Gauss-Newton expansions: smallest eigenvalues %.3e, %.3e", name, lmin, tmin);
  bool threw = false;
  try {
    c.validate(2, false);
  } catch (const InvalidArgument&) {
    threw = true;
  }
  CHECK(threw, "%s: hand bases rejected for a model without a hand", name);
}

void check_hand_costs() {
  using Dyn = JointDynamics<HumanArm>;
  using Model = DiscreteJointModel<Dyn>;
  const Model model(Dyn(HumanArm{}), 0.01, Integrator::RK4);
  const Vec<double, 4> x(0.7, 1.3, 0.5, -0.8);
  check_hand_costs("human_arm", model, x);
  Vec<double, 10> xa;
  xa << x, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  check_hand_costs("human_arm with u_{t-1}", WithPreviousCommand<Model>(model), xa);
}

}  // namespace

int main() {
  check_mass_matrix();
  check_energy();
  check_step_jacobians<HumanArm>(false);
  check_step_jacobians<HumanArm>(true);
  check_step_jacobians<MaccepaArm>(true);
  check_step_jacobians<QbMoveArm>(false);
  check_step_jacobians<CoupledVsaArm>(true);
  check_human_arm();
  check_hand_costs();
  return impedance_transfer_test::report();
}
