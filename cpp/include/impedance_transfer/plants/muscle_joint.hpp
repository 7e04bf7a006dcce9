// Kelvin-Voigt muscle model of eqs. (25)-(29), in the consistent form of
// docs/models.md, written for P joints and M muscles:
//   tau = A' [ K_m(u) (l_q0 - l_0 + diag(g_r) u - A q) - B_m(u) A qdot ],
//   K_m = diag(k0 + g_k u), B_m = diag(b0 + g_b u),
// with A the M x P moment-arm matrix. Closed forms: eqs. (31)-(32).
// Registered twice: the paper's two-muscle wrist (P = 1, constant inertia) and
// the six-muscle two-link arm of Katayama & Kawato (1993) (P = 2, docs/arm.md).
#pragma once

#include "impedance_transfer/links.hpp"
#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

template <int P_, int M_, class Body_ = JointInertia<P_>>
class MuscleJoint {
 public:
  static constexpr int P = P_;
  static constexpr int S = M_;  // one activation per muscle
  static constexpr bool kArm = P_ == 2 && M_ == 6;
  static_assert((P_ == 1 && M_ == 2) || kArm,
                "registered as human_wrist (P = 1, two muscles) and human_arm (P = 2, six)");
  static constexpr const char* kName = kArm ? "human_arm" : "human_wrist";
  static constexpr const char* kClassName = kArm ? "HumanArm" : "HumanWrist";
  static constexpr const char* kSummary =
      kArm ? "Six-muscle two-link human arm (Katayama & Kawato 1993), the muscle law of eqs. "
             "(26)-(29)"
           : "Two-muscle human wrist, eqs. (25)-(29): Kelvin-Voigt flexor and extensor";
  static constexpr PlantRole kRole = PlantRole::Human;
  static constexpr bool kHasServo = false;  // muscles: the activation acts directly

  // Wrist: Sec. IV-A; arm: Katayama & Kawato (1993) pp. 356-357 (docs/arm.md),
  // with b0 = 54.1, g_b = 108.1 N s/m and g_r in metres.
  struct Params {
    Mat<double, M_, P_> A = default_moment_arms();  // moment arms [m], flexor first
    double k0 = kArm ? 810.8 : 121.62;              // muscle base stiffness [N/m]
    double g_k = kArm ? 1621.6 : 1459.44;           // stiffness gain [N/m]
    double b0 = kArm ? 54.1 : 0.0;    // base damping [N s/m]; wrist: 54.1 for the full model
    double g_b = kArm ? 108.1 : 0.0;  // damping gain [N s/m]
    Vec<double, M_> g_r = default_rest_gain();          // rest-length gain [m]
    Vec<double, M_> pretension = default_pretension();  // l_(q=0) - l_0 [m]
    double u_min = 0.0;                                 // activations in [u_min, u_max]
    double u_max = 1.0;
    Body_ joint;
  };

  static std::vector<SignalInfo> commands() {
    if constexpr (kArm)
      return {{"u_sf", "", "shoulder flexor activation"},
              {"u_se", "", "shoulder extensor activation"},
              {"u_ef", "", "elbow flexor activation"},
              {"u_ee", "", "elbow extensor activation"},
              {"u_bf", "", "bi-articular flexor activation"},
              {"u_be", "", "bi-articular extensor activation"}};
    else
      return {{"u_flexor", "", "flexor activation"}, {"u_extensor", "", "extensor activation"}};
  }
  static constexpr auto param_fields() {
    return std::make_tuple(
        param("A", &Params::A, "m", "moment arms (M, P), flexor first"),
        param("k0", &Params::k0, "N/m", "muscle base stiffness"),
        param("g_k", &Params::g_k, "N/m", "muscle stiffness gain"),
        param("b0", &Params::b0, "N s/m", "muscle base damping"),
        param("g_b", &Params::g_b, "N s/m", "muscle damping gain"),
        param("g_r", &Params::g_r, "m", "rest-length gain per muscle (M,)"),
        param("pretension", &Params::pretension, "m", "l_(q=0) - l_0 per muscle (M,)"),
        param("u_min", &Params::u_min, "", "activation lower bound"),
        param("u_max", &Params::u_max, "", "activation upper bound"),
        param("joint", &Params::joint, "", ""));
  }
  static std::vector<Preset<Params>> presets() {
    if constexpr (kArm) {
      Params rigid;  // Katayama & Kawato's damping off: the wrist's default form
      rigid.b0 = 0.0;
      rigid.g_b = 0.0;
      return {{"without_damping", "muscle damping b0 = g_b = 0", rigid}};
    }
    Params full;
    full.b0 = 54.1;  // Sec. IV-C: command-dependent muscle damping
    full.g_b = 108.1;
    return {{"full_muscle_model",
             "with command-dependent damping b0 = 54.1, g_b = 108.1 N s/m "
             "(Sec. IV-C)",
             full}};
  }

