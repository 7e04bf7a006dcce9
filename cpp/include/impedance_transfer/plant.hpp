// The plant contract that every algorithm uses.
//
// A plant is an immutable model (parameters only) of a variable impedance
// actuator with P joints and S commands. It provides
//
//   static constexpr int P, S;
//   template <class T> Vec<T, P> torque(q, qdot, u) const;  // tau(q, qdot, u)
//   const CommandBox<S>& command_box() const;               // admissible u
//   const Body& joint() const;        // JointInertia<P> (I, b of eq. 25) or TwoLinkArm (links.hpp)
//   Vec<double, P> equilibrium_guess(u) const;              // Newton start
//
// and the registry declarations of plant_description.hpp (name, role,
// commands, parameter fields).
//
// The torque is templated on the scalar type so that exact first and second
// derivatives come from forward-mode automatic differentiation (autodiff.hpp).
// Sign convention (docs/models.md): tau is the torque the actuator applies to the
// joint, stiffness K = -d tau / d q is positive, q0 solves tau(q0, 0, u) = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>  // closed-form determinant() and inverse() of the 2 x 2 and smaller matrices

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "impedance_transfer/autodiff.hpp"
#include "impedance_transfer/plant_description.hpp"
#include "impedance_transfer/small_linalg.hpp"

