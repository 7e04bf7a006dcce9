// Closed-form Jacobians of JointDynamics (dynamics.hpp): the flow
// xdot = f(x, u) with f_x, f_u, and the integrator step x_{t+1} = F(x_t, u_t)
// with A = dF/dx, B = dF/du by the chain rule through the RK4 stages.
//
// The rigid body's part is written out (links.hpp):
//   M(q) a = r,  r = tau - C(q, qdot) qdot - B qdot + tau_ext + J(q)' F_ext(x_h, J qdot),
//   da/dq = M^-1 (dr/dq - dM/dq2 a e2'),  da/dqdot = M^-1 dr/dqdot,
//   da/dm = M^-1 dtau/dm  (m: the command, or the servo position),
// and the torque's Jacobians come from the plant: its closed form
// (torque_and_jacobians<T>: muscle_joint.hpp and the robot arms), else one
// forward-mode pass over the torque alone (2P + S directions).
//
// Everything is templated on the scalar, so that the same code on duals over
// z = (x, u) gives the step's second derivatives F_zz for DDP (one pass of
// NX + NU directions over the first-order code, instead of second-order jets
// through every stage: DiscreteJointModel::step_derivatives, ilqg_models.hpp).
#pragma once

#include <type_traits>
#include <utility>

#include "impedance_transfer/autodiff.hpp"
#include "impedance_transfer/dynamics.hpp"

