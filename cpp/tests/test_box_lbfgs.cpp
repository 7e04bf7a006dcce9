// C++ tests of the projected L-BFGS (box_lbfgs.hpp): random box QPs against the
// projected-Newton box QP (box_qp.hpp), Rosenbrock with the minimum inside and
// outside the box (closed-form solutions), the trial protocol (each trial
// accepted or rejected once, the point restored on rejection), and the
// statuses for a misleading gradient and a spent budget. Exit status 0 = pass.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "impedance_transfer/box_lbfgs.hpp"
#include "impedance_transfer/box_qp.hpp"

#include "check.hpp"

using namespace impedance_transfer;

namespace {

// f(x) from a closed form, with the objective's trial protocol checked on the way.
class Function : public BoxLbfgsObjective {
 public:
  using F = double (*)(const std::vector<double>&, std::vector<double>*, const void*);
  Function(F f, const void* data, std::vector<double> x0) : f_(f), data_(data), x_(std::move(x0)) {}
  bool trial(const std::vector<double>& x, double* f) override {
    if (pending_) protocol_ok = false;  // the last trial was neither accepted nor rejected
    pending_ = true;
    ++trials;
    keep_ = x_;
    x_ = x;
    *f = f_(x_, nullptr, data_);
    return true;
  }
  void accept() override {
    if (!pending_) protocol_ok = false;
    pending_ = false;
  }
  void reject() override {
    if (!pending_) protocol_ok = false;
    pending_ = false;
    x_ = keep_;
  }
  void gradient(std::vector<double>* g) override {
    if (pending_) protocol_ok = false;
    f_(x_, g, data_);
    if (flip_gradient)
      for (double& v : *g) v = -v;
  }
  void record(double, double, double alpha) override { accepted += alpha > 0.0; }
  double value() const { return f_(x_, nullptr, data_); }
  const std::vector<double>& point() const { return x_; }

  bool protocol_ok = true, flip_gradient = false;
  int trials = 0, accepted = 0;

 private:
  F f_;
  const void* data_;
  std::vector<double> x_, keep_;
  bool pending_ = false;
};

struct Qp {
  Mat<double, 6, 6> H;
  Vec<double, 6> g;
};

double qp(const std::vector<double>& x, std::vector<double>* grad, const void* data) {
  const Qp& q = *static_cast<const Qp*>(data);
  Vec<double, 6> v;
  for (int i = 0; i < 6; ++i) v[i] = x[i];
  const Vec<double, 6> Hx = q.H * v;
  if (grad)
    for (int i = 0; i < 6; ++i) (*grad)[i] = Hx[i] + q.g[i];
  return 0.5 * v.dot(Hx) + q.g.dot(v);
}

double rosenbrock(const std::vector<double>& x, std::vector<double>* grad, const void*) {
  const double a = 1.0 - x[0], b = x[1] - x[0] * x[0];
  if (grad) {
    (*grad)[0] = -2.0 * a - 400.0 * x[0] * b;
    (*grad)[1] = 200.0 * b;
  }
  return a * a + 100.0 * b * b;
}

void box_qps_match_projected_newton() {
  std::mt19937 gen(5);
  std::normal_distribution<double> N01;
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Qp q;
    Mat<double, 6, 6> M;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) M(i, j) = N01(gen);
    q.H = M * M.transpose() + 0.1 * Mat<double, 6, 6>::Identity();
    for (int i = 0; i < 6; ++i) q.g[i] = 3.0 * N01(gen);
    Vec<double, 6> lo = Vec<double, 6>::Constant(-1.0), hi = Vec<double, 6>::Constant(1.0);
    Vec<double, 6> xr = Vec<double, 6>::Zero();
    BoxQpWorkspace<6> ws;
    CHECK(box_qp_newton<6>(q.H, q.g, lo, hi, &xr, &ws), "trial %d: projected Newton failed", trial);
    std::vector<double> x(6, 0.0), l(6, -1.0), h(6, 1.0);
    Function f(qp, &q, x);
    double fx = f.value();
    int its = 0;
    BoxLbfgsSettings s;
    s.max_iterations = 2000;
    const auto st = box_lbfgs(f, &x, &fx, l, h, s, &its);
    CHECK(st == BoxLbfgsStatus::Converged, "trial %d: status %d after %d", trial, int(st), its);
    CHECK(f.protocol_ok, "trial %d: trial protocol broken", trial);
    CHECK(fx == f.value(), "trial %d: f %.17g is not the value at x %.17g", trial, fx, f.value());
    for (int i = 0; i < 6; ++i) {
      CHECK(x[i] == f.point()[i], "trial %d: x is not the objective's point", trial);
      worst = std::max(worst, std::abs(x[i] - xr[i]));
    }
  }
  CHECK(worst < 1e-7, "box QPs: max |x - x_newton| = %.3g", worst);
  std::printf("box QPs (200, n = 6): max |x - x_newton| = %.2e\n", worst);
}

