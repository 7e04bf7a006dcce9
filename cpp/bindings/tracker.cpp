// Bindings of the eq. (18) tracker (tracker.hpp) and its tracking loop
// (track.hpp): the settings, step and trajectory results once, and one
// tracker class per plant of the registry (also <Plant>.Tracker).
#include "impedance_transfer/tracker.hpp"

#include "bindings.hpp"
#include "common.hpp"
#include "impedance_transfer/plants.hpp"
#include "impedance_transfer/track.hpp"

namespace impedance_transfer::bindings {

namespace {

// The slice ":" of NumPy indexing.
py::object every_row() {
  return py::reinterpret_steal<py::object>(PySlice_New(nullptr, nullptr, nullptr));
}

// Plant-independent view of TrackerInfo.
struct StepInfo {
  unsigned status = 0;
  Eigen::VectorXd phi, error, u_dot;
  double sigma_min = 0, damping = 0, residual = 0;
  int newton_iterations = 0;
};

template <int P, int S>
StepInfo to_step_info(const TrackerInfo<P, S>& i) {
  return {i.status,    i.phi,    i.error,    i.u_dot,
          i.sigma_min, i.lambda, i.residual, i.newton_iterations};
}

// A fixed-size vector argument of the real-time step: its length and finiteness
// are checked here (the step itself never raises: it flags and holds).
template <int N>
Vec<double, N> fixed_arg(py::handle v, const char* name) {
  const py::array_t<double> a = as_float_array(v, name);
  if (!((a.ndim() == 1 && a.shape(0) == N) || (N == 1 && a.ndim() == 0)))
    throw InvalidArgument(std::string(name) + " must have shape (" + std::to_string(N) +
                          ",), got " + std::to_string(a.size()) + " values in " +
                          std::to_string(a.ndim()) + " dimensions");
  Vec<double, N> out;
  for (int i = 0; i < N; ++i) out[i] = a.data()[i];
  return out;
}

// A bool argument: True/False or numpy.bool_ only (no truthiness of other objects).
bool strict_bool(py::handle v, const char* name) {
  py::detail::make_caster<bool> c;
  if (!c.load(v, false))
    throw py::type_error(std::string(name) + " must be True or False, got " +
                         std::string(py::str(py::repr(v))));
  return static_cast<bool>(c);
}

// The tracker's methods as plain functions whose `self` is a py::handle, so
// that the plants with the same command and feature sizes share one pybind11
// instantiation per method (as in plant_binder.hpp).
template <class Plant>
struct TrackerMethods {
  using T = Tracker<Plant>;
  static constexpr int P = Plant::P, S = Plant::S, NF = T::NF;

  static T& tracker(py::handle self) { return self.cast<T&>(); }

