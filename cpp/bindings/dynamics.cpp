// Bindings of the state-space joint dynamics and integrators (dynamics.hpp)
// for every plant of the registry, and with servo lag for those that have it.
// Each is also reachable from its plant class: <Plant>.Dynamics and
// <Plant>.ServoDynamics (None without servo lag).
#include "impedance_transfer/dynamics.hpp"

#include "bindings.hpp"
#include "common.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bindings {

namespace {

// Rows of (N, n) keep the caller's shape: one point in, one point out.
inline py::object rows_output(RowMatrix rows, bool single) {
  if (single) return py::cast(Eigen::VectorXd(rows.row(0).transpose()));
  return py::cast(std::move(rows));
}

// A (2, 2) matrix from a float, a (2, 2) array or 4 values; the name is in every error.
inline Mat<double, 2, 2> to_mat2(py::handle obj, const char* name) {
  const py::array_t<double> a = as_float_array(obj, name);
  const double* v = a.data();
  Mat<double, 2, 2> m;
  if (a.size() == 1 && a.ndim() <= 1)
    m = Mat<double, 2, 2>::Identity() * v[0];
  else if (a.size() == 4 && (a.ndim() == 1 || (a.ndim() == 2 && a.shape(0) == 2)))
    m << v[0], v[1], v[2], v[3];
  else
    throw InvalidArgument(std::string(name) + " must be a float or have shape (2, 2), got " +
                          std::to_string(a.size()) + " values");
  return m;
}

void bind_force_field(py::module_& m) {
  py::class_<HandForceField>(
      m, "HandForceField",
      "Hand force field F = K_f (x - origin) + B_f xdot [N] acting on an arm's hand; K_f = beta n "
      "n'\n"
      "is the divergent field of Burdet et al. (2001) (n the unit normal of the reach).")
      .def(py::init([](py::handle stiffness, py::handle damping, py::handle origin) {
             HandForceField f;
             if (!stiffness.is_none()) f.stiffness = to_mat2(stiffness, "stiffness");
             if (!damping.is_none()) f.damping = to_mat2(damping, "damping");
             if (!origin.is_none()) f.origin = to_vector(origin, "origin", 2);
             f.validate();
             return f;
           }),
           py::arg("stiffness") = py::none(), py::arg("damping") = py::none(),
           py::arg("origin") = py::none())
      .def_property_readonly(
          "stiffness", [](const HandForceField& f) { return Eigen::MatrixXd(f.stiffness); },
          "K_f (2, 2) [N/m]")
      .def_property_readonly(
          "damping", [](const HandForceField& f) { return Eigen::MatrixXd(f.damping); },
          "B_f (2, 2) [N s/m]")
      .def_property_readonly(
          "origin", [](const HandForceField& f) { return Eigen::VectorXd(f.origin); },
          "origin of the field (2,) [m]")
      .def(
          "force",
          [](const HandForceField& f, py::handle x, py::handle xdot) {
            const Eigen::VectorXd a = to_vector(x, "x", 2), b = to_vector(xdot, "xdot", 2);
            return Eigen::VectorXd(f.force<double>(Vec<double, 2>(a), Vec<double, 2>(b)));
          },
          py::arg("x"), py::arg("xdot"), "F(x, xdot) (2,) [N]")
      .def("__repr__", [](const HandForceField& f) {
        std::ostringstream os;
        os << "HandForceField(stiffness=[[" << f.stiffness(0, 0) << ", " << f.stiffness(0, 1)
           << "], [" << f.stiffness(1, 0) << ", " << f.stiffness(1, 1) << "]], damping=[["
           << f.damping(0, 0) << ", " << f.damping(0, 1) << "], [" << f.damping(1, 0) << ", "
           << f.damping(1, 1) << "]], origin=[" << f.origin[0] << ", " << f.origin[1] << "])";
        return os.str();
      });
}

inline py::object stack_output(const MatrixStack& s, bool single) {
  py::array a = stack_view(s, py::handle());  // a copy: s is a temporary
  return single ? py::object(a[py::int_(0)]) : py::object(a);
}

// The methods of one dynamics class as plain functions of py::handle
// arguments, `self` included, so that every plant's binding has the same C++
// signature and pybind11's machinery is compiled once per method, not once per
// plant and method (as in plant_binder.hpp).
template <class Dyn>
struct DynamicsMethods {
  static constexpr int NX = Dyn::NX, NU = Dyn::NU;
  using B = DynamicsBatch<Dyn>;

  static const Dyn& dyn(py::handle self) { return self.cast<const Dyn&>(); }

