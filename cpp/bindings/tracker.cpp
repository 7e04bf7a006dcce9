// Bindings of the eq. (18) tracker (tracker.hpp): one <Plant>Tracker class
// per plant of the registry, with a single-step call and a batch call that
// runs a whole reference trajectory in C++ with the GIL released, optionally
// co-simulating the joint dynamics (with servo lag).
#include "impedance_transfer/tracker.hpp"

#include "bindings.hpp"
#include "common.hpp"
#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bindings {

namespace {

// Plant-independent view of TrackerInfo for Python.
struct StepInfo {
  unsigned status = 0;
  Eigen::VectorXd phi, error, u_dot;
  double sigma_min = 0, lambda = 0, residual = 0;
  int newton_iterations = 0;
};

template <int P, int S>
StepInfo to_step_info(const TrackerInfo<P, S>& i) {
  StepInfo s;
  s.status = i.status;
  s.phi = i.phi;
  s.error = i.error;
  s.u_dot = i.u_dot;
  s.sigma_min = i.sigma_min;
  s.lambda = i.lambda;
  s.residual = i.residual;
  s.newton_iterations = i.newton_iterations;
  return s;
}

template <class V>
V fixed_vector(const Eigen::VectorXd& v, const char* name) {
  if (v.size() != V::RowsAtCompileTime)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(V::RowsAtCompileTime) +
                          " elements, got " + std::to_string(v.size()));
  return v;
}

template <class Plant, bool kServo>
py::dict run_track(Tracker<Plant> tracker, const RowMatrixRef& targets, const Vec<double, Plant::S>& u_init,
                   bool simulate, const std::optional<Eigen::VectorXd>& x0, double servo_alpha,
                   Integrator method) {
  constexpr int P = Plant::P, S = Plant::S, NF = num_features<P>();
  using Dyn = JointDynamics<Plant, kServo>;
  constexpr int NX = Dyn::NX;
  const Eigen::Index T = targets.rows();
  RowMatrix U(T, S), PHI(T, NF), E(T, NF);
  RowMatrix X(simulate ? T + 1 : 0, NX);
  Eigen::VectorXi status(T), newton(T);
  Eigen::VectorXd sigma(T);
  Vec<double, S> u_final;
  const Dyn dyn(tracker.plant(), servo_alpha);
  Vec<double, NX> x;
  if (simulate) {
    if (x0) {
      x = fixed_vector<Vec<double, NX>>(*x0, "x0");
      if (!x.allFinite()) throw InvalidArgument("x0 must be finite");
    } else {  // at rest at the equilibrium of u_init, servos settled
      x.setZero();
      x.template head<P>() = equilibrium(tracker.plant(), u_init).q0;
      if constexpr (kServo) x.template segment<S>(2 * P) = u_init;
    }
    X.row(0) = x.transpose();
  }
  {
    py::gil_scoped_release nogil;
    tracker.reset(u_init);
    Vec<double, S> u = tracker.plant().command_box().clamp(u_init), un;
    TrackerInfo<P, S> info;
    const double dt = tracker.settings().dt;
    for (Eigen::Index t = 0; t < T; ++t) {
      const Vec<double, NF> target = targets.row(t).transpose();
      tracker.step(u, target, &un, &info);
      U.row(t) = u.transpose();
      PHI.row(t) = info.phi.transpose();
      E.row(t) = info.error.transpose();
      status[t] = static_cast<int>(info.status);
      newton[t] = info.newton_iterations;
      sigma[t] = info.sigma_min;
      if (simulate) {
        x = dyn.template step<double>(x, u, dt, method);
        X.row(t + 1) = x.transpose();
      }
      u = un;
    }
    u_final = u;
  }
  py::dict d;
  d["u"] = U;
  d["phi"] = PHI;
  d["error"] = E;
  d["status"] = status;
  d["newton_iterations"] = newton;
  d["sigma_min"] = sigma;
  d["u_next"] = Eigen::VectorXd(u_final);
  d["x"] = simulate ? py::object(py::cast(X)) : py::object(py::none());
  return d;
}