  static Mat<double, M_, P_> default_moment_arms() {
    Mat<double, M_, P_> A;
    if constexpr (kArm)  // rows: muscles in command order; columns: shoulder, elbow [m]
      A << 0.04, 0.0, -0.04, 0.0, 0.0, 0.025, 0.0, -0.025, 0.028, 0.035, -0.028, -0.035;
    else
      A << 0.025, -0.025;
    return A;
  }
  static Vec<double, M_> default_rest_gain() {
    Vec<double, M_> g;
    if constexpr (kArm)  // 3.491, 3.491, 2.182, 2.182, 5.498, 5.498 cm
      g << 0.03491, 0.03491, 0.02182, 0.02182, 0.05498, 0.05498;
    else
      g.setConstant(0.05);
    return g;
  }
  // Arm: the minimum-norm l_m0 - l_0 that puts the equilibrium at u = 0 at
  // q = (45, 70) deg (docs/arm.md). With K_m = k0 I at u = 0, A'(p - A q*) = 0
  // and the minimum-norm p is A q*. Wrist: zero (q0 = 0 at rest).
  static Vec<double, P_> rest_posture() {
    Vec<double, P_> q;
    if constexpr (kArm)
      q << 45.0 * kDegree, 70.0 * kDegree;
    else
      q.setZero();
    return q;
  }
  static Vec<double, M_> default_pretension() { return default_moment_arms() * rest_posture(); }

  MuscleJoint() : MuscleJoint(Params{}) {}
  explicit MuscleJoint(const Params& p) : p_(p) {
    require_nonnegative("k0", p.k0);
    require_nonnegative("g_k", p.g_k);
    require_nonnegative("b0", p.b0);
    require_nonnegative("g_b", p.g_b);
    require_finite("u_min", p.u_min);
    require_finite("u_max", p.u_max);
    if (!(p.u_min >= 0))
      throw InvalidArgument("u_min must be >= 0 (activations), got " + format_value(p.u_min));
    for (int m = 0; m < M_; ++m) {
      require_finite("g_r", p.g_r[m]);
      require_finite("pretension", p.pretension[m]);
      for (int j = 0; j < P_; ++j) require_finite("A", p.A(m, j));
    }
    if (!(p.k0 + p.g_k * p.u_min > 0))
      throw InvalidArgument("muscle stiffness k0 + g_k u_min must be > 0, got k0 = " +
                            format_value(p.k0));
    // A' K_m A must be positive definite for a stable equilibrium.
    const Mat<double, P_, P_> k = p.A.transpose() * (p.k0 * p.A);
    if (!(k.determinant() > 0))
      throw InvalidArgument("moment arms A give a singular joint stiffness A' K_m A");
    p.joint.validate();
    box_.lower.setConstant(p.u_min);
    box_.upper.setConstant(p.u_max);
    box_.validate();
  }

  template <class T>
  Vec<T, P> torque(const Vec<T, P>& q, const Vec<T, P>& qdot, const Vec<T, S>& u) const {
    Vec<T, P> tau = Vec<T, P>::Zero();
    for (int m = 0; m < M_; ++m) {
      T dl = T(p_.pretension[m]) + p_.g_r[m] * u[m];  // l_r(u) - l(0)
      T dldot = T(0.0);
      for (int j = 0; j < P_; ++j) {
        dl -= p_.A(m, j) * q[j];        // - A q: muscle shortens as q grows
        dldot += p_.A(m, j) * qdot[j];  // A qdot
      }
      T tension = (p_.k0 + p_.g_k * u[m]) * dl;  // eq. (27)
      if (p_.b0 != 0.0 || p_.g_b != 0.0)
        tension -= (p_.b0 + p_.g_b * u[m]) * dldot;                 // (off by default)
      for (int j = 0; j < P_; ++j) tau[j] += p_.A(m, j) * tension;  // eq. (26)
    }
    return tau;
  }

