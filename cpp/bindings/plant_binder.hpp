// Generic binding of one plant of the registry: its Params class (fields from
// Plant::params(), presets as static methods), the plant class with the batch
// methods of batch.hpp, and its PlantInfo entry. Every plant is bound by this
// one template, so the Python layer and the contract tests treat all alike.
#pragma once

#include <type_traits>

#include "common.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/ranges.hpp"

namespace impedance_transfer::bindings {

// One parameter field as Python sees it.
struct ParamInfo {
  std::string name, unit, doc;
  py::object default_value;
  std::vector<Eigen::Index> shape;  // () for a float
};

// The registry entry of one plant (impedance_transfer._core.PLANTS).
struct PlantInfo {
  std::string name, class_name, summary;
  PlantRole role = PlantRole::Robot;
  int P = 0, S = 0, NF = 0;
  bool has_servo = false;
  bool has_hand = false;  // a two-link arm: configuration-dependent M(q), hand kinematics
  std::vector<SignalInfo> commands;
  std::vector<ParamInfo> params;
  std::vector<std::string> presets;
  std::vector<std::string> feature_names;
};

template <class T>
struct is_fixed_matrix : std::false_type {};
template <int R, int C, int O, int MR, int MC>
struct is_fixed_matrix<Eigen::Matrix<double, R, C, O, MR, MC>>
    : std::bool_constant<(R > 0 && C > 0)> {};

template <class T>
struct is_joint_inertia : std::false_type {};
template <int P>
struct is_joint_inertia<JointInertia<P>> : std::true_type {};

// A fixed-size vector (as_matrix false: bound as (R,)) or matrix property,
// with a shape check that names the field.
template <class Params, class M, class Get>
void def_matrix_property(py::class_<Params>& c, const std::string& name, Get get, const char* doc,
                         bool as_matrix) {
  c.def_property(
      name.c_str(),
      [get, as_matrix](const Params& p) -> py::object {
        const M& v = get(const_cast<Params&>(p));
        if (as_matrix) return py::cast(Eigen::MatrixXd(v));
        return py::cast(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), v.size())));
      },
      [get, name](Params& p, py::object v) {
        M& target = get(p);
        const Eigen::Index R = M::RowsAtCompileTime, C = M::ColsAtCompileTime;
        const py::array_t<double> a = as_float_array(v, name.c_str());
        const Eigen::Index n = static_cast<Eigen::Index>(a.size());
        const bool scalar_diag = n == 1 && R == C && R > 1;  // c -> c I for a square matrix
        if (!(n == R * C || scalar_diag))
          throw InvalidArgument(name + " must have shape (" + std::to_string(R) +
                                (C == 1 ? ",)" : ", " + std::to_string(C) + ")") + ", got " +
                                std::to_string(n) + " values");
        const double* d = a.data();
        M m;
        for (Eigen::Index i = 0; i < R; ++i)
          for (Eigen::Index j = 0; j < C; ++j)
            m(i, j) = scalar_diag ? (i == j ? d[0] : 0.0) : d[i * C + j];
        target = m;
      },
      doc);
}

template <class T, class = void>
struct has_param_fields : std::false_type {};
template <class T>
struct has_param_fields<T, std::void_t<decltype(T::param_fields())>> : std::true_type {};

