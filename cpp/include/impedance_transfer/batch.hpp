// Batch evaluation of a plant over rows of inputs: what the Python layer and
// any other batch user calls. Rows are independent samples; an input with a
// single row broadcasts against the others. Inputs are validated here, once
// (shape, finiteness, the command box where a method needs it), and every
// error names the argument, the row and the value.
//
// Results are plain structs of row-major arrays; a stack of matrices is a
// MatrixStack (n, rows, cols) in C order, so that it maps onto a NumPy array
// without a copy.
#pragma once

#include <Eigen/Core>

#include <sstream>
#include <string>
#include <vector>

#include "impedance_transfer/dynamics.hpp"
#include "impedance_transfer/impedance.hpp"

namespace impedance_transfer {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixRef = Eigen::Ref<const RowMatrix>;

// n matrices of rows x cols, C order: element (k, i, j) at (k * rows + i) * cols + j.
struct MatrixStack {
  Eigen::Index n = 0, rows = 0, cols = 0;
  std::vector<double> data;

  MatrixStack() = default;
  MatrixStack(Eigen::Index n_, Eigen::Index rows_, Eigen::Index cols_)
      : n(n_), rows(rows_), cols(cols_), data(static_cast<std::size_t>(n_ * rows_ * cols_)) {}
  template <class M>
  void set(Eigen::Index k, const M& m) {
    double* p = data.data() + k * rows * cols;
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) p[i * cols + j] = m(i, j);
  }
  Eigen::Map<const RowMatrix> operator[](Eigen::Index k) const {
    return {data.data() + k * rows * cols, rows, cols};
  }
};

// Number of rows of a batch whose inputs have `rows` rows each (1 broadcasts).
inline Eigen::Index batch_rows(std::initializer_list<std::pair<const char*, Eigen::Index>> inputs) {
  Eigen::Index n = 1;
  for (const auto& in : inputs) n = std::max(n, in.second);
  for (const auto& in : inputs)
    if (in.second != 1 && in.second != n) {
      std::ostringstream os;
      os << "batch sizes disagree:";
      for (const auto& other : inputs)
        os << " " << other.first << " has " << other.second << " rows";
      throw InvalidArgument(os.str());
    }
  return n;
}

// Shape (N, cols) and finiteness of a batch input; errors name the argument.
inline void check_rows(const char* name, const RowMatrixRef& a, Eigen::Index cols,
                       bool allow_empty = false) {
  if (a.cols() != cols)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(cols) +
                          " values per row (shape (" + std::to_string(cols) + ",) or (N, " +
                          std::to_string(cols) + ")), got shape (" + std::to_string(a.rows()) +
                          ", " + std::to_string(a.cols()) + ")");
  if (a.rows() == 0 && !allow_empty)
    throw InvalidArgument(std::string(name) + " is empty (0 rows)");
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!std::isfinite(a(i, j)))
        throw InvalidArgument(std::string(name) + " contains a non-finite value " +
                              format_value(a(i, j)) + " at [" + std::to_string(i) + ", " +
                              std::to_string(j) + "]");
}

// Row n of a batch input that may hold a single broadcast row.
template <int R>
Vec<double, R> row_at(const RowMatrixRef& a, Eigen::Index n) {
  const Eigen::Index i = a.rows() == 1 ? 0 : n;
  Vec<double, R> v;
  for (int j = 0; j < R; ++j) v[j] = a(i, j);
  return v;
}

// Commands must lie in the admissible box where a method says so (equilibrium
// and impedance are only meaningful, and only guaranteed to converge, there).
template <class Plant>
void check_in_box(const Plant& p, const char* name, const RowMatrixRef& u, double tol = 1e-9) {
  const auto& box = p.command_box();
  for (Eigen::Index n = 0; n < u.rows(); ++n)
    if (!box.contains(u.row(n).transpose(), tol)) {
      std::ostringstream os;
      os.precision(17);
      os << name << "[" << n << "] = [" << u.row(n) << "] is outside the admissible command box [["
         << box.lower.transpose() << "], [" << box.upper.transpose() << "]] of " << Plant::kName;
      throw InvalidArgument(os.str());
    }
}

// Equilibrium solves of a batch (eq. 14).
struct EquilibriumBatch {
  RowMatrix q0;                     // (N, P) [rad]
  std::vector<SolveStatus> status;  // (N,)
  Eigen::VectorXi iterations;       // (N,)
  Eigen::VectorXd residual;         // (N,) |tau + tau_ext|_inf [N m]
};

