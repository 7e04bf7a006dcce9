// Ideal variable stiffness actuator, eq. (6) with the sign of docs/models.md:
// tau_i = k_i (q0_i - q_i), commands u = (q0_1..q0_P, k_1..k_P) set the
// equilibrium and stiffness of each joint directly and independently.
#pragma once

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

template <int P_ = 1>
class IdealVSA {
 public:
  static constexpr int P = P_;
  static constexpr int S = 2 * P_;
  static_assert(P_ == 1 || P_ == 2, "registered as ideal_vsa (P = 1) and ideal_vsa_2dof (P = 2)");
  static constexpr const char* kName = P_ == 1 ? "ideal_vsa" : "ideal_vsa_2dof";
  static constexpr const char* kClassName = P_ == 1 ? "IdealVSA" : "IdealVSA2";
  static constexpr const char* kSummary =
      P_ == 1 ? "Ideal VSA, eq. (6): tau = k (q0 - q), u = (q0, k) set directly"
              : "Two independent ideal VSA joints, eq. (6): u = (q0_1, q0_2, k_1, k_2)";
  static constexpr PlantRole kRole = PlantRole::Robot;
  static constexpr bool kHasServo = P_ == 1;

  struct Params {
    // Admissible ranges, chosen to match the default wrist's (docs/models.md):
    // q0 in [-1.857, 1.857] rad, k in [0.152, 1.976] N m/rad.
    double q0_max = 1.857;  // |u_i| <= q0_max for the equilibrium commands [rad]
    double k_min = 0.152;   // stiffness command lower bound [N m/rad]
    double k_max = 1.976;   // stiffness command upper bound [N m/rad]
    JointInertia<P_> joint;
  };

  static std::vector<SignalInfo> commands() {
    std::vector<SignalInfo> c;
    for (int i = 0; i < P; ++i)
      c.push_back({P == 1 ? "q0" : "q0_" + std::to_string(i), "rad", "equilibrium position"});
    for (int i = 0; i < P; ++i)
      c.push_back({P == 1 ? "k" : "k_" + std::to_string(i), "N m/rad", "joint stiffness"});
    return c;
  }
  static constexpr auto param_fields() {
    return std::make_tuple(
        param("q0_max", &Params::q0_max, "rad", "equilibrium command range +-q0_max"),
        param("k_min", &Params::k_min, "N m/rad", "stiffness command lower bound"),
        param("k_max", &Params::k_max, "N m/rad", "stiffness command upper bound"),
        param("joint", &Params::joint, "", ""));
  }

  IdealVSA() : IdealVSA(Params{}) {}
  explicit IdealVSA(const Params& p) : p_(p) {
    require_positive("q0_max", p.q0_max);
    require_positive("k_min", p.k_min);
    require_positive("k_max", p.k_max);
    if (!(p.k_max > p.k_min))
      throw InvalidArgument("k_max = " + format_value(p.k_max) +
                            " must be > k_min = " + format_value(p.k_min));
    p.joint.validate();
    box_.lower.template head<P>().setConstant(-p.q0_max);
    box_.upper.template head<P>().setConstant(p.q0_max);
    box_.lower.template tail<P>().setConstant(p.k_min);
    box_.upper.template tail<P>().setConstant(p.k_max);
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u) const {
    Vec<T, P> tau;
    for (int i = 0; i < P; ++i) tau[i] = u[P + i] * (u[i] - q[i]);  // eq. (6)
    return tau;
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& u) const { return u.template head<P>(); }
  const CommandBox<S>& command_box() const { return box_; }
  const JointInertia<P>& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

 private:
  Params p_;
  CommandBox<S> box_;
};

}  // namespace impedance_transfer
