// State-space joint dynamics xdot = f(x, u) (eqs. 25, 30) and integrators
// with exact discrete-time Jacobians.
//
//   x = (q, qdot)                      without servo lag,
//   x = (q, qdot, theta, thetadot)     with the second-order servo model
//        thetaddot = alpha^2 (u - theta) - 2 alpha thetadot  (docs/models.md),
//   I qddot + b qdot = tau(q, qdot, theta or u) + tau_ext
// for constant-inertia joints, and for a two-link arm (links.hpp)
//   M(q) qddot + C(q, qdot) qdot + B qdot = tau + tau_ext + J(q)' F_ext(x, xdot)
// with an optional hand force field F_ext.
#pragma once

#include <type_traits>
#include <utility>

#include "impedance_transfer/links.hpp"
#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

enum class Integrator { Euler = 0, RK4 = 1 };

// Upper bound of the servo bandwidth alpha [1/s] (a 1.6 kHz servo): beyond it
// alpha^2 overflows the stiff servo states at any usable time step.
inline constexpr double kMaxServoAlpha = 1e4;

template <class Plant_, bool kServo = false>
class JointDynamics {
 public:
  using Plant = Plant_;
  static constexpr int P = Plant::P;
  static constexpr int S = Plant::S;
  static constexpr bool kHasServo = kServo;
  static constexpr int NX = 2 * P + (kServo ? 2 * S : 0);
  static constexpr int NU = S;
  using StateVec = Vec<double, NX>;
  using ControlVec = Vec<double, NU>;
  using Body = std::decay_t<decltype(std::declval<const Plant&>().joint())>;
  static constexpr bool kHasHand = Body::kHasKinematics;

  explicit JointDynamics(const Plant& plant, double servo_alpha = 25.0)
      : plant_(plant), servo_alpha_(servo_alpha) {
    if (kServo) {
      require_positive("servo_alpha", servo_alpha);
      if (!(servo_alpha <= kMaxServoAlpha))
        throw InvalidArgument("servo_alpha must be <= " + format_value(kMaxServoAlpha) +
                              " 1/s, got " + format_value(servo_alpha));
    }
    if constexpr (Body::kConstantInertia) inertia_inv_ = plant.joint().inertia.inverse();
    tau_ext_.setZero();
  }

  const Plant& plant() const { return plant_; }
  double servo_alpha() const { return servo_alpha_; }
  const Vec<double, P>& tau_ext() const { return tau_ext_; }
  void set_tau_ext(const Vec<double, P>& tau_ext) { tau_ext_ = tau_ext; }
  // Hand force field F_ext(x, xdot) (arms only).
  const HandForceField& force_field() const { return field_; }
  void set_force_field(const HandForceField& field) {
    static_assert(kHasHand, "a hand force field needs a body with kinematics (TwoLinkArm)");
    field.validate();
    field_ = field;
  }

  // Hand position and velocity along the state (arms only).
  template <class T>
  Vec<T, 2> hand_position(const Vec<T, NX>& x) const {
    static_assert(kHasHand, "hand_position needs a body with kinematics (TwoLinkArm)");
    return plant_.joint().template hand<T>(Vec<T, 2>(x.template head<2>()));
  }
  // x_h, J = dx_h/dq and dJ/dq_i at the state's angles, in closed form (links.hpp):
  // what the task-space cost bases' expansion needs, without jets (cost.hpp).
  void hand_kinematics(const Vec<double, NX>& x, Vec<double, 2>* xh, Mat<double, 2, 2>* J,
                       Mat<double, 2, 2> dJ[2]) const {
    static_assert(kHasHand, "hand_kinematics needs a body with kinematics (TwoLinkArm)");
    double s1, c1, s12, c12;
    sin_cos(x[0], &s1, &c1);
    sin_cos(x[0] + x[1], &s12, &c12);
    const Body& body = plant_.joint();
    *xh = body.template hand_at<double>(s1, c1, s12, c12);
    *J = body.template hand_jacobian_at<double>(s1, c1, s12, c12);
    Body::template hand_jacobian_derivatives<double>(*J, dJ);
  }
  template <class T>
  Vec<T, 2> hand_velocity(const Vec<T, NX>& x) const {
    static_assert(kHasHand, "hand_velocity needs a body with kinematics (TwoLinkArm)");
    return plant_.joint().template hand_velocity<T>(Vec<T, 2>(x.template head<2>()),
                                                    Vec<T, 2>(x.template segment<2>(2)));
  }

  // The command that reaches the actuator: the servo position with lag, else u.
  template <class T>
  Vec<T, S> motor_position(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    if constexpr (kServo) {
      (void)u;
      return x.template segment<S>(2 * P);
    } else {
      (void)x;
      return u;
    }
  }

  // Actuator torque along the state (what the effort cost of eq. 33 integrates).
  template <class T>
  Vec<T, P> actuator_torque(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    const Vec<T, P> q = x.template head<P>();
    const Vec<T, P> qdot = x.template segment<P>(P);
    return plant_.template torque<T>(q, qdot, motor_position<T>(x, u));
  }

