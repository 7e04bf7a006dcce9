// Cost functions of the optimal control problem as weighted sums of bases:
//
//   J(x_0..N, u_0..N-1) = sum_i w_i psi_i,
//   psi_i = h_i(x_N)                                  (terminal basis)
//   psi_i = s * sum_{t=0}^{N-1} l_i(x_t, u_t, t)      (running basis)
//
// with s = dt when running costs are integrated (eq. 33: int tau^2 dt) and
// s = 1 for plain per-step sums (the VSA pendulum benchmark). The per-basis
// values psi are what MWAL needs (eqs. 20-23). Gradients and Hessians are
// exact: closed forms for the quadratic bases, second-order forward-mode AD (jet2.hpp)
// through the plant's actuator torque for the torque-squared basis.
//
// Bases are data (an enum plus index/target), so costs compose from Python
// without callbacks in the inner loop.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "impedance_transfer/jet2.hpp"
#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

enum class BasisKind {
  TerminalSquaredError = 0,  // (x_N[i] - r)^2, e.g. (q(T) - q*)^2 of eq. 33
  TerminalNegative = 1,      // -x_N[i], e.g. -qdot(T) of eq. 33
  RunningSquaredError = 2,   // (x_t[i] - r)^2
  CommandSquared = 3,        // (u_t[k] - r)^2, k = -1: all commands
  CommandRateSquared = 4,    // ((u_t[k] - u_{t-1}[k]) / dt)^2, needs a model that carries u_{t-1}
  TorqueSquared = 5,         // tau_j(x_t, u_t)^2, j = -1: all joints (eq. 33 effort)
  // Task-space bases of a two-link arm (links.hpp): hand position x_h, velocity v_h.
  HandTerminalSquaredError = 6,  // (x_h(T)[i] - r)^2, i = 0 (x) or 1 (y), r [m]
  HandTerminalVelocity = 7,      // -v_h(T) . n, n = (cos r, sin r): speed along r [rad]
  HandRunningSquaredError = 8,   // (x_h,t[i] - r)^2, e.g. the lateral deviation of a reach
};

// Whether a discrete model exposes hand_position / hand_velocity (an arm).
template <class Model, class = void>
struct model_has_hand : std::false_type {};
template <class Model>
struct model_has_hand<Model, std::enable_if_t<Model::kHasHand>> : std::true_type {};

inline const char* basis_kind_name(BasisKind k) {
  switch (k) {
    case BasisKind::TerminalSquaredError:
      return "terminal_squared_error";
    case BasisKind::TerminalNegative:
      return "terminal_negative";
    case BasisKind::RunningSquaredError:
      return "running_squared_error";
    case BasisKind::CommandSquared:
      return "command_squared";
    case BasisKind::CommandRateSquared:
      return "command_rate_squared";
    case BasisKind::TorqueSquared:
      return "torque_squared";
    case BasisKind::HandTerminalSquaredError:
      return "hand_terminal_squared_error";
    case BasisKind::HandTerminalVelocity:
      return "hand_terminal_velocity";
    case BasisKind::HandRunningSquaredError:
      return "hand_running_squared_error";
  }
  return "unknown";
}

inline bool is_terminal(BasisKind k) {
  return k == BasisKind::TerminalSquaredError || k == BasisKind::TerminalNegative ||
         k == BasisKind::HandTerminalSquaredError || k == BasisKind::HandTerminalVelocity;
}
inline bool is_hand_basis(BasisKind k) {
  return k == BasisKind::HandTerminalSquaredError || k == BasisKind::HandTerminalVelocity ||
         k == BasisKind::HandRunningSquaredError;
}

// Bounds of a basis's weight and target: the weighted squares of any
// finite state within them stay far from overflow.
inline constexpr double kMaxCostWeight = 1e12;
inline constexpr double kMaxCostTarget = 1e6;

struct CostBasis {
  BasisKind kind = BasisKind::TerminalSquaredError;
  int index = 0;        // state, command or joint index (-1: all, where allowed)
  double target = 0.0;  // reference r of the squared-error bases
  double weight = 1.0;  // w_i
};

