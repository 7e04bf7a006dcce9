// Two-link arm with a MACCEPA (eq. 7) at each joint: diagonal joint stiffness,
// each joint's equilibrium set by its lever (u1) and its stiffness by its
// pretension drum (u2), on the rigid-body dynamics of links.hpp.
// Geometry B, C, r of a two-link MACCEPA arm of the literature (docs/arm.md);
// the spring constants and command ranges are calibrated to the human arm's
// capabilities (impedance_transfer.studies.arm.calibration reproduces them).
#pragma once

#include "impedance_transfer/links.hpp"
#include "impedance_transfer/plants/diagonal_arm.hpp"
#include "impedance_transfer/plants/maccepa.hpp"

namespace impedance_transfer {

class MaccepaArm {
 public:
  static constexpr int P = 2;
  static constexpr int S = 4;
  static constexpr const char* kName = "maccepa_arm";
  static constexpr const char* kClassName = "MaccepaArm";
  static constexpr const char* kSummary =
      "Two-link arm with a MACCEPA (eq. 7) per joint: u = (u1_s, u1_e, u2_s, u2_e), diagonal K";
  static constexpr PlantRole kRole = PlantRole::Robot;
  static constexpr bool kHasServo = true;

  struct Params {
    double B = 0.036;  // lever arm on the joint [m]
    double C = 0.135;  // lever length on the equilibrium motor [m]
    double r = 0.015;  // pretension drum radius [m]
    // Spring constants [N/m] (shoulder, elbow): k_j(u2_max) equals the human arm's
    // largest joint stiffness, K_jj at full activation (11.60, 9.00 N m/rad).
    Vec<double, 2> kappa = Vec<double, 2>(10026.7, 7780.8);
    // Equilibrium (lever) command ranges [rad] (shoulder, elbow): the human arm's
    // equilibrium ranges over its activation box.
    Vec<double, 2> u1_lower = Vec<double, 2>(-0.10158, -0.02780);
    Vec<double, 2> u1_upper = Vec<double, 2>(1.67237, 2.47126);
    double u2_max = 1.5707963267948966;  // pretension drum range [0, u2_max] [rad]
    TwoLinkArm joint = robot_links();
  };

  static TwoLinkArm robot_links() {
    TwoLinkArm links;  // the human arm's segments (docs/arm.md) with bearing friction
    links.damping = Mat<double, 2, 2>::Identity() * 0.05;
    return links;
  }

  static std::vector<SignalInfo> commands() {
    return {{"u1_shoulder", "rad", "shoulder lever angle: its equilibrium"},
            {"u1_elbow", "rad", "elbow lever angle: its equilibrium"},
            {"u2_shoulder", "rad", "shoulder pretension drum angle: its stiffness"},
            {"u2_elbow", "rad", "elbow pretension drum angle: its stiffness"}};
  }
  static constexpr auto param_fields() {
    return std::make_tuple(
        param("B", &Params::B, "m", "lever arm on the joint"),
        param("C", &Params::C, "m", "lever length on the equilibrium motor"),
        param("r", &Params::r, "m", "pretension drum radius"),
        param("kappa", &Params::kappa, "N/m", "spring constants (shoulder, elbow)"),
        param("u1_lower", &Params::u1_lower, "rad", "lever command lower bounds"),
        param("u1_upper", &Params::u1_upper, "rad", "lever command upper bounds"),
        param("u2_max", &Params::u2_max, "rad", "pretension command upper bound"),
        param("joint", &Params::joint, "", ""));
  }

  MaccepaArm() : MaccepaArm(Params{}) {}
  explicit MaccepaArm(const Params& p) : p_(p) {
    require_positive("B", p.B);
    require_positive("C", p.C);
    require_positive("r", p.r);
    require_positive("u2_max", p.u2_max);
    if (!(p.C > p.B))
      throw InvalidArgument("MACCEPA needs C > B, got C = " + format_value(p.C) +
                            ", B = " + format_value(p.B));
    for (int j = 0; j < 2; ++j) require_positive("kappa", p.kappa[j]);
    p.joint.validate();
    box_.lower << p.u1_lower, 0.0, 0.0;
    box_.upper << p.u1_upper, p.u2_max, p.u2_max;
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u) const {
    Vec<T, P> tau;
    for (int j = 0; j < 2; ++j)
      tau[j] = maccepa_torque<T>(p_.B, p_.C, p_.r, p_.kappa[j], q[j], u[j], u[2 + j]);
    return tau;
  }

  // The torque with its Jacobians on any scalar (step_jacobians.hpp): diagonal, each joint's
  // eq. (7) partials (maccepa_torque_partials); dtau/dqdot = 0.
  template <class T>
  Vec<T, P> torque_and_jacobians(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u,
                                 Mat<T, P, P>* tq, Mat<T, P, P>* tv, Mat<T, P, S>* tu) const {
    return diagonal_arm_torque<T>(
        q, u,
        [&](int j, const T& qj, const T& u1, const T& u2, T* d1, T* d2) {
          return maccepa_torque_partials<T>(p_.B, p_.C, p_.r, p_.kappa[j], qj, u1, u2, d1, d2);
        },
        tq, tv, tu);
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& u) const { return u.head<2>(); }
  const CommandBox<S>& command_box() const { return box_; }
  const TwoLinkArm& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

  // Per joint as the one-joint MACCEPA: q0_j = u1_j, K_jj = kappa_j B C r u2_j / (C - B).
  Vec<double, P> closed_form_equilibrium(const Vec<double, S>& u) const { return u.head<2>(); }
  Mat<double, P, P> closed_form_stiffness(const Vec<double, S>& u) const {
    Mat<double, P, P> K = Mat<double, P, P>::Zero();
    for (int j = 0; j < 2; ++j)
      K(j, j) = p_.kappa[j] * p_.B * p_.C * p_.r * u[2 + j] / (p_.C - p_.B);
    return K;
  }

 private:
  Params p_;
  CommandBox<S> box_;
};

}  // namespace impedance_transfer