template <class Plant>
void bind_tracker_for(py::module_& m, const std::string& name) {
  using T = Tracker<Plant>;
  constexpr int P = Plant::P, S = Plant::S, NF = T::NF;
  py::class_<T>(m, name.c_str(),
                "Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).\n"
                "Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.")
      .def(py::init([](const Plant& plant, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       double kappa_p, double dt, const Eigen::VectorXd& rate_limit,
                       const Eigen::VectorXi& priority, double nullspace_gain,
                       const Eigen::VectorXd& preferred_command, double dls_epsilon,
                       double dls_lambda_max, double dls_error_gain, int newton_iterations, int newton_backtracks,
                       double newton_tol) {
             FeatureRanges<P> r;
             r.lower = fixed_vector<Vec<double, NF>>(lower, "ranges.lower");
             r.upper = fixed_vector<Vec<double, NF>>(upper, "ranges.upper");
             typename T::Settings s;
             s.kappa_p = kappa_p;
             s.dt = dt;
             s.rate_limit = fixed_vector<Vec<double, S>>(rate_limit, "rate_limit");
             if (priority.size() != NF)
               throw InvalidArgument("priority must have " + std::to_string(NF) + " elements, got " +
                                     std::to_string(priority.size()));
             s.priority = priority;
             s.nullspace_gain = nullspace_gain;
             s.preferred_command = fixed_vector<Vec<double, S>>(preferred_command, "preferred_command");
             s.dls_epsilon = dls_epsilon;
             s.dls_lambda_max = dls_lambda_max;
             s.dls_error_gain = dls_error_gain;
             s.newton_iterations = newton_iterations;
             s.newton_backtracks = newton_backtracks;
             s.newton_tol = newton_tol;
             return T(plant, r, s);
           }),
           py::arg("plant"), py::arg("ranges_lower"), py::arg("ranges_upper"), py::arg("kappa_p"),
           py::arg("dt"), py::arg("rate_limit"), py::arg("priority"), py::arg("nullspace_gain"),
           py::arg("preferred_command"), py::arg("dls_epsilon"), py::arg("dls_lambda_max"),
           py::arg("dls_error_gain"), py::arg("newton_iterations"), py::arg("newton_backtracks"), py::arg("newton_tol"))
      .def_property_readonly_static("P", [](py::object) { return P; })
      .def_property_readonly_static("S", [](py::object) { return S; })
      .def_property_readonly_static("NF", [](py::object) { return NF; })
      .def_property_readonly("preferred_command",
                             [](const T& t) { return Eigen::VectorXd(t.settings().preferred_command); })
      .def("reset", [](T& t, const Vec<double, S>& u) { t.reset(u); }, py::arg("u"),
           "Full equilibrium solve at u: the warm start of the next step")
      .def("invalidate", &T::invalidate, "Forget the warm start (the next step solves from scratch)")
      .def(
          "step",
          [](T& t, const Vec<double, S>& u, const Vec<double, NF>& phi_target) {
            Vec<double, S> un;
            TrackerInfo<P, S> info;
            t.step(u, phi_target, &un, &info);
            return py::make_tuple(Eigen::VectorXd(un), to_step_info(info));
          },
          py::arg("u"), py::arg("phi_target"),
          "One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).\n"
          "Never raises on NaN: the status flags say what happened.")
      .def(
          "step_checked",
          [](T& t, const Eigen::VectorXd& u, const Eigen::VectorXd& phi_target) {
            if (u.size() != S)
              throw InvalidArgument("u must have shape (" + std::to_string(S) + ",), got " +
                                    std::to_string(u.size()) + " elements");
            if (phi_target.size() != NF)
              throw InvalidArgument("phi_target must have shape (" + std::to_string(NF) +
                                    ",), got " + std::to_string(phi_target.size()) + " elements");
            const CommandBox<S>& box = t.plant().command_box();
            for (int i = 0; i < S; ++i) {
              if (!std::isfinite(u[i]))
                throw InvalidArgument("u contains a non-finite value " + format_value(u[i]) +
                                      " at [" + std::to_string(i) + "]");
              if (u[i] < box.lower[i] - 1e-9 || u[i] > box.upper[i] + 1e-9)
                throw InvalidArgument("u[" + std::to_string(i) + "] = " + format_value(u[i]) +
                                      " is outside the admissible command box [" +
                                      format_value(box.lower[i]) + ", " + format_value(box.upper[i]) +
                                      "] of " + Plant::kName);
            }
            for (int f = 0; f < NF; ++f)
              if (!std::isfinite(phi_target[f]))
                throw InvalidArgument("phi_target contains a non-finite value " +
                                      format_value(phi_target[f]) + " at [" + std::to_string(f) + "]");
            Vec<double, S> un;
            TrackerInfo<P, S> info;
            t.step(Vec<double, S>(u), Vec<double, NF>(phi_target), &un, &info);
            return py::make_tuple(Eigen::VectorXd(un), to_step_info(info));
          },
          py::arg("u"), py::arg("phi_target"),
          "As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite\n"
          "value or a command outside the box (what Tracker.step in Python calls).")
      .def(
          "step_status",
          [](T& t, const Vec<double, S>& u, const Vec<double, NF>& phi_target) {
            Vec<double, S> un;
            TrackerInfo<P, S> info;
            const unsigned st = t.step(u, phi_target, &un, &info);
            return py::make_tuple(Eigen::VectorXd(un), st);
          },
          py::arg("u"), py::arg("phi_target"), "As step, returning only (u_next, status) (lower overhead)")
      .def(
          "track",
          [](const T& t, RowMatrixRef targets, const Eigen::VectorXd& u_init, bool simulate, bool servo,
             std::optional<Eigen::VectorXd> x0, double servo_alpha, Integrator method) {
            check_batch("phi_target", targets, NF);
            const Vec<double, S> u0 = fixed_vector<Vec<double, S>>(u_init, "u_init");
            if (!u0.allFinite()) throw InvalidArgument("u_init must be finite");
            if (simulate && servo) require_positive("servo_alpha", servo_alpha);
            if (servo) return run_track<Plant, true>(t, targets, u0, simulate, x0, servo_alpha, method);
            return run_track<Plant, false>(t, targets, u0, simulate, x0, servo_alpha, method);
          },
          py::arg("phi_target"), py::arg("u_init"), py::arg("simulate") = false,
          py::arg("servo") = false, py::arg("x0") = py::none(), py::arg("servo_alpha") = 25.0,
          py::arg("method") = Integrator::RK4,
          "Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm\n"
          "start is untouched), GIL released. Returns dict: u (T, S) command of each period,\n"
          "phi (T, NF) features at that command, error (T, NF) normalised, status (T,),\n"
          "newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint\n"
          "dynamics driven by u (with servo lag if servo) when simulate, else None.");
}

}  // namespace

