// Bindings of the ILQG solver (ilqg.hpp, ilqg_rows.hpp) and its cost bases
// (cost.hpp): settings, problem and result structs, and one `ilqg_solve`
// overload per discrete model (the one-joint plants' dynamics and the VSA
// pendulum benchmark here; the multi-joint plants in ilqg_arms.cpp, servo lag
// in ilqg_servo.cpp).
#include "bindings.hpp"
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

namespace {

// Pickling: a solution is plain data (matrices, numbers, the status), so its state is a
// tuple of its fields, checked for consistent shapes when it is read back.
py::tuple stack_state(const MatrixStack& m) {
  return py::make_tuple(m.n, m.rows, m.cols,
                        Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                            m.data.data(), static_cast<Eigen::Index>(m.data.size()))));
}
MatrixStack stack_from_state(const py::handle& h) {
  const auto t = h.cast<py::tuple>();
  if (t.size() != 4) throw InvalidArgument("a pickled matrix stack must hold 4 values");
  MatrixStack m(t[0].cast<Eigen::Index>(), t[1].cast<Eigen::Index>(), t[2].cast<Eigen::Index>());
  const auto v = t[3].cast<Eigen::VectorXd>();
  if (m.n < 0 || m.rows < 0 || m.cols < 0 || v.size() != m.n * m.rows * m.cols)
    throw InvalidArgument("a pickled matrix stack's data does not fit its shape");
  for (Eigen::Index i = 0; i < v.size(); ++i) m.data[static_cast<std::size_t>(i)] = v[i];
  return m;
}