// Rosenbrock from (-1.2, 1) in a box, the objective kept for its counters.
struct RosenbrockRun {
  explicit RosenbrockRun(bool flip_gradient = false) : f(rosenbrock, nullptr, x) {
    f.flip_gradient = flip_gradient;
    f0 = fx = f.value();
  }
  BoxLbfgsStatus run(const std::vector<double>& lo, const std::vector<double>& hi,
                     int max_iterations) {
    BoxLbfgsSettings s;
    s.max_iterations = max_iterations;
    return box_lbfgs(f, &x, &fx, lo, hi, s, &iterations);
  }
  std::vector<double> x = {-1.2, 1.0};
  Function f;
  double f0 = 0.0, fx = 0.0;
  int iterations = 0;
};

void rosenbrock_inside_and_outside_the_box() {
  // Minimum (1, 1) inside the box.
  {
    RosenbrockRun r;
    const auto st = r.run({-2.0, -2.0}, {2.0, 2.0}, 1000);
    CHECK(st == BoxLbfgsStatus::Converged, "rosenbrock inside: status %d", int(st));
    CHECK(std::abs(r.x[0] - 1.0) < 1e-8 && std::abs(r.x[1] - 1.0) < 1e-8,
          "rosenbrock inside: x = (%.10f, %.10f)", r.x[0], r.x[1]);
    std::printf("rosenbrock, minimum inside: %d iterations, %d trials\n", r.iterations, r.f.trials);
  }
  // x1 <= 0.5: the minimum is on that bound, at x2 = x1^2 = 0.25 with f = 0.25.
  {
    RosenbrockRun r;
    const auto st = r.run({-1.5, -1.0}, {0.5, 2.0}, 1000);
    CHECK(st == BoxLbfgsStatus::Converged, "rosenbrock on the bound: status %d", int(st));
    CHECK(r.x[0] == 0.5 && std::abs(r.x[1] - 0.25) < 1e-9 && std::abs(r.fx - 0.25) < 1e-14,
          "rosenbrock on the bound: x = (%.12f, %.12f), f = %.15f", r.x[0], r.x[1], r.fx);
    std::printf("rosenbrock, minimum on a bound: %d iterations\n", r.iterations);
  }
}

void statuses() {
  // A gradient of the wrong sign never gives a decrease: stalled, the point unchanged.
  {
    RosenbrockRun r(true);
    const auto st = r.run({-2.0, -2.0}, {2.0, 2.0}, BoxLbfgsSettings{}.max_iterations);
    CHECK(st == BoxLbfgsStatus::Stalled, "flipped gradient: status %d", int(st));
    CHECK(r.iterations == 1 && r.fx == r.f0 && r.f.accepted == 0 && r.f.protocol_ok,
          "flipped gradient: %d iterations, f %.17g against %.17g", r.iterations, r.fx, r.f0);
    CHECK(r.x[0] == -1.2 && r.x[1] == 1.0 && r.f.point()[0] == -1.2,
          "flipped gradient: point moved");
  }
  // The budget counts on from *iterations.
  {
    RosenbrockRun r;
    r.iterations = 7;
    const auto st = r.run({-2.0, -2.0}, {2.0, 2.0}, 12);
    CHECK(st == BoxLbfgsStatus::MaxIterations && r.iterations == 12,
          "budget: status %d, %d iterations", int(st), r.iterations);
    CHECK(r.fx < r.f0 && r.fx == r.f.value(), "budget: f %.6g", r.fx);
  }
}

}  // namespace

int main() {
  box_qps_match_projected_newton();
  rosenbrock_inside_and_outside_the_box();
  statuses();
  return impedance_transfer_test::report();
}
