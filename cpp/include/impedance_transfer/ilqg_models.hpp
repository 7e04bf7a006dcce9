// Discrete-time models for the ILQG solver (ilqg.hpp). A model is
//
//   static constexpr int NX, NU, P;
//   template <class T> Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const;
//   template <class T> Vec<T, P> actuator_torque(const Vec<T, NX>&, const Vec<T, NU>&) const;
//   Vec<double, NU> command_lower() const, command_upper() const;
//
// step is templated on the scalar so that forward-mode AD (autodiff.hpp,
// jet2.hpp) gives the exact Jacobians and the second-order terms of DDP. A
// model with closed-form derivatives may also provide
//
//   Vec<double, NX> step_derivatives(x, u, Mat<NX, NX>* A, Mat<NX, NU>* B,
//                                    std::array<Mat<NZ, NZ>, NX>* F_zz) const;  // F_zz may be null
//
// returning step(x, u) beside its derivatives (they share the expensive
// terms), which ILQG then uses instead of AD (StepDerivatives in ilqg.hpp);
// the unit test cpp/tests/test_jet2.cpp checks it against AD.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "impedance_transfer/cost.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/step_derivatives.hpp"
#include "impedance_transfer/step_jacobians.hpp"

namespace impedance_transfer {

// JointDynamics<Plant, servo> discretised with a fixed time step and integrator.
template <class Dyn>
class DiscreteJointModel {
 public:
  static constexpr int NX = Dyn::NX;
  static constexpr int NU = Dyn::NU;
  static constexpr int P = Dyn::P;
  static constexpr int NZ = NX + NU;
  static constexpr bool kHasHand = Dyn::kHasHand;  // task-space cost bases (cost.hpp)
  using Dynamics = Dyn;

  DiscreteJointModel(const Dyn& dyn, double dt, Integrator method)
      : dyn_(dyn), dt_(dt), method_(method) {
    require_positive("dt", dt);
  }

  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return dyn_.template step<T>(x, u, dt_, method_);
  }
  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return dyn_.template actuator_torque<T>(x, u);
  }
  template <class T>
  Vec<T, 2> hand_position(const Vec<T, NX>& x) const {
    return dyn_.template hand_position<T>(x);
  }
  template <class T>
  Vec<T, 2> hand_velocity(const Vec<T, NX>& x) const {
    return dyn_.template hand_velocity<T>(x);
  }
  void hand_kinematics(const Vec<double, NX>& x, Vec<double, 2>* xh, Mat<double, 2, 2>* J,
                       Mat<double, 2, 2> dJ[2]) const {
    dyn_.hand_kinematics(x, xh, J, dJ);
  }
  Vec<double, NU> command_lower() const { return dyn_.plant().command_box().lower; }
  Vec<double, NU> command_upper() const { return dyn_.plant().command_box().upper; }

  // The arms' step with its closed-form A, B (step_jacobians.hpp), and F_zz
  // where asked: the same code on duals over z = (x, u), whose derivative parts
  // are the rows of d[A B]/dz (half of second-order jets' work on the arms).
  // The one-joint models keep forward-mode AD (StepDerivatives): with two
  // states and at most six commands it costs as little (bench/README.md).
  template <class Dy = Dyn, std::enable_if_t<!Dy::Body::kConstantInertia, int> = 0>
  Vec<double, NX> step_derivatives(const Vec<double, NX>& x, const Vec<double, NU>& u,
                                   Mat<double, NX, NX>* A, Mat<double, NX, NU>* B,
                                   std::array<Mat<double, NZ, NZ>, NX>* Fzz) const {
    if (!Fzz) return step_with_jacobians<Dyn, double>(dyn_, x, u, dt_, method_, A, B);
    using D = Dual<double, NZ>;
    Vec<D, NX> xd;
    Vec<D, NU> ud;
    seed_state_command<D>(x, u, &xd, &ud);
    Mat<D, NX, NX> Ad;
    Mat<D, NX, NU> Bd;
    const Vec<D, NX> y = step_with_jacobians<Dyn, D>(dyn_, xd, ud, dt_, method_, &Ad, &Bd);
    Vec<double, NX> value;
    for (int i = 0; i < NX; ++i) {
      value[i] = y[i].v;
      auto& H = (*Fzz)[i];
      for (int j = 0; j < NX; ++j) {
        (*A)(i, j) = Ad(i, j).v;
        for (int b = 0; b < NZ; ++b) H(j, b) = Ad(i, j).d[b];
      }
      for (int k = 0; k < NU; ++k) {
        (*B)(i, k) = Bd(i, k).v;
        for (int b = 0; b < NZ; ++b) H(NX + k, b) = Bd(i, k).d[b];
      }
      H = (0.5 * (H + H.transpose())).eval();  // equal up to rounding
    }
    return value;
  }
  // On the arms A, B cost about two steps, F_zz tens: the line search expands
  // its full-step trial only without F_zz (ilqg.hpp).
  static constexpr bool kCheapStepDerivatives = !Dyn::Body::kConstantInertia;
  static constexpr bool kCheapSecondDerivatives = false;
  double dt() const { return dt_; }
  const Dyn& dynamics() const { return dyn_; }

 private:
  Dyn dyn_;
  double dt_;
  Integrator method_;
};