// Binds one field reached through get(Params&) -> M&; a nested struct that
// declares its own param_fields() (the TwoLinkArm body) is flattened into its
// fields, so every parameter is one keyword of the plant class.
template <class Params, class M, class Get>
void bind_field(py::class_<Params>& c, const char* fname, const char* unit, const char* doc,
                Get get, const M& default_value, std::vector<ParamInfo>* info) {
  if constexpr (std::is_same_v<M, double>) {
    c.def_property(
        fname, [get](const Params& p) { return get(const_cast<Params&>(p)); },
        [get, name = std::string(fname)](Params& p, py::object v) {
          get(p) = named_cast<double>(v, name);  // a TypeError naming it (a bool is no float)
        },
        (std::string(doc) + " [" + unit + "]").c_str());
    info->push_back({fname, unit, doc, py::float_(default_value), {}});
  } else if constexpr (is_joint_inertia<M>::value) {
    constexpr int P = M::kJoints;
    using PP = Mat<double, P, P>;
    def_matrix_property<Params, PP>(
        c, "inertia", [get](Params& p) -> PP& { return get(p).inertia; },
        "link inertia I (P, P) [kg m^2]", true);
    def_matrix_property<Params, PP>(
        c, "damping", [get](Params& p) -> PP& { return get(p).damping; },
        "joint viscous damping b (P, P) [N m s/rad]", true);
    info->push_back({"inertia",
                     "kg m^2",
                     "link inertia I (P, P)",
                     py::cast(Eigen::MatrixXd(default_value.inertia)),
                     {P, P}});
    info->push_back({"damping",
                     "N m s/rad",
                     "joint viscous damping b (P, P)",
                     py::cast(Eigen::MatrixXd(default_value.damping)),
                     {P, P}});
  } else if constexpr (has_param_fields<M>::value) {
    std::apply(
        [&](const auto&... f) {
          (bind_field(
               c, f.name, f.unit, f.doc,
               [get, member = f.member](Params& p) -> auto& { return get(p).*member; },
               default_value.*(f.member), info),
           ...);
        },
        M::param_fields());
  } else {
    static_assert(is_fixed_matrix<M>::value,
                  "a parameter is a double, an Eigen array, the joint or a body");
    def_matrix_property<Params, M>(c, fname, get, (std::string(doc) + " [" + unit + "]").c_str(),
                                   M::ColsAtCompileTime != 1);
    std::vector<Eigen::Index> shape{M::RowsAtCompileTime};
    if (M::ColsAtCompileTime != 1) shape.push_back(M::ColsAtCompileTime);
    const Eigen::MatrixXd d = default_value;
    info->push_back({fname, unit, doc,
                     M::ColsAtCompileTime == 1 ? py::cast(Eigen::VectorXd(d.col(0))) : py::cast(d),
                     shape});
  }
}

template <class Params, class M>
void bind_param(py::class_<Params>& c, const ParamField<Params, M>& f,
                std::vector<ParamInfo>* info) {
  const Params defaults{};
  auto member = f.member;
  bind_field(
      c, f.name, f.unit, f.doc, [member](Params& p) -> M& { return p.*member; }, defaults.*member,
      info);
}

// Configuration-dependent rigid-body terms and kinematics of an arm (links.hpp),
// as plain functions of py::handle (see PlantMethods below).
template <class Plant>
struct BodyMethods {
  // fn(body, q) -> row of `cols` values, for each row of q (2,) or (N, 2).
  template <class F>
  static std::pair<RowMatrix, bool> per_row(py::handle self, py::handle q, int cols, F fn) {
    const Plant& p = self.cast<const Plant&>();
    const Rows a = to_rows(q, 2, "q");
    check_rows("q", a.m, 2);
    RowMatrix out(a.m.rows(), cols);
    for (Eigen::Index n = 0; n < a.m.rows(); ++n) {
      const auto v = fn(p.joint(), row_at<2>(a.m, n));
      for (int c = 0; c < cols; ++c) out(n, c) = v[c];  // element-wise: no packet copy
    }
    return {std::move(out), a.single};
  }
  // Rows of 4 values as 2 x 2 matrices: (2, 2) for one point, else (N, 2, 2).
  static py::object matrices(const RowMatrix& flat, bool single) {
    MatrixStack s(flat.rows(), 2, 2);
    for (Eigen::Index n = 0; n < flat.rows(); ++n) {
      Mat<double, 2, 2> m;
      m << flat(n, 0), flat(n, 1), flat(n, 2), flat(n, 3);
      s.set(n, m);
    }
    py::array out = stack_view(s, py::handle());
    return single ? py::object(out[py::int_(0)]) : py::object(out);
  }
  static py::object mass_matrix(py::handle self, py::handle q) {
    auto [m, single] = per_row(self, q, 4, [](const TwoLinkArm& b, const Vec<double, 2>& x) {
      const Mat<double, 2, 2> M = b.mass_matrix<double>(x);
      return Eigen::RowVector4d(M(0, 0), M(0, 1), M(1, 0), M(1, 1));
    });
    return matrices(m, single);
  }
  static py::object hand(py::handle self, py::handle q) {
    auto [m, single] = per_row(self, q, 2, [](const TwoLinkArm& b, const Vec<double, 2>& x) {
      return Eigen::RowVector2d(b.hand<double>(x).transpose());
    });
    return joint_output(std::move(m), single);
  }
  static py::object hand_jacobian(py::handle self, py::handle q) {
    auto [m, single] = per_row(self, q, 4, [](const TwoLinkArm& b, const Vec<double, 2>& x) {
      const Mat<double, 2, 2> J = b.hand_jacobian<double>(x);
      return Eigen::RowVector4d(J(0, 0), J(0, 1), J(1, 0), J(1, 1));
    });
    return matrices(m, single);
  }
  static Eigen::MatrixXd endpoint_stiffness(py::handle self, py::handle q, py::handle K_q,
                                            py::handle force) {
    const Plant& p = self.cast<const Plant&>();
    const Eigen::VectorXd qq = to_vector(q, "q", 2);
    const Eigen::VectorXd k = to_flat(K_q, "K_q");
    if (k.size() != 4)
      throw InvalidArgument("K_q must have shape (2, 2), got " + std::to_string(k.size()) +
                            " values");
    Mat<double, 2, 2> K;
    K << k[0], k[1], k[2], k[3];
    Vec<double, 2> F = Vec<double, 2>::Zero();
    if (!force.is_none()) F = to_vector(force, "force", 2);
    check_rows("q", RowMatrix(qq.transpose()), 2);
    check_rows("K_q", RowMatrix(k.transpose()), 4);
    check_rows("force", RowMatrix(F.transpose()), 2);
    return impedance_transfer::endpoint_stiffness(p.joint(), qq, K, F);
  }
};