void bind_tracker(py::module_& m) {
  py::class_<StepInfo>(m, "TrackerStepInfo", "Diagnostics of one tracker step")
      .def_readonly("status", &StepInfo::status, "TrackerFlag bit set (0 = tracking normally)")
      .def_readonly("phi", &StepInfo::phi, "features (q0, vech K) at the input command")
      .def_readonly("error", &StepInfo::error, "normalised target - phi (0 for untracked features)")
      .def_readonly("u_dot", &StepInfo::u_dot, "applied command rate [command unit/s]")
      .def_readonly("sigma_min", &StepInfo::sigma_min, "smallest singular value of normalised J")
      .def_readonly("damping", &StepInfo::lambda, "DLS damping lambda used")
      .def_readonly("newton_iterations", &StepInfo::newton_iterations)
      .def_readonly("residual", &StepInfo::residual, "equilibrium residual [N m]");
  m.attr("TRACKER_FLAGS") = py::dict(
      py::arg("box_active") = static_cast<unsigned>(kTrackerBoxActive),
      py::arg("rate_limited") = static_cast<unsigned>(kTrackerRateLimited),
      py::arg("damped") = static_cast<unsigned>(kTrackerDamped),
      py::arg("not_converged") = static_cast<unsigned>(kTrackerNotConverged),
      py::arg("non_finite_target") = static_cast<unsigned>(kTrackerNonFiniteTarget),
      py::arg("non_finite_command") = static_cast<unsigned>(kTrackerNonFiniteCommand),
      py::arg("non_finite_impedance") = static_cast<unsigned>(kTrackerNonFiniteImpedance));
  bind_tracker_for<IdealVSA1>(m, "IdealVSATracker");
  bind_tracker_for<IdealVSA2>(m, "IdealVSA2Tracker");
  bind_tracker_for<Maccepa>(m, "MaccepaTracker");
  bind_tracker_for<EdinburghSEA>(m, "EdinburghSEATracker");
  bind_tracker_for<HumanWrist>(m, "HumanWristTracker");
}

}  // namespace impedance_transfer::bindings