namespace impedance_transfer {

template <class T, int R>
using Vec = Eigen::Matrix<T, R, 1>;
template <class T, int R, int C>
using Mat = Eigen::Matrix<T, R, C>;

// Plants with closed-form equilibrium and stiffness (for tests and calibration).
template <class Plant, class = void>
struct has_closed_forms : std::false_type {};
template <class Plant>
struct has_closed_forms<Plant,
                        std::void_t<decltype(std::declval<const Plant&>().closed_form_equilibrium(
                                        std::declval<const Vec<double, Plant::S>&>())),
                                    decltype(std::declval<const Plant&>().closed_form_stiffness(
                                        std::declval<const Vec<double, Plant::S>&>()))>>
    : std::true_type {};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;  // one degree [rad]

// Thrown for invalid user input (bad parameters, shapes, NaN); bound to
// Python's ValueError.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

inline std::string format_value(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Parameter validation helpers: every message names the parameter and value.
inline void require_finite(const char* name, double v) {
  if (!std::isfinite(v))
    throw InvalidArgument(std::string(name) + " must be finite, got " + format_value(v));
}
inline void require_positive(const char* name, double v) {
  require_finite(name, v);
  if (!(v > 0)) throw InvalidArgument(std::string(name) + " must be > 0, got " + format_value(v));
}
inline void require_nonnegative(const char* name, double v) {
  require_finite(name, v);
  if (!(v >= 0)) throw InvalidArgument(std::string(name) + " must be >= 0, got " + format_value(v));
}

// Admissible command box lower <= u <= upper (element-wise).
template <int S>
struct CommandBox {
  Vec<double, S> lower;
  Vec<double, S> upper;

  void validate() const {
    for (int i = 0; i < S; ++i) {
      const std::string lo = "command_lower[" + std::to_string(i) + "]";
      const std::string hi = "command_upper[" + std::to_string(i) + "]";
      require_finite(lo.c_str(), lower[i]);
      require_finite(hi.c_str(), upper[i]);
      if (!(upper[i] > lower[i]))
        throw InvalidArgument("empty command box: " + hi + " = " + format_value(upper[i]) +
                              " must be > " + lo + " = " + format_value(lower[i]));
    }
  }
  bool contains(const Vec<double, S>& u, double tol = 1e-12) const {
    return ((u - lower).array() >= -tol).all() && ((upper - u).array() >= -tol).all();
  }
  Vec<double, S> clamp(const Vec<double, S>& u) const { return u.cwiseMax(lower).cwiseMin(upper); }
  // Commands normalised by the box: 0 at lower, 1 at upper (Sec. IV-A, direct route).
  Vec<double, S> normalise(const Vec<double, S>& u) const {
    return (u - lower).cwiseQuotient(upper - lower);
  }
  Vec<double, S> denormalise(const Vec<double, S>& u_hat) const {
    return lower + u_hat.cwiseProduct(upper - lower);
  }
};

// Rigid link dynamics of eq. (25): I qddot + b qdot = tau + tau_ext.
template <int P>
struct JointInertia {
  static constexpr int kJoints = P;
  static constexpr bool kConstantInertia = true;
  static constexpr bool kHasKinematics = false;
  Mat<double, P, P> inertia = Mat<double, P, P>::Identity() * 4.5e-3;  // I [kg m^2]
  Mat<double, P, P> damping = Mat<double, P, P>::Identity() * 5e-3;    // b [N m s/rad]

  void validate() const {
    for (int i = 0; i < P; ++i)
      for (int j = 0; j < P; ++j) {
        require_finite("inertia", inertia(i, j));
        require_finite("damping", damping(i, j));
      }
    // Inertia must be symmetric positive definite, damping positive semidefinite.
    const double inertia_min = SymmetricEigen<P>::smallest(inertia);
    if (!(inertia_min > 0))
      throw InvalidArgument("inertia must be positive definite, smallest eigenvalue " +
                            format_value(inertia_min));
    const double damping_min = SymmetricEigen<P>::smallest(damping);
    if (!(damping_min >= 0))
      throw InvalidArgument("damping must be positive semidefinite, smallest eigenvalue " +
                            format_value(damping_min));
  }
};

// Exact derivatives of the torque at one point.
// Second derivatives are stored as vec() of d(dtau/dq) (column-major, P*P
// rows), one column per differentiation variable, which is the layout the
// stiffness Jacobian J_k = d vec(K) / du needs.
template <int P, int S>
struct TorqueDerivatives {
  Vec<double, P> tau;
  Mat<double, P, P> dtau_dq;
  Mat<double, P, P> dtau_dqdot;
  Mat<double, P, S> dtau_du;
  Mat<double, P * P, P> d2tau_dq2;      // column l: vec(d (dtau/dq) / d q_l)
  Mat<double, P * P, P> d2tau_dqdqdot;  // column l: vec(d (dtau/dq) / d qdot_l)
  Mat<double, P * P, S> d2tau_dqdu;     // column k: vec(d (dtau/dq) / d u_k)
};

// Torque value and first derivatives only (the dynamics need no more).
template <int P, int S>
struct TorqueJacobians {
  Vec<double, P> tau;
  Mat<double, P, P> dtau_dq;
  Mat<double, P, P> dtau_dqdot;
  Mat<double, P, S> dtau_du;
};

template <class Plant>
using TorqueDerivativesOf = TorqueDerivatives<Plant::P, Plant::S>;
template <class Plant>
using TorqueJacobiansOf = TorqueJacobians<Plant::P, Plant::S>;

// Seeds a state x and a command u as the AD variables z = (x, u): x_i is
// direction i, u_k direction NX + k (T: Dual<double, NZ> or Jet2<NZ>, NZ >= NX + NU).
template <class T, int NX, int NU>
void seed_state_command(const Vec<double, NX>& x, const Vec<double, NU>& u, Vec<T, NX>* xd,
                        Vec<T, NU>* ud) {
  for (int i = 0; i < NX; ++i) (*xd)[i] = T::variable(x[i], i);
  for (int k = 0; k < NU; ++k) (*ud)[k] = T::variable(u[k], NX + k);
}

// First derivatives by one forward-mode pass over z = (q, qdot, u).
template <class Plant>
TorqueJacobiansOf<Plant> torque_jacobians(const Plant& plant, const Vec<double, Plant::P>& q,
                                          const Vec<double, Plant::P>& qdot,
                                          const Vec<double, Plant::S>& u) {
  constexpr int P = Plant::P, S = Plant::S, N = 2 * P + S;
  using D = Dual<double, N>;
  Vec<D, P> qd, qdotd;
  Vec<D, S> ud;
  for (int i = 0; i < P; ++i) {
    qd[i] = D::variable(q[i], i);
    qdotd[i] = D::variable(qdot[i], P + i);
  }
  for (int k = 0; k < S; ++k) ud[k] = D::variable(u[k], 2 * P + k);
  const Vec<D, P> tau = plant.template torque<D>(qd, qdotd, ud);
  TorqueJacobiansOf<Plant> r;
  for (int i = 0; i < P; ++i) {
    r.tau[i] = tau[i].v;
    for (int j = 0; j < P; ++j) {
      r.dtau_dq(i, j) = tau[i].d[j];
      r.dtau_dqdot(i, j) = tau[i].d[P + j];
    }
    for (int k = 0; k < S; ++k) r.dtau_du(i, k) = tau[i].d[2 * P + k];
  }
  return r;
}

// Torque and d tau / d q only (P directions): what Newton and K need.
template <int P>
struct TorqueSlope {
  Vec<double, P> tau;
  Mat<double, P, P> dtau_dq;
};
template <class Plant>
TorqueSlope<Plant::P> torque_slope(const Plant& plant, const Vec<double, Plant::P>& q,
                                   const Vec<double, Plant::P>& qdot,
                                   const Vec<double, Plant::S>& u) {
  constexpr int P = Plant::P, S = Plant::S;
  using D = Dual<double, P>;
  Vec<D, P> qd, qdotd;
  Vec<D, S> ud;
  for (int i = 0; i < P; ++i) {
    qd[i] = D::variable(q[i], i);
    qdotd[i] = D(qdot[i]);
  }
  for (int k = 0; k < S; ++k) ud[k] = D(u[k]);
  const Vec<D, P> tau = plant.template torque<D>(qd, qdotd, ud);
  TorqueSlope<P> r;
  for (int i = 0; i < P; ++i) {
    r.tau[i] = tau[i].v;
    for (int j = 0; j < P; ++j) r.dtau_dq(i, j) = tau[i].d[j];
  }
  return r;
}

// Value, first and the mixed second derivatives, by one nested pass:
// inner duals over q (P directions), outer duals over z = (q, qdot, u).
template <class Plant>
TorqueDerivativesOf<Plant> torque_derivatives_ad(const Plant& plant, const Vec<double, Plant::P>& q,
                                                 const Vec<double, Plant::P>& qdot,
                                                 const Vec<double, Plant::S>& u) {
  constexpr int P = Plant::P, S = Plant::S, N = 2 * P + S;
  using Di = Dual<double, P>;
  using D = Dual<Di, N>;
  Vec<D, P> qd, qdotd;
  Vec<D, S> ud;
  for (int i = 0; i < P; ++i) {
    qd[i] = D::variable(Di::variable(q[i], i), i);
    qdotd[i] = D::variable(Di(qdot[i]), P + i);
  }
  for (int k = 0; k < S; ++k) ud[k] = D::variable(Di(u[k]), 2 * P + k);
  const Vec<D, P> tau = plant.template torque<D>(qd, qdotd, ud);
  TorqueDerivativesOf<Plant> r;
  for (int i = 0; i < P; ++i) {
    r.tau[i] = tau[i].v.v;
    for (int j = 0; j < P; ++j) {
      r.dtau_dq(i, j) = tau[i].d[j].v;
      r.dtau_dqdot(i, j) = tau[i].d[P + j].v;
      // d/dz_l of (dtau_i/dq_j) lives in tau[i].d[l].d[j].
      for (int l = 0; l < P; ++l) {
        r.d2tau_dq2(i + P * j, l) = tau[i].d[l].d[j];
        r.d2tau_dqdqdot(i + P * j, l) = tau[i].d[P + l].d[j];
      }
      for (int k = 0; k < S; ++k) r.d2tau_dqdu(i + P * j, k) = tau[i].d[2 * P + k].d[j];
    }
    for (int k = 0; k < S; ++k) r.dtau_du(i, k) = tau[i].d[2 * P + k].v;
  }
  return r;
}

// A plant may supply these derivatives in closed form,
//   TorqueDerivatives<P, S> torque_derivatives(q, qdot, u) const;
// then every algorithm uses it (cpp/tests/test_core.cpp checks it against the
// nested duals above). The nested pass costs 2P + S outer directions of
// P-direction duals; a closed form is worth it where the impedance runs in a
// control loop with many commands.
template <class Plant, class = void>
struct has_closed_torque_derivatives : std::false_type {};
template <class Plant>
struct has_closed_torque_derivatives<
    Plant,
    std::void_t<decltype(std::declval<const Plant&>().torque_derivatives(
        std::declval<const Vec<double, Plant::P>&>(), std::declval<const Vec<double, Plant::P>&>(),
        std::declval<const Vec<double, Plant::S>&>()))>> : std::true_type {};

template <class Plant>
TorqueDerivativesOf<Plant> torque_derivatives(const Plant& plant, const Vec<double, Plant::P>& q,
                                              const Vec<double, Plant::P>& qdot,
                                              const Vec<double, Plant::S>& u) {
  if constexpr (has_closed_torque_derivatives<Plant>::value)
    return plant.torque_derivatives(q, qdot, u);
  else
    return torque_derivatives_ad(plant, q, qdot, u);
}

// Plain double evaluation.
template <class Plant>
Vec<double, Plant::P> torque(const Plant& plant, const Vec<double, Plant::P>& q,
                             const Vec<double, Plant::P>& qdot, const Vec<double, Plant::S>& u) {
  return plant.template torque<double>(q, qdot, u);
}

}  // namespace impedance_transfer