// Equilibrium impedance of a batch (eqs. 14-17).
struct ImpedanceBatch {
  RowMatrix q0;      // (N, P)
  MatrixStack K;     // (N, P, P) [N m/rad]
  MatrixStack J_q0;  // (N, P, S) d q0 / du
  MatrixStack J_k;   // (N, P*P, S) d vec(K) / du, column-major vec
  std::vector<SolveStatus> status;
  Eigen::VectorXi iterations;
  Eigen::VectorXd residual;
};

// Impedance along states of a batch (eqs. 14-17 with the state's velocity).
struct StateImpedanceBatch {
  RowMatrix q0;
  MatrixStack K, J_q0, J_k;
  MatrixStack P_q0;  // (N, P, 2P) d q0 / dx
  MatrixStack P_k;   // (N, P*P, 2P) d vec(K) / dx
  std::vector<SolveStatus> status;
  Eigen::VectorXi iterations;
  Eigen::VectorXd residual;
};

// Torque and its exact first and mixed second derivatives of a batch.
struct TorqueDerivativesBatch {
  RowMatrix tau;                             // (N, P)
  MatrixStack dtau_dq, dtau_dqdot, dtau_du;  // (N, P, P), (N, P, P), (N, P, S)
  MatrixStack d2tau_dq2, d2tau_dqdqdot;      // (N, P*P, P): column l is vec(d (dtau/dq) / d z_l)
  MatrixStack d2tau_dqdu;                    // (N, P*P, S)
};

template <class Plant>
struct PlantBatch {
  static constexpr int P = Plant::P, S = Plant::S;

  static Eigen::Index check_qqu(const RowMatrixRef& q, const RowMatrixRef& qdot,
                                const RowMatrixRef& u) {
    check_rows("q", q, P);
    check_rows("qdot", qdot, P);
    check_rows("u", u, S);
    return batch_rows({{"q", q.rows()}, {"qdot", qdot.rows()}, {"u", u.rows()}});
  }

