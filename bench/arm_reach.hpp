// The arm reaching problem of bench/arm.cpp, shared by our ILQG rows and the
// crocoddyl peer (bench/peers/crocoddyl_arm.hpp), on every registered arm:
//
//   HumanArm (links.hpp, muscle_joint.hpp), x = (q, qdot), u in [0, 1]^6, RK4 at
//   dt = 0.01 s, T = 50 steps, from the hand at `start` (zero velocity), with an
//   optional divergent field F = beta n n' (x_h - start) (Burdet et al. 2001);
//   the field-reaching cost of python/impedance_transfer/arm.py
//   (field_reaching_cost) with the effort on the activations, as in the muscle
//   arms of Li & Todorov (2004) and Mitrovic et al. (2010), running bases
//   integrated (times dt) at (x_t, u_t):
//     J = w_p |x_h(T) - x*|^2 + w_v |qdot(T)|^2
//         + dt sum_t [ w_l (x_h,t[lat] - line)^2 + w_u |u_t|^2 + w_e |tau(x_t, u_t)|^2 ].
//   field_reaching_cost's own effort is the torque term (w_e = 1e-3, w_u = 0);
//   it leaves co-contraction free (an antagonist pair adds no net torque), so
//   four of the six command directions are nearly flat at every step and every
//   solver crawls (bench/README.md); the benchmark's default is w_u = 1e-2,
//   w_e = 0.
//
// ArmRk4 writes the HumanArm problem a second time, by hand: the arm's
// xdot = f(x, u) with its analytic Jacobians f_x, f_u (M^-1 r with the
// derivative of M(q), Coriolis, muscle law and field terms), the RK4 step with
// its Jacobians by the chain rule through the four stages, and the cost with its
// exact gradient and Hessian. It is independent of the library's code, so
// check() compares the library with it (values, the closed-form and the AD
// Jacobians, cost expansions) before the benchmark times anything; the solvers
// themselves all run on the library's model.
#pragma once

#include <cmath>
#include <cstdio>

#include "impedance_transfer/ilqg.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bench {

using ArmDyn = JointDynamics<HumanArm>;
using ArmModel = DiscreteJointModel<ArmDyn>;
using V2 = Vec<double, 2>;
using V4 = Vec<double, 4>;
using V6 = Vec<double, 6>;
using M22 = Mat<double, 2, 2>;
using M44 = Mat<double, 4, 4>;
using M46 = Mat<double, 4, 6>;

// The problem's data: a straight reach along y (lateral axis x).
struct ArmReach {
  V2 start = V2(0.0, 0.30);   // hand start [m]
  V2 target = V2(0.0, 0.45);  // hand target x* [m]
  // field_reaching_cost's default weights: terminal position, terminal
  // velocity, lateral deviation, effort.
  double w_position = 1000.0, w_velocity = 1.0, w_lateral = 200.0;
  double w_activation = 1e-2;  // w_u of the activation effort
  double w_effort = 0.0;       // w_e of the torque effort
  double beta = 0.0;           // divergent field strength [N/m]
  double dt = 0.01;            // [s]
  int horizon = 50;            // steps
  static constexpr int kLateralAxis = 0;

  double line() const { return start[kLateralAxis]; }

  // arm.divergent_field(beta, start, target): K_f = beta n n', n the unit normal.
  HandForceField field() const {
    HandForceField f;
    const V2 d = target - start;
    const V2 n = V2(-d[1], d[0]) / d.norm();
    f.stiffness = beta * n * n.transpose();
    f.origin = start;
    return f;
  }

  // arm.field_reaching_cost(start, target, weights)'s bases in the same order,
  // then the effort bases with a nonzero weight.
  template <int NU = 6>
  Cost<4, NU> cost() const {
    Cost<4, NU> c;
    c.dt = dt;
    c.integrate_running = true;
    c.bases = {{BasisKind::HandTerminalSquaredError, 0, target[0], w_position},
               {BasisKind::HandTerminalSquaredError, 1, target[1], w_position},
               {BasisKind::TerminalSquaredError, 2, 0.0, w_velocity},
               {BasisKind::TerminalSquaredError, 3, 0.0, w_velocity},
               {BasisKind::HandRunningSquaredError, kLateralAxis, line(), w_lateral}};
    if (w_activation != 0.0) c.bases.push_back({BasisKind::CommandSquared, -1, 0.0, w_activation});
    if (w_effort != 0.0) c.bases.push_back({BasisKind::TorqueSquared, -1, 0.0, w_effort});
    return c;
  }

