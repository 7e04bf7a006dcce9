// The six-muscle arm reaching problem (bench/arm_reach.hpp) as a crocoddyl
// action model, solved with crocoddyl's BoxFDDP and BoxDDP in the process of
// bench/arm.cpp. The action model is the discrete problem itself: our RK4 step
// x_{t+1} = F(x_t, u_t) with its Jacobians by the chain rule through the
// stages and the running cost at (x_t, u_t) times dt, all analytic (ArmRk4,
// checked against the library by the benchmark before it times anything).
// crocoddyl's own IntegratedActionModelRK4 would evaluate the running cost at
// the RK stages and its Euler integrator is semi-implicit: either would be a
// different optimum from ours, so neither is used.
#pragma once

#include <crocoddyl/core/action-base.hpp>
#include <crocoddyl/core/optctrl/shooting.hpp>
#include <crocoddyl/core/solvers/box-ddp.hpp>
#include <crocoddyl/core/solvers/box-fddp.hpp>
#include <crocoddyl/core/states/euclidean.hpp>

#include <memory>

class ArmReachAction : public crocoddyl::ActionModelAbstract {
 public:
  explicit ArmReachAction(const impedance_transfer::bench::ArmRk4& arm)
      : crocoddyl::ActionModelAbstract(std::make_shared<crocoddyl::StateVector>(4), 6, 0),
        arm_(arm) {
    set_u_lb(Eigen::VectorXd::Zero(6));
    set_u_ub(Eigen::VectorXd::Ones(6));
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x,
            const Eigen::Ref<const Eigen::VectorXd>& u) override {
    const impedance_transfer::bench::V4 xs(x);
    const impedance_transfer::bench::V6 us(u);
    d->xnext = arm_.step(xs, us);
    d->cost = arm_.running(xs, us);
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x) override {
    d->xnext = x;
    d->cost = arm_.terminal(impedance_transfer::bench::V4(x));
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u) override {
    using namespace impedance_transfer::bench;
    const V4 xs(x);
    const V6 us(u);
    M44 A;
    M46 B;
    arm_.step(xs, us, &A, &B);
    d->Fx = A;
    d->Fu = B;
    V4 Lx;
    V6 Lu;
    M44 Lxx;
    impedance_transfer::Mat<double, 6, 6> Luu;
    impedance_transfer::Mat<double, 4, 6> Lxu;
    arm_.running(xs, us, &Lx, &Lu, &Lxx, &Luu, &Lxu);
    d->Lx = Lx;
    d->Lu = Lu;
    d->Lxx = Lxx;
    d->Luu = Luu;
    d->Lxu = Lxu;
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x) override {
    impedance_transfer::bench::V4 Lx;
    impedance_transfer::bench::M44 Lxx;
    arm_.terminal(impedance_transfer::bench::V4(x), &Lx, &Lxx);
    d->Lx = Lx;
    d->Lxx = Lxx;
  }
  std::shared_ptr<crocoddyl::ActionDataAbstract> createData() override {
    return std::allocate_shared<crocoddyl::ActionDataAbstract>(
        Eigen::aligned_allocator<crocoddyl::ActionDataAbstract>(), this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsDouble() const override {
    return std::make_shared<ArmReachAction>(*this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsFloat() const override {
    return nullptr;  // not used by the benchmark
  }

 private:
  impedance_transfer::bench::ArmRk4 arm_;
};

// One crocoddyl solve of the reaching problem from the feasible warm start
// (the rollout of u0), 1000 iterations at most, one thread. th_stop bounds
// crocoddyl's own stopping measure (a squared-gradient norm, scale dependent);
// bench/ilqg.cpp uses 1e-9.
template <class TimeIt>
Row run_crocoddyl_arm(const impedance_transfer::bench::ArmRk4& arm,
                      const impedance_transfer::bench::V4& x0,
                      const std::vector<impedance_transfer::bench::V6>& u0, bool box_ddp,
                      double th_stop, int repeats, TimeIt&& time_it) {
  const int T = static_cast<int>(u0.size());
  auto running = std::make_shared<ArmReachAction>(arm);
  auto terminal = std::make_shared<ArmReachAction>(arm);
  std::vector<std::shared_ptr<crocoddyl::ActionModelAbstract>> models(T, running);
  auto problem =
      std::make_shared<crocoddyl::ShootingProblem>(Eigen::VectorXd(x0), models, terminal);
  problem->set_nthreads(1);  // single-threaded like ours
  std::vector<Eigen::VectorXd> us(T), xs(T + 1);
  xs[0] = x0;
  for (int t = 0; t < T; ++t) {
    us[t] = u0[t];
    xs[t + 1] = arm.step(impedance_transfer::bench::V4(xs[t]), u0[t]);
  }
  std::unique_ptr<crocoddyl::SolverAbstract> solver;
  if (box_ddp)
    solver.reset(new crocoddyl::SolverBoxDDP(problem));
  else
    solver.reset(new crocoddyl::SolverBoxFDDP(problem));
  solver->set_th_stop(th_stop);
  Row row;
  row.time = time_it([&] { solver->solve(xs, us, 1000, false); }, repeats);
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
  row.status = solver->get_iter() < 1000 ? "converged" : "max_iterations";
  return row;
}
