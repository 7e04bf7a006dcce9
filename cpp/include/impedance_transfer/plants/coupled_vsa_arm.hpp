// A coupled variable-stiffness arm of our own design (no public robot model of
// this kind was found, docs/arm.md): six elastic units act along the human arm's
// six muscle lines (the moment arms A of HumanArm, with a bi-articular pair), so
// that the joint stiffness K_q = A' diag(k_i) A has off-diagonal terms and a full
// vech K is realisable. Unit i is a motor of drum radius rho winding a cable
// through an exponential (qbmove-style) elastic element:
//   s_i = rho theta_i - A_i (q - q_c),   F_i = (kappa / a) (exp(a s_i) - 1),
//   tau = A' F,                          K_q = A' diag(kappa exp(a s_i)) A,
// with theta_i in [0, theta_max] the motor command and q_c the posture where the
// relaxed units are unstretched. Co-activating an antagonistic pair stiffens
// without moving; reciprocal activation moves the equilibrium. The commands have
// the human's structure (one per muscle line, in HumanArm's order), so direct
// imitation maps each normalised activation to the normalised motor command.
// Calibration (impedance_transfer.studies.arm.calibration): kappa = k0 of the
// human arm (equal stiffness matrices when relaxed) and a rho theta_max = ln 3,
// the human's stiffness gain (k0 + g_k) / k0 at full co-contraction.
#pragma once

#include <cmath>

#include "impedance_transfer/links.hpp"
#include "impedance_transfer/plants/maccepa_arm.hpp"
#include "impedance_transfer/plants/muscle_joint.hpp"

namespace impedance_transfer {

class CoupledVsaArm {
 public:
  static constexpr int P = 2;
  static constexpr int S = 6;
  static constexpr const char* kName = "coupled_vsa_arm";
  static constexpr const char* kClassName = "CoupledVsaArm";
  static constexpr const char* kSummary =
      "Two-link arm with six exponential elastic units along the human's muscle lines "
      "(bi-articular pair): full joint stiffness";
  static constexpr PlantRole kRole = PlantRole::Robot;
  static constexpr bool kHasServo = true;

  struct Params {
    Mat<double, 6, 2> A = HumanArm::default_moment_arms();  // unit moment arms [m]
    double kappa = 810.8;                                   // unit stiffness when unstretched [N/m]
    double a = 34.970;                                      // exponential coefficient [1/m]
    double rho = 0.01;                                      // motor drum radius [m]
    double theta_max = 3.141592653589793;           // motor commands in [0, theta_max] [rad]
    Vec<double, 2> q_c = HumanArm::rest_posture();  // posture of unstretched units [rad]
    TwoLinkArm joint = MaccepaArm::robot_links();
  };

  static std::vector<SignalInfo> commands() {
    return {{"theta_sf", "rad", "shoulder flexor unit motor"},
            {"theta_se", "rad", "shoulder extensor unit motor"},
            {"theta_ef", "rad", "elbow flexor unit motor"},
            {"theta_ee", "rad", "elbow extensor unit motor"},
            {"theta_bf", "rad", "bi-articular flexor unit motor"},
            {"theta_be", "rad", "bi-articular extensor unit motor"}};
  }
  static constexpr auto param_fields() {
    return std::make_tuple(
        param("A", &Params::A, "m", "unit moment arms (6, 2), HumanArm's muscle order"),
        param("kappa", &Params::kappa, "N/m", "unit stiffness when unstretched"),
        param("a", &Params::a, "1/m", "exponential stiffening coefficient"),
        param("rho", &Params::rho, "m", "motor drum radius"),
        param("theta_max", &Params::theta_max, "rad", "motor command upper bound"),
        param("q_c", &Params::q_c, "rad", "posture at which relaxed units are unstretched"),
        param("joint", &Params::joint, "", ""));
  }

  CoupledVsaArm() : CoupledVsaArm(Params{}) {}
  explicit CoupledVsaArm(const Params& p) : p_(p) {
    require_positive("kappa", p.kappa);
    require_positive("a", p.a);
    require_positive("rho", p.rho);
    require_positive("theta_max", p.theta_max);
    for (int j = 0; j < 2; ++j) require_finite("q_c", p.q_c[j]);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 2; ++j) require_finite("A", p.A(i, j));
    if (!((p.A.transpose() * p.A).determinant() > 0))
      throw InvalidArgument("moment arms A give a singular joint stiffness A' A");
    p.joint.validate();
    box_.lower.setZero();
    box_.upper.setConstant(p.theta_max);
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u) const {
    using std::exp;
    Vec<T, P> tau = Vec<T, P>::Zero();
    for (int i = 0; i < 6; ++i) {
      T s = p_.rho * u[i];
      for (int j = 0; j < 2; ++j) s -= p_.A(i, j) * (q[j] - p_.q_c[j]);
      const T F = (p_.kappa / p_.a) * (exp(p_.a * s) - 1.0);
      for (int j = 0; j < 2; ++j) tau[j] += p_.A(i, j) * F;
    }
    return tau;
  }