// The cost of one problem for a discrete model with NX states, NU commands,
// P joints (actuator torque size). Model-dependent index ranges are checked by
// validate(); derivative code assumes a validated cost.
template <int NX, int NU>
struct Cost {
  std::vector<CostBasis> bases;
  double dt = 0.01;               // time step [s] (command-rate basis, integration)
  bool integrate_running = true;  // s = dt (true) or s = 1 (false)
  // Offset in x of the previous command u_{t-1} (rate-augmented models), -1 if absent.
  int previous_command_offset = -1;
  // Whether x_0 carries a meaningful u_{-1}; otherwise the rate basis starts at t = 1.
  bool rate_from_start = false;

  double running_scale() const { return integrate_running ? dt : 1.0; }
  bool has_torque() const {
    for (const auto& b : bases)
      if (b.kind == BasisKind::TorqueSquared) return true;
    return false;
  }
  bool has_running_hand() const {
    for (const auto& b : bases)
      if (b.kind == BasisKind::HandRunningSquaredError) return true;
    return false;
  }

  void validate(int n_joints, bool has_hand = false) const {
    require_positive("dt", dt);
    if (bases.empty()) throw InvalidArgument("cost must have at least one basis, got none");
    for (std::size_t n = 0; n < bases.size(); ++n) {
      const auto& b = bases[n];
      const std::string at =
          "cost basis " + std::to_string(n) + " (" + basis_kind_name(b.kind) + ")";
      if (!std::isfinite(b.weight))
        throw InvalidArgument(at + ": weight must be finite, got " + format_value(b.weight));
      if (!std::isfinite(b.target))
        throw InvalidArgument(at + ": target must be finite, got " + format_value(b.target));
      // A squared basis with a negative weight is unbounded below (the problem
      // has no minimum); targets are bounded so that the squares stay finite.
      if (b.kind != BasisKind::TerminalNegative && b.weight < 0)
        throw InvalidArgument(at + ": weight must be >= 0 (a negative weight on a squared " +
                              "basis makes the cost unbounded below), got " +
                              format_value(b.weight));
      if (std::abs(b.weight) > kMaxCostWeight || std::abs(b.target) > kMaxCostTarget)
        throw InvalidArgument(at + ": |weight| must be <= " + format_value(kMaxCostWeight) +
                              " and |target| <= " + format_value(kMaxCostTarget) + ", got " +
                              format_value(b.weight) + " and " + format_value(b.target));
      int limit = 0;
      bool all_ok = false;
      switch (b.kind) {
        case BasisKind::TerminalSquaredError:
        case BasisKind::TerminalNegative:
        case BasisKind::RunningSquaredError:
          limit = NX;
          break;
        case BasisKind::CommandSquared:
          limit = NU;
          all_ok = true;
          break;
        case BasisKind::CommandRateSquared:
          limit = NU;
          all_ok = true;
          if (previous_command_offset < 0)
            throw InvalidArgument(at + ": needs a model that carries the previous command");
          break;
        case BasisKind::TorqueSquared:
          limit = n_joints;
          all_ok = true;
          break;
        case BasisKind::HandTerminalSquaredError:
        case BasisKind::HandRunningSquaredError:
        case BasisKind::HandTerminalVelocity:
          if (!has_hand) throw InvalidArgument(at + ": needs an arm model with a hand (has_hand)");
          limit = b.kind == BasisKind::HandTerminalVelocity ? 1 : 2;
          all_ok = b.kind == BasisKind::HandTerminalVelocity;
          if (all_ok && b.index != -1)
            throw InvalidArgument(at +
                                  ": index must be -1 (the direction is the target angle), got " +
                                  std::to_string(b.index));
          break;
        default:
          throw InvalidArgument(at + ": unknown basis kind");
      }
      if (!((b.index >= 0 && b.index < limit) || (all_ok && b.index == -1)))
        throw InvalidArgument(at + ": index must be in [" + (all_ok ? std::string("-1") : "0") +
                              ", " + std::to_string(limit - 1) + "], got " +
                              std::to_string(b.index));
    }
  }
};

// Gradient and Hessian of the running cost at one (x_t, u_t).
template <int NX, int NU>
struct CostDerivatives {
  Vec<double, NX> lx;
  Vec<double, NU> lu;
  Mat<double, NX, NX> lxx;
  Mat<double, NU, NU> luu;
  Mat<double, NU, NX> lux;
};

