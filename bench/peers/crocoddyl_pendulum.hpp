// The VSA pendulum (ilqg_models.hpp) as a crocoddyl action model (hand-written
// analytic derivatives, the way crocoddyl users write models), solved with
// crocoddyl's BoxFDDP and BoxDDP in the process of bench/ilqg.cpp.
#pragma once

#include <crocoddyl/core/action-base.hpp>
#include <crocoddyl/core/optctrl/shooting.hpp>
#include <crocoddyl/core/solvers/box-ddp.hpp>
#include <crocoddyl/core/solvers/box-fddp.hpp>
#include <crocoddyl/core/states/euclidean.hpp>

#include <memory>

class VsaPendulumAction : public crocoddyl::ActionModelAbstract {
 public:
  VsaPendulumAction(const impedance_transfer::VsaPendulum& m, bool terminal)
      : crocoddyl::ActionModelAbstract(std::make_shared<crocoddyl::StateVector>(2), 2, 0),
        m_(m),
        terminal_(terminal) {
    set_u_lb(m.lower);
    set_u_ub(m.upper);
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x,
            const Eigen::Ref<const Eigen::VectorXd>& u) override {
    const double q = x[0], v = x[1];
    const double a = (-m_.gravity_torque * std::sin(q) - m_.damping * v +
                      (m_.base_stiffness + u[1]) * (u[0] - q)) /
                     m_.inertia;
    d->xnext << q + m_.dt * v, v + m_.dt * a;
    d->cost = (q - 1) * (q - 1) + 0.1 * v * v + 0.01 * u.squaredNorm();
  }
  void calc(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
            const Eigen::Ref<const Eigen::VectorXd>& x) override {
    d->xnext = x;
    d->cost = 100 * (x[0] - 1) * (x[0] - 1) + 10 * x[1] * x[1];
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u) override {
    const double q = x[0], dt = m_.dt, I = m_.inertia, k = m_.base_stiffness + u[1];
    d->Fx << 1, dt, dt * (-m_.gravity_torque * std::cos(q) - k) / I, 1 - dt * m_.damping / I;
    d->Fu << 0, 0, dt * k / I, dt * (u[0] - q) / I;
    d->Lx << 2 * (q - 1), 0.2 * x[1];
    d->Lu = 0.02 * u;
    d->Lxx.setZero();
    d->Lxx.diagonal() << 2, 0.2;
    d->Luu.setZero();
    d->Luu.diagonal() << 0.02, 0.02;
    d->Lxu.setZero();
  }
  void calcDiff(const std::shared_ptr<crocoddyl::ActionDataAbstract>& d,
                const Eigen::Ref<const Eigen::VectorXd>& x) override {
    d->Lx << 200 * (x[0] - 1), 20 * x[1];
    d->Lxx.setZero();
    d->Lxx.diagonal() << 200, 20;
  }
  std::shared_ptr<crocoddyl::ActionDataAbstract> createData() override {
    return std::allocate_shared<crocoddyl::ActionDataAbstract>(
        Eigen::aligned_allocator<crocoddyl::ActionDataAbstract>(), this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsDouble() const override {
    return std::make_shared<VsaPendulumAction>(*this);
  }
  std::shared_ptr<crocoddyl::ActionModelBase> cloneAsFloat() const override {
    return nullptr;  // not used by the benchmark
  }

 private:
  impedance_transfer::VsaPendulum m_;
  bool terminal_;
};

template <class TimeIt>
Row run_crocoddyl_pendulum(const impedance_transfer::VsaPendulum& model,
                           const impedance_transfer::IlqgProblem<2, 2>& p,
                           const std::vector<impedance_transfer::Vec<double, 2>>& u0, bool box_ddp,
                           int repeats, TimeIt&& time_it) {
  const int T = p.horizon;
  auto running = std::make_shared<VsaPendulumAction>(model, false);
  auto terminal = std::make_shared<VsaPendulumAction>(model, true);
  std::vector<std::shared_ptr<crocoddyl::ActionModelAbstract>> models(T, running);
  auto problem =
      std::make_shared<crocoddyl::ShootingProblem>(Eigen::VectorXd(p.x0), models, terminal);
  problem->set_nthreads(1);  // single-threaded like ours (OpenMP spin-waits distort timings)
  std::vector<Eigen::VectorXd> us(T), xs(T + 1);
  xs[0] = p.x0;
  for (int t = 0; t < T; ++t) {  // feasible warm start: the rollout of u0
    us[t] = u0[t];
    xs[t + 1] = model.step<double>(impedance_transfer::Vec<double, 2>(xs[t]), u0[t]);
  }
  std::unique_ptr<crocoddyl::SolverAbstract> solver;
  if (box_ddp)
    solver.reset(new crocoddyl::SolverBoxDDP(problem));
  else
    solver.reset(new crocoddyl::SolverBoxFDDP(problem));
  solver->set_th_stop(1e-9);  // the threshold of the reference run
  Row row;
  row.time = time_it([&] { solver->solve(xs, us, 1000, false); }, repeats);
  row.problem = "vsa_pendulum";
  row.solver = box_ddp ? "crocoddyl BoxDDP" : "crocoddyl BoxFDDP";
  row.horizon = T;
  row.cost = solver->get_cost();
  row.iterations = static_cast<int>(solver->get_iter());
  row.per_iteration = row.time.median / std::max(1, row.iterations);
  row.full_iterations = row.iterations;  // crocoddyl counts complete iterations only
  row.per_full_iteration = row.per_iteration;
  row.status = solver->get_iter() < 1000 ? "converged" : "max_iterations";
  return row;
}
