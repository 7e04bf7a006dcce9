// Edinburgh SEA ("Swinger"), eq. (8) with the consistent sign of docs/models.md.
// Two servo levers of length L (pivots at (-h, -d) and (h, -d)) pull the link
// attachment a(q) = (a cos q, a sin q) through two linear springs:
//   s1 = (-h - L sin u1, -d + L cos u1) + a(q),  s2 = (h + L sin u2, -d + L cos u2) - a(q),
//   F_i = kappa (|s_i| - s0) s_i / |s_i|,        tau = z . (a(q) x (F2 - F1)).
// The springs are linear in tension and compression (docs/models.md).
#pragma once

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

class EdinburghSEA {
 public:
  static constexpr int P = 1;
  static constexpr int S = 2;
  static constexpr const char* kName = "edinburgh_sea";
  static constexpr const char* kClassName = "EdinburghSEA";
  static constexpr const char* kSummary =
      "Edinburgh SEA, eq. (8): two antagonistic servo levers pulling the link through springs";
  static constexpr PlantRole kRole = PlantRole::Robot;
  static constexpr bool kHasServo = true;

  // Defaults: the geometry rescaled toward the wrist's ranges (docs/models.md; the
  // fit is reproduced by impedance_transfer.studies.table1.calibration.fit_edinburgh_sea).
  // hardware() gives Howard's lab device.
  struct Params {
    double L = 0.0515;     // servo lever length [m]
    double h = 0.0513;     // horizontal offset of the lever pivots [m]
    double d = 0.0749;     // vertical offset of the lever pivots [m]
    double a = 0.0208;     // link attachment radius [m]
    double kappa = 672.0;  // spring constant [N/m]
    double s0 = 0.0404;    // spring rest length [m]
    double u_min = 0.0;    // both servo commands in [u_min, u_max] [rad]
    double u_max = 3.141592653589793;
    JointInertia<1> joint;
  };

  static std::vector<SignalInfo> commands() {
    return {{"u1", "rad", "angle of servo lever 1"}, {"u2", "rad", "angle of servo lever 2"}};
  }
  static constexpr auto param_fields() {
    return std::make_tuple(param("L", &Params::L, "m", "servo lever length"),
                           param("h", &Params::h, "m", "horizontal offset of the lever pivots"),
                           param("d", &Params::d, "m", "vertical offset of the lever pivots"),
                           param("a", &Params::a, "m", "link attachment radius"),
                           param("kappa", &Params::kappa, "N/m", "spring constant"),
                           param("s0", &Params::s0, "m", "spring rest length"),
                           param("u_min", &Params::u_min, "rad", "servo command lower bound"),
                           param("u_max", &Params::u_max, "rad", "servo command upper bound"),
                           param("joint", &Params::joint, "", ""));
  }
  static std::vector<Preset<Params>> presets() {
    return {{"hardware", "Howard's lab device geometry", hardware()}};
  }

  static Params hardware() {
    Params p;
    p.L = 0.026;
    p.h = 0.027;
    p.d = 0.081;
    p.a = 0.026;
    p.kappa = 424.0;
    p.s0 = 0.02737;
    return p;
  }

  EdinburghSEA() : EdinburghSEA(Params{}) {}
  explicit EdinburghSEA(const Params& p) : p_(p) {
    require_positive("L", p.L);
    require_nonnegative("h", p.h);
    require_positive("d", p.d);
    require_positive("a", p.a);
    require_positive("kappa", p.kappa);
    require_nonnegative("s0", p.s0);
    require_finite("u_min", p.u_min);
    require_finite("u_max", p.u_max);
    p.joint.validate();
    box_.lower.setConstant(p.u_min);
    box_.upper.setConstant(p.u_max);
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& /*qdot*/, const Vec<T, S>& u) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T ax = p_.a * cos(q[0]), ay = p_.a * sin(q[0]);
    const T s1x = -p_.h - p_.L * sin(u[0]) + ax, s1y = -p_.d + p_.L * cos(u[0]) + ay;
    const T s2x = p_.h + p_.L * sin(u[1]) - ax, s2y = -p_.d + p_.L * cos(u[1]) - ay;
    const T n1 = sqrt(s1x * s1x + s1y * s1y), n2 = sqrt(s2x * s2x + s2y * s2y);
    const T f1 = p_.kappa * (n1 - p_.s0) / n1, f2 = p_.kappa * (n2 - p_.s0) / n2;
    const T Fx = f2 * s2x - f1 * s1x, Fy = f2 * s2y - f1 * s1y;  // F2 - F1
    Vec<T, P> tau;
    tau[0] = ax * Fy - ay * Fx;  // z . (a x (F2 - F1)), eq. (8)
    return tau;
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& /*u*/) const {
    return Vec<double, P>::Zero();
  }
  const CommandBox<S>& command_box() const { return box_; }
  const JointInertia<P>& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

 private:
  Params p_;
  CommandBox<S> box_;
};

}  // namespace impedance_transfer
