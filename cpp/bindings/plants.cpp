// Bindings of the plant registry (plants.hpp): every plant, its Params, the
// shared result types of the batch methods (batch.hpp), the Newton settings
// and status, and the registry itself as _core.PLANTS.
#include "impedance_transfer/plants.hpp"
#include "bindings.hpp"
#include "plant_binder.hpp"

namespace impedance_transfer::bindings {

namespace {

void bind_results(py::module_& m) {
  py::class_<Shaped<EquilibriumBatch>> eq(m, "EquilibriumResult",
                                          "Equilibrium solves (eq. 14), one per command row");
  eq.def_property_readonly(
      "q0",
      [](py::object self) {
        const auto& s = self.cast<const Shaped<EquilibriumBatch>&>();
        return joint_output(s.value.q0, s.single);
      },
      "equilibrium q0: a float for one command of a one-joint plant, else (P,), (N,) or (N, P) "
      "[rad]");
  def_rows(
      eq, "status", [](const auto& r) -> const auto& { return r.status; }, "SolveStatus per row");
  def_rows(
      eq, "iterations", [](const auto& r) -> const auto& { return r.iterations; },
      "Newton iterations per row");
  def_rows(
      eq, "residual", [](const auto& r) -> const auto& { return r.residual; },
      "|tau(q0) + tau_ext|_inf per row [N m]");
  eq.def_property_readonly(
      "converged",
      [](const Shaped<EquilibriumBatch>& s) -> py::object {
        Eigen::Matrix<bool, Eigen::Dynamic, 1> ok(s.value.status.size());
        for (std::size_t i = 0; i < s.value.status.size(); ++i)
          ok[i] = s.value.status[i] == SolveStatus::Converged ||
                  s.value.status[i] == SolveStatus::Singular;
        return s.single ? py::cast(bool(ok[0])) : py::cast(ok);
      },
      "whether each row reached the residual tolerance (a singular stiffness counts)");

  py::class_<Shaped<ImpedanceBatch>> imp(
      m, "ImpedanceResult",
      "Equilibrium impedance per command row (eqs. 14-17); vec is column-major");
  def_rows(imp, "q0", [](const auto& r) -> const auto& { return r.q0; }, "(N, P) [rad]");
  def_rows(imp, "K", [](const auto& r) -> const auto& { return r.K; }, "(N, P, P) [N m/rad]");
  def_rows(imp, "J_q0", [](const auto& r) -> const auto& { return r.J_q0; }, "(N, P, S) d q0 / du");
  def_rows(
      imp, "J_k", [](const auto& r) -> const auto& { return r.J_k; }, "(N, P*P, S) d vec(K) / du");
  def_rows(
      imp, "status", [](const auto& r) -> const auto& { return r.status; }, "SolveStatus per row");
  def_rows(imp, "iterations", [](const auto& r) -> const auto& { return r.iterations; }, "(N,)");
  def_rows(imp, "residual", [](const auto& r) -> const auto& { return r.residual; }, "(N,) [N m]");

  py::class_<Shaped<StateImpedanceBatch>> st(
      m, "StateImpedanceResult",
      "Impedance along states (eqs. 14-17 with the state's velocity); vec is column-major");
  def_rows(st, "q0", [](const auto& r) -> const auto& { return r.q0; }, "(N, P) [rad]");
  def_rows(st, "K", [](const auto& r) -> const auto& { return r.K; }, "(N, P, P) at the state");
  def_rows(st, "J_q0", [](const auto& r) -> const auto& { return r.J_q0; }, "(N, P, S)");
  def_rows(st, "J_k", [](const auto& r) -> const auto& { return r.J_k; }, "(N, P*P, S)");
  def_rows(st, "P_q0", [](const auto& r) -> const auto& { return r.P_q0; }, "(N, P, 2P) d q0 / dx");
  def_rows(
      st, "P_k", [](const auto& r) -> const auto& { return r.P_k; }, "(N, P*P, 2P) d vec(K) / dx");
  def_rows(
      st, "status", [](const auto& r) -> const auto& { return r.status; }, "SolveStatus per row");
  def_rows(st, "iterations", [](const auto& r) -> const auto& { return r.iterations; }, "(N,)");
  def_rows(st, "residual", [](const auto& r) -> const auto& { return r.residual; }, "(N,)");

  py::class_<Shaped<TorqueDerivativesBatch>> td(
      m, "TorqueDerivatives",
      "Exact torque derivatives (forward-mode AD); second derivatives are vec(d(dtau/dq)/dz)");
  def_rows(td, "tau", [](const auto& r) -> const auto& { return r.tau; }, "(N, P) [N m]");
  def_rows(td, "dtau_dq", [](const auto& r) -> const auto& { return r.dtau_dq; }, "(N, P, P)");
  def_rows(
      td, "dtau_dqdot", [](const auto& r) -> const auto& { return r.dtau_dqdot; }, "(N, P, P)");
  def_rows(td, "dtau_du", [](const auto& r) -> const auto& { return r.dtau_du; }, "(N, P, S)");
  def_rows(
      td, "d2tau_dq2", [](const auto& r) -> const auto& { return r.d2tau_dq2; }, "(N, P*P, P)");
  def_rows(
      td, "d2tau_dqdqdot", [](const auto& r) -> const auto& { return r.d2tau_dqdqdot; },
      "(N, P*P, P)");
  def_rows(
      td, "d2tau_dqdu", [](const auto& r) -> const auto& { return r.d2tau_dqdu; }, "(N, P*P, S)");
}

void bind_registry_types(py::module_& m) {
  py::enum_<PlantRole>(m, "PlantRole", "Whether a plant models a human demonstrator or a robot")
      .value("human", PlantRole::Human)
      .value("robot", PlantRole::Robot);
  py::class_<SignalInfo>(m, "SignalInfo", "A named signal: name, unit, meaning")
      .def_readonly("name", &SignalInfo::name)
      .def_readonly("unit", &SignalInfo::unit)
      .def_readonly("doc", &SignalInfo::doc)
      .def("__repr__", [](const SignalInfo& s) {
        return "SignalInfo(" + s.name + " [" + s.unit + "]: " + s.doc + ")";
      });
  py::class_<ParamInfo>(m, "ParamInfo", "One plant parameter: name, unit, doc, default, shape")
      .def_readonly("name", &ParamInfo::name)
      .def_readonly("unit", &ParamInfo::unit)
      .def_readonly("doc", &ParamInfo::doc)
      .def_readonly("default", &ParamInfo::default_value)
      .def_property_readonly("shape", [](const ParamInfo& p) {
        py::tuple t(p.shape.size());
        for (std::size_t i = 0; i < p.shape.size(); ++i) t[i] = p.shape[i];
        return t;
      });
  py::class_<PlantInfo>(m, "PlantInfo", "The registry entry of one plant (plants.hpp)")
      .def_readonly("name", &PlantInfo::name, "unique snake_case name")
      .def_readonly("class_name", &PlantInfo::class_name, "Python class name")
      .def_readonly("summary", &PlantInfo::summary)
      .def_readonly("role", &PlantInfo::role)
      .def_readonly("P", &PlantInfo::P, "number of joints")
      .def_readonly("S", &PlantInfo::S, "number of commands")
      .def_readonly("NF", &PlantInfo::NF, "number of features (q0, vech K)")
      .def_readonly("has_servo", &PlantInfo::has_servo, "servo-lag dynamics available")
      .def_readonly("has_hand", &PlantInfo::has_hand,
                    "a two-link arm: M(q), hand kinematics, endpoint stiffness")
      .def_readonly("commands", &PlantInfo::commands)
      .def_readonly("params", &PlantInfo::params)
      .def_readonly("presets", &PlantInfo::presets, "names of the preset parameter sets")
      .def_readonly("feature_names", &PlantInfo::feature_names)
      .def("__repr__", [](const PlantInfo& p) { return "PlantInfo(" + p.name + ")"; });
}

}  // namespace

void bind_plants(py::module_& m) {
  py::enum_<SolveStatus>(m, "SolveStatus", "Outcome of an iterative solve")
      .value("converged", SolveStatus::Converged)
      .value("max_iterations", SolveStatus::MaxIterations)
      .value("stalled", SolveStatus::Stalled)
      .value("singular", SolveStatus::Singular)
      .value("non_finite", SolveStatus::NonFinite);

  py::class_<NewtonSettings> ns(m, "NewtonSettings", "Settings of the equilibrium Newton solve");
  def_settings(ns, field("max_iterations", &NewtonSettings::max_iterations, "iteration bound"),
               field("residual_tol", &NewtonSettings::residual_tol,
                     "|tau + tau_ext|_inf [N m] for convergence"),
               field("step_tol", &NewtonSettings::step_tol, "|dq|_inf [rad] of a stalled step"),
               field("max_step", &NewtonSettings::max_step, "trust radius on |dq|_inf [rad]"),
               field("max_backtracks", &NewtonSettings::max_backtracks,
                     "line-search halvings per iteration"),
               field("singular_tol", &NewtonSettings::singular_tol,
                     "smallest stiffness eigenvalue treated as nonsingular"));

  bind_results(m);
  bind_registry_types(m);
  py::list registry;
  for_each_plant_type([&](auto plant) { registry.append(bind_plant<decltype(plant)>(m)); });
  m.attr("PLANTS") = registry;
}

}  // namespace impedance_transfer::bindings
