// Bindings of the state-space joint dynamics and integrators (dynamics.hpp)
// for every plant, with and without servo lag.
#include "impedance_transfer/dynamics.hpp"

#include "bindings.hpp"
#include "common.hpp"
#include "impedance_transfer/plants.hpp"

namespace impedance_transfer::bindings {

namespace {

template <class Dyn>
void bind_dyn(py::module_& m, const std::string& name) {
  using Plant = typename Dyn::Plant;
  static constexpr int NX = Dyn::NX, NU = Dyn::NU;
  py::class_<Dyn>(m, name.c_str(),
                  "State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext"
                  " (eq. 25/30); with servo lag x also holds the motor positions and velocities")
      .def(py::init<const Plant&, double>(), py::arg("plant"), py::arg("servo_alpha") = 25.0)
      .def_property_readonly_static("NX", [](py::object) { return NX; }, "state dimension")
      .def_property_readonly_static("NU", [](py::object) { return NU; }, "command dimension")
      .def_property_readonly_static("has_servo", [](py::object) { return Dyn::kHasServo; })
      .def_property_readonly("plant", &Dyn::plant)
      .def_property_readonly("servo_alpha", &Dyn::servo_alpha)
      .def_property(
          "tau_ext", [](const Dyn& d) { return Eigen::VectorXd(d.tau_ext()); },
          [](Dyn& d, const Eigen::VectorXd& t) {
            if (t.size() != Plant::P || !t.allFinite())
              throw InvalidArgument("tau_ext must be a finite vector of length P");
            d.set_tau_ext(t);
          },
          "constant external joint torque [N m]")
      .def(
          "f",
          [](const Dyn& d, RowMatrixRef x, RowMatrixRef u) {
            check_batch("x", x, NX);
            check_batch("u", u, NU, x.rows());
            RowMatrix out(x.rows(), NX);
            for (Eigen::Index n = 0; n < x.rows(); ++n)
              out.row(n) = d.template f<double>(row<NX>(x, n), row<NU>(u, n)).transpose();
            return out;
          },
          py::arg("x"), py::arg("u"), "xdot = f(x, u) for rows x (N, NX), u (N, NU)")
      .def(
          "f_jacobians",
          [](const Dyn& d, RowMatrixRef x, RowMatrixRef u) {
            check_batch("x", x, NX);
            check_batch("u", u, NU, x.rows());
            const Eigen::Index N = x.rows();
            RowMatrix xd(N, NX);
            auto fx = new_array3(N, NX, NX), fu = new_array3(N, NX, NU);
            for (Eigen::Index n = 0; n < N; ++n) {
              Vec<double, NX> v;
              Mat<double, NX, NX> A;
              Mat<double, NX, NU> B;
              d.f_jacobians(row<NX>(x, n), row<NU>(u, n), &v, &A, &B);
              xd.row(n) = v.transpose();
              set3(fx, n, A);
              set3(fu, n, B);
            }
            return py::make_tuple(xd, fx, fu);
          },
          py::arg("x"), py::arg("u"), "(f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact")
      .def(
          "step",
          [](const Dyn& d, RowMatrixRef x, RowMatrixRef u, double dt, Integrator method) {
            check_batch("x", x, NX);
            check_batch("u", u, NU, x.rows());
            require_positive("dt", dt);
            RowMatrix out(x.rows(), NX);
            for (Eigen::Index n = 0; n < x.rows(); ++n)
              out.row(n) =
                  d.template step<double>(row<NX>(x, n), row<NU>(u, n), dt, method).transpose();
            return out;
          },
          py::arg("x"), py::arg("u"), py::arg("dt"), py::arg("method") = Integrator::RK4,
          "x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]")
      .def(
          "step_jacobians",
          [](const Dyn& d, RowMatrixRef x, RowMatrixRef u, double dt, Integrator method) {
            check_batch("x", x, NX);
            check_batch("u", u, NU, x.rows());
            require_positive("dt", dt);
            const Eigen::Index N = x.rows();
            RowMatrix xn(N, NX);
            auto Aa = new_array3(N, NX, NX), Ba = new_array3(N, NX, NU);
            for (Eigen::Index n = 0; n < N; ++n) {
              Vec<double, NX> v;
              Mat<double, NX, NX> A;
              Mat<double, NX, NU> B;
              d.step_jacobians(row<NX>(x, n), row<NU>(u, n), dt, method, &v, &A, &B);
              xn.row(n) = v.transpose();
              set3(Aa, n, A);
              set3(Ba, n, B);
            }
            return py::make_tuple(xn, Aa, Ba);
          },
          py::arg("x"), py::arg("u"), py::arg("dt"), py::arg("method") = Integrator::RK4,
          "(x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact")
      .def(
          "rollout",
          [](const Dyn& d, const Eigen::VectorXd& x0, RowMatrixRef U, double dt, Integrator method) {
            if (x0.size() != NX)
              throw InvalidArgument("x0 must have " + std::to_string(NX) + " elements, got " +
                                    std::to_string(x0.size()));
            if (!x0.allFinite()) throw InvalidArgument("x0 must be finite");
            check_batch("U", U, NU);
            require_positive("dt", dt);
            RowMatrix X(U.rows() + 1, NX);
            Vec<double, NX> x = x0;
            // Element-wise row copies: Eigen's packet copy of a fixed vector into a
            // dynamic row trips a GCC 12 -Wstringop-overread false positive.
            auto put = [&](Eigen::Index t) {
              for (int i = 0; i < NX; ++i) X(t, i) = x[i];
            };
            put(0);
            {
              MaybeRelease nogil(U.rows());
              for (Eigen::Index t = 0; t < U.rows(); ++t) {
                x = d.template step<double>(x, row<NU>(U, t), dt, method);
                put(t + 1);
              }
            }
            return X;
          },
          py::arg("x0"), py::arg("U"), py::arg("dt"), py::arg("method") = Integrator::RK4,
          "Open-loop simulation: states (T+1, NX) under commands U (T, NU)")
      .def(
          "actuator_torque",
          [](const Dyn& d, RowMatrixRef x, RowMatrixRef u) {
            check_batch("x", x, NX);
            check_batch("u", u, NU, x.rows());
            RowMatrix out(x.rows(), Plant::P);
            for (Eigen::Index n = 0; n < x.rows(); ++n)
              out.row(n) = d.template actuator_torque<double>(row<NX>(x, n), row<NU>(u, n)).transpose();
            return out;
          },
          py::arg("x"), py::arg("u"), "actuator torque tau along rows of (x, u) -> (N, P)");
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::enum_<Integrator>(m, "Integrator", "Time discretisation of xdot = f(x, u)")
      .value("euler", Integrator::Euler)
      .value("rk4", Integrator::RK4);
  bind_dyn<JointDynamics<IdealVSA1>>(m, "IdealVSADynamics");
  bind_dyn<JointDynamics<IdealVSA2>>(m, "IdealVSA2Dynamics");
  bind_dyn<JointDynamics<Maccepa>>(m, "MaccepaDynamics");
  bind_dyn<JointDynamics<EdinburghSEA>>(m, "EdinburghSEADynamics");
  bind_dyn<JointDynamics<HumanWrist>>(m, "HumanWristDynamics");
  bind_dyn<JointDynamics<IdealVSA1, true>>(m, "IdealVSAServoDynamics");
  bind_dyn<JointDynamics<Maccepa, true>>(m, "MaccepaServoDynamics");
  bind_dyn<JointDynamics<EdinburghSEA, true>>(m, "EdinburghSEAServoDynamics");
}

}  // namespace impedance_transfer::bindings