// Every running basis but the torque one is a squared affine function of
// z = (x, u), so their weighted sum is one quadratic 0.5 z'Hz + g'z + const
// with H and g fixed for the whole problem: built once per solve, it turns the
// per-step expansion into l_z = H z + g, and without a torque basis the
// Hessian is that constant H. Two versions, because the command-rate basis is
// off at t = 0 unless x_0 carries u_{-1}.
template <int NX, int NU>
struct QuadraticRunningCost {
  static constexpr int NZ = NX + NU;
  std::array<Mat<double, NZ, NZ>, 2> H;  // [0]: t = 0, [1]: t >= 1
  std::array<Vec<double, NZ>, 2> g;
  bool has_torque = false;
  bool has_hand = false;  // a running task-space basis (expanded by AD per step)
  // Whether the running-cost Hessian varies along the trajectory.
  bool per_step_hessian() const { return has_torque || has_hand; }
  // H in the blocks of CostDerivatives (gradient parts zero): the whole
  // running-cost Hessian where !has_torque.
  std::array<CostDerivatives<NX, NU>, 2> hessian;

  QuadraticRunningCost() = default;
  explicit QuadraticRunningCost(const Cost<NX, NU>& c) {
    for (int v = 0; v < 2; ++v) {
      H[v].setZero();
      g[v].setZero();
    }
    const double s = c.running_scale();
    for (const auto& b : c.bases) {
      const double w = s * b.weight;
      switch (b.kind) {
        case BasisKind::RunningSquaredError:  // w (x_i - r)^2
          add_square(b.index, -1, b.target, w, 0);
          add_square(b.index, -1, b.target, w, 1);
          break;
        case BasisKind::CommandSquared:  // w (u_k - r)^2
          for (int k = 0; k < NU; ++k)
            if (b.index < 0 || b.index == k) {
              add_square(NX + k, -1, b.target, w, 0);
              add_square(NX + k, -1, b.target, w, 1);
            }
          break;
        case BasisKind::CommandRateSquared:  // w ((u_k - x_{o+k}) / dt)^2
          for (int k = 0; k < NU; ++k)
            if (b.index < 0 || b.index == k) {
              const int o = c.previous_command_offset + k;
              if (c.rate_from_start) add_square(NX + k, o, 0.0, w / (c.dt * c.dt), 0);
              add_square(NX + k, o, 0.0, w / (c.dt * c.dt), 1);
            }
          break;
        case BasisKind::TorqueSquared:
          has_torque = true;
          break;
        case BasisKind::HandRunningSquaredError:
          has_hand = true;
          break;
        default:
          break;  // terminal bases
      }
    }
    for (int v = 0; v < 2; ++v) {
      hessian[v].lx.setZero();
      hessian[v].lu.setZero();
      hessian[v].lxx = H[v].template topLeftCorner<NX, NX>();
      hessian[v].luu = H[v].template bottomRightCorner<NU, NU>();
      hessian[v].lux = H[v].template bottomLeftCorner<NU, NX>();
    }
  }

 private:
  // Adds w (z_i - z_j - r)^2 (j = -1: w (z_i - r)^2) to version v.
  void add_square(int i, int j, double r, double w, int v) {
    H[v](i, i) += 2 * w;
    g[v][i] -= 2 * w * r;
    if (j >= 0) {
      H[v](j, j) += 2 * w;
      H[v](i, j) -= 2 * w;
      H[v](j, i) -= 2 * w;
      g[v][j] += 2 * w * r;
    }
  }
};

namespace cost_detail {
template <class T>
T sq(const T& a) {
  return a * a;
}
}  // namespace cost_detail

// Value of running basis b at (x_t, u_t, t), unscaled and unweighted.
template <class Model>
double running_basis_value(const Model& model, const Cost<Model::NX, Model::NU>& c,
                           const CostBasis& b, const Vec<double, Model::NX>& x,
                           const Vec<double, Model::NU>& u, int t) {
  using cost_detail::sq;
  constexpr int NU = Model::NU;
  switch (b.kind) {
    case BasisKind::RunningSquaredError:
      return sq(x[b.index] - b.target);
    case BasisKind::CommandSquared: {
      if (b.index >= 0) return sq(u[b.index] - b.target);
      double s = 0;
      for (int k = 0; k < NU; ++k) s += sq(u[k] - b.target);
      return s;
    }
    case BasisKind::CommandRateSquared: {
      if (t == 0 && !c.rate_from_start) return 0.0;
      const int o = c.previous_command_offset;
      double s = 0;
      for (int k = 0; k < NU; ++k)
        if (b.index < 0 || b.index == k) s += sq((u[k] - x[o + k]) / c.dt);
      return s;
    }
    case BasisKind::TorqueSquared: {
      const auto tau = model.template actuator_torque<double>(x, u);
      if (b.index >= 0) return sq(tau[b.index]);
      return tau.squaredNorm();
    }
    case BasisKind::HandRunningSquaredError:
      if constexpr (model_has_hand<Model>::value)
        return sq(model.template hand_position<double>(x)[b.index] - b.target);
      return 0.0;
    default:
      return 0.0;
  }
}