template <class Plant>
void bind_body_methods(py::class_<Plant>& cls) {
  using Fn = BodyMethods<Plant>;
  cls.def("mass_matrix", &Fn::mass_matrix, py::arg("q"),
          "inertia matrix M(q): (2, 2) or (N, 2, 2) [kg m^2]");
  cls.def("hand", &Fn::hand, py::arg("q"), "hand position x(q): (2,) or (N, 2) [m]");
  cls.def("hand_jacobian", &Fn::hand_jacobian, py::arg("q"),
          "hand Jacobian J(q) = dx/dq: (2, 2) or (N, 2, 2) [m/rad]");
  cls.def("endpoint_stiffness", &Fn::endpoint_stiffness, py::arg("q"), py::arg("K_q"),
          py::arg("force") = py::none(),
          "Endpoint stiffness K_x = J^-T (K_q - K_g) J^-1 (2, 2) [N/m] at joint angles q with\n"
          "joint stiffness K_q and hand force F (K_g = d(J' F)/dq; zero when unloaded).\n"
          "Raises ValueError where J is singular.");
}

// The batch methods of one plant (batch.hpp) as plain functions of py::handle
// arguments, `self` included: every plant's method then has the same C++
// signature, so that pybind11's dispatcher, argument loader and signature are
// compiled once per method rather than once per plant and method. Only the
// bodies, which call the plant's own batch code, are per plant.
template <class Plant>
struct PlantMethods {
  static constexpr int P = Plant::P, S = Plant::S;
  using B = PlantBatch<Plant>;

  static const Plant& plant(py::handle self) { return self.cast<const Plant&>(); }

  static Eigen::VectorXd command_lower(py::handle self) { return plant(self).command_box().lower; }
  static Eigen::VectorXd command_upper(py::handle self) { return plant(self).command_box().upper; }
  static Eigen::MatrixXd damping(py::handle self) { return plant(self).joint().damping; }
  static Eigen::MatrixXd inertia(py::handle self) { return plant(self).joint().inertia; }