  static Eigen::VectorXi priority(py::handle self) { return tracker(self).priority(); }
  static Eigen::VectorXd rate_limit(py::handle self) { return tracker(self).rate_limit(); }
  static Eigen::VectorXd preferred_command(py::handle self) {
    return tracker(self).preferred_command();
  }
  static void reset(py::handle self, py::handle u) { tracker(self).reset(fixed_arg<S>(u, "u")); }
  static auto step(py::handle self, const Vec<double, S>& u, const Vec<double, NF>& phi_target) {
    Vec<double, S> un;
    TrackerInfo<P, S> info;
    tracker(self).step(u, phi_target, &un, &info);
    return py::make_tuple(Eigen::VectorXd(un), to_step_info(info));
  }
  // The second overload of step and step_status: pybind11 tries it only when the
  // typed one above cannot take the arguments (a list, an integer array, a wrong
  // type or shape), so the float64 fast path costs nothing more; fixed_arg
  // converts what it can and names the argument and its shape otherwise.
  static auto step_any(py::handle self, py::handle u, py::handle phi_target) {
    return step(self, fixed_arg<S>(u, "u"), fixed_arg<NF>(phi_target, "phi_target"));
  }
  static auto step_checked(py::handle self, py::handle u, py::handle phi_target) {
    T& t = tracker(self);
    const Vec<double, S> uc = fixed_arg<S>(u, "u");
    const Vec<double, NF> target = fixed_arg<NF>(phi_target, "phi_target");
    for (int i = 0; i < S; ++i) require_finite("u", uc[i]);
    for (int f = 0; f < NF; ++f) require_finite("phi_target", target[f]);
    check_in_box(t.plant(), "u", RowMatrix(uc.transpose()));
    Vec<double, S> un;
    TrackerInfo<P, S> info;
    t.step(uc, target, &un, &info);
    return py::make_tuple(Eigen::VectorXd(un), to_step_info(info));
  }
  static auto step_status(py::handle self, const Vec<double, S>& u,
                          const Vec<double, NF>& phi_target) {
    Vec<double, S> un;
    TrackerInfo<P, S> info;
    const unsigned st = tracker(self).step(u, phi_target, &un, &info);
    return py::make_tuple(Eigen::VectorXd(un), st);
  }
  static auto step_status_any(py::handle self, py::handle u, py::handle phi_target) {
    return step_status(self, fixed_arg<S>(u, "u"), fixed_arg<NF>(phi_target, "phi_target"));
  }
  // Not a real-time path: every argument is converted here, so that a wrong type
  // is an error naming it rather than pybind11's list of signatures.
  static TrackerResult track(py::handle self, py::handle targets, py::handle u_init,
                             py::handle simulate, py::handle servo, py::handle x0,
                             py::handle servo_alpha, py::handle method) {
    const T& t = tracker(self);
    const Rows tg = to_rows(targets, NF, "phi_target");
    TrackOptions opt;
    opt.simulate = strict_bool(simulate, "simulate");
    opt.servo = strict_bool(servo, "servo");
    opt.servo_alpha = named_cast<double>(servo_alpha, "servo_alpha");
    if (!py::isinstance<Integrator>(method))
      throw py::type_error(
          "method must be an Integrator (Integrator.rk4 or Integrator.euler), got " +
          std::string(py::str(py::repr(method))));
    opt.method = method.cast<Integrator>();
    if (!x0.is_none()) {
      opt.x0 = to_flat(x0, "x0");
      if (opt.x0.size() == 0)  // empty is the core's "at rest" default: say None instead
        throw InvalidArgument("x0 is empty; pass the start state (NX,) or None (at rest)");
    }
    const Eigen::VectorXd u0 = to_vector(u_init, "u_init", S);
    py::gil_scoped_release nogil;
    return impedance_transfer::track(t, tg.m, u0, opt);
  }
};

template <class Plant>
void bind_tracker_for(py::module_& m) {
  using T = Tracker<Plant>;
  using Fn = TrackerMethods<Plant>;
  constexpr int P = Plant::P, S = Plant::S, NF = T::NF;
  const std::string name = std::string(Plant::kClassName) + "Tracker";
  py::class_<T> cls(
      m, name.c_str(),
      "Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).\n"
      "Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.");
  cls.def(py::init([](py::handle plant, py::handle lower, py::handle upper, py::handle s) {
            if (!py::isinstance<Plant>(plant))
              throw py::type_error(std::string("plant must be a ") + Plant::kClassName +
                                   " (the bound C++ plant, Plant.core), got " +
                                   std::string(py::str(py::repr(plant))));
            FeatureRanges<P> r;
            r.lower = fixed_arg<NF>(lower, "ranges_lower");
            r.upper = fixed_arg<NF>(upper, "ranges_upper");
            if (!s.is_none() && !py::isinstance<TrackerSettings>(s))
              throw py::type_error("settings must be a TrackerSettings, got " +
                                   std::string(py::str(py::repr(s))));
            const TrackerSettings settings =
                s.is_none() ? TrackerSettings{} : s.cast<TrackerSettings>();
            return T(plant.cast<const Plant&>(), r, settings);
          }),
          py::arg("plant"), py::arg("ranges_lower"), py::arg("ranges_upper"),
          py::arg("settings") = py::none());
  cls.def_property_readonly_static("P", &static_value<int, P>);
  cls.def_property_readonly_static("S", &static_value<int, S>);
  cls.def_property_readonly_static("NF", &static_value<int, NF>);
  cls.def_property_readonly("settings", &T::settings);
  cls.def_property_readonly("priority", &Fn::priority,
                            "per feature: 0 = not tracked, 1 = primary, 2 = secondary");
  cls.def_property_readonly("rate_limit", &Fn::rate_limit,
                            "resolved |u_dot| limit per command (inf = unlimited)");
  cls.def_property_readonly("preferred_command", &Fn::preferred_command,
                            "resolved preferred command of the nullspace objective");
  cls.def("reset", &Fn::reset, py::arg("u"),
          "Full equilibrium solve at u: the warm start of the next step");
  cls.def("invalidate", &T::invalidate,
          "Forget the warm start (the next step solves from scratch)");
  cls.def(
      "step", &Fn::step, py::arg("u"), py::arg("phi_target"),
      "One control period without argument checks: command u (S,), target phi (NF,) ->\n"
      "(u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.");
  cls.def("step", &Fn::step_any, py::arg("u"), py::arg("phi_target"),
          "The same, for other array-likes (lists, integer arrays); a wrong type or shape\n"
          "raises an error naming the argument and its shape.");
  cls.def("step_checked", &Fn::step_checked, py::arg("u"), py::arg("phi_target"),
          "As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite\n"
          "value or a command outside the box.");
  cls.def("step_status", &Fn::step_status, py::arg("u"), py::arg("phi_target"),
          "As step, returning only (u_next, status) (lower overhead)");
  cls.def("step_status", &Fn::step_status_any, py::arg("u"), py::arg("phi_target"),
          "The same, for other array-likes; a wrong type or shape names the argument.");
  cls.def("track", &Fn::track, py::arg("phi_target"), py::arg("u_init"),
          py::arg("simulate") = false, py::arg("servo") = false, py::arg("x0") = py::none(),
          py::arg("servo_alpha") = 25.0, py::arg("method") = Integrator::RK4,
          "Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm\n"
          "start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with\n"
          "servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a\n"
          "TrackerResult.");
  m.attr(Plant::kClassName).attr("Tracker") = cls;
}

void bind_types(py::module_& m) {
  using S = TrackerSettings;
  py::class_<S> s(m, "TrackerSettings",
                  "Settings of the eq. (18) tracker (checked against the plant when a tracker is "
                  "built).\nrate_limit: empty = unlimited, one value or S values [command unit/s]; "
                  "features / low_priority:\nfeature names (empty = all tracked); "
                  "preferred_command: empty = box centre.");
  def_settings(
      s, field("kappa_p", &S::kappa_p, "feedback gain of r_dot [1/s] (Sec. III-A)"),
      field("dt", &S::dt, "control period [s]"),
      field("rate_limit", &S::rate_limit,
            "max |u_dot| per command [command unit/s]: None/[] unlimited, one value or S values",
            &values_or_scalar),
      field("features", &S::features, "tracked feature names: None/[] all", &names_or_none),
      field("low_priority", &S::low_priority, "features resolved in the nullspace of the others",
            &names_or_none),
      field("nullspace_gain", &S::nullspace_gain, "gain toward the preferred command [1/s]"),
      field("preferred_command", &S::preferred_command,
            "preferred command of the nullspace objective: None/[] the box centre, or S values",
            &values_or_scalar),
      field("dls_epsilon", &S::dls_epsilon, "singular-value threshold of the damping rule"),
      field("dls_lambda_max", &S::dls_lambda_max, "damping at sigma_min = 0"),
      field("dls_error_gain", &S::dls_error_gain, "Levenberg-Marquardt error term gain"),
      field("newton_iterations", &S::newton_iterations, "Newton steps per control period"),
      field("newton_backtracks", &S::newton_backtracks, "halvings per Newton step"),
      field("newton_tol", &S::newton_tol, "equilibrium residual accepted [N m]"));

  py::class_<StepInfo>(m, "TrackerStepInfo", "Diagnostics of one tracker step")
      .def_readonly("status", &StepInfo::status, "TrackerFlag bit set (0 = tracking normally)")
      .def_readonly("phi", &StepInfo::phi, "features (q0, vech K) at the input command")
      .def_readonly("error", &StepInfo::error, "normalised target - phi (0 for untracked features)")
      .def_readonly("u_dot", &StepInfo::u_dot, "applied command rate [command unit/s]")
      .def_readonly("sigma_min", &StepInfo::sigma_min, "smallest singular value of normalised J")
      .def_readonly("damping", &StepInfo::damping, "DLS damping lambda used")
      .def_readonly("newton_iterations", &StepInfo::newton_iterations)
      .def_readonly("residual", &StepInfo::residual, "equilibrium residual [N m]")
      .def(py::pickle(
          [](const StepInfo& i) {
            return py::make_tuple(i.status, i.phi, i.error, i.u_dot, i.sigma_min, i.damping,
                                  i.residual, i.newton_iterations);
          },
          [](const py::tuple& t) {
            if (t.size() != 8)
              throw InvalidArgument("a pickled TrackerStepInfo must hold 8 values");
            return StepInfo{t[0].cast<unsigned>(),        t[1].cast<Eigen::VectorXd>(),
                            t[2].cast<Eigen::VectorXd>(), t[3].cast<Eigen::VectorXd>(),
                            t[4].cast<double>(),          t[5].cast<double>(),
                            t[6].cast<double>(),          t[7].cast<int>()};
          }));

  using R = TrackerResult;
  py::class_<R>(m, "TrackerResult",
                "A tracked trajectory: u[t] is the command held over period t, phi[t] its "
                "features;\nu[0] = u_init, u[t + 1] = step(u[t], phi_target[t]); x[t + 1] is the "
                "state after period t.")
      .def_readonly("u", &R::u, "(T, S) commands")
      .def_readonly("phi", &R::phi, "(T, NF) features (q0, vech K) at u[t], robot units")
      .def_readonly("error", &R::error, "(T, NF) normalised target - phi")
      .def_readonly("status", &R::status, "(T,) TrackerFlag bits")
      .def_readonly("newton_iterations", &R::newton_iterations, "(T,)")
      .def_readonly("sigma_min", &R::sigma_min, "(T,)")
      .def_readonly("u_next", &R::u_next, "(S,) command after the last period")
      .def_property_readonly(
          "x",
          [](py::object self) -> py::object {
            const R& r = self.cast<const R&>();
            if (r.x.rows() == 0) return py::none();
            return matrix_view(r.x, self);
          },
          "(T+1, NX) simulated states, or None")
      .def_readonly("dt", &R::dt, "control period [s]")
      .def_readonly("P", &R::P)
      .def_readonly("servo", &R::servo, "x includes the servo states")
      .def(py::pickle(
          [](const R& r) {
            return py::make_tuple(r.u, r.phi, r.error, r.status, r.newton_iterations, r.sigma_min,
                                  r.u_next, r.x, r.dt, r.P, r.servo);
          },
          [](const py::tuple& t) {
            if (t.size() != 11)
              throw InvalidArgument("a pickled TrackerResult must hold 11 values");
            R r;
            r.u = t[0].cast<RowMatrix>();
            r.phi = t[1].cast<RowMatrix>();
            r.error = t[2].cast<RowMatrix>();
            r.status = t[3].cast<Eigen::Matrix<unsigned, Eigen::Dynamic, 1>>();
            r.newton_iterations = t[4].cast<Eigen::VectorXi>();
            r.sigma_min = t[5].cast<Eigen::VectorXd>();
            r.u_next = t[6].cast<Eigen::VectorXd>();
            r.x = t[7].cast<RowMatrix>();
            r.dt = t[8].cast<double>();
            r.P = t[9].cast<int>();
            r.servo = t[10].cast<bool>();
            const Eigen::Index T = r.u.rows();
            const bool fits = r.phi.rows() == T && r.error.rows() == T && r.status.size() == T &&
                              r.newton_iterations.size() == T && r.sigma_min.size() == T &&
                              r.u_next.size() == r.u.cols() && r.phi.cols() == r.error.cols() &&
                              r.P >= 1 && r.phi.cols() >= r.P &&
                              (r.x.rows() == 0 || r.x.rows() == T + 1);
            if (!fits)
              throw InvalidArgument("a pickled TrackerResult's shapes do not fit together");
            return r;
          }))
      .def_property_readonly(
          "u_after",
          [](const R& r) {
            RowMatrix a(r.u.rows(), r.u.cols());
            if (r.u.rows() > 0) {
              a.topRows(r.u.rows() - 1) = r.u.bottomRows(r.u.rows() - 1);
              a.row(r.u.rows() - 1) = r.u_next.transpose();
            }
            return a;
          },
          "(T, S) the command once target t is processed: u[1:] then u_next")
      .def_property_readonly(
          "t",
          [](const R& r) {
            return Eigen::VectorXd(
                Eigen::VectorXd::LinSpaced(r.u.rows(), 0.0, (r.u.rows() - 1) * r.dt));
          },
          "time of each period [s]")
      .def_property_readonly(
          "q0",
          [](py::object self) {
            const R& r = self.cast<const R&>();
            py::array a = matrix_view(r.phi, self);
            return r.P == 1 ? py::object(a[py::make_tuple(every_row(), 0)])
                            : py::object(a[py::make_tuple(every_row(), py::slice(0, r.P, 1))]);
          },
          "equilibrium at each command: (T,) for one joint, else (T, P) [rad]")
      .def_property_readonly(
          "k",
          [](py::object self) {
            const R& r = self.cast<const R&>();
            py::array a = matrix_view(r.phi, self);
            const py::object all = every_row();
            return r.P == 1 ? py::object(a[py::make_tuple(all, 1)])
                            : py::object(a[py::make_tuple(all, py::slice(r.P, r.phi.cols(), 1))]);
          },
          "stiffness vech(K) at each command: (T,) for one joint, else (T, P(P+1)/2)")
      .def_property_readonly(
          "q",
          [](py::object self) -> py::object {
            const R& r = self.cast<const R&>();
            if (r.x.rows() == 0) return py::none();
            py::array a = matrix_view(r.x, self);
            const py::object all = every_row();
            return r.P == 1 ? py::object(a[py::make_tuple(all, 0)])
                            : py::object(a[py::make_tuple(all, py::slice(0, r.P, 1))]);
          },
          "simulated joint position (T+1,) or (T+1, P) [rad], or None")
      .def(
          "flagged",
          [](const R& r, unsigned flag) {
            Eigen::Matrix<bool, Eigen::Dynamic, 1> out(r.status.size());
            for (Eigen::Index i = 0; i < r.status.size(); ++i) out[i] = (r.status[i] & flag) != 0;
            return out;
          },
          py::arg("flag"), "(T,) whether each period's status has `flag` set");

  m.attr("TRACKER_FLAGS") =
      py::dict(py::arg("box_active") = static_cast<unsigned>(kTrackerBoxActive),
               py::arg("rate_limited") = static_cast<unsigned>(kTrackerRateLimited),
               py::arg("damped") = static_cast<unsigned>(kTrackerDamped),
               py::arg("not_converged") = static_cast<unsigned>(kTrackerNotConverged),
               py::arg("non_finite_target") = static_cast<unsigned>(kTrackerNonFiniteTarget),
               py::arg("non_finite_command") = static_cast<unsigned>(kTrackerNonFiniteCommand),
               py::arg("non_finite_impedance") = static_cast<unsigned>(kTrackerNonFiniteImpedance),
               py::arg("target_saturated") = static_cast<unsigned>(kTrackerTargetSaturated),
               py::arg("non_finite_step") = static_cast<unsigned>(kTrackerNonFiniteStep),
               py::arg("non_finite_state") = static_cast<unsigned>(kTrackerNonFiniteState));
  m.attr("TRACKER_MAX_NORMALISED_ERROR") = kMaxNormalisedError;
  m.attr("TRACKER_MAX_GAIN") = kMaxGain;
  m.attr("MAX_SERVO_ALPHA") = kMaxServoAlpha;
}

}  // namespace

void bind_tracker(py::module_& m) {
  bind_types(m);
  for_each_plant_type([&](auto plant) { bind_tracker_for<decltype(plant)>(m); });
}

}  // namespace impedance_transfer::bindings