void bind_types(py::module_& m) {
  py::enum_<BasisKind>(m, "BasisKind", "Cost basis functions (cost.hpp)")
      .value("terminal_squared_error", BasisKind::TerminalSquaredError)
      .value("terminal_negative", BasisKind::TerminalNegative)
      .value("running_squared_error", BasisKind::RunningSquaredError)
      .value("command_squared", BasisKind::CommandSquared)
      .value("command_rate_squared", BasisKind::CommandRateSquared)
      .value("torque_squared", BasisKind::TorqueSquared)
      .value("hand_terminal_squared_error", BasisKind::HandTerminalSquaredError)
      .value("hand_terminal_velocity", BasisKind::HandTerminalVelocity)
      .value("hand_running_squared_error", BasisKind::HandRunningSquaredError);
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

  using S = IlqgSettings;
  py::class_<S> s(m, "IlqgSettings", "ILQG solver settings (ilqg.hpp)");
  def_settings(
      s, field("max_iterations", &S::max_iterations, "iteration budget"),
      field("cost_tolerance", &S::cost_tolerance,
            "relative cost change after a full step, or (iLQR) predicted decrease of the "
            "full step with mu below mu_min"),
      field("gradient_tolerance", &S::gradient_tolerance, "projected gradient inf-norm"),
      field("second_order", &S::second_order,
            "True: DDP (second-order dynamics terms); False: iLQR; None: by rule for the "
            "plant and cost (docs/ilqg-modes.md)"),
      field("mu_init", &S::mu_init, "initial Levenberg-Marquardt regulariser on Q_uu"),
      field("mu_min", &S::mu_min, "below this mu is set to 0"),
      field("mu_max", &S::mu_max, "cap of mu"),
      field("mu_factor", &S::mu_factor, "schedule factor (Tassa et al. 2012)"),
      field("gauss_newton_mu", &S::gauss_newton_mu,
            "iLQR: a backward pass failing at mu >= this is retried with the cost's "
            "Gauss-Newton Hessian"),
      field("max_extension", &S::max_extension,
            "iLQR: after a full step that beat its predicted decrease, one longer step along "
            "it (alpha up to this) is tried; 1 turns it off"),
      field("line_search_steps", &S::line_search_steps, "step sizes 1, f, f^2, ..."),
      field("line_search_factor", &S::line_search_factor, "f"),
      field("armijo", &S::armijo, "accept if actual >= armijo * predicted decrease"),
      field("max_stall", &S::max_stall, "rejected iterations at mu_max before stalled"),
      field("box_qp_iterations", &S::box_qp_iterations, "box QP iteration bound"),
      field("minimise_expected_cost", &S::minimise_expected_cost,
            "with noise: minimise Phi(U) with W(U)'s dependence on U, from the fixed point"));

  py::class_<IlqgProblemSpec>(m, "IlqgProblemSpec",
                              "Problem of an ILQG solve besides the model and the start state")
      .def(py::init<>())
      .def_readwrite("bases", &IlqgProblemSpec::bases)
      .def_readwrite("horizon", &IlqgProblemSpec::horizon, "number of steps N")
      .def_readwrite("dt", &IlqgProblemSpec::dt, "time step [s]")
      .def_readwrite("integrate_running", &IlqgProblemSpec::integrate_running,
                     "running costs times dt (True) or plain per-step sums (False)")
      .def_readwrite("lower", &IlqgProblemSpec::lower,
                     "command box lower (NU,); empty: the plant's")
      .def_readwrite("upper", &IlqgProblemSpec::upper)
      .def_readwrite("noise_additive", &IlqgProblemSpec::noise_additive, "(NU,) or one value")
      .def_readwrite("noise_multiplicative", &IlqgProblemSpec::noise_multiplicative)
      .def_readwrite("u_previous", &IlqgProblemSpec::u_previous, "u_{-1} for command-rate costs")
      .def_readwrite("settings", &IlqgProblemSpec::settings);

  py::class_<IlqgHistory>(m, "IlqgHistory", "Per-iteration history of an ILQG solve")
      .def_readonly("cost", &IlqgHistory::cost, "(expected) cost after each iteration")
      .def_readonly("mu", &IlqgHistory::mu, "regulariser of the backward pass")
      .def_readonly("alpha", &IlqgHistory::alpha,
                    "accepted step size (above 1: an iLQR longer step), 0 if rejected")
      .def_readonly("expected_reduction", &IlqgHistory::expected_reduction)
      .def_readonly("gradient", &IlqgHistory::gradient, "projected gradient at the start")
      .def_readonly("accepted", &IlqgHistory::accepted)
      .def(py::pickle(
          [](const IlqgHistory& h) {
            return py::make_tuple(h.cost, h.mu, h.alpha, h.expected_reduction, h.gradient,
                                  h.accepted);
          },
          [](const py::tuple& t) {
            if (t.size() != 6) throw InvalidArgument("a pickled IlqgHistory must hold 6 values");
            IlqgHistory h;
            h.cost = t[0].cast<Eigen::VectorXd>();
            h.mu = t[1].cast<Eigen::VectorXd>();
            h.alpha = t[2].cast<Eigen::VectorXd>();
            h.expected_reduction = t[3].cast<Eigen::VectorXd>();
            h.gradient = t[4].cast<Eigen::VectorXd>();
            h.accepted = t[5].cast<Eigen::Matrix<bool, Eigen::Dynamic, 1>>();
            return h;
          }));

  using R = IlqgSolution;
  py::class_<R>(m, "IlqgResult",
                "ILQG solution: the closed-loop policy u = clamp(controls[t] + gains[t] (x - "
                "states[t]))")
      .def_readonly("states", &R::states, "(N+1, NX)")
      .def_readonly("controls", &R::controls, "(N, NU)")
      .def_property_readonly(
          "gains", [](py::object self) { return stack_view(self.cast<const R&>().gains, self); },
          "(N, NU, NX) feedback gains L_t")
      .def_readonly("feedforward", &R::feedforward, "(N, NU)")
      .def_readonly("noise_weights", &R::noise_weights,
                    "(N, NU) weights W of the expected cost: expected_cost = cost + sum W (a + m "
                    "u)^2 (zeros without noise)")
      .def_property_readonly(
          "gains_previous_command",
          [](py::object self) -> py::object {
            const R& r = self.cast<const R&>();
            if (r.gains_previous_command.n == 0) return py::none();
            return stack_view(r.gains_previous_command, self);
          },
          "(N, NU, NU) gains on u_{t-1} with a command-rate cost, else None")
      .def_readonly("psi", &R::psi, "per-basis values (MWAL, eqs. 20-23)")
      .def_readonly("lower", &R::lower, "command box of the policy")
      .def_readonly("upper", &R::upper)
      .def_readonly("status", &R::status)
      .def_property_readonly("converged", &R::converged)
      .def_readonly("iterations", &R::iterations)
      .def_readonly("cost", &R::cost, "deterministic cost of the nominal trajectory")
      .def_readonly("expected_cost", &R::expected_cost,
                    "cost + noise term: the second-order expected cost of the policy "
                    "controls[t] + gains[t] (x - states[t]) under the noise")
      .def_readonly("mu", &R::mu)
      .def_readonly("projected_gradient", &R::projected_gradient)
      .def_readonly("backward_failures", &R::backward_failures)
      .def_readonly("noise_updates", &R::noise_updates,
                    "outer updates of the noise weights, with minimise_expected_cost also "
                    "its gradients (0 without noise)")
      .def_readonly("solve_time_s", &R::solve_time_s)
      .def_readonly("second_order", &R::second_order,
                    "the mode the solve ended in: DDP (True) or iLQR (False)")
      .def_readonly("dt", &R::dt, "time step [s]")
      .def_readonly("history", &R::history)
      .def(
          "policy",
          [](const R& r, int t, py::handle x, py::handle lower, py::handle upper) -> py::object {
            if (t < 0 || t >= r.controls.rows())
              throw InvalidArgument("t must be in [0, " + std::to_string(r.controls.rows()) +
                                    "), got " + std::to_string(t));
            const Rows xr = to_rows(x, r.states.cols(), "x");
            check_rows("x", xr.m, r.states.cols());
            const Eigen::Index nu = r.controls.cols();
            const Eigen::VectorXd lo = lower.is_none() ? r.lower : to_vector(lower, "lower", nu);
            const Eigen::VectorXd hi = upper.is_none() ? r.upper : to_vector(upper, "upper", nu);
            const Eigen::Map<const RowMatrix> L = r.gains[t];
            RowMatrix u(xr.m.rows(), r.controls.cols());
            for (Eigen::Index n = 0; n < xr.m.rows(); ++n) {
              const Eigen::VectorXd dx = (xr.m.row(n) - r.states.row(t)).transpose();
              const Eigen::VectorXd un = r.controls.row(t).transpose() + L * dx;
              u.row(n) = un.cwiseMax(lo).cwiseMin(hi).transpose();
            }
            if (xr.single) return py::cast(Eigen::VectorXd(u.row(0).transpose()));
            return py::cast(std::move(u));
          },
          py::arg("t"), py::arg("x"), py::arg("lower") = py::none(), py::arg("upper") = py::none(),
          "Closed-loop command at step t for states x (NX,) or (B, NX), clamped to [lower, upper]\n"
          "(default: the solve's command box)")
      .def(py::pickle(
          [](const R& r) {
            return py::make_tuple(r.states, r.controls, stack_state(r.gains), r.feedforward,
                                  r.noise_weights, stack_state(r.gains_previous_command), r.psi,
                                  r.lower, r.upper, r.status, r.iterations,
                                  py::make_tuple(r.cost, r.expected_cost, r.mu,
                                                 r.projected_gradient, r.solve_time_s, r.dt),
                                  r.backward_failures, r.noise_updates, r.second_order, r.history);
          },
          [](const py::tuple& t) {
            if (t.size() != 16) throw InvalidArgument("a pickled IlqgResult must hold 16 values");
            R r;
            r.states = t[0].cast<RowMatrix>();
            r.controls = t[1].cast<RowMatrix>();
            r.gains = stack_from_state(t[2]);
            r.feedforward = t[3].cast<RowMatrix>();
            r.noise_weights = t[4].cast<RowMatrix>();
            r.gains_previous_command = stack_from_state(t[5]);
            r.psi = t[6].cast<Eigen::VectorXd>();
            r.lower = t[7].cast<Eigen::VectorXd>();
            r.upper = t[8].cast<Eigen::VectorXd>();
            r.status = t[9].cast<IlqgStatus>();
            r.iterations = t[10].cast<int>();
            const auto d = t[11].cast<py::tuple>();
            r.cost = d[0].cast<double>();
            r.expected_cost = d[1].cast<double>();
            r.mu = d[2].cast<double>();
            r.projected_gradient = d[3].cast<double>();
            r.solve_time_s = d[4].cast<double>();
            r.dt = d[5].cast<double>();
            r.backward_failures = t[12].cast<int>();
            r.noise_updates = t[13].cast<int>();
            r.second_order = t[14].cast<bool>();
            r.history = t[15].cast<IlqgHistory>();
            const Eigen::Index N = r.controls.rows(), NU = r.controls.cols();
            if (r.states.rows() != N + 1 || r.gains.n != N || r.gains.rows != NU ||
                r.gains.cols != r.states.cols() || r.lower.size() != NU || r.upper.size() != NU)
              throw InvalidArgument("a pickled IlqgResult's shapes do not fit together");
            return r;
          }));

  py::class_<KktColumns>(m, "KktColumns",
                         "First-order optimality conditions of a demonstration, linear in the "
                         "cost weights (inverse_kkt.hpp)")
      .def_readonly("states", &KktColumns::states, "(N+1, NX) rollout of U from x0")
      .def_readonly("gradient", &KktColumns::gradient, "(N NU, I) dpsi_i/dU, row t NU + k")
      .def_readonly("noise", &KktColumns::noise,
                    "(N NU, I) noise-term columns at the gains of the weights (0 without noise)")
      .def_readonly("noise_weights", &KktColumns::noise_weights, "(N, NU) W(U; w)")
      .def_readonly("psi", &KktColumns::psi, "(I,) per-basis values of the rollout")
      .def_readonly("noise_ok", &KktColumns::noise_ok,
                    "Q_uu of the policy positive definite at some rung of the ladder")
      .def_readonly("mu", &KktColumns::mu, "regulariser of the gains");

  py::class_<KktExpansionBase>(m, "KktExpansion",
                               "The expansion of a demonstration for its KKT columns "
                               "(inverse_kkt.hpp)")
      .def(
          "columns",
          [](const KktExpansionBase& e, py::handle weights) {
            const Eigen::VectorXd w =
                weights.is_none() ? Eigen::VectorXd() : to_flat(weights, "weights");
            py::gil_scoped_release nogil;
            return e.columns(w);
          },
          py::arg("weights") = py::none(),
          "KktColumns; weights (one per basis) give the noise columns' gains");

  py::class_<VsaPendulum>(
      m, "VsaPendulum",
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
          [](const VsaPendulum& p, py::handle x0, py::handle U) {
            p.validate();
            const Eigen::VectorXd x = to_vector(x0, "x0", 2);
            if (x.size() != 2) throw InvalidArgument("x0 must have 2 elements");
            for (int i = 0; i < 2; ++i) require_finite("x0", x[i]);
            const Rows u = to_rows(U, 2, "U");
            check_rows("U", u.m, 2, /*allow_empty=*/true);
            RowMatrix X(u.m.rows() + 1, 2);
            Vec<double, 2> xs = x;
            X(0, 0) = xs[0], X(0, 1) = xs[1];
            for (Eigen::Index t = 0; t < u.m.rows(); ++t) {
              xs = p.step<double>(xs, row_at<2>(u.m, t));
              X(t + 1, 0) = xs[0], X(t + 1, 1) = xs[1];
            }
            return X;
          },
          py::arg("x0"), py::arg("U"), "states (T+1, 2) under commands U (T, 2)");
}

}  // namespace

void bind_ilqg(py::module_& m) {
  bind_types(m);
  m.def(
      "ilqg_solve",
      [](const VsaPendulum& model, py::handle x0, IlqgProblemSpec spec, const py::list& u_init,
         Integrator, int threads) {
        model.validate();
        spec.dt = model.dt;  // the pendulum carries its own time step
        return solve_model(model, x0, spec, u_init, threads);
      },
      py::arg("dynamics"), py::arg("x0"), py::arg("problem"), py::arg("u_init") = py::list(),
      py::arg("method") = Integrator::Euler, py::arg("threads") = 1, kSolveDoc);
  bind_registry_solvers<SolverGroup::OneJoint>(m);
  bind_ilqg_arms(m);
  bind_ilqg_servo(m);
}

}  // namespace impedance_transfer::bindings