// The "VSA pendulum" benchmark problem (bench/ilqg.cpp): x = (q, qdot),
// u = (u1 equilibrium, u2 added stiffness),
//   I qddot = -m g l sin q - b qdot + (1 + u2)(u1 - q),   explicit Euler.
struct VsaPendulum {
  static constexpr int NX = 2;
  static constexpr int NU = 2;
  static constexpr int P = 1;

  double gravity_torque = 4.905;  // m g l [N m]
  double damping = 0.1;           // b [N m s/rad]
  double inertia = 1.0;           // I [kg m^2]
  double base_stiffness = 1.0;    // k0 in (k0 + u2)(u1 - q) [N m/rad]
  double dt = 0.01;               // [s]
  Vec<double, 2> lower = Vec<double, 2>(-2.0, 0.0);
  Vec<double, 2> upper = Vec<double, 2>(2.0, 5.0);

  void validate() const {
    require_finite("gravity_torque", gravity_torque);
    require_nonnegative("damping", damping);
    require_positive("inertia", inertia);
    require_finite("base_stiffness", base_stiffness);
    require_positive("dt", dt);
    CommandBox<2> box{lower, upper};
    box.validate();
  }

  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    Vec<T, P> tau;
    tau[0] = (base_stiffness + u[1]) * (u[0] - x[0]);
    return tau;
  }
  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    using std::sin;
    return step_with_sin<T>(x, u, sin(x[0]));
  }
  Vec<double, NU> command_lower() const { return lower; }
  Vec<double, NU> command_upper() const { return upper; }

  // Closed-form derivatives of step, z = (q, qdot, u1, u2), c = dt / I:
  //   A = [1, dt; -c (m g l cos q + k0 + u2), 1 - c b],  B = [0, 0; c (k0 + u2), c (u1 - q)],
  //   F_zz[0] = 0; F_zz[1]: (q, q) = c m g l sin q, (q, u2) = -c, (u1, u2) = c.
  // Returns step(x, u), evaluated with the same sin q.
  Vec<double, NX> step_derivatives(const Vec<double, NX>& x, const Vec<double, NU>& u,
                                   Mat<double, NX, NX>* A, Mat<double, NX, NU>* B,
                                   std::array<Mat<double, NX + NU, NX + NU>, NX>* Fzz) const {
    const double c = dt / inertia, k = base_stiffness + u[1];
    double sin_q, cos_q;
#if defined(__GLIBC__)
    ::sincos(x[0], &sin_q, &cos_q);  // one call for both (GNU libm)
#else
    sin_q = std::sin(x[0]);
    cos_q = std::cos(x[0]);
#endif
    *A << 1.0, dt, -c * (gravity_torque * cos_q + k), 1.0 - c * damping;
    *B << 0.0, 0.0, c * k, c * (u[0] - x[0]);
    if (Fzz) {
      (*Fzz)[0].setZero();
      auto& H = (*Fzz)[1];
      H.setZero();
      H(0, 0) = c * gravity_torque * sin_q;
      H(0, 3) = H(3, 0) = -c;
      H(2, 3) = H(3, 2) = c;
    }
    return step_with_sin<double>(x, u, sin_q);
  }

 private:
  // The Euler step given sin q (step computes it, step_derivatives shares it).
  template <class T>
  Vec<T, NX> step_with_sin(const Vec<T, NX>& x, const Vec<T, NU>& u, const T& sin_q) const {
    const T qddot =
        (-gravity_torque * sin_q - damping * x[1] + actuator_torque<T>(x, u)[0]) / inertia;
    Vec<T, NX> xn;
    xn[0] = x[0] + dt * x[1];
    xn[1] = x[1] + dt * qddot;
    return xn;
  }
};