  // xdot = f(x, u), eq. (30).
  template <class T>
  Vec<T, NX> f(const Vec<T, NX>& x, const Vec<T, NU>& u) const {
    const Vec<T, P> qdot = x.template segment<P>(P);
    const Vec<T, P> tau = actuator_torque<T>(x, u);
    // Constant matrices times jets as mixed double x T products (the number
    // types' ScalarBinaryOpTraits): a cast would multiply full jets whose
    // derivative parts are zero.
    Vec<T, P> rhs = tau - plant_.joint().damping * qdot;
    for (int j = 0; j < P; ++j) rhs[j] += tau_ext_[j];
    Vec<T, NX> xdot;
    xdot.template head<P>() = qdot;
    if constexpr (Body::kConstantInertia) {
      xdot.template segment<P>(P) = inertia_inv_ * rhs;
    } else {
      const Body& body = plant_.joint();
      // Each angle's sine and cosine once, shared by M, C qdot, x_h and J (links.hpp).
      T s2, c2;
      sin_cos(T(x[1]), &s2, &c2);
      rhs -= body.template coriolis_at<T>(s2, qdot);
      if (field_.active()) {
        T s1, c1, s12, c12;
        sin_cos(T(x[0]), &s1, &c1);
        sin_cos_sum(T(x[0]), T(x[1]), s1, c1, s2, c2, &s12, &c12);
        const Mat<T, 2, 2> J = body.template hand_jacobian_at<T>(s1, c1, s12, c12);
        const Vec<T, 2> F =
            field_.force<T>(body.template hand_at<T>(s1, c1, s12, c12), Vec<T, 2>(J * qdot));
        rhs += J.transpose() * F;
      }
      xdot.template segment<P>(P) = solve_2x2<T>(body.template mass_matrix_at<T>(c2), rhs);
    }
    if constexpr (kServo) {
      const Vec<T, S> theta = x.template segment<S>(2 * P);
      const Vec<T, S> thetadot = x.template segment<S>(2 * P + S);
      const double a = servo_alpha_;
      xdot.template segment<S>(2 * P) = thetadot;
      xdot.template segment<S>(2 * P + S) = (a * a) * (u - theta) - (2.0 * a) * thetadot;
    }
    return xdot;
  }

  // One integrator step x_{t+1} = F(x_t, u_t) (zero-order hold on u).
  template <class T>
  Vec<T, NX> step(const Vec<T, NX>& x, const Vec<T, NU>& u, double dt, Integrator method) const {
    if (method == Integrator::Euler) return x + dt * f<T>(x, u);
    const Vec<T, NX> k1 = f<T>(x, u);
    const Vec<T, NX> k2 = f<T>(Vec<T, NX>(x + (0.5 * dt) * k1), u);
    const Vec<T, NX> k3 = f<T>(Vec<T, NX>(x + (0.5 * dt) * k2), u);
    const Vec<T, NX> k4 = f<T>(Vec<T, NX>(x + dt * k3), u);
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  // Exact continuous-time Jacobians fx = df/dx, fu = df/du.
  void f_jacobians(const StateVec& x, const ControlVec& u, StateVec* xdot, Mat<double, NX, NX>* fx,
                   Mat<double, NX, NU>* fu) const {
    jacobians_of([&](const auto& xd, const auto& ud) { return f(xd, ud); }, x, u, xdot, fx, fu);
  }

  // Exact discrete-time Jacobians A = dx_{t+1}/dx_t, B = dx_{t+1}/du_t of the
  // integrator step (forward-mode AD through all RK4 stages).
  void step_jacobians(const StateVec& x, const ControlVec& u, double dt, Integrator method,
                      StateVec* x_next, Mat<double, NX, NX>* A, Mat<double, NX, NU>* B) const {
    jacobians_of([&](const auto& xd, const auto& ud) { return step(xd, ud, dt, method); }, x, u,
                 x_next, A, B);
  }

 private:
  template <class F>
  static void jacobians_of(F&& fun, const StateVec& x, const ControlVec& u, StateVec* value,
                           Mat<double, NX, NX>* jx, Mat<double, NX, NU>* ju) {
    using D = Dual<double, NX + NU>;
    Vec<D, NX> xd;
    Vec<D, NU> ud;
    seed_state_command<D>(x, u, &xd, &ud);
    const Vec<D, NX> y = fun(xd, ud);
    for (int i = 0; i < NX; ++i) {
      if (value) (*value)[i] = y[i].v;
      if (jx)
        for (int j = 0; j < NX; ++j) (*jx)(i, j) = y[i].d[j];
      if (ju)
        for (int k = 0; k < NU; ++k) (*ju)(i, k) = y[i].d[NX + k];
    }
  }

  Plant plant_;
  double servo_alpha_;
  Mat<double, P, P> inertia_inv_ = Mat<double, P, P>::Zero();  // constant-inertia joints
  Vec<double, P> tau_ext_;
  HandForceField field_;
};

}  // namespace impedance_transfer