  static py::object torque(py::handle self, py::handle q, py::handle qdot, py::handle u) {
    const Rows a = to_rows(q, P, "q"), b = to_rows(qdot, P, "qdot"), c = to_rows(u, S, "u");
    return joint_output(B::torque(plant(self), a.m, b.m, c.m), a.single && b.single && c.single);
  }
  static py::object stiffness_at(py::handle self, py::handle q, py::handle qdot, py::handle u) {
    const Rows a = to_rows(q, P, "q"), b = to_rows(qdot, P, "qdot"), c = to_rows(u, S, "u");
    const MatrixStack K = B::stiffness(plant(self), a.m, b.m, c.m);
    py::array out = stack_view(K, py::handle());
    return (a.single && b.single && c.single) ? py::object(out[py::int_(0)]) : py::object(out);
  }
  static Shaped<TorqueDerivativesBatch> torque_derivatives(py::handle self, py::handle q,
                                                           py::handle qdot, py::handle u) {
    const Rows a = to_rows(q, P, "q"), b = to_rows(qdot, P, "qdot"), c = to_rows(u, S, "u");
    return {B::torque_derivatives(plant(self), a.m, b.m, c.m), a.single && b.single && c.single};
  }
  static Shaped<EquilibriumBatch> equilibrium(py::handle self, py::handle u, py::handle q_init,
                                              py::handle qdot, py::handle tau_ext,
                                              const NewtonSettings& s) {
    const Plant& p = plant(self);
    const Rows ur = to_rows(u, S, "u");
    std::optional<Rows> qi, qd;
    if (!q_init.is_none()) qi = to_rows(q_init, P, "q_init");
    if (!qdot.is_none()) qd = to_rows(qdot, P, "qdot");
    const Eigen::VectorXd te = to_vector(tau_ext, "tau_ext", P);
    Shaped<EquilibriumBatch> r;
    r.single = ur.single && (!qi || qi->single) && (!qd || qd->single);
    const ReleaseGil nogil(ur.m.rows());
    r.value = B::equilibrium(p, ur.m, qi ? &qi->m : nullptr, qd ? &qd->m : nullptr, te, s);
    return r;
  }
  static Shaped<ImpedanceBatch> impedance(py::handle self, py::handle u, py::handle q_init,
                                          py::handle tau_ext, const NewtonSettings& s) {
    const Plant& p = plant(self);
    const Rows ur = to_rows(u, S, "u");
    std::optional<Rows> qi;
    if (!q_init.is_none()) qi = to_rows(q_init, P, "q_init");
    const Eigen::VectorXd te = to_vector(tau_ext, "tau_ext", P);
    Shaped<ImpedanceBatch> r;
    r.single = ur.single && (!qi || qi->single);
    const ReleaseGil nogil(ur.m.rows());
    r.value = B::impedance(p, ur.m, qi ? &qi->m : nullptr, te, s);
    return r;
  }
  static Shaped<StateImpedanceBatch> impedance_at_state(py::handle self, py::handle x, py::handle u,
                                                        py::handle tau_ext,
                                                        const NewtonSettings& s) {
    const Plant& p = plant(self);
    const Rows xr = to_rows(x, 2 * P, "x"), ur = to_rows(u, S, "u");
    const Eigen::VectorXd te = to_vector(tau_ext, "tau_ext", P);
    Shaped<StateImpedanceBatch> r;
    r.single = xr.single && ur.single;
    const ReleaseGil nogil(ur.m.rows());
    r.value = B::impedance_at_state(p, xr.m, ur.m, te, s);
    return r;
  }
  static auto ranges(py::handle self, int grid_points, int refine_iterations) {
    const Plant& p = plant(self);
    RangeSettings s;
    s.grid_points = grid_points;
    s.refine_iterations = refine_iterations;
    FeatureRanges<P> r;
    {
      py::gil_scoped_release nogil;
      r = compute_ranges(p, s);
    }
    return py::make_tuple(Eigen::VectorXd(r.lower), Eigen::VectorXd(r.upper));
  }
};