  // The torque with its Jacobians in closed form (step_jacobians.hpp): the law
  // is bilinear, so with dl_m = p_m + g_r,m u_m - A_m q and T_m its tension,
  //   dtau/dq = -A' K_m A,  dtau/dqdot = -A' B_m A,
  //   dtau/du_m = A_m' (g_k dl_m + k_m g_r,m - g_b A_m qdot).
  template <class T>
  Vec<T, P> torque_and_jacobians(const Vec<T, P>& q, const Vec<T, P>& qdot, const Vec<T, S>& u,
                                 Mat<T, P, P>* tq, Mat<T, P, P>* tv, Mat<T, P, S>* tu) const {
    Vec<T, P> tau = Vec<T, P>::Zero();
    tq->setZero();
    tv->setZero();
    const bool damped = p_.b0 != 0.0 || p_.g_b != 0.0;
    for (int m = 0; m < M_; ++m) {
      T dl = T(p_.pretension[m]) + p_.g_r[m] * u[m];
      T dldot = T(0.0);
      for (int j = 0; j < P_; ++j) {
        dl -= p_.A(m, j) * q[j];
        dldot += p_.A(m, j) * qdot[j];
      }
      const T km = p_.k0 + p_.g_k * u[m];
      T tension = km * dl;
      T dT_du = p_.g_k * dl + km * p_.g_r[m];
      T bm = T(0.0);
      if (damped) {
        bm = p_.b0 + p_.g_b * u[m];
        tension -= bm * dldot;
        dT_du -= p_.g_b * dldot;
      }
      for (int j = 0; j < P_; ++j) {
        tau[j] += p_.A(m, j) * tension;
        (*tu)(j, m) = p_.A(m, j) * dT_du;
        for (int i = 0; i < P_; ++i) {
          const double aa = p_.A(m, j) * p_.A(m, i);
          (*tq)(j, i) -= aa * km;
          if (damped) (*tv)(j, i) -= aa * bm;
        }
      }
    }
    return tau;
  }

  // Eq. (31): q0 = (A' K_m A)^-1 A' K_m (l_q0 - l_0 + diag(g_r) u).
  Vec<double, P> closed_form_equilibrium(const Vec<double, S>& u) const {
    const Vec<double, S> km = (Vec<double, S>::Constant(p_.k0) + p_.g_k * u);
    const Mat<double, P, P> k = p_.A.transpose() * km.asDiagonal() * p_.A;
    const Vec<double, P> rhs =
        p_.A.transpose() * km.asDiagonal() * (p_.pretension + p_.g_r.cwiseProduct(u));
    SmallLU<P> lu;  // A' K_m A is positive definite (validate)
    lu.compute(k);
    return lu.template solve<1>(rhs);
  }
  // Eq. (32): K = A' K_m A.
  Mat<double, P, P> closed_form_stiffness(const Vec<double, S>& u) const {
    const Vec<double, S> km = (Vec<double, S>::Constant(p_.k0) + p_.g_k * u);
    return p_.A.transpose() * km.asDiagonal() * p_.A;
  }

  Vec<double, P> equilibrium_guess(const Vec<double, S>& u) const {
    (void)u;  // generic start: Newton must do the work (tests compare with eq. 31)
    return Vec<double, P>::Zero();
  }
  const CommandBox<S>& command_box() const { return box_; }
  const Body_& joint() const { return p_.joint; }
  const Params& params() const { return p_; }

 private:
  Params p_;
  CommandBox<S> box_;
};

using HumanWrist = MuscleJoint<1, 2>;
using HumanArm = MuscleJoint<2, 6, TwoLinkArm>;

}  // namespace impedance_transfer
