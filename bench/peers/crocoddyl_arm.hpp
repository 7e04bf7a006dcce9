// The arm reaching problem (bench/arm_reach.hpp) as a crocoddyl action model,
// solved with crocoddyl's BoxFDDP and BoxDDP in the process of bench/arm.cpp.
// The action model is the library's own discrete problem for the plant at
// hand: the RK4 step x_{t+1} = F(x_t, u_t) with its closed-form A, B
// (step_jacobians.hpp) and the running cost at (x_t, u_t) times dt with its
// exact expansion (cost.hpp), the same code our solver reads, so both solve
// one problem with one derivative code. crocoddyl's own
// IntegratedActionModelRK4 would evaluate the running cost at the RK stages and
// its Euler integrator is semi-implicit: either would be a different optimum
// from ours, so neither is used.
#pragma once

#include <crocoddyl/core/action-base.hpp>
#include <crocoddyl/core/optctrl/shooting.hpp>
#include <crocoddyl/core/solvers/box-ddp.hpp>
#include <crocoddyl/core/solvers/box-fddp.hpp>
#include <crocoddyl/core/states/euclidean.hpp>

#include <memory>

template <class Model>
class LibraryAction : public crocoddyl::ActionModelAbstract {
 public:
  static constexpr int NX = Model::NX, NU = Model::NU;
  using X = impedance_transfer::Vec<double, NX>;
  using U = impedance_transfer::Vec<double, NU>;

  LibraryAction(const Model& model, const impedance_transfer::Cost<NX, NU>& cost)
      : crocoddyl::ActionModelAbstract(std::make_shared<crocoddyl::StateVector>(NX), NU, 0),
        model_(model),
        cost_(cost),
        quad_(cost) {
    set_u_lb(Eigen::VectorXd(model.command_lower()));
    set_u_ub(Eigen::VectorXd(model.command_upper()));
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x,
            const Eigen::Ref<const Eigen::VectorXd>& u) override {
    const X xs(x);
    const U us(u);
    d->xnext = model_.template step<double>(xs, us);
    d->cost = impedance_transfer::running_cost(model_, cost_, xs, us, 1);
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x) override {
    d->xnext = x;
    d->cost = impedance_transfer::terminal_cost(model_, cost_, X(x));
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u) override {
    const X xs(x);
    const U us(u);
    impedance_transfer::Mat<double, NX, NX> A;
    impedance_transfer::Mat<double, NX, NU> B;
    impedance_transfer::StepDerivatives<Model>::first(model_, xs, us, &A, &B);
    d->Fx = A;
    d->Fu = B;
    impedance_transfer::CostDerivatives<NX, NU> c;
    impedance_transfer::running_cost_derivatives(model_, cost_, quad_, xs, us, 1, &c, true);
    d->Lx = c.lx;
    d->Lu = c.lu;
    d->Lxx = c.lxx;
    d->Luu = c.luu;
    d->Lxu = c.lux.transpose();
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x) override {
    double h;
    X hx;
    impedance_transfer::Mat<double, NX, NX> hxx;
    impedance_transfer::terminal_cost_derivatives(model_, cost_, X(x), &h, &hx, &hxx);
    d->Lx = hx;
    d->Lxx = hxx;
  }
  std::shared_ptr<crocoddyl::ActionDataAbstract> createData() override {
    return std::allocate_shared<crocoddyl::ActionDataAbstract>(
        Eigen::aligned_allocator<crocoddyl::ActionDataAbstract>(), this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsDouble() const override {
    return std::make_shared<LibraryAction>(*this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsFloat() const override {
    return nullptr;  // not used by the benchmark
  }

 private:
  Model model_;
  impedance_transfer::Cost<NX, NU> cost_;
  impedance_transfer::QuadraticRunningCost<NX, NU> quad_;
};

// One crocoddyl solve of the reaching problem from the feasible warm start
// (the rollout of u0), 2000 iterations at most, one thread. th_stop bounds
// crocoddyl's own stopping measure (a squared-gradient norm, scale dependent);
// bench/ilqg.cpp uses 1e-9.
template <class Model, class TimeIt>
Row run_crocoddyl_arm(const Model& model,
                      const impedance_transfer::Cost<Model::NX, Model::NU>& cost,
                      const impedance_transfer::Vec<double, Model::NX>& x0,
                      const std::vector<impedance_transfer::Vec<double, Model::NU>>& u0,
                      bool box_ddp, double th_stop, int repeats, TimeIt&& time_it) {
  constexpr int kMaxIterations = 2000;
  const int T = static_cast<int>(u0.size());
  auto running = std::make_shared<LibraryAction<Model>>(model, cost);
  auto terminal = std::make_shared<LibraryAction<Model>>(model, cost);
  std::vector<std::shared_ptr<crocoddyl::ActionModelAbstract>> models(T, running);
  auto problem =
      std::make_shared<crocoddyl::ShootingProblem>(Eigen::VectorXd(x0), models, terminal);
  problem->set_nthreads(1);  // single-threaded like ours
  std::vector<Eigen::VectorXd> us(T), xs(T + 1);
  xs[0] = x0;
  for (int t = 0; t < T; ++t) {
    us[t] = u0[t];
    xs[t + 1] =
        model.template step<double>(impedance_transfer::Vec<double, Model::NX>(xs[t]), u0[t]);
  }
  std::unique_ptr<crocoddyl::SolverAbstract> solver;
  if (box_ddp)
    solver.reset(new crocoddyl::SolverBoxDDP(problem));
  else
    solver.reset(new crocoddyl::SolverBoxFDDP(problem));
  solver->set_th_stop(th_stop);
  Row row;
  bool converged = false;
  row.time = time_it([&] { converged = solver->solve(xs, us, kMaxIterations, false); }, repeats);
  row.solver = box_ddp ? "crocoddyl BoxDDP" : "crocoddyl BoxFDDP";
  if (th_stop != 1e-9) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " (%.0e)", th_stop);
    row.solver += buf;
  }
  row.horizon = T;
  row.cost = solver->get_cost();
  row.iterations = static_cast<int>(solver->get_iter());
  row.full_iterations = row.iterations;  // crocoddyl counts complete iterations only
  row.status = converged ? "converged" : "not_converged";
  return row;
}
