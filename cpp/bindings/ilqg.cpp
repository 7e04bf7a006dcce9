// Bindings of the ILQG solver (ilqg.hpp) and its cost bases (cost.hpp): one
// overloaded `ilqg_solve` / `ilqg_solve_batch` per discrete model (every
// plant's JointDynamics, with servo where it exists, and the VSA pendulum).
// Solves release the GIL; batches loop over std::threads in C++.
#include "bindings.hpp"
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg(py::module_& m) {
  py::enum_<BasisKind>(m, "BasisKind", "Cost basis functions (cost.hpp)")
      .value("terminal_squared_error", BasisKind::TerminalSquaredError)
      .value("terminal_negative", BasisKind::TerminalNegative)
      .value("running_squared_error", BasisKind::RunningSquaredError)
      .value("command_squared", BasisKind::CommandSquared)
      .value("command_rate_squared", BasisKind::CommandRateSquared)
      .value("torque_squared", BasisKind::TorqueSquared);
  py::class_<CostBasis>(m, "CostBasis", "One weighted cost basis: kind, index, target, weight")
      .def(py::init([](BasisKind k, int index, double target, double weight) {
             return CostBasis{k, index, target, weight};
           }),
           py::arg("kind"), py::arg("index") = 0, py::arg("target") = 0.0, py::arg("weight") = 1.0)
      .def_readwrite("kind", &CostBasis::kind)
      .def_readwrite("index", &CostBasis::index)
      .def_readwrite("target", &CostBasis::target)
      .def_readwrite("weight", &CostBasis::weight);
  py::enum_<IlqgStatus>(m, "IlqgStatus", "Termination status of an ILQG solve")
      .value("converged", IlqgStatus::Converged)
      .value("max_iterations", IlqgStatus::MaxIterations)
      .value("stalled", IlqgStatus::Stalled)
      .value("diverged", IlqgStatus::Diverged);
  py::class_<IlqgSettings>(m, "IlqgSettings", "ILQG solver settings (ilqg.hpp)")
      .def(py::init<>())
      .def_readwrite("max_iterations", &IlqgSettings::max_iterations)
      .def_readwrite("cost_tolerance", &IlqgSettings::cost_tolerance)
      .def_readwrite("gradient_tolerance", &IlqgSettings::gradient_tolerance)
      .def_readwrite("second_order", &IlqgSettings::second_order)
      .def_readwrite("mu_init", &IlqgSettings::mu_init)
      .def_readwrite("mu_min", &IlqgSettings::mu_min)
      .def_readwrite("mu_max", &IlqgSettings::mu_max)
      .def_readwrite("mu_factor", &IlqgSettings::mu_factor)
      .def_readwrite("line_search_steps", &IlqgSettings::line_search_steps)
      .def_readwrite("line_search_factor", &IlqgSettings::line_search_factor)
      .def_readwrite("armijo", &IlqgSettings::armijo)
      .def_readwrite("max_stall", &IlqgSettings::max_stall)
      .def_readwrite("box_qp_iterations", &IlqgSettings::box_qp_iterations);
  py::class_<SolveArgs>(m, "IlqgArgs", "Problem description of an ILQG solve (besides model, x0)")
      .def(py::init<>())
      .def_readwrite("bases", &SolveArgs::bases)
      .def_readwrite("horizon", &SolveArgs::horizon, "number of steps N")
      .def_readwrite("dt", &SolveArgs::dt, "time step [s]")
      .def_readwrite("integrate_running", &SolveArgs::integrate_running,
                     "running costs times dt (True) or plain per-step sums (False)")
      .def_readwrite("u_init", &SolveArgs::u_init, "(N, NU) warm start or None (box midpoint)")
      .def_readwrite("settings", &SolveArgs::settings)
      .def_readwrite("noise_additive", &SolveArgs::noise_additive)
      .def_readwrite("noise_multiplicative", &SolveArgs::noise_multiplicative)
      .def_readwrite("lower", &SolveArgs::lower, "command box lower (NU,) or None: the plant's")
      .def_readwrite("upper", &SolveArgs::upper)
      .def_readwrite("u_previous", &SolveArgs::u_previous, "u_{-1} for command-rate costs")
      .def_readwrite("command_rate", &SolveArgs::command_rate);

  py::class_<VsaPendulum>(m, "VsaPendulum",
                          "Benchmark VSA pendulum: I qddot = -mgl sin q - b qdot + (k0 + u2)(u1 - q), "
                          "explicit Euler")
      .def(py::init<>())
      .def_readwrite("gravity_torque", &VsaPendulum::gravity_torque)
      .def_readwrite("damping", &VsaPendulum::damping)
      .def_readwrite("inertia", &VsaPendulum::inertia)
      .def_readwrite("base_stiffness", &VsaPendulum::base_stiffness)
      .def_readwrite("dt", &VsaPendulum::dt)
      .def_readwrite("lower", &VsaPendulum::lower)
      .def_readwrite("upper", &VsaPendulum::upper)
      .def(
          "rollout",
          [](const VsaPendulum& p, const Eigen::VectorXd& x0, RowMatrixRef U) {
            p.validate();
            if (x0.size() != 2 || !x0.allFinite()) throw InvalidArgument("x0 must be 2 finite values");
            check_batch("U", U, 2);
            RowMatrix X(U.rows() + 1, 2);
            Vec<double, 2> x = x0;
            X(0, 0) = x[0], X(0, 1) = x[1];  // element-wise: see dynamics.cpp's rollout
            for (Eigen::Index t = 0; t < U.rows(); ++t) {
              x = p.step<double>(x, row<2>(U, t));
              X(t + 1, 0) = x[0], X(t + 1, 1) = x[1];
            }
            return X;
          },
          py::arg("x0"), py::arg("U"), "states (T+1, 2) under commands U (T, 2)");
  m.def(
      "ilqg_solve",
      [](const VsaPendulum& model, RowMatrixRef X0, SolveArgs a, Integrator, int threads) {
        model.validate();
        a.dt = model.dt;
        return dispatch(model, X0, a, threads);
      },
      py::arg("dynamics"), py::arg("x0"), py::arg("args"), py::arg("method") = Integrator::Euler,
      py::arg("threads") = 1, kSolveDoc);

  bind_dyn_solver<JointDynamics<IdealVSA1>>(m);
  bind_dyn_solver<JointDynamics<IdealVSA2>>(m);
  bind_dyn_solver<JointDynamics<Maccepa>>(m);
  bind_dyn_solver<JointDynamics<EdinburghSEA>>(m);
  bind_ilqg_servo(m);
}

}  // namespace impedance_transfer::bindings