  static RowMatrix torque(const Plant& p, const RowMatrixRef& q, const RowMatrixRef& qdot,
                          const RowMatrixRef& u) {
    const Eigen::Index N = check_qqu(q, qdot, u);
    RowMatrix out(N, P);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, P> t =
          impedance_transfer::torque(p, row_at<P>(q, n), row_at<P>(qdot, n), row_at<S>(u, n));
      for (int j = 0; j < P; ++j) out(n, j) = t[j];
    }
    return out;
  }

  // K = -dtau/dq at the given states (eq. 15).
  static MatrixStack stiffness(const Plant& p, const RowMatrixRef& q, const RowMatrixRef& qdot,
                               const RowMatrixRef& u) {
    const Eigen::Index N = check_qqu(q, qdot, u);
    MatrixStack K(N, P, P);
    for (Eigen::Index n = 0; n < N; ++n)
      K.set(n,
            impedance_transfer::stiffness(p, row_at<P>(q, n), row_at<S>(u, n), row_at<P>(qdot, n)));
    return K;
  }

  static TorqueDerivativesBatch torque_derivatives(const Plant& p, const RowMatrixRef& q,
                                                   const RowMatrixRef& qdot,
                                                   const RowMatrixRef& u) {
    const Eigen::Index N = check_qqu(q, qdot, u);
    TorqueDerivativesBatch r;
    r.tau.resize(N, P);
    r.dtau_dq = MatrixStack(N, P, P);
    r.dtau_dqdot = MatrixStack(N, P, P);
    r.dtau_du = MatrixStack(N, P, S);
    r.d2tau_dq2 = MatrixStack(N, P * P, P);
    r.d2tau_dqdqdot = MatrixStack(N, P * P, P);
    r.d2tau_dqdu = MatrixStack(N, P * P, S);
    for (Eigen::Index n = 0; n < N; ++n) {
      const auto d = impedance_transfer::torque_derivatives(p, row_at<P>(q, n), row_at<P>(qdot, n),
                                                            row_at<S>(u, n));
      for (int j = 0; j < P; ++j) r.tau(n, j) = d.tau[j];
      r.dtau_dq.set(n, d.dtau_dq);
      r.dtau_dqdot.set(n, d.dtau_dqdot);
      r.dtau_du.set(n, d.dtau_du);
      r.d2tau_dq2.set(n, d.d2tau_dq2);
      r.d2tau_dqdqdot.set(n, d.d2tau_dqdqdot);
      r.d2tau_dqdu.set(n, d.d2tau_dqdu);
    }
    return r;
  }

  // tau_ext: empty (zero) or P values.
  static Vec<double, P> external_torque(const Eigen::VectorXd& tau_ext) {
    if (tau_ext.size() == 0) return Vec<double, P>::Zero();
    if (tau_ext.size() != P)
      throw InvalidArgument("tau_ext must have " + std::to_string(P) + " elements, got " +
                            std::to_string(tau_ext.size()));
    for (int j = 0; j < P; ++j)
      if (!std::isfinite(tau_ext[j]))
        throw InvalidArgument("tau_ext contains a non-finite value " + format_value(tau_ext[j]) +
                              " at [" + std::to_string(j) + "]");
    return tau_ext;
  }

  // q_init (optional, empty = the plant's guess) must have P columns.
  static Vec<double, P> start(const Plant& p, const RowMatrix* q_init, const Vec<double, S>& u,
                              Eigen::Index n) {
    return q_init ? row_at<P>(*q_init, n) : p.equilibrium_guess(u);
  }

  static EquilibriumBatch equilibrium(const Plant& p, const RowMatrixRef& u,
                                      const RowMatrix* q_init, const RowMatrix* qdot,
                                      const Eigen::VectorXd& tau_ext, const NewtonSettings& s) {
    check_rows("u", u, S);
    check_in_box(p, "u", u);
    if (q_init) check_rows("q_init", *q_init, P);
    if (qdot) check_rows("qdot", *qdot, P);
    const Eigen::Index N = batch_rows({{"u", u.rows()},
                                       {"q_init", q_init ? q_init->rows() : 1},
                                       {"qdot", qdot ? qdot->rows() : 1}});
    s.validate();
    const Vec<double, P> te = external_torque(tau_ext);
    EquilibriumBatch r;
    r.q0.resize(N, P);
    r.status.resize(N);
    r.iterations.resize(N);
    r.residual.resize(N);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, S> un = row_at<S>(u, n);
      const Vec<double, P> qd = qdot ? row_at<P>(*qdot, n) : Vec<double, P>::Zero();
      const auto e = impedance_transfer::equilibrium(p, un, start(p, q_init, un, n), qd, te, s);
      for (int j = 0; j < P; ++j) r.q0(n, j) = e.q0[j];
      r.status[n] = e.status;
      r.iterations[n] = e.iterations;
      r.residual[n] = e.residual;
    }
    return r;
  }

  static ImpedanceBatch impedance(const Plant& p, const RowMatrixRef& u, const RowMatrix* q_init,
                                  const Eigen::VectorXd& tau_ext, const NewtonSettings& s) {
    check_rows("u", u, S);
    check_in_box(p, "u", u);
    if (q_init) check_rows("q_init", *q_init, P);
    const Eigen::Index N = batch_rows({{"u", u.rows()}, {"q_init", q_init ? q_init->rows() : 1}});
    s.validate();
    const Vec<double, P> te = external_torque(tau_ext);
    ImpedanceBatch r;
    r.q0.resize(N, P);
    r.K = MatrixStack(N, P, P);
    r.J_q0 = MatrixStack(N, P, S);
    r.J_k = MatrixStack(N, P * P, S);
    r.status.resize(N);
    r.iterations.resize(N);
    r.residual.resize(N);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, S> un = row_at<S>(u, n);
      const auto imp = impedance_at_equilibrium(p, un, start(p, q_init, un, n), te, s);
      for (int j = 0; j < P; ++j) r.q0(n, j) = imp.q0[j];
      r.K.set(n, imp.K);
      r.J_q0.set(n, imp.J_q0);
      r.J_k.set(n, imp.J_k);
      r.status[n] = imp.info.status;
      r.iterations[n] = imp.info.iterations;
      r.residual[n] = imp.info.residual;
    }
    return r;
  }

  static StateImpedanceBatch impedance_at_state(const Plant& p, const RowMatrixRef& x,
                                                const RowMatrixRef& u,
                                                const Eigen::VectorXd& tau_ext,
                                                const NewtonSettings& s) {
    check_rows("x", x, 2 * P);
    check_rows("u", u, S);
    const Eigen::Index N = batch_rows({{"x", x.rows()}, {"u", u.rows()}});
    s.validate();
    const Vec<double, P> te = external_torque(tau_ext);
    StateImpedanceBatch r;
    r.q0.resize(N, P);
    r.K = MatrixStack(N, P, P);
    r.J_q0 = MatrixStack(N, P, S);
    r.J_k = MatrixStack(N, P * P, S);
    r.P_q0 = MatrixStack(N, P, 2 * P);
    r.P_k = MatrixStack(N, P * P, 2 * P);
    r.status.resize(N);
    r.iterations.resize(N);
    r.residual.resize(N);
    for (Eigen::Index n = 0; n < N; ++n) {
      const auto imp =
          impedance_transfer::impedance_at_state(p, row_at<2 * P>(x, n), row_at<S>(u, n), te, s);
      for (int j = 0; j < P; ++j) r.q0(n, j) = imp.q0[j];
      r.K.set(n, imp.K);
      r.J_q0.set(n, imp.J_q0);
      r.J_k.set(n, imp.J_k);
      r.P_q0.set(n, imp.P_q0);
      r.P_k.set(n, imp.P_k);
      r.status[n] = imp.info.status;
      r.iterations[n] = imp.info.iterations;
      r.residual[n] = imp.info.residual;
    }
    return r;
  }
};