// The model whose actuator torque and hand kinematics the cost bases
// differentiate: the model itself, or the base a model names as CostModel
// when the bases read only its leading CostModel::NX states
// (WithPreviousCommand, ilqg_models.hpp), so that the jets run over fewer
// variables and share the base model's instantiations.
template <class Model, class = void>
struct cost_model {
  using type = Model;
  static const Model& of(const Model& m) { return m; }
};
template <class Model>
struct cost_model<Model, std::void_t<typename Model::CostModel>> {
  using type = typename Model::CostModel;
  static const type& of(const Model& m) { return m.base(); }
};

// A task-space basis on any scalar (second-order jets give its expansion).
template <class Model, class T>
T hand_basis(const Model& model, const CostBasis& b, const Vec<T, Model::NX>& x) {
  using cost_detail::sq;
  if constexpr (model_has_hand<Model>::value) {
    if (b.kind == BasisKind::HandTerminalVelocity) {
      const Vec<T, 2> v = model.template hand_velocity<T>(x);
      return -(std::cos(b.target) * v[0] + std::sin(b.target) * v[1]);
    }
    return sq(model.template hand_position<T>(x)[b.index] - b.target);
  } else {
    (void)model;
    (void)b;
    return T(x[0] * 0.0);
  }
}

// Whether a model with a hand gives x_h, J and dJ/dq in closed form
// (JointDynamics::hand_kinematics); the others' task-space bases expand on jets.
template <class Model, class = void>
struct has_hand_kinematics : std::false_type {};
template <class Model>
struct has_hand_kinematics<Model, std::void_t<decltype(&Model::hand_kinematics)>>
    : model_has_hand<Model> {};

// Adds w e, with e = (x_h[i] - target)^2, to *value and its gradient and Hessian over
// the angles to g, H: de/dq_a = 2 r J_ia, d2e/dq_a dq_b = 2 (J_ia J_ib + r dJ_ia/dq_b),
// r = x_h[i] - target (the kinematics in closed form).
template <class Model, class G, class H>
void add_hand_squared_error(const Model& model, const CostBasis& b, const Vec<double, Model::NX>& x,
                            double w, double* value, G* g, H* h, bool gauss_newton = false) {
  Vec<double, 2> xh;
  Mat<double, 2, 2> J, dJ[2];
  model.hand_kinematics(x, &xh, &J, dJ);
  const int i = b.index;
  const double r = xh[i] - b.target;
  *value += w * r * r;
  for (int a = 0; a < 2; ++a) {
    (*g)[a] += 2.0 * w * r * J(i, a);
    for (int c = 0; c < 2; ++c)
      (*h)(a, c) += 2.0 * w * (J(i, a) * J(i, c) + (gauss_newton ? 0.0 : r * dJ[c](i, a)));
  }
}

// A task-space basis on second-order jets with, for gauss_newton, its Gauss-Newton
// Hessian: 2 g_r g_r' for e = r^2 (the residual's own curvature dropped) and none for the
// hand-velocity basis (linear in the hand velocity, bilinear in q and qdot).
template <class Model, int N>
Jet2<N> hand_basis_expansion(const Model& model, const CostBasis& b, const Vec<Jet2<N>, N>& x,
                             bool gauss_newton) {
  Jet2<N> e = hand_basis<Model, Jet2<N>>(model, b, x);
  if constexpr (model_has_hand<Model>::value) {
    if (!gauss_newton) return e;
    if (b.kind == BasisKind::HandTerminalVelocity) {
      e.h.fill(0.0);
      return e;
    }
    const Jet2<N> r = model.template hand_position<Jet2<N>>(x)[b.index] - b.target;
    for (int i = 0; i < N; ++i)
      for (int k = i; k < N; ++k) e.h[Jet2<N>::index(i, k)] = 2.0 * r.g[i] * r.g[k];
  }
  (void)gauss_newton;
  return e;
}