namespace impedance_transfer {

// Whether a plant has the closed-form torque Jacobians
//   template <class T> Vec<T, P> torque_and_jacobians(q, qdot, u, Mat<T, P, P>* dtau_dq,
//                                                     Mat<T, P, P>* dtau_dqdot,
//                                                     Mat<T, P, S>* dtau_du) const;
template <class Plant, class = void>
struct has_torque_and_jacobians : std::false_type {};
template <class Plant>
struct has_torque_and_jacobians<
    Plant,
    std::void_t<decltype(std::declval<const Plant&>().template torque_and_jacobians<double>(
        std::declval<const Vec<double, Plant::P>&>(), std::declval<const Vec<double, Plant::P>&>(),
        std::declval<const Vec<double, Plant::S>&>(),
        static_cast<Mat<double, Plant::P, Plant::P>*>(nullptr),
        static_cast<Mat<double, Plant::P, Plant::P>*>(nullptr),
        static_cast<Mat<double, Plant::P, Plant::S>*>(nullptr)))>> : std::true_type {};

// tau(q, qdot, m) and its Jacobians on any scalar T.
template <class Plant, class T>
Vec<T, Plant::P> torque_with_jacobians(const Plant& plant, const Vec<T, Plant::P>& q,
                                       const Vec<T, Plant::P>& qdot, const Vec<T, Plant::S>& m,
                                       Mat<T, Plant::P, Plant::P>* tq,
                                       Mat<T, Plant::P, Plant::P>* tv,
                                       Mat<T, Plant::P, Plant::S>* tm) {
  constexpr int P = Plant::P, S = Plant::S, N = 2 * P + S;
  if constexpr (has_torque_and_jacobians<Plant>::value) {
    return plant.template torque_and_jacobians<T>(q, qdot, m, tq, tv, tm);
  } else {
    using D = Dual<T, N>;
    Vec<D, P> qd, vd;
    Vec<D, S> md;
    for (int i = 0; i < P; ++i) {
      qd[i] = D::variable(q[i], i);
      vd[i] = D::variable(qdot[i], P + i);
    }
    for (int k = 0; k < S; ++k) md[k] = D::variable(m[k], 2 * P + k);
    const Vec<D, P> tau = plant.template torque<D>(qd, vd, md);
    Vec<T, P> out;
    for (int i = 0; i < P; ++i) {
      out[i] = tau[i].v;
      for (int j = 0; j < P; ++j) {
        (*tq)(i, j) = tau[i].d[j];
        (*tv)(i, j) = tau[i].d[P + j];
      }
      for (int k = 0; k < S; ++k) (*tm)(i, k) = tau[i].d[2 * P + k];
    }
    return out;
  }
}

// f(x, u) with f_x, f_u (every entry written).
template <class Dyn, class T>
Vec<T, Dyn::NX> flow_with_jacobians(const Dyn& dyn, const Vec<T, Dyn::NX>& x,
                                    const Vec<T, Dyn::NU>& u, Mat<T, Dyn::NX, Dyn::NX>* fx,
                                    Mat<T, Dyn::NX, Dyn::NU>* fu) {
  constexpr int P = Dyn::P, S = Dyn::S, NX = Dyn::NX;
  using Body = typename Dyn::Body;
  const auto& plant = dyn.plant();
  const Body& body = plant.joint();
  const Vec<T, P> q = x.template head<P>();
  const Vec<T, P> v = x.template segment<P>(P);
  const Vec<T, S> m = dyn.template motor_position<T>(x, u);
  Mat<T, P, P> rq, rv;
  Mat<T, P, S> tm;
  Vec<T, P> r = torque_with_jacobians<typename Dyn::Plant, T>(plant, q, v, m, &rq, &rv, &tm);
  r -= body.damping * v;
  for (int j = 0; j < P; ++j) r[j] += dyn.tau_ext()[j];
  rv -= body.damping;
  Vec<T, P> acc;
  Mat<T, P, P> aq, av;
  Mat<T, P, S> am;
  if constexpr (Body::kConstantInertia) {
    const Mat<double, P, P> Mi = body.inertia.inverse();
    acc = Mi * r;
    aq = Mi * rq;
    av = Mi * rv;
    am = Mi * tm;
  } else {
    static_assert(P == 2, "the rigid-body terms are the two-link arm's (links.hpp)");
    // Each angle's sine and cosine once, shared by M, C qdot, x_h and J (links.hpp).
    T s2, c2;
    sin_cos(q[1], &s2, &c2);
    const Mat<T, 2, 2> M = body.template mass_matrix_at<T>(c2);
    const Mat<T, 2, 2> dM = body.template mass_matrix_dq2_at<T>(s2);
    Vec<T, 2> dc_dq2;
    Mat<T, 2, 2> dc_dv;
    r -= body.template coriolis_at<T>(s2, c2, v, &dc_dq2, &dc_dv);
    rq.col(1) -= dc_dq2;
    rv -= dc_dv;
    const HandForceField& field = dyn.force_field();
    if (field.active()) {
      // J' F with F = K_f (x_h - o) + B_f J qdot, and dJ/dq_i from the kinematics.
      T s1, c1, s12, c12;
      sin_cos(q[0], &s1, &c1);
      sin_cos_sum(q[0], q[1], s1, c1, s2, c2, &s12, &c12);
      const Vec<T, 2> xh = body.template hand_at<T>(s1, c1, s12, c12);
      const Mat<T, 2, 2> J = body.template hand_jacobian_at<T>(s1, c1, s12, c12);
      Mat<T, 2, 2> dJ[2];
      Body::template hand_jacobian_derivatives<T>(J, dJ);
      const Vec<T, 2> xdot_h = J * v;
      const Vec<T, 2> F = field.template force<T>(xh, xdot_h);
      r += J.transpose() * F;
      for (int i = 0; i < 2; ++i) {
        const Vec<T, 2> dF = field.stiffness * J.col(i) + field.damping * (dJ[i] * v);
        rq.col(i) += dJ[i].transpose() * F + J.transpose() * dF;
      }
      rv += J.transpose() * (field.damping * J);
    }
    const T det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    Mat<T, 2, 2> Mi;
    Mi(0, 0) = M(1, 1) / det;
    Mi(0, 1) = -M(0, 1) / det;
    Mi(1, 0) = Mi(0, 1);
    Mi(1, 1) = M(0, 0) / det;
    acc = Mi * r;
    aq = Mi * rq;
    aq.col(1) -= Mi * (dM * acc);
    av = Mi * rv;
    am = Mi * tm;
  }
  Vec<T, NX> xdot;
  fx->setZero();
  fu->setZero();
  xdot.template head<P>() = v;
  xdot.template segment<P>(P) = acc;
  for (int i = 0; i < P; ++i) (*fx)(i, P + i) = T(1.0);
  fx->template block<P, P>(P, 0) = aq;
  fx->template block<P, P>(P, P) = av;
  if constexpr (Dyn::kHasServo) {
    const double a = dyn.servo_alpha();
    const Vec<T, S> theta = x.template segment<S>(2 * P);
    const Vec<T, S> thetadot = x.template segment<S>(2 * P + S);
    fx->template block<P, S>(P, 2 * P) = am;
    xdot.template segment<S>(2 * P) = thetadot;
    xdot.template segment<S>(2 * P + S) = (a * a) * (u - theta) - (2.0 * a) * thetadot;
    for (int k = 0; k < S; ++k) {
      (*fx)(2 * P + k, 2 * P + S + k) = T(1.0);
      (*fx)(2 * P + S + k, 2 * P + k) = T(-a * a);
      (*fx)(2 * P + S + k, 2 * P + S + k) = T(-2.0 * a);
      (*fu)(2 * P + S + k, k) = T(a * a);
    }
  } else {
    fu->template block<P, S>(P, 0) = am;
  }
  return xdot;
}

// c + h f_x M, a stage of the RK4 chain rule below. Without servo states
// f_x = [0 I; a_q a_v] over x = (q, qdot) (flow_with_jacobians): the top rows of
// f_x M are M's bottom rows, so only the bottom rows take a product. On doubles
// only: on the duals of DDP's F_zz the dense product measured 5 % faster.
template <class Dyn, class T, int C>
inline Mat<T, Dyn::NX, C> stage_jacobian(const Mat<T, Dyn::NX, C>& c, double h,
                                         const Mat<T, Dyn::NX, Dyn::NX>& fx,
                                         const Mat<T, Dyn::NX, C>& M) {
  constexpr int P = Dyn::P, NX = Dyn::NX;
  if constexpr (!Dyn::kHasServo && NX == 2 * P && std::is_same_v<T, double>) {
    Mat<T, NX, C> out = c;
    out.template topRows<P>() += h * M.template bottomRows<P>();
    out.template bottomRows<P>().noalias() +=
        h * (fx.template block<P, P>(P, 0) * M.template topRows<P>() +
             fx.template block<P, P>(P, P) * M.template bottomRows<P>());
    return out;
  } else {
    return c + h * (fx * M);
  }
}

// One integrator step with A = dF/dx, B = dF/du (zero-order hold on u).
template <class Dyn, class T>
Vec<T, Dyn::NX> step_with_jacobians(const Dyn& dyn, const Vec<T, Dyn::NX>& x,
                                    const Vec<T, Dyn::NU>& u, double dt, Integrator method,
                                    Mat<T, Dyn::NX, Dyn::NX>* A, Mat<T, Dyn::NX, Dyn::NU>* B) {
  constexpr int NX = Dyn::NX, NU = Dyn::NU;
  using MX = Mat<T, NX, NX>;
  using MU = Mat<T, NX, NU>;
  MX fx;
  MU fu;
  const Vec<T, NX> k1 = flow_with_jacobians<Dyn, T>(dyn, x, u, &fx, &fu);
  if (method == Integrator::Euler) {
    *A = dt * fx;
    for (int i = 0; i < NX; ++i) (*A)(i, i) += 1.0;
    *B = dt * fu;
    return x + dt * k1;
  }
  // Stage s at x + c_s h k_{s-1}: dk_s/dz = f_x (dz + c_s h dk_{s-1}/dz) + f_u du/dz.
  const MX K1x = fx;
  const MU K1u = fu;
  const Vec<T, NX> k2 =
      flow_with_jacobians<Dyn, T>(dyn, Vec<T, NX>(x + (0.5 * dt) * k1), u, &fx, &fu);
  const MX K2x = stage_jacobian<Dyn, T, NX>(fx, 0.5 * dt, fx, K1x);
  const MU K2u = stage_jacobian<Dyn, T, NU>(fu, 0.5 * dt, fx, K1u);
  const Vec<T, NX> k3 =
      flow_with_jacobians<Dyn, T>(dyn, Vec<T, NX>(x + (0.5 * dt) * k2), u, &fx, &fu);
  const MX K3x = stage_jacobian<Dyn, T, NX>(fx, 0.5 * dt, fx, K2x);
  const MU K3u = stage_jacobian<Dyn, T, NU>(fu, 0.5 * dt, fx, K2u);
  const Vec<T, NX> k4 = flow_with_jacobians<Dyn, T>(dyn, Vec<T, NX>(x + dt * k3), u, &fx, &fu);
  const MX K4x = stage_jacobian<Dyn, T, NX>(fx, dt, fx, K3x);
  const MU K4u = stage_jacobian<Dyn, T, NU>(fu, dt, fx, K3u);
  const double w = dt / 6.0;
  *A = w * (K1x + 2.0 * K2x + 2.0 * K3x + K4x);
  for (int i = 0; i < NX; ++i) (*A)(i, i) += 1.0;
  *B = w * (K1u + 2.0 * K2u + 2.0 * K3u + K4u);
  return x + w * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace impedance_transfer