  static py::object f(py::handle self, py::handle x, py::handle u) {
    const Rows a = to_rows(x, NX, "x"), b = to_rows(u, NU, "u");
    return rows_output(B::f(dyn(self), a.m, b.m), a.single && b.single);
  }
  static auto jacobians(py::handle self, py::handle x, py::handle u, bool discrete, double dt,
                        Integrator method) {
    const Rows a = to_rows(x, NX, "x"), b = to_rows(u, NU, "u");
    const bool single = a.single && b.single;
    const JacobianBatch j = B::jacobians(dyn(self), a.m, b.m, discrete, dt, method);
    return py::make_tuple(rows_output(j.value, single), stack_output(j.A, single),
                          stack_output(j.B, single));
  }
  static auto f_jacobians(py::handle self, py::handle x, py::handle u) {
    return jacobians(self, x, u, false, 0.0, Integrator::Euler);
  }
  static py::object step(py::handle self, py::handle x, py::handle u, double dt,
                         Integrator method) {
    const Rows a = to_rows(x, NX, "x"), b = to_rows(u, NU, "u");
    return rows_output(B::step(dyn(self), a.m, b.m, dt, method), a.single && b.single);
  }
  static auto step_jacobians(py::handle self, py::handle x, py::handle u, double dt,
                             Integrator method) {
    return jacobians(self, x, u, true, dt, method);
  }
  static RowMatrix rollout(py::handle self, py::handle x0, py::handle U, double dt,
                           Integrator method) {
    const Dyn& d = dyn(self);
    const Eigen::VectorXd x = to_vector(x0, "x0", NX);
    if (x.size() == 0) throw InvalidArgument("x0 must have " + std::to_string(NX) + " elements");
    const Rows u = to_rows(U, NU, "U");
    const ReleaseGil nogil(u.m.rows());
    return B::rollout(d, x, u.m, dt, method);
  }
  static py::object actuator_torque(py::handle self, py::handle x, py::handle u) {
    const Rows a = to_rows(x, NX, "x"), b = to_rows(u, NU, "u");
    return rows_output(B::actuator_torque(dyn(self), a.m, b.m), a.single && b.single);
  }
  // Hand position (velocity) along states x, for the arms.
  template <bool Velocity>
  static py::object hand(py::handle self, py::handle x) {
    const Dyn& d = dyn(self);
    const Rows a = to_rows(x, NX, "x");
    check_rows("x", a.m, NX);
    RowMatrix out(a.m.rows(), 2);
    for (Eigen::Index n = 0; n < a.m.rows(); ++n) {
      const Vec<double, NX> xn = row_at<NX>(a.m, n);
      const Vec<double, 2> v =
          Velocity ? d.template hand_velocity<double>(xn) : d.template hand_position<double>(xn);
      out(n, 0) = v[0];
      out(n, 1) = v[1];
    }
    return rows_output(std::move(out), a.single);
  }
  static py::object hand_position(py::handle self, py::handle x) { return hand<false>(self, x); }
  static py::object hand_velocity(py::handle self, py::handle x) { return hand<true>(self, x); }
};

template <class Dyn>
py::object bind_dyn(py::module_& m, const std::string& name) {
  using Plant = typename Dyn::Plant;
  static constexpr int NX = Dyn::NX, NU = Dyn::NU;
  py::class_<Dyn> cls(
      m, name.c_str(),
      "State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);\n"
      "with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),\n"
      "u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.");
  cls.def(py::init<const Plant&, double>(), py::arg("plant"), py::arg("servo_alpha") = 25.0)
      .def_property_readonly_static("NX", &static_value<int, NX>, "state dimension")
      .def_property_readonly_static("NU", &static_value<int, NU>, "command dimension")
      .def_property_readonly_static("has_servo", &static_value<bool, Dyn::kHasServo>)
      .def_property_readonly("plant", &Dyn::plant)
      .def_property_readonly("servo_alpha", &Dyn::servo_alpha, "servo bandwidth alpha [1/s]")
      .def_property(
          "tau_ext", [](const Dyn& d) { return Eigen::VectorXd(d.tau_ext()); },
          [](Dyn& d, py::handle t) {
            d.set_tau_ext(PlantBatch<Plant>::external_torque(to_vector(t, "tau_ext", Plant::P)));
          },
          "constant external joint torque (P,) [N m]");
  using Fn = DynamicsMethods<Dyn>;
  cls.def("f", &Fn::f, py::arg("x"), py::arg("u"), "xdot = f(x, u)");
  cls.def("f_jacobians", &Fn::f_jacobians, py::arg("x"), py::arg("u"),
          "(f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact");
  cls.def("step", &Fn::step, py::arg("x"), py::arg("u"), py::arg("dt"),
          py::arg("method") = Integrator::RK4, "x_{t+1} with zero-order hold on u over dt [s]");
  cls.def("step_jacobians", &Fn::step_jacobians, py::arg("x"), py::arg("u"), py::arg("dt"),
          py::arg("method") = Integrator::RK4,
          "(x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact");
  cls.def("rollout", &Fn::rollout, py::arg("x0"), py::arg("U"), py::arg("dt"),
          py::arg("method") = Integrator::RK4,
          "Open-loop simulation: states (T+1, NX) under commands U (T, NU)");
  cls.def("actuator_torque", &Fn::actuator_torque, py::arg("x"), py::arg("u"),
          "actuator torque tau along (x, u) -> (N, P) [N m]");
  if constexpr (Dyn::kHasHand) {
    cls.def_property(
        "force_field", [](const Dyn& d) { return d.force_field(); },
        [](Dyn& d, const HandForceField& f) { d.set_force_field(f); },
        "hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)");
    cls.def("hand_position", &Fn::hand_position, py::arg("x"),
            "hand position (2,) or (N, 2) [m] along states x");
    cls.def("hand_velocity", &Fn::hand_velocity, py::arg("x"),
            "hand velocity (2,) or (N, 2) [m/s] along states x");
  }
  return cls;
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::enum_<Integrator>(m, "Integrator", "Time discretisation of xdot = f(x, u)")
      .value("euler", Integrator::Euler)
      .value("rk4", Integrator::RK4);
  bind_force_field(m);
  for_each_plant_type([&](auto plant) {
    using Plant = decltype(plant);
    const std::string name = Plant::kClassName;
    py::object cls = m.attr(name.c_str());
    cls.attr("Dynamics") = bind_dyn<JointDynamics<Plant>>(m, name + "Dynamics");
    if constexpr (Plant::kHasServo)
      cls.attr("ServoDynamics") = bind_dyn<JointDynamics<Plant, true>>(m, name + "ServoDynamics");
    else
      cls.attr("ServoDynamics") = py::none();
  });
}

}  // namespace impedance_transfer::bindings