template <class Model>
double terminal_basis_value(const Model& model, const CostBasis& b,
                            const Vec<double, Model::NX>& x) {
  if (b.kind == BasisKind::TerminalSquaredError) return cost_detail::sq(x[b.index] - b.target);
  if (b.kind == BasisKind::TerminalNegative) return -x[b.index];
  if (is_hand_basis(b.kind)) return hand_basis<Model, double>(model, b, x);
  return 0.0;
}

// Weighted running cost s * sum_i w_i l_i(x, u, t).
template <class Model>
double running_cost(const Model& model, const Cost<Model::NX, Model::NU>& c,
                    const Vec<double, Model::NX>& x, const Vec<double, Model::NU>& u, int t) {
  double s = 0;
  for (const auto& b : c.bases)
    if (!is_terminal(b.kind)) s += b.weight * running_basis_value(model, c, b, x, u, t);
  return c.running_scale() * s;
}

template <class Model>
double terminal_cost(const Model& model, const Cost<Model::NX, Model::NU>& c,
                     const Vec<double, Model::NX>& x) {
  double s = 0;
  for (const auto& b : c.bases)
    if (is_terminal(b.kind)) s += b.weight * terminal_basis_value(model, b, x);
  return s;
}

// Exact expansion of the weighted running cost (scaled by s) at (x, u, t):
// the quadratic bases from q (built from c), the torque basis by second-order
// AD through the plant's actuator torque. With hessian = false and no torque
// basis only the gradient is written (the Hessian is q.hessian's). With
// gauss_newton the torque and task-space bases' Hessians drop their residuals'
// curvature (positive semidefinite; ILQG's fallback in iLQR mode).
template <class Model>
inline void running_cost_derivatives(const Model& model, const Cost<Model::NX, Model::NU>& c,
                                     const QuadraticRunningCost<Model::NX, Model::NU>& q,
                                     const Vec<double, Model::NX>& x,
                                     const Vec<double, Model::NU>& u, int t,
                                     CostDerivatives<Model::NX, Model::NU>* d, bool hessian = true,
                                     bool gauss_newton = false) {
  constexpr int NX = Model::NX, NU = Model::NU, NZ = NX + NU;
  const int v = t == 0 ? 0 : 1;
  const auto& H = q.H[v];
  const auto& g = q.g[v];
  for (int i = 0; i < NZ; ++i) {
    double s = g[i];
    for (int j = 0; j < NX; ++j) s += H(i, j) * x[j];
    for (int k = 0; k < NU; ++k) s += H(i, NX + k) * u[k];
    if (i < NX)
      d->lx[i] = s;
    else
      d->lu[i - NX] = s;
  }
  if (!q.has_torque && !q.has_hand && !hessian) return;
  d->lxx = H.template topLeftCorner<NX, NX>();
  d->luu = H.template bottomRightCorner<NU, NU>();
  d->lux = H.template bottomLeftCorner<NU, NX>();
  if (!q.has_torque && !q.has_hand) return;
  const double s = c.running_scale();
  using CM = typename cost_model<Model>::type;
  const CM& cm = cost_model<Model>::of(model);
  constexpr int NC = CM::NX;  // the leading states the torque and the hand read
  const Vec<double, NC> xc = x.template head<NC>();
  if constexpr (model_has_hand<Model>::value) {
    for (const auto& b : c.bases) {
      if (b.kind != BasisKind::HandRunningSquaredError) continue;
      if constexpr (has_hand_kinematics<CM>::value) {
        double value = 0.0;
        add_hand_squared_error(cm, b, xc, s * b.weight, &value, &d->lx, &d->lxx, gauss_newton);
        continue;
      }
      // The hand depends on x only: second-order jets over x.
      using J = Jet2<NC>;
      Vec<J, NC> xd;
      for (int i = 0; i < NC; ++i) xd[i] = J::variable(xc[i], i);
      const J e = hand_basis_expansion<CM, NC>(cm, b, xd, gauss_newton);
      const double w = s * b.weight;
      for (int i = 0; i < NC; ++i) {
        d->lx[i] += w * e.g[i];
        for (int j = 0; j < NC; ++j) d->lxx(i, j) += w * e.hessian(i, j);
      }
    }
  }
  for (const auto& b : c.bases) {
    if (b.kind != BasisKind::TorqueSquared) continue;
    // tau^2 on second-order jets over (x_c, u): value, gradient and Hessian in one pass.
    const double w = s * b.weight;
    using J = Jet2<NC + NU>;
    Vec<J, NC> xd;
    Vec<J, NU> ud;
    seed_state_command<J>(xc, u, &xd, &ud);
    const auto tau = cm.template actuator_torque<J>(xd, ud);
    J e(0.0);
    for (int j = 0; j < tau.size(); ++j)
      if (b.index < 0 || b.index == j) e += tau[j] * tau[j];
    if (gauss_newton) {  // 2 sum_j g_j g_j' over the torques' gradients: tau . tau_zz dropped
      for (int i = 0; i < NC + NU; ++i)
        for (int k = i; k < NC + NU; ++k) {
          double h = 0.0;
          for (int j = 0; j < tau.size(); ++j)
            if (b.index < 0 || b.index == j) h += 2.0 * tau[j].g[i] * tau[j].g[k];
          e.h[J::index(i, k)] = h;
        }
    }
    for (int i = 0; i < NC + NU; ++i) {
      const double gi = w * e.g[i];
      if (i < NC)
        d->lx[i] += gi;
      else
        d->lu[i - NC] += gi;
      for (int j = 0; j < NC + NU; ++j) {
        const double h = w * e.hessian(i, j);
        if (i < NC && j < NC)
          d->lxx(i, j) += h;
        else if (i >= NC && j >= NC)
          d->luu(i - NC, j - NC) += h;
        else if (i >= NC && j < NC)
          d->lux(i - NC, j) += h;
      }
    }
  }
}

