// Bindings of the open-loop stochastic optimal control (open_loop.hpp): the
// spec, status and solution, and per plant's dynamics (every registered plant,
// the hand force field included) `open_loop_solve` and `open_loop_cost` (Phi,
// its adjoint gradient and the per-sample costs, for checks and scoring).
#include "impedance_transfer/open_loop.hpp"
#include "bindings.hpp"
#include "common.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bindings {

namespace {

// The draws (K, N, NU) as a flat sample-major vector (K = 0: an empty array).
std::vector<double> draws(py::handle eps, int N, int NU, const char* name = "eps") {
  const py::array_t<double> a = as_float_array(eps, name);
  if (a.size() == 0) return {};
  if (a.ndim() != 3 || a.shape(1) != N || a.shape(2) != NU)
    throw InvalidArgument(std::string(name) + " must have shape (K, " + std::to_string(N) + ", " +
                          std::to_string(NU) + "), got " + std::to_string(a.ndim()) +
                          " dimensions of size " + std::to_string(a.size()));
  return std::vector<double>(a.data(), a.data() + a.size());
}

template <class Dyn>
Substepped<DiscreteJointModel<Dyn>> model_of(const Dyn& dyn, double dt, Integrator method,
                                             int substeps) {
  check_time_step(dt);
  if (substeps < 1 || substeps > 1000)
    throw InvalidArgument("substeps must be in [1, 1000], got " + std::to_string(substeps));
  return {DiscreteJointModel<Dyn>(dyn, dt / substeps, method), substeps};
}

template <class Dyn>
void bind_dyn(py::module_& m) {
  constexpr int NX = Dyn::NX, NU = Dyn::NU;
  m.def(
      "open_loop_solve",
      [](const Dyn& dyn, py::handle x0, const OpenLoopSpec& spec, py::handle eps, py::handle u_init,
         Integrator method, int substeps, int threads, py::handle force_eps) {
        const auto model = model_of(dyn, spec.dt, method, substeps);
        const Eigen::VectorXd x = to_vector(x0, "x0", NX);
        std::vector<double> e = draws(eps, spec.horizon, NU);
        std::vector<double> fe = draws(force_eps, spec.horizon, 2, "force_eps");
        RowMatrix U0;
        if (!u_init.is_none()) U0 = to_rows(u_init, NU, "u_init").m;
        py::gil_scoped_release nogil;
        return solve_open_loop(model, Vec<double, NX>(x), spec, std::move(e), U0, threads,
                               std::move(fe));
      },
      py::arg("dynamics"), py::arg("x0"), py::arg("spec"), py::arg("eps"),
      py::arg("u_init") = py::none(), py::arg("method") = Integrator::RK4, py::arg("substeps") = 1,
      py::arg("threads") = 1, py::arg("force_eps") = py::array_t<double>(),
      "Minimises the sample average of the cost over the draws eps (K, N, NU) of the\n"
      "executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).");
  m.def(
      "open_loop_cost",
      [](const Dyn& dyn, py::handle x0, py::handle U, const OpenLoopSpec& spec, py::handle eps,
         Integrator method, int substeps, int threads, py::handle force_eps) {
        const auto model = model_of(dyn, spec.dt, method, substeps);
        const Eigen::VectorXd x = to_vector(x0, "x0", NX);
        const Rows u = to_rows(U, NU, "U");
        if (u.m.rows() != spec.horizon)
          throw InvalidArgument("U must have horizon = " + std::to_string(spec.horizon) +
                                " rows, got " + std::to_string(u.m.rows()));
        check_rows("U", u.m, NU);
        std::vector<double> e = draws(eps, spec.horizon, NU);
        std::vector<double> fe = draws(force_eps, spec.horizon, 2, "force_eps");
        std::vector<Vec<double, NU>> Uv(spec.horizon);
        for (int t = 0; t < spec.horizon; ++t) Uv[t] = u.m.row(t).transpose();
        double phi;
        std::vector<double> g, per;
        {
          py::gil_scoped_release nogil;
          auto c = make_sample_average_cost(model, Vec<double, NX>(x), spec, std::move(e), threads,
                                            std::move(fe));
          phi = c.value_gradient(Uv, &g, &per);
          if (c.samples() == 0) per.clear();
        }
        RowMatrix G = Eigen::Map<const RowMatrix>(g.data(), spec.horizon, NU);
        Eigen::VectorXd P =
            Eigen::Map<const Eigen::VectorXd>(per.data(), static_cast<Eigen::Index>(per.size()));
        return py::make_tuple(phi, G, P);
      },
      py::arg("dynamics"), py::arg("x0"), py::arg("U"), py::arg("spec"), py::arg("eps"),
      py::arg("method") = Integrator::RK4, py::arg("substeps") = 1, py::arg("threads") = 1,
      py::arg("force_eps") = py::array_t<double>(),
      "(Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).");
}

}  // namespace

