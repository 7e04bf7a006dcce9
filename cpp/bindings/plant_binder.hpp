// Generic binding of one plant of the contract: every plant exposes the same
// batch methods (rows are independent samples), so the Python layer and the
// contract tests treat all plants alike.
#pragma once

#include "common.hpp"
#include "impedance_transfer/impedance.hpp"
#include "impedance_transfer/ranges.hpp"

namespace impedance_transfer::bindings {

template <class Plant>
py::dict impedance_dict(const std::vector<ImpedanceOf<Plant>>& res);

// Commands must lie in the admissible box (equilibrium and impedance are only
// meaningful, and only guaranteed to converge, there).
template <class Plant>
void check_in_box(const Plant& p, const RowMatrixRef& u, double tol = 1e-9) {
  const auto& box = p.command_box();
  for (Eigen::Index n = 0; n < u.rows(); ++n)
    if (!box.contains(u.row(n).transpose(), tol)) {
      std::ostringstream os;
      os << "u[" << n << "] = [" << u.row(n) << "] is outside the admissible command box [["
         << box.lower.transpose() << "], [" << box.upper.transpose() << "]] of " << Plant::kName;
      throw InvalidArgument(os.str());
    }
}

template <class Plant, class Params>
py::class_<Plant> bind_plant(py::module_& m, const char* name, const char* doc) {
  static constexpr int P = Plant::P, S = Plant::S;
  py::class_<Plant> cls(m, name, doc);
  cls.def(py::init<const Params&>(), py::arg("params"))
      .def_property_readonly("params", &Plant::params, "Parameters (a copy)")
      .def_property_readonly_static("P", [](py::object) { return P; }, "number of joints p")
      .def_property_readonly_static("S", [](py::object) { return S; }, "number of commands s")
      .def_property_readonly_static("name", [](py::object) { return std::string(Plant::kName); })
      .def_property_readonly(
          "command_lower", [](const Plant& p) { return Eigen::VectorXd(p.command_box().lower); },
          "lower corner of the admissible command box, shape (S,)")
      .def_property_readonly(
          "command_upper", [](const Plant& p) { return Eigen::VectorXd(p.command_box().upper); },
          "upper corner of the admissible command box, shape (S,)")
      .def_property_readonly(
          "inertia", [](const Plant& p) { return Eigen::MatrixXd(p.joint().inertia); },
          "link inertia I, shape (P, P) [kg m^2]")
      .def_property_readonly(
          "damping", [](const Plant& p) { return Eigen::MatrixXd(p.joint().damping); },
          "joint viscous damping b, shape (P, P) [N m s/rad]");

  cls.def(
      "torque",
      [](const Plant& p, RowMatrixRef q, RowMatrixRef qdot, RowMatrixRef u) {
        check_batch("q", q, P);
        check_batch("qdot", qdot, P, q.rows());
        check_batch("u", u, S, q.rows());
        RowMatrix out(q.rows(), P);
        for (Eigen::Index n = 0; n < q.rows(); ++n)
          out.row(n) = torque(p, row<P>(q, n), row<P>(qdot, n), row<S>(u, n)).transpose();
        return out;
      },
      py::arg("q"), py::arg("qdot"), py::arg("u"),
      "Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)");

  cls.def(
      "stiffness",
      [](const Plant& p, RowMatrixRef q, RowMatrixRef qdot, RowMatrixRef u) {
        check_batch("q", q, P);
        check_batch("qdot", qdot, P, q.rows());
        check_batch("u", u, S, q.rows());
        auto K = new_array3(q.rows(), P, P);
        for (Eigen::Index n = 0; n < q.rows(); ++n)
          set3(K, n, stiffness(p, row<P>(q, n), row<S>(u, n), row<P>(qdot, n)));
        return K;
      },
      py::arg("q"), py::arg("qdot"), py::arg("u"),
      "Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)");

  cls.def(
      "torque_derivatives",
      [](const Plant& p, RowMatrixRef q, RowMatrixRef qdot, RowMatrixRef u) {
        check_batch("q", q, P);
        check_batch("qdot", qdot, P, q.rows());
        check_batch("u", u, S, q.rows());
        const Eigen::Index N = q.rows();
        RowMatrix tau(N, P);
        auto dq = new_array3(N, P, P), dqd = new_array3(N, P, P), du = new_array3(N, P, S);
        auto dqq = new_array3(N, P * P, P), dqqd = new_array3(N, P * P, P),
             dqu = new_array3(N, P * P, S);
        for (Eigen::Index n = 0; n < N; ++n) {
          const auto d = torque_derivatives(p, row<P>(q, n), row<P>(qdot, n), row<S>(u, n));
          tau.row(n) = d.tau.transpose();
          set3(dq, n, d.dtau_dq);
          set3(dqd, n, d.dtau_dqdot);
          set3(du, n, d.dtau_du);
          set3(dqq, n, d.d2tau_dq2);
          set3(dqqd, n, d.d2tau_dqdqdot);
          set3(dqu, n, d.d2tau_dqdu);
        }
        py::dict r;
        r["tau"] = tau;
        r["dtau_dq"] = dq;
        r["dtau_dqdot"] = dqd;
        r["dtau_du"] = du;
        r["d2tau_dq2"] = dqq;
        r["d2tau_dqdqdot"] = dqqd;
        r["d2tau_dqdu"] = dqu;
        return r;
      },
      py::arg("q"), py::arg("qdot"), py::arg("u"),
      "Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with\n"
      "column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).");

  cls.def(
      "equilibrium",
      [](const Plant& p, RowMatrixRef u, std::optional<RowMatrix> q_init,
         std::optional<RowMatrix> qdot, std::optional<Eigen::VectorXd> tau_ext,
         const NewtonSettings& s) {
        check_batch("u", u, S);
        check_in_box(p, u);
        const Eigen::Index N = u.rows();
        if (q_init) check_batch("q_init", *q_init, P, N);
        if (qdot) check_batch("qdot", *qdot, P, N);
        const Vec<double, P> te = opt_vec<P>(tau_ext, "tau_ext", 0.0);
        RowMatrix q0(N, P), res(N, 1);
        Eigen::VectorXi status(N), iters(N);
        {
          MaybeRelease nogil(N);
          for (Eigen::Index n = 0; n < N; ++n) {
            const Vec<double, S> un = row<S>(u, n);
            const Vec<double, P> qi = q_init ? Vec<double, P>(q_init->row(n).transpose())
                                             : p.equilibrium_guess(un);
            const Vec<double, P> qd =
                qdot ? Vec<double, P>(qdot->row(n).transpose()) : Vec<double, P>::Zero();
            const auto r = equilibrium(p, un, qi, qd, te, s);
            q0.row(n) = r.q0.transpose();
            res(n, 0) = r.residual;
            status[n] = static_cast<int>(r.status);
            iters[n] = r.iterations;
          }
        }
        py::dict d;
        d["q0"] = q0;
        d["status"] = status;
        d["iterations"] = iters;
        d["residual"] = Eigen::VectorXd(res.col(0));
        return d;
      },
      py::arg("u"), py::arg("q_init") = py::none(), py::arg("qdot") = py::none(),
      py::arg("tau_ext") = py::none(), py::arg("settings") = NewtonSettings{},
      "Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).\n"
      "u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with\n"
      "q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].");

  cls.def(
      "impedance",
      [](const Plant& p, RowMatrixRef u, std::optional<RowMatrix> q_init,
         std::optional<Eigen::VectorXd> tau_ext, const NewtonSettings& s) {
        check_batch("u", u, S);
        check_in_box(p, u);
        const Eigen::Index N = u.rows();
        if (q_init) check_batch("q_init", *q_init, P, N);
        const Vec<double, P> te = opt_vec<P>(tau_ext, "tau_ext", 0.0);
        std::vector<ImpedanceOf<Plant>> out(N);
        {
          MaybeRelease nogil(N);
          for (Eigen::Index n = 0; n < N; ++n) {
            const Vec<double, S> un = row<S>(u, n);
            const Vec<double, P> qi = q_init ? Vec<double, P>(q_init->row(n).transpose())
                                             : p.equilibrium_guess(un);
            out[n] = impedance_at_equilibrium(p, un, qi, te, s);
          }
        }
        return impedance_dict<Plant>(out);
      },
      py::arg("u"), py::arg("q_init") = py::none(), py::arg("tau_ext") = py::none(),
      py::arg("settings") = NewtonSettings{},
      "Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),\n"
      "J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,\n"
      "residual.");

  cls.def(
      "impedance_at_state",
      [](const Plant& p, RowMatrixRef x, RowMatrixRef u, std::optional<Eigen::VectorXd> tau_ext,
         const NewtonSettings& s) {
        check_batch("x", x, 2 * P);
        check_batch("u", u, S, x.rows());
        const Vec<double, P> te = opt_vec<P>(tau_ext, "tau_ext", 0.0);
        const Eigen::Index N = x.rows();
        auto q0 = RowMatrix(N, P);
        auto K = new_array3(N, P, P), Jq = new_array3(N, P, S), Jk = new_array3(N, P * P, S),
             Pq = new_array3(N, P, 2 * P), Pk = new_array3(N, P * P, 2 * P);
        Eigen::VectorXi status(N);
        for (Eigen::Index n = 0; n < N; ++n) {
          const auto r = impedance_at_state(p, row<2 * P>(x, n), row<S>(u, n), te, s);
          q0.row(n) = r.q0.transpose();
          set3(K, n, r.K);
          set3(Jq, n, r.J_q0);
          set3(Jk, n, r.J_k);
          set3(Pq, n, r.P_q0);
          set3(Pk, n, r.P_k);
          status[n] = static_cast<int>(r.info.status);
        }
        py::dict d;
        d["q0"] = q0;
        d["K"] = K;
        d["J_q0"] = Jq;
        d["J_k"] = Jk;
        d["P_q0"] = Pq;
        d["P_k"] = Pk;
        d["status"] = status;
        return d;
      },
      py::arg("x"), py::arg("u"), py::arg("tau_ext") = py::none(),
      py::arg("settings") = NewtonSettings{},
      "Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves\n"
      "tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),\n"
      "P_k = d vec(K)/dx (N, P*P, 2P).");

  cls.def(
      "ranges",
      [](const Plant& p, int grid_points, int refine_iterations) {
        RangeSettings s;
        s.grid_points = grid_points;
        s.refine_iterations = refine_iterations;
        FeatureRanges<P> r;
        {
          py::gil_scoped_release nogil;
          r = compute_ranges(p, s);
        }
        return py::make_tuple(Eigen::VectorXd(r.lower), Eigen::VectorXd(r.upper));
      },
      py::arg("grid_points") = 0, py::arg("refine_iterations") = 60,
      "Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for\n"
      "phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.");
  return cls;
}

template <class Plant>
py::dict impedance_dict(const std::vector<ImpedanceOf<Plant>>& res) {
  static constexpr int P = Plant::P, S = Plant::S;
  const Eigen::Index N = static_cast<Eigen::Index>(res.size());
  RowMatrix q0(N, P);
  Eigen::VectorXd resid(N);
  Eigen::VectorXi status(N), iters(N);
  auto K = new_array3(N, P, P), Jq = new_array3(N, P, S), Jk = new_array3(N, P * P, S);
  for (Eigen::Index n = 0; n < N; ++n) {
    q0.row(n) = res[n].q0.transpose();
    set3(K, n, res[n].K);
    set3(Jq, n, res[n].J_q0);
    set3(Jk, n, res[n].J_k);
    status[n] = static_cast<int>(res[n].info.status);
    iters[n] = res[n].info.iterations;
    resid[n] = res[n].info.residual;
  }
  py::dict d;
  d["q0"] = q0;
  d["K"] = K;
  d["J_q0"] = Jq;
  d["J_k"] = Jk;
  d["status"] = status;
  d["iterations"] = iters;
  d["residual"] = resid;
  return d;
}

}  // namespace impedance_transfer::bindings