// The same model with its closed-form derivatives hidden, so that ILQG
// differentiates its step by AD: for checking a closed form and for
// benchmarking what AD costs (bench/ilqg.cpp).
template <class Base>
class AutodiffOnly {
 public:
  static constexpr int NX = Base::NX;
  static constexpr int NU = Base::NU;
  static constexpr int P = Base::P;

  explicit AutodiffOnly(const Base& base) : base_(base) {}

  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return base_.template step<T>(x, u);
  }
  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return base_.template actuator_torque<T>(x, u);
  }
  Vec<double, NU> command_lower() const { return base_.command_lower(); }
  Vec<double, NU> command_upper() const { return base_.command_upper(); }

 private:
  Base base_;
};

// A model whose state also carries the previous command, x' = (x, u_{t-1}),
// so that command-rate costs ((u_t - u_{t-1}) / dt)^2 stay Markov.
//
// The step (x, u_{t-1}), u -> (F(x, u), u) is the base step plus a copy of u,
// so its derivatives are the base model's embedded (step_derivatives): the
// jets run over the base's NX + NU variables, not NX + 2 NU, and the costs
// differentiate the base's torque and hand kinematics (CostModel, cost.hpp).
template <class Base>
class WithPreviousCommand {
 public:
  static constexpr int NXB = Base::NX;
  static constexpr int NU = Base::NU;
  static constexpr int NX = NXB + NU;
  static constexpr int P = Base::P;
  static constexpr int kPreviousCommandOffset = NXB;
  static constexpr bool kHasHand = model_has_hand<Base>::value;
  static constexpr bool kCheapStepDerivatives = cheap_step_derivatives<Base>::value;
  static constexpr bool kCheapSecondDerivatives = cheap_second_derivatives<Base>::value;
  using CostModel = Base;  // the costs read the leading NXB states only

  explicit WithPreviousCommand(const Base& base) : base_(base) {}

  // A' = [A 0; 0 0], B' = [B; I], F'_zz[i] = F_zz[i] of the base on the rows and
  // columns of (x, u) for i < NXB and zero for the copied command (linear).
  Vec<double, NX> step_derivatives(const Vec<double, NX>& x, const Vec<double, NU>& u,
                                   Mat<double, NX, NX>* A, Mat<double, NX, NU>* B,
                                   std::array<Mat<double, NX + NU, NX + NU>, NX>* Fzz) const {
    using SD = StepDerivatives<Base>;
    const Vec<double, NXB> xb = x.template head<NXB>();
    Mat<double, NXB, NXB> Ab;
    Mat<double, NXB, NU> Bb;
    Vec<double, NX> xn;
    if (Fzz) {
      typename SD::Hessians Hb;
      xn.template head<NXB>() = SD::second(base_, xb, u, &Ab, &Bb, &Hb);
      constexpr int NZB = NXB + NU;
      // Base variable a (x_b then u) is augmented variable a, or a + NU for u.
      auto at = [](int a) { return a < NXB ? a : a + NU; };
      for (int i = 0; i < NX; ++i) (*Fzz)[i].setZero();
      for (int i = 0; i < NXB; ++i)
        for (int a = 0; a < NZB; ++a)
          for (int b = 0; b < NZB; ++b) (*Fzz)[i](at(a), at(b)) = Hb[i](a, b);
    } else {
      xn.template head<NXB>() = SD::first(base_, xb, u, &Ab, &Bb);
    }
    A->setZero();
    A->template topLeftCorner<NXB, NXB>() = Ab;
    B->template topRows<NXB>() = Bb;
    B->template bottomRows<NU>().setIdentity();
    xn.template tail<NU>() = u;
    return xn;
  }

  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    Vec<T, NX> xn;
    xn.template head<NXB>() = base_.template step<T>(Vec<T, NXB>(x.template head<NXB>()), u);
    xn.template tail<NU>() = u;
    return xn;
  }
  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    return base_.template actuator_torque<T>(Vec<T, NXB>(x.template head<NXB>()), u);
  }
  template <class T>
  Vec<T, 2> hand_position(const Vec<T, NX>& x) const {
    return base_.template hand_position<T>(Vec<T, NXB>(x.template head<NXB>()));
  }
  template <class T>
  Vec<T, 2> hand_velocity(const Vec<T, NX>& x) const {
    return base_.template hand_velocity<T>(Vec<T, NXB>(x.template head<NXB>()));
  }
  Vec<double, NU> command_lower() const { return base_.command_lower(); }
  Vec<double, NU> command_upper() const { return base_.command_upper(); }
  const Base& base() const { return base_; }

 private:
  Base base_;
};

}  // namespace impedance_transfer