void bind_open_loop(py::module_& m) {
  py::enum_<OpenLoopStatus>(m, "OpenLoopStatus", "Termination status of an open-loop solve")
      .value("converged", OpenLoopStatus::Converged)
      .value("max_iterations", OpenLoopStatus::MaxIterations)
      .value("stalled", OpenLoopStatus::Stalled)
      .value("diverged", OpenLoopStatus::Diverged);
  using S = OpenLoopSpec;
  py::class_<S>(m, "OpenLoopSpec", "Problem of an open-loop solve besides the model, x0, draws")
      .def(py::init<>())
      .def_readwrite("bases", &S::bases)
      .def_readwrite("horizon", &S::horizon, "number of steps N")
      .def_readwrite("dt", &S::dt, "time step [s]")
      .def_readwrite("integrate_running", &S::integrate_running, "running costs times dt")
      .def_readwrite("lower", &S::lower, "command box lower (NU,); empty: the plant's")
      .def_readwrite("upper", &S::upper)
      .def_readwrite("noise_additive", &S::noise_additive, "a: (NU,) or one value")
      .def_readwrite("noise_multiplicative", &S::noise_multiplicative, "m: (NU,) or one value")
      .def_readwrite("clamp", &S::clamp, "the executed command saturates at the box")
      .def_readwrite("force_noise", &S::force_noise,
                     "sigma_f [N] of a random hand force per step (arms), draws force_eps")
      .def_readwrite("max_iterations", &S::max_iterations)
      .def_readwrite("gradient_tolerance", &S::gradient_tolerance, "projected gradient inf-norm")
      .def_readwrite("cost_tolerance", &S::cost_tolerance,
                     "relative decrease of Phi that, three steps in a row, also converges");
  using R = OpenLoopSolution;
  py::class_<R>(m, "OpenLoopSolution", "An open-loop plan and its sample-average cost")
      .def_readonly("controls", &R::controls, "(N, NU) the plan")
      .def_readonly("states", &R::states, "(N + 1, NX) its noise-free rollout")
      .def_readonly("sample_costs", &R::sample_costs, "(K,) cost of each sampled rollout")
      .def_readonly("cost", &R::cost, "Phi: the sample-average cost at the plan")
      .def_readonly("nominal_cost", &R::nominal_cost, "cost of the noise-free rollout")
      .def_readonly("projected_gradient", &R::projected_gradient)
      .def_readonly("status", &R::status)
      .def_readonly("iterations", &R::iterations)
      .def_readonly("evaluations", &R::evaluations, "values of Phi")
      .def_readonly("gradients", &R::gradients, "adjoint gradients of Phi")
      .def_readonly("hessian_products", &R::hessian_products, "Gauss-Newton products (CG)")
      .def_readonly("solve_time_s", &R::solve_time_s)
      .def_property_readonly("converged", &R::converged);
  for_each_plant_type([&](auto plant) {
    using Plant = decltype(plant);
    bind_dyn<JointDynamics<Plant, false>>(m);
  });
}

}  // namespace impedance_transfer::bindings
