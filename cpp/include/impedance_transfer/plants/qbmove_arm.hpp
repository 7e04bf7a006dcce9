// Two-link arm with a qbmove-style antagonistic joint at each joint
// (qbmove.hpp): tau_j = 2 k cosh(a d_j) sinh(a (r_j - q_j)), diagonal joint
// stiffness 2 a k cosh(a d_j) cosh(a (q_j - r_j)), on the rigid-body dynamics of
// links.hpp. The pretension ranges are calibrated to the human arm's
// capabilities (impedance_transfer.studies.arm.calibration reproduces them).
#pragma once

#include "impedance_transfer/links.hpp"
#include "impedance_transfer/plants/diagonal_arm.hpp"
#include "impedance_transfer/plants/maccepa_arm.hpp"
#include "impedance_transfer/plants/qbmove.hpp"

namespace impedance_transfer {

class QbMoveArm {
 public:
  static constexpr int P = 2;
  static constexpr int S = 4;
  static constexpr const char* kName = "qbmove_arm";
  static constexpr const char* kClassName = "QbMoveArm";
  static constexpr const char* kSummary =
      "Two-link arm with a qbmove-style antagonistic joint per joint: u = (r_s, r_e, d_s, d_e)";
  static constexpr PlantRole kRole = PlantRole::Robot;
  static constexpr bool kHasServo = true;

  struct Params {
    double a = 8.9992;  // exponential stiffness coefficient [1/rad] (docs/arm.md)
    double k = 0.0019;  // torque coefficient of each elastic element [N m] (docs/arm.md)
    // Equilibrium command ranges [rad] (shoulder, elbow): the human arm's equilibrium ranges.
    Vec<double, 2> r_lower = MaccepaArm::Params{}.u1_lower;
    Vec<double, 2> r_upper = MaccepaArm::Params{}.u1_upper;
    // Pretension upper bounds [rad] (shoulder, elbow): 2 a k cosh(a d_max) equals the
    // human arm's largest joint stiffness K_jj (11.60, 9.00 N m/rad).
    Vec<double, 2> d_max = Vec<double, 2>(0.72446, 0.69628);
    TwoLinkArm joint = MaccepaArm::robot_links();
  };

  static std::vector<SignalInfo> commands() {
    return {{"r_shoulder", "rad", "shoulder equilibrium position"},
            {"r_elbow", "rad", "elbow equilibrium position"},
            {"d_shoulder", "rad", "shoulder pretension: its stiffness"},
            {"d_elbow", "rad", "elbow pretension: its stiffness"}};
  }
  static constexpr auto param_fields() {
    return std::make_tuple(
        param("a", &Params::a, "1/rad", "exponential stiffness coefficient"),
        param("k", &Params::k, "N m", "torque coefficient of each elastic element"),
        param("r_lower", &Params::r_lower, "rad", "equilibrium command lower bounds"),
        param("r_upper", &Params::r_upper, "rad", "equilibrium command upper bounds"),
        param("d_max", &Params::d_max, "rad", "pretension command upper bounds"),
        param("joint", &Params::joint, "", ""));
  }

  QbMoveArm() : QbMoveArm(Params{}) {}
  explicit QbMoveArm(const Params& p) : p_(p) {
    require_positive("a", p.a);
    require_positive("k", p.k);
    for (int j = 0; j < 2; ++j) require_positive("d_max", p.d_max[j]);
    p.joint.validate();
    box_.lower << p.r_lower, 0.0, 0.0;
    box_.upper << p.r_upper, p.d_max;
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u) const {
    Vec<T, P> tau;
    for (int j = 0; j < 2; ++j) tau[j] = qbmove_torque<T>(p_.a, p_.k, q[j], u[j], u[2 + j]);
    return tau;
  }

  // The torque with its Jacobians on any scalar (step_jacobians.hpp): diagonal, each joint's
  // partials (qbmove_torque_partials); dtau/dqdot = 0.
  template <class T>
  Vec<T, P> torque_and_jacobians(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u,
                                 Mat<T, P, P>* tq, Mat<T, P, P>* tv, Mat<T, P, S>* tu) const {
    return diagonal_arm_torque<T>(
        q, u,
        [&](int, const T& qj, const T& r, const T& d, T* d1, T* d2) {
          return qbmove_torque_partials<T>(p_.a, p_.k, qj, r, d, d1, d2);
        },
        tq, tv, tu);
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& u) const { return u.head<2>(); }
  const CommandBox<S>& command_box() const { return box_; }
  const TwoLinkArm& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

  Vec<double, P> closed_form_equilibrium(const Vec<double, S>& u) const { return u.head<2>(); }
  Mat<double, P, P> closed_form_stiffness(const Vec<double, S>& u) const {
    Mat<double, P, P> K = Mat<double, P, P>::Zero();
    for (int j = 0; j < 2; ++j) K(j, j) = 2.0 * p_.a * p_.k * std::cosh(p_.a * u[2 + j]);
    return K;
  }

 private:
  Params p_;
  CommandBox<S> box_;
};

}  // namespace impedance_transfer