  // Start state: arm.inverse_kinematics (elbow flexed, q2 > 0) at zero velocity.
  V4 x0(const TwoLinkArm& b) const {
    const double r2 = start.squaredNorm();
    const double c2 = (r2 - b.L1 * b.L1 - b.L2 * b.L2) / (2 * b.L1 * b.L2);
    const double q2 = std::acos(c2);
    const double q1 = std::atan2(start[1], start[0]) -
                      std::atan2(b.L2 * std::sin(q2), b.L1 + b.L2 * std::cos(q2));
    return V4(q1, q2, 0.0, 0.0);
  }

  // The discrete model of any arm plant (the library's: closed-form step
  // derivatives, step_jacobians.hpp).
  template <class Plant>
  DiscreteJointModel<JointDynamics<Plant>> model(const Plant& arm) const {
    JointDynamics<Plant> dyn(arm);
    if (beta != 0.0) dyn.set_force_field(field());
    return DiscreteJointModel<JointDynamics<Plant>>(dyn, dt, Integrator::RK4);
  }
};

// The same arm, step and cost written out by hand with analytic derivatives.
class ArmRk4 {
 public:
  ArmRk4(const HumanArm& arm, const ArmReach& reach)
      : p_(arm.params()), b_(arm.joint()), field_(reach.field()), r_(reach) {
    field_on_ = reach.beta != 0.0;
  }

  // xdot = f(x, u) and, where asked, f_x, f_u.
  V4 f(const V4& x, const V6& u, M44* fx = nullptr, M46* fu = nullptr) const {
    const double q0 = x[0], q1 = x[1], v0 = x[2], v1 = x[3];
    // Muscles (Kelvin-Voigt, eqs. 26-29): T_m = k_m (l_m) - b_m A_m qdot, tau = A' T.
    V2 tau = V2::Zero();
    M22 tq = M22::Zero(), tv = M22::Zero();
    Mat<double, 2, 6> tu;
    for (int m = 0; m < 6; ++m) {
      const double a0 = p_.A(m, 0), a1 = p_.A(m, 1);
      const double km = p_.k0 + p_.g_k * u[m], bm = p_.b0 + p_.g_b * u[m];
      const double l = p_.pretension[m] + p_.g_r[m] * u[m] - (a0 * q0 + a1 * q1);
      const double ld = a0 * v0 + a1 * v1;
      const double T = km * l - bm * ld;
      tau[0] += a0 * T;
      tau[1] += a1 * T;
      const double dT = p_.g_k * l + km * p_.g_r[m] - p_.g_b * ld;  // dT_m / du_m
      tu(0, m) = a0 * dT;
      tu(1, m) = a1 * dT;
      tq(0, 0) -= km * a0 * a0, tq(0, 1) -= km * a0 * a1, tq(1, 1) -= km * a1 * a1;
      tv(0, 0) -= bm * a0 * a0, tv(0, 1) -= bm * a0 * a1, tv(1, 1) -= bm * a1 * a1;
    }
    tq(1, 0) = tq(0, 1);
    tv(1, 0) = tv(0, 1);
    // Rigid body (links.hpp): M(q) a = tau - C(q, v) v - B v + J' F.
    const double h = b_.m2 * b_.L1 * b_.Lg2;
    const double s2 = std::sin(q1), c2 = std::cos(q1);
    const double ma =
        b_.I1 + b_.m1 * b_.Lg1 * b_.Lg1 + b_.I2 + b_.m2 * (b_.L1 * b_.L1 + b_.Lg2 * b_.Lg2);
    const double md = b_.I2 + b_.m2 * b_.Lg2 * b_.Lg2;
    M22 M;
    M << ma + 2 * h * c2, md + h * c2, md + h * c2, md;
    M22 dM;  // dM / dq2
    dM << -2 * h * s2, -h * s2, -h * s2, 0.0;
    const V2 cw(-v1 * (2 * v0 + v1), v0 * v0);  // C v = h sin q2 cw
    V2 r = tau - h * s2 * cw - b_.damping * V2(v0, v1);
    M22 rq = tq, rv = tv - b_.damping;
    rq.col(1) -= h * c2 * cw;
    M22 dcw;  // d cw / dv
    dcw << -2 * v1, -2 * v0 - 2 * v1, 2 * v0, 0.0;
    rv -= h * s2 * dcw;
    if (field_on_) {
      const double s1 = std::sin(q0), c1 = std::cos(q0);
      const double s12 = std::sin(q0 + q1), c12 = std::cos(q0 + q1);
      const V2 xh(b_.L1 * c1 + b_.L2 * c12, b_.L1 * s1 + b_.L2 * s12);
      M22 J;
      J << -b_.L1 * s1 - b_.L2 * s12, -b_.L2 * s12, b_.L1 * c1 + b_.L2 * c12, b_.L2 * c12;
      M22 dJ[2];  // dJ / dq_i
      dJ[0] << -b_.L1 * c1 - b_.L2 * c12, -b_.L2 * c12, -b_.L1 * s1 - b_.L2 * s12, -b_.L2 * s12;
      dJ[1] << -b_.L2 * c12, -b_.L2 * c12, -b_.L2 * s12, -b_.L2 * s12;
      const V2 v(v0, v1);
      const V2 F = field_.stiffness * (xh - field_.origin) + field_.damping * (J * v);
      r += J.transpose() * F;
      for (int i = 0; i < 2; ++i) {
        const V2 dF = field_.stiffness * J.col(i) + field_.damping * (dJ[i] * v);
        rq.col(i) += dJ[i].transpose() * F + J.transpose() * dF;
      }
      rv += J.transpose() * field_.damping * J;
    }
    const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    M22 Mi;
    Mi << M(1, 1) / det, -M(0, 1) / det, -M(1, 0) / det, M(0, 0) / det;
    const V2 acc = Mi * r;
    V4 xd;
    xd << v0, v1, acc;
    if (fx) {
      M22 aq = Mi * rq;
      aq.col(1) -= Mi * (dM * acc);  // d(M^-1 r)/dq2 = M^-1 (r_q2 - dM/dq2 M^-1 r)
      fx->setZero();
      (*fx)(0, 2) = 1.0;
      (*fx)(1, 3) = 1.0;
      fx->block<2, 2>(2, 0) = aq;
      fx->block<2, 2>(2, 2) = Mi * rv;
    }
    if (fu) {
      fu->setZero();
      fu->bottomRows<2>() = Mi * tu;
    }
    return xd;
  }