  // The torque with its Jacobians on any scalar (step_jacobians.hpp), k_i = kappa exp(a s_i):
  //   dtau/dq = -A' diag(k) A,  dtau/dqdot = 0,  dtau/du_i = rho k_i A_i'.
  template <class T>
  Vec<T, P> torque_and_jacobians(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u,
                                 Mat<T, P, P>* tq, Mat<T, P, P>* tv, Mat<T, P, S>* tu) const {
    using std::exp;
    Vec<T, P> tau = Vec<T, P>::Zero();
    tq->setZero();
    tv->setZero();
    for (int i = 0; i < 6; ++i) {
      T s = p_.rho * u[i];
      for (int j = 0; j < 2; ++j) s -= p_.A(i, j) * (q[j] - p_.q_c[j]);
      const T e = exp(p_.a * s);
      const T F = (p_.kappa / p_.a) * (e - 1.0);
      const T k = p_.kappa * e;
      for (int j = 0; j < 2; ++j) {
        tau[j] += p_.A(i, j) * F;
        (*tu)(j, i) = (p_.rho * p_.A(i, j)) * k;
        for (int m = 0; m < 2; ++m) (*tq)(j, m) -= (p_.A(i, j) * p_.A(i, m)) * k;
      }
    }
    return tau;
  }

  // Closed form of the torque's derivatives (plant.hpp): with k_i = kappa exp(a s_i),
  //   d tau / d q = -A' diag(k) A,   d tau / d u_k = rho k_k A_k',
  //   d(d tau_j / d q_m) / d q_l = a sum_i k_i A_ij A_im A_il,
  //   d(d tau_j / d q_m) / d u_k = -a rho k_k A_kj A_km.
  // Six exponentials instead of nested duals over ten directions: the tracker's
  // stiffness Jacobian J_k needs these at every control period.
  TorqueDerivatives<P, S> torque_derivatives(const Vec<double, P>& q,
                                             const Vec<double, P>& /*qdot*/,
                                             const Vec<double, S>& u) const {
    TorqueDerivatives<P, S> d;
    d.tau.setZero();
    d.dtau_dq.setZero();
    d.dtau_dqdot.setZero();
    d.d2tau_dq2.setZero();
    d.d2tau_dqdqdot.setZero();
    const Vec<double, P> dq = q - p_.q_c;
    for (int i = 0; i < 6; ++i) {
      const double s = p_.rho * u[i] - p_.A(i, 0) * dq[0] - p_.A(i, 1) * dq[1];
      const double e = std::exp(p_.a * s);
      const double F = (p_.kappa / p_.a) * (e - 1.0);
      const double k = p_.kappa * e;
      for (int j = 0; j < 2; ++j) {
        d.tau[j] += p_.A(i, j) * F;
        d.dtau_du(j, i) = p_.rho * k * p_.A(i, j);
        for (int m = 0; m < 2; ++m) {
          const double aa = p_.A(i, j) * p_.A(i, m);
          d.dtau_dq(j, m) -= k * aa;
          d.d2tau_dqdu(j + P * m, i) = -p_.a * p_.rho * k * aa;
          for (int l = 0; l < 2; ++l) d.d2tau_dq2(j + P * m, l) += p_.a * k * aa * p_.A(i, l);
        }
      }
    }
    return d;
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& u) const {
    // The linearised equilibrium: A' kappa (rho theta - A (q - q_c)) = 0.
    const Mat<double, 2, 2> AtA = p_.A.transpose() * p_.A;
    SmallLU<2> lu;  // A'A is nonsingular (validate)
    lu.compute(AtA);
    return p_.q_c + lu.solve<1>(p_.A.transpose() * (p_.rho * u));
  }
  const CommandBox<S>& command_box() const { return box_; }
  const TwoLinkArm& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

 private:
  Params p_;
  CommandBox<S> box_;
};

}  // namespace impedance_transfer