template <class Plant>
PlantInfo bind_plant(py::module_& m) {
  using Params = typename Plant::Params;
  constexpr int P = Plant::P, S = Plant::S, NF = num_features<P>();
  const std::string cname = Plant::kClassName;

  PlantInfo info;
  info.name = Plant::kName;
  info.class_name = cname;
  info.summary = Plant::kSummary;
  info.role = Plant::kRole;
  info.P = P;
  info.S = S;
  info.NF = NF;
  info.has_servo = Plant::kHasServo;
  info.has_hand = JointDynamics<Plant>::kHasHand;
  info.commands = Plant::commands();
  info.feature_names = feature_names<P>();

  py::class_<Params> pc(m, (cname + "Params").c_str(),
                        ("Parameters of " + cname + ": " + Plant::kSummary).c_str());
  pc.def(py::init<>());
  for_each_param<Plant>([&](const auto& f) { bind_param(pc, f, &info.params); });
  if constexpr (has_presets<Plant>::value)
    for (const auto& preset : Plant::presets()) {
      const Params value = preset.params;
      pc.def_static(preset.name.c_str(), [value] { return value; }, preset.doc.c_str());
      info.presets.push_back(preset.name);
    }

  py::class_<Plant> cls(m, cname.c_str(), Plant::kSummary);
  using Fn = PlantMethods<Plant>;
  cls.def(py::init<const Params&>(), py::arg("params"))
      .def_property_readonly("params", &Plant::params, "Parameters (a copy)")
      .def_property_readonly("command_lower", &Fn::command_lower,
                             "lower corner of the admissible command box, shape (S,)")
      .def_property_readonly("command_upper", &Fn::command_upper,
                             "upper corner of the admissible command box, shape (S,)")
      .def_property_readonly("damping", &Fn::damping,
                             "joint viscous damping b, shape (P, P) [N m s/rad]");
  using Body = std::decay_t<decltype(std::declval<const Plant&>().joint())>;
  if constexpr (Body::kConstantInertia) {
    cls.def_property_readonly("inertia", &Fn::inertia, "link inertia I, shape (P, P) [kg m^2]");
  } else {
    bind_body_methods<Plant>(cls);
  }

  cls.def(
      "torque", &Fn::torque, py::arg("q"), py::arg("qdot"), py::arg("u"),
      "Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)\n"
      "or (N, S); a single row broadcasts. A float for one point of a one-joint plant.");
  cls.def("stiffness_at", &Fn::stiffness_at, py::arg("q"), py::arg("qdot"), py::arg("u"),
          "Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]");
  cls.def("torque_derivatives", &Fn::torque_derivatives, py::arg("q"), py::arg("qdot"),
          py::arg("u"),
          "Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.");
  cls.def(
      "equilibrium", &Fn::equilibrium, py::arg("u"), py::arg("q_init") = py::none(),
      py::arg("qdot") = py::none(), py::arg("tau_ext") = py::none(),
      py::arg("settings") = NewtonSettings{},
      "Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),\n"
      "u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).\n"
      "Returns an EquilibriumResult.");
  cls.def("impedance", &Fn::impedance, py::arg("u"), py::arg("q_init") = py::none(),
          py::arg("tau_ext") = py::none(), py::arg("settings") = NewtonSettings{},
          "Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,\n"
          "J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, "
          "residual.");
  cls.def("impedance_at_state", &Fn::impedance_at_state, py::arg("x"), py::arg("u"),
          py::arg("tau_ext") = py::none(), py::arg("settings") = NewtonSettings{},
          "Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves\n"
          "tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,\n"
          "P_k = d vec(K)/dx. Returns a StateImpedanceResult.");
  cls.def("ranges", &Fn::ranges, py::arg("grid_points") = 0, py::arg("refine_iterations") = 60,
          "Admissible feature ranges over the command box: (lower, upper), each (NF,) for\n"
          "phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.");

  if constexpr (has_closed_forms<Plant>::value) {
    cls.def(
        "closed_form_equilibrium",
        [](const Plant& p, py::handle u) {
          const Rows ur = to_rows(u, S, "u");
          check_rows("u", ur.m, S);
          RowMatrix out(ur.m.rows(), Eigen::Index{Plant::P});
          for (Eigen::Index n = 0; n < ur.m.rows(); ++n) {
            const Vec<double, Plant::P> q0 = p.closed_form_equilibrium(row_at<S>(ur.m, n));
            for (int j = 0; j < Plant::P; ++j) out(n, j) = q0[j];
          }
          return joint_output(std::move(out), ur.single);
        },
        py::arg("u"), "Equilibrium q0(u) in closed form (docs/models.md)");
    cls.def(
        "closed_form_stiffness",
        [](const Plant& p, py::handle u) -> py::object {
          const Rows ur = to_rows(u, S, "u");
          check_rows("u", ur.m, S);
          MatrixStack K(ur.m.rows(), P, P);
          for (Eigen::Index n = 0; n < ur.m.rows(); ++n)
            K.set(n, p.closed_form_stiffness(row_at<S>(ur.m, n)));
          if (Plant::P == 1) {
            RowMatrix k = Eigen::Map<const RowMatrix>(K.data.data(), K.n, 1);
            return joint_output(std::move(k), ur.single);
          }
          py::array out = stack_view(K, py::handle());
          return ur.single ? py::object(out[py::int_(0)]) : py::object(out);
        },
        py::arg("u"), "Equilibrium stiffness K(u) in closed form (docs/models.md)");
  }
  return info;
}

}  // namespace impedance_transfer::bindings