  // x_{t+1} (RK4, zero-order hold on u) and its Jacobians A, B (both or neither).
  V4 step(const V4& x, const V6& u, M44* A = nullptr, M46* B = nullptr) const {
    const double h = r_.dt;
    if (!A) {
      const V4 k1 = f(x, u);
      const V4 k2 = f(x + 0.5 * h * k1, u);
      const V4 k3 = f(x + 0.5 * h * k2, u);
      const V4 k4 = f(x + h * k3, u);
      return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const M44 I = M44::Identity();
    M44 Fx;
    M46 Fu;
    const V4 k1 = f(x, u, &Fx, &Fu);
    const M44 K1x = Fx;  // dk1/dx, dk1/du
    const M46 K1u = Fu;
    const V4 k2 = f(x + 0.5 * h * k1, u, &Fx, &Fu);  // stage 2 at x + h/2 k1
    const M44 K2x = Fx * (I + 0.5 * h * K1x);
    const M46 K2u = Fx * (0.5 * h * K1u) + Fu;
    const V4 k3 = f(x + 0.5 * h * k2, u, &Fx, &Fu);
    const M44 K3x = Fx * (I + 0.5 * h * K2x);
    const M46 K3u = Fx * (0.5 * h * K2u) + Fu;
    const V4 k4 = f(x + h * k3, u, &Fx, &Fu);
    const M44 K4x = Fx * (I + h * K3x);
    const M46 K4u = Fx * (h * K3u) + Fu;
    *A = I + (h / 6.0) * (K1x + 2.0 * K2x + 2.0 * K3x + K4x);
    *B = (h / 6.0) * (K1u + 2.0 * K2u + 2.0 * K3u + K4u);
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  // Running cost dt (w_l e^2 + w_u |u|^2 + w_e |tau|^2) at (x_t, u_t), with its exact
  // gradient and Hessian where asked (Lxu is 4 x 6, crocoddyl's layout).
  double running(const V4& x, const V6& u, V4* Lx = nullptr, V6* Lu = nullptr, M44* Lxx = nullptr,
                 Mat<double, 6, 6>* Luu = nullptr, Mat<double, 4, 6>* Lxu = nullptr) const {
    const double s = r_.dt;
    // Muscle torque tau = A' T and its derivatives (tau is linear in x).
    V2 tau = V2::Zero();
    Mat<double, 2, 4> tx = Mat<double, 2, 4>::Zero();
    Mat<double, 2, 6> tu;
    for (int m = 0; m < 6; ++m) {
      const double a0 = p_.A(m, 0), a1 = p_.A(m, 1);
      const double km = p_.k0 + p_.g_k * u[m], bm = p_.b0 + p_.g_b * u[m];
      const double l = p_.pretension[m] + p_.g_r[m] * u[m] - (a0 * x[0] + a1 * x[1]);
      const double ld = a0 * x[2] + a1 * x[3];
      const double T = km * l - bm * ld;
      tau[0] += a0 * T;
      tau[1] += a1 * T;
      const double dT = p_.g_k * l + km * p_.g_r[m] - p_.g_b * ld;
      tu(0, m) = a0 * dT;
      tu(1, m) = a1 * dT;
      for (int j = 0; j < 2; ++j) {
        const double aj = p_.A(m, j);
        tx(j, 0) -= km * aj * a0, tx(j, 1) -= km * aj * a1;
        tx(j, 2) -= bm * aj * a0, tx(j, 3) -= bm * aj * a1;
      }
    }
    const int ax = ArmReach::kLateralAxis;
    const double c1 = std::cos(x[0]), s1 = std::sin(x[0]);
    const double c12 = std::cos(x[0] + x[1]), s12 = std::sin(x[0] + x[1]);
    const double L1 = b_.L1, L2 = b_.L2;
    // Lateral hand coordinate, its gradient and Hessian in q.
    const double xh = ax == 0 ? L1 * c1 + L2 * c12 : L1 * s1 + L2 * s12;
    const V2 g = ax == 0 ? V2(-L1 * s1 - L2 * s12, -L2 * s12) : V2(L1 * c1 + L2 * c12, L2 * c12);
    M22 H;
    if (ax == 0)
      H << -L1 * c1 - L2 * c12, -L2 * c12, -L2 * c12, -L2 * c12;
    else
      H << -L1 * s1 - L2 * s12, -L2 * s12, -L2 * s12, -L2 * s12;
    const double e = xh - r_.line();
    const double wl = s * r_.w_lateral, we = s * r_.w_effort, wu = s * r_.w_activation;
    const double value = wl * e * e + wu * u.squaredNorm() + we * tau.squaredNorm();
    if (!Lx) return value;
    // Gradients: 2 wl e dxh/dq, 2 we tau' dtau/dz.
    *Lx = 2.0 * we * tx.transpose() * tau;
    Lx->head<2>() += 2.0 * wl * e * g;
    *Lu = 2.0 * we * tu.transpose() * tau + 2.0 * wu * u;
    // Hessians: Gauss-Newton terms plus the curvature tau_j d2tau_j/dz2 of the
    // bilinear muscle law (d2tau_j/du_m2 = 2 g_k g_r,m A_mj,
    // d2tau_j/du_m dq_i = -g_k A_mi A_mj, d2tau_j/du_m dqdot_i = -g_b A_mi A_mj).
    *Lxx = 2.0 * we * tx.transpose() * tx;
    Lxx->topLeftCorner<2, 2>() += 2.0 * wl * (g * g.transpose() + e * H);
    *Luu = 2.0 * we * tu.transpose() * tu;
    Luu->diagonal().array() += 2.0 * wu;
    *Lxu = 2.0 * we * tx.transpose() * tu;
    for (int m = 0; m < 6; ++m) {
      const double cm = p_.A(m, 0) * tau[0] + p_.A(m, 1) * tau[1];  // A_m . tau
      (*Luu)(m, m) += 2.0 * we * 2.0 * p_.g_k * p_.g_r[m] * cm;
      for (int i = 0; i < 2; ++i) {
        (*Lxu)(i, m) -= 2.0 * we * p_.g_k * p_.A(m, i) * cm;
        (*Lxu)(2 + i, m) -= 2.0 * we * p_.g_b * p_.A(m, i) * cm;
      }
    }
    return value;
  }

  // Terminal cost w_p |x_h - x*|^2 + w_v |qdot|^2 with its gradient and Hessian.
  double terminal(const V4& x, V4* Lx = nullptr, M44* Lxx = nullptr) const {
    const double c1 = std::cos(x[0]), s1 = std::sin(x[0]);
    const double c12 = std::cos(x[0] + x[1]), s12 = std::sin(x[0] + x[1]);
    const double L1 = b_.L1, L2 = b_.L2;
    const V2 xh(L1 * c1 + L2 * c12, L1 * s1 + L2 * s12);
    const V2 e = xh - r_.target;
    const double wp = r_.w_position, wv = r_.w_velocity;
    const double value = wp * e.squaredNorm() + wv * x.tail<2>().squaredNorm();
    if (!Lx) return value;
    M22 J;
    J << -L1 * s1 - L2 * s12, -L2 * s12, L1 * c1 + L2 * c12, L2 * c12;
    M22 Hx, Hy;  // Hessians of x_h[0], x_h[1] in q
    Hx << -L1 * c1 - L2 * c12, -L2 * c12, -L2 * c12, -L2 * c12;
    Hy << -L1 * s1 - L2 * s12, -L2 * s12, -L2 * s12, -L2 * s12;
    Lx->setZero();
    Lx->head<2>() = 2.0 * wp * J.transpose() * e;
    Lx->tail<2>() = 2.0 * wv * x.tail<2>();
    Lxx->setZero();
    Lxx->topLeftCorner<2, 2>() = 2.0 * wp * (J.transpose() * J + e[0] * Hx + e[1] * Hy);
    (*Lxx)(2, 2) = (*Lxx)(3, 3) = 2.0 * wv;
    return value;
  }

  // Largest relative deviation from the library at (x, u): step value,
  // step Jacobians (AD and closed form), running and terminal cost values and
  // expansions.
  double check(const ArmModel& model, const V4& x, const V6& u) const {
    auto rel = [](const auto& a, const auto& b) {
      return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
    };
    M44 A, Aref;
    M46 B, Bref;
    V4 xn_ref;
    model.dynamics().step_jacobians(x, u, r_.dt, Integrator::RK4, &xn_ref, &Aref, &Bref);
    const V4 xn = step(x, u, &A, &B);
    double worst = std::max({rel(xn, xn_ref), rel(A, Aref), rel(B, Bref)});
    M44 Ac;  // the library's closed form (step_jacobians.hpp)
    M46 Bc;
    const V4 xc = model.step_derivatives(x, u, &Ac, &Bc, nullptr);
    worst = std::max({worst, rel(xc, xn_ref), rel(Ac, A), rel(Bc, B)});
    const Cost<4, 6> c = r_.cost();
    const QuadraticRunningCost<4, 6> q(c);
    CostDerivatives<4, 6> d;
    running_cost_derivatives(model, c, q, x, u, 1, &d, true);
    V4 Lx;
    V6 Lu;
    M44 Lxx;
    Mat<double, 6, 6> Luu;
    Mat<double, 4, 6> Lxu;
    const double l = running(x, u, &Lx, &Lu, &Lxx, &Luu, &Lxu);
    const double l_ref = running_cost(model, c, x, u, 1);
    worst = std::max({worst, std::abs(l - l_ref) / std::max(1.0, std::abs(l_ref)), rel(Lx, d.lx),
                      rel(Lu, d.lu), rel(Lxx, d.lxx), rel(Luu, d.luu),
                      rel(Lxu, Mat<double, 4, 6>(d.lux.transpose()))});
    double h, h_ref;
    V4 hx, hx_ref;
    M44 hxx, hxx_ref;
    terminal_cost_derivatives(model, c, x, &h_ref, &hx_ref, &hxx_ref);
    h = terminal(x, &hx, &hxx);
    worst = std::max({worst, std::abs(h - h_ref) / std::max(1.0, std::abs(h_ref)), rel(hx, hx_ref),
                      rel(hxx, hxx_ref)});
    return worst;
  }

  const ArmReach& reach() const { return r_; }

 private:
  HumanArm::Params p_;
  TwoLinkArm b_;
  HandForceField field_;
  ArmReach r_;
  bool field_on_ = false;
};

}  // namespace impedance_transfer::bench