// Exact expansion of the weighted terminal cost at x_N (the task-space bases from
// the closed-form hand kinematics, or by second-order jets through them); with
// gauss_newton their Hessians as in running_cost_derivatives.
template <class Model>
void terminal_cost_derivatives(const Model& model, const Cost<Model::NX, Model::NU>& c,
                               const Vec<double, Model::NX>& x, double* h,
                               Vec<double, Model::NX>* hx, Mat<double, Model::NX, Model::NX>* hxx,
                               bool gauss_newton = false) {
  using CM = typename cost_model<Model>::type;
  constexpr int NC = CM::NX;  // the leading states the hand reads
  *h = 0;
  hx->setZero();
  hxx->setZero();
  for (const auto& b : c.bases) {
    if constexpr (has_hand_kinematics<CM>::value) {
      if (b.kind == BasisKind::HandTerminalSquaredError) {
        add_hand_squared_error(cost_model<Model>::of(model), b,
                               Vec<double, NC>(x.template head<NC>()), b.weight, h, hx, hxx,
                               gauss_newton);
        continue;
      }
    }
    if (is_hand_basis(b.kind) && is_terminal(b.kind)) {
      using J = Jet2<NC>;
      Vec<J, NC> xd;
      for (int i = 0; i < NC; ++i) xd[i] = J::variable(x[i], i);
      const J e = hand_basis_expansion<CM, NC>(cost_model<Model>::of(model), b, xd, gauss_newton);
      *h += b.weight * e.v;
      for (int i = 0; i < NC; ++i) {
        (*hx)[i] += b.weight * e.g[i];
        for (int j = 0; j < NC; ++j) (*hxx)(i, j) += b.weight * e.hessian(i, j);
      }
      continue;
    }
    if (b.kind == BasisKind::TerminalSquaredError) {
      const double e = x[b.index] - b.target;
      *h += b.weight * e * e;
      (*hx)[b.index] += 2 * b.weight * e;
      (*hxx)(b.index, b.index) += 2 * b.weight;
    } else if (b.kind == BasisKind::TerminalNegative) {
      *h -= b.weight * x[b.index];
      (*hx)[b.index] -= b.weight;
    }
  }
}

// Per-basis values psi_i of a trajectory X (N+1 states), U (N commands).
template <class Model, class StateSeq, class ControlSeq>
std::vector<double> basis_values(const Model& model, const Cost<Model::NX, Model::NU>& c,
                                 const StateSeq& X, const ControlSeq& U) {
  const int N = static_cast<int>(U.size());
  std::vector<double> psi(c.bases.size(), 0.0);
  for (std::size_t i = 0; i < c.bases.size(); ++i) {
    const auto& b = c.bases[i];
    if (is_terminal(b.kind)) {
      psi[i] = terminal_basis_value(model, b, X[N]);
    } else {
      double s = 0;
      for (int t = 0; t < N; ++t) s += running_basis_value(model, c, b, X[t], U[t], t);
      psi[i] = c.running_scale() * s;
    }
  }
  return psi;
}

}  // namespace impedance_transfer
