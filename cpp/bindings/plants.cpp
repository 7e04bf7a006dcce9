// Bindings of the plant registry (plants.hpp), their parameter structs, the
// Newton settings and the solver status enum.
#include "bindings.hpp"
#include "impedance_transfer/plants.hpp"
#include "plant_binder.hpp"

namespace impedance_transfer::bindings {

namespace {

template <class Params>
void bind_joint_fields(py::class_<Params>& c) {
  c.def_property(
       "inertia", [](const Params& p) { return Eigen::MatrixXd(p.joint.inertia); },
       [](Params& p, const Eigen::MatrixXd& v) {
         if (v.rows() != p.joint.inertia.rows() || v.cols() != p.joint.inertia.cols())
           throw InvalidArgument("inertia must be a (P, P) matrix");
         p.joint.inertia = v;
       },
       "link inertia I (P, P) [kg m^2]")
      .def_property(
          "damping", [](const Params& p) { return Eigen::MatrixXd(p.joint.damping); },
          [](Params& p, const Eigen::MatrixXd& v) {
            if (v.rows() != p.joint.damping.rows() || v.cols() != p.joint.damping.cols())
              throw InvalidArgument("damping must be a (P, P) matrix");
            p.joint.damping = v;
          },
          "joint viscous damping b (P, P) [N m s/rad]");
}

template <class Plant>
void bind_ideal_vsa(py::module_& m, const char* name, const char* pname) {
  using Params = typename Plant::Params;
  py::class_<Params> pc(m, pname, "Parameters of the ideal VSA (eq. 6)");
  pc.def(py::init<>())
      .def_readwrite("q0_max", &Params::q0_max, "equilibrium command range +-q0_max [rad]")
      .def_readwrite("k_min", &Params::k_min, "stiffness command lower bound [N m/rad]")
      .def_readwrite("k_max", &Params::k_max, "stiffness command upper bound [N m/rad]");
  bind_joint_fields(pc);
  bind_plant<Plant, Params>(m, name,
                            "Ideal VSA, eq. (6): tau_i = k_i (q0_i - q_i), u = (q0_1..q0_P, k_1..k_P)");
}

}  // namespace

void bind_plants(py::module_& m) {
  py::enum_<SolveStatus>(m, "SolveStatus", "Outcome of an iterative solve")
      .value("converged", SolveStatus::Converged)
      .value("max_iterations", SolveStatus::MaxIterations)
      .value("stalled", SolveStatus::Stalled)
      .value("singular", SolveStatus::Singular)
      .value("non_finite", SolveStatus::NonFinite);

  py::class_<NewtonSettings>(m, "NewtonSettings", "Settings of the equilibrium Newton solve")
      .def(py::init<>())
      .def_readwrite("max_iterations", &NewtonSettings::max_iterations)
      .def_readwrite("residual_tol", &NewtonSettings::residual_tol)
      .def_readwrite("step_tol", &NewtonSettings::step_tol)
      .def_readwrite("max_step", &NewtonSettings::max_step)
      .def_readwrite("max_backtracks", &NewtonSettings::max_backtracks)
      .def_readwrite("singular_tol", &NewtonSettings::singular_tol);

  bind_ideal_vsa<IdealVSA1>(m, "IdealVSA", "IdealVSAParams");
  bind_ideal_vsa<IdealVSA2>(m, "IdealVSA2", "IdealVSA2Params");

  {
    using Params = Maccepa::Params;
    py::class_<Params> pc(m, "MaccepaParams", "Parameters of the MACCEPA (eq. 7)");
    pc.def(py::init<>())
        .def_readwrite("B", &Params::B, "lever arm on the joint [m]")
        .def_readwrite("C", &Params::C, "lever length on motor 1 [m]")
        .def_readwrite("r", &Params::r, "pretension drum radius [m]")
        .def_readwrite("kappa", &Params::kappa, "spring constant [N/m]")
        .def_readwrite("u1_max", &Params::u1_max, "equilibrium motor range +-u1_max [rad]")
        .def_readwrite("u2_min", &Params::u2_min, "pretension motor lower bound [rad]")
        .def_readwrite("u2_max", &Params::u2_max, "pretension motor upper bound [rad]");
    bind_joint_fields(pc);
    bind_plant<Maccepa, Params>(m, "Maccepa", "MACCEPA, eq. (7)")
        .def("closed_form_stiffness", &Maccepa::closed_form_stiffness, py::arg("u"),
             "k at equilibrium: kappa B C r u2 / (C - B)");
  }
  {
    using Params = EdinburghSEA::Params;
    py::class_<Params> pc(m, "EdinburghSEAParams", "Parameters of the Edinburgh SEA (eq. 8)");
    pc.def(py::init<>())
        .def_static("hardware", &EdinburghSEA::hardware, "Howard's lab device geometry")
        .def_readwrite("L", &Params::L, "servo lever length [m]")
        .def_readwrite("h", &Params::h, "horizontal offset of the lever pivots [m]")
        .def_readwrite("d", &Params::d, "vertical offset of the lever pivots [m]")
        .def_readwrite("a", &Params::a, "link attachment radius [m]")
        .def_readwrite("kappa", &Params::kappa, "spring constant [N/m]")
        .def_readwrite("s0", &Params::s0, "spring rest length [m]")
        .def_readwrite("u_min", &Params::u_min, "servo command lower bound [rad]")
        .def_readwrite("u_max", &Params::u_max, "servo command upper bound [rad]");
    bind_joint_fields(pc);
    bind_plant<EdinburghSEA, Params>(m, "EdinburghSEA", "Edinburgh SEA, eq. (8)");
  }
  {
    using Params = HumanWrist::Params;
    py::class_<Params> pc(m, "HumanWristParams", "Parameters of the two-muscle wrist (eqs. 25-29)");
    pc.def(py::init<>())
        .def_property(
            "A", [](const Params& p) { return Eigen::MatrixXd(p.A); },
            [](Params& p, const Eigen::MatrixXd& v) {
              if (v.rows() != p.A.rows() || v.cols() != p.A.cols())
                throw InvalidArgument("A must be a (M, P) = (2, 1) moment-arm matrix");
              p.A = v;
            },
            "moment arms (M, P) [m], flexor first")
        .def_readwrite("k0", &Params::k0, "muscle base stiffness [N/m]")
        .def_readwrite("g_k", &Params::g_k, "muscle stiffness gain [N/m]")
        .def_readwrite("b0", &Params::b0, "muscle base damping [N s/m]")
        .def_readwrite("g_b", &Params::g_b, "muscle damping gain [N s/m]")
        .def_readwrite("g_r", &Params::g_r, "rest-length gain per muscle (M,) [m]")
        .def_readwrite("pretension", &Params::pretension, "l_(q=0) - l_0 per muscle (M,) [m]")
        .def_readwrite("u_min", &Params::u_min, "activation lower bound")
        .def_readwrite("u_max", &Params::u_max, "activation upper bound");
    bind_joint_fields(pc);
    bind_plant<HumanWrist, Params>(m, "HumanWrist", "Two-muscle human wrist, eqs. (25)-(29)")
        .def("closed_form_equilibrium", &HumanWrist::closed_form_equilibrium, py::arg("u"),
             "eq. (31)")
        .def("closed_form_stiffness", &HumanWrist::closed_form_stiffness, py::arg("u"), "eq. (32)");
  }
}

}  // namespace impedance_transfer::bindings