// Value and Jacobians of the dynamics or of one integrator step, per row.
struct JacobianBatch {
  RowMatrix value;  // (N, NX): f(x, u) or x_{t+1}
  MatrixStack A;    // (N, NX, NX): d value / dx
  MatrixStack B;    // (N, NX, NU): d value / du
};

inline void check_time_step(double dt) {
  require_positive("dt", dt);
  if (!(dt <= 10.0)) throw InvalidArgument("dt must be <= 10 s, got " + format_value(dt));
}

template <class Dyn>
struct DynamicsBatch {
  static constexpr int NX = Dyn::NX, NU = Dyn::NU, P = Dyn::P;

  static Eigen::Index check_xu(const RowMatrixRef& x, const RowMatrixRef& u) {
    check_rows("x", x, NX);
    check_rows("u", u, NU);
    return batch_rows({{"x", x.rows()}, {"u", u.rows()}});
  }

  static RowMatrix f(const Dyn& d, const RowMatrixRef& x, const RowMatrixRef& u) {
    const Eigen::Index N = check_xu(x, u);
    RowMatrix out(N, NX);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, NX> v = d.template f<double>(row_at<NX>(x, n), row_at<NU>(u, n));
      for (int i = 0; i < NX; ++i) out(n, i) = v[i];
    }
    return out;
  }

  static RowMatrix step(const Dyn& d, const RowMatrixRef& x, const RowMatrixRef& u, double dt,
                        Integrator method) {
    const Eigen::Index N = check_xu(x, u);
    check_time_step(dt);
    RowMatrix out(N, NX);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, NX> v =
          d.template step<double>(row_at<NX>(x, n), row_at<NU>(u, n), dt, method);
      for (int i = 0; i < NX; ++i) out(n, i) = v[i];
    }
    return out;
  }

  // with_step: Jacobians of the integrator step (else of f).
  static JacobianBatch jacobians(const Dyn& d, const RowMatrixRef& x, const RowMatrixRef& u,
                                 bool with_step, double dt, Integrator method) {
    const Eigen::Index N = check_xu(x, u);
    if (with_step) check_time_step(dt);
    JacobianBatch r;
    r.value.resize(N, NX);
    r.A = MatrixStack(N, NX, NX);
    r.B = MatrixStack(N, NX, NU);
    for (Eigen::Index n = 0; n < N; ++n) {
      Vec<double, NX> v;
      Mat<double, NX, NX> A;
      Mat<double, NX, NU> B;
      if (with_step)
        d.step_jacobians(row_at<NX>(x, n), row_at<NU>(u, n), dt, method, &v, &A, &B);
      else
        d.f_jacobians(row_at<NX>(x, n), row_at<NU>(u, n), &v, &A, &B);
      for (int i = 0; i < NX; ++i) r.value(n, i) = v[i];
      r.A.set(n, A);
      r.B.set(n, B);
    }
    return r;
  }

  // Open-loop simulation: states (T+1, NX) from x0 under commands U (T, NU).
  static RowMatrix rollout(const Dyn& d, const Eigen::VectorXd& x0, const RowMatrixRef& U,
                           double dt, Integrator method) {
    if (x0.size() != NX)
      throw InvalidArgument("x0 must have " + std::to_string(NX) + " elements, got " +
                            std::to_string(x0.size()));
    for (int i = 0; i < NX; ++i) require_finite("x0", x0[i]);
    check_rows("U", U, NU, /*allow_empty=*/true);
    check_time_step(dt);
    RowMatrix X(U.rows() + 1, NX);
    Vec<double, NX> x = x0;
    for (int i = 0; i < NX; ++i) X(0, i) = x[i];
    for (Eigen::Index t = 0; t < U.rows(); ++t) {
      x = d.template step<double>(x, row_at<NU>(U, t), dt, method);
      for (int i = 0; i < NX; ++i) X(t + 1, i) = x[i];
    }
    return X;
  }

  static RowMatrix actuator_torque(const Dyn& d, const RowMatrixRef& x, const RowMatrixRef& u) {
    const Eigen::Index N = check_xu(x, u);
    RowMatrix out(N, P);
    for (Eigen::Index n = 0; n < N; ++n) {
      const Vec<double, P> t =
          d.template actuator_torque<double>(row_at<NX>(x, n), row_at<NU>(u, n));
      for (int j = 0; j < P; ++j) out(n, j) = t[j];
    }
    return out;
  }
};

}  // namespace impedance_transfer
