// C++ unit test of the small dense kernels of ILQG's backward pass:
//   - SmallCholesky (L D L') against Eigen's LLT on random SPD matrices, and
//     its refusal of indefinite, singular and non-finite ones;
//   - box_qp against brute-force enumeration of all 3^n active sets (each
//     variable at its lower bound, its upper bound or free; the feasible KKT
//     point of lowest value), from cold and from warm workspaces whose
//     active-set guess is right, wrong or stale, and the free-set factor it
//     leaves for the feedback gains; each path (the first guess, further
//     primal-dual active-set steps, projected Newton alone) against it.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "check.hpp"
#include "impedance_transfer/box_qp.hpp"

using namespace impedance_transfer;

template <int n>
Mat<double, n, n> random_spd(std::mt19937& gen, double min_eig) {
  std::normal_distribution<double> N01(0.0, 1.0);
  Mat<double, n, n> M;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N01(gen);
  return M * M.transpose() + min_eig * Mat<double, n, n>::Identity();
}

// Minimum of 0.5 x'Hx + g'x on the box by enumerating active sets.
template <int n>
Vec<double, n> brute_force(const Mat<double, n, n>& H, const Vec<double, n>& g,
                           const Vec<double, n>& lo, const Vec<double, n>& hi) {
  int combos = 1;
  for (int k = 0; k < n; ++k) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  Vec<double, n> xbest = Vec<double, n>::Zero();
  for (int c = 0; c < combos; ++c) {
    int code = c, nf = 0;
    Vec<double, n> x = Vec<double, n>::Zero();
    std::array<int, n> freeidx{};
    for (int k = 0; k < n; ++k, code /= 3) {
      if (code % 3 == 0)
        x[k] = lo[k];
      else if (code % 3 == 1)
        x[k] = hi[k];
      else
        freeidx[nf++] = k;
    }
    if (nf > 0) {
      Eigen::MatrixXd Hf(nf, nf);
      Eigen::VectorXd rf(nf);
      const Vec<double, n> r = g + H * x;  // free entries of x are 0 here
      for (int a = 0; a < nf; ++a) {
        rf[a] = -r[freeidx[a]];
        for (int b = 0; b < nf; ++b) Hf(a, b) = H(freeidx[a], freeidx[b]);
      }
      const Eigen::VectorXd xf = Hf.llt().solve(rf);
      for (int a = 0; a < nf; ++a) x[freeidx[a]] = xf[a];
    }
    if (((x - lo).array() < -1e-12).any() || ((hi - x).array() < -1e-12).any()) continue;
    const double f = g.dot(x) + 0.5 * x.dot(H * x);
    if (f < best) best = f, xbest = x;
  }
  return xbest;
}

template <int n>
void check_cholesky(std::mt19937& gen) {
  for (int trial = 0; trial < 200; ++trial) {
    const Mat<double, n, n> A = random_spd<n>(gen, 1e-3);
    const Mat<double, n, 3> B = Mat<double, n, 3>::Random();
    SmallCholesky<n> f;
    CHECK(f.compute(A), "n = %d: SPD matrix refused", n);
    const Mat<double, n, 3> X = f.template solve<3>(B);
    const Mat<double, n, 3> Xe = A.llt().solve(B);
    CHECK((X - Xe).norm() <= 1e-9 * (1 + Xe.norm()), "n = %d: solve differs from Eigen LLT by %g",
          n, (X - Xe).norm());
    CHECK((A * X - B).norm() <= 1e-9 * (1 + B.norm()), "n = %d: residual", n);
    Mat<double, n, n> indefinite = A;
    indefinite(n - 1, n - 1) -= A.eigenvalues().real().maxCoeff() * 2.0;  // one negative pivot
    CHECK(!f.compute(indefinite), "n = %d: indefinite matrix accepted", n);
  }
  SmallCholesky<n> f;
  CHECK(!f.compute(Mat<double, n, n>::Zero()), "n = %d: zero matrix accepted", n);
  Mat<double, n, n> nan = Mat<double, n, n>::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(!f.compute(nan), "n = %d: NaN accepted", n);
  Mat<double, n, n> inf = Mat<double, n, n>::Identity();
  inf(n - 1, n - 1) = std::numeric_limits<double>::infinity();
  CHECK(!f.compute(inf), "n = %d: inf accepted", n);
}

template <int n>
void check_box_qp(std::mt19937& gen) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int clamped_seen = 0;
  int by_guess = 0, by_active_set_steps = 0, by_newton = 0;  // which path solved it
  for (int trial = 0; trial < 300; ++trial) {
    const Mat<double, n, n> H = random_spd<n>(gen, 0.05);
    Vec<double, n> g, lo, hi;
    for (int k = 0; k < n; ++k) {
      g[k] = 3.0 * U(gen);
      lo[k] = -0.5 - std::abs(U(gen));
      hi[k] = 0.2 + std::abs(U(gen));
    }
    const Vec<double, n> ref = brute_force<n>(H, g, lo, hi);
    BoxQpWorkspace<n> ws;
    // A sequence of nearby problems on one workspace, as ILQG's iterations at
    // one time step: the first from cold, then warm with a perturbed g (the
    // previous active set is a right or a wrong guess).
    Vec<double, n> x = Vec<double, n>::Zero();
    for (int rep = 0; rep < 4; ++rep) {
      Vec<double, n> gr = g;
      if (rep > 0)
        for (int k = 0; k < n; ++k) gr[k] += (rep == 3 ? 2.0 : 0.05) * U(gen);
      const Vec<double, n> want = rep == 0 ? ref : brute_force<n>(H, gr, lo, hi);
      CHECK(box_qp<n>(H, gr, lo, hi, &x, &ws), "n = %d: box_qp failed on an SPD problem", n);
      if (ws.attempts == 1)
        ++by_guess;
      else if (ws.attempts > 1)
        ++by_active_set_steps;
      else
        ++by_newton;
      {  // projected Newton alone (box_qp's fallback), cold, on the same problem
        BoxQpWorkspace<n> wn;
        Vec<double, n> xn = Vec<double, n>::Zero();
        CHECK(box_qp_newton<n>(H, gr, lo, hi, &xn, &wn), "n = %d: projected Newton failed", n);
        CHECK((xn - want).cwiseAbs().maxCoeff() <= 1e-8,
              "n = %d trial %d rep %d: Newton |x - x_ref| = %g", n, trial, rep,
              (xn - want).cwiseAbs().maxCoeff());
      }
      CHECK((x - want).cwiseAbs().maxCoeff() <= 1e-8, "n = %d trial %d rep %d: |x - x_ref| = %g", n,
            trial, rep, (x - want).cwiseAbs().maxCoeff());
      CHECK(((x - lo).array() >= 0).all() && ((hi - x).array() >= 0).all(), "n = %d: box violated",
            n);
      // The free set and its factor: H_ff^-1 applied to a masked right-hand side.
      const Vec<double, n> grad = gr + H * x;
      for (int k = 0; k < n; ++k) {
        const bool at_bound = x[k] <= lo[k] || x[k] >= hi[k];
        if (ws.free[k] == 0.0) {
          ++clamped_seen;
          CHECK(at_bound, "n = %d: clamped variable %d not at a bound", n, k);
          CHECK((x[k] <= lo[k] && grad[k] > 0) || (x[k] >= hi[k] && grad[k] < 0),
                "n = %d: clamped variable %d not pushed outward", n, k);
        } else {
          CHECK(std::abs(grad[k]) <= 1e-9 * (1 + gr.norm()), "n = %d: free gradient %g", n,
                grad[k]);
        }
      }
      if (ws.free.sum() > 0) {
        Vec<double, n> r = Vec<double, n>::Ones().cwiseProduct(ws.free);
        const Vec<double, n> y = ws.llt.template solve<1>(r);
        Vec<double, n> Hy = Vec<double, n>::Zero();
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) Hy[i] += ws.free[i] * H(i, j) * ws.free[j] * y[j];
        CHECK((Hy - r).norm() <= 1e-9 * (1 + r.norm()) &&
                  (y.cwiseProduct(Vec<double, n>::Ones() - ws.free)).norm() == 0,
              "n = %d: free-set factor", n);
      }
    }
  }
  CHECK(clamped_seen > 100,
        "n = %d: only %d clamped variables seen; the test does not exercise the box", n,
        clamped_seen);
  // Both fast paths must have been checked against the enumeration (projected
  // Newton is checked alone above; inside box_qp it is rarely needed).
  std::printf("n = %d: solved by the guess %d, by active-set steps %d, by projected Newton %d\n", n,
              by_guess, by_active_set_steps, by_newton);
  CHECK(by_guess > 50 && by_active_set_steps > 50, "n = %d: fast paths not exercised (%d, %d)", n,
        by_guess, by_active_set_steps);
  // Not positive definite on the free set: reported, not looped on.
  BoxQpWorkspace<n> ws;
  Vec<double, n> x = Vec<double, n>::Zero();
  const Mat<double, n, n> Hneg = -Mat<double, n, n>::Identity();
  const Vec<double, n> lo = -Vec<double, n>::Ones(), hi = Vec<double, n>::Ones();
  Vec<double, n> g = Vec<double, n>::Zero();
  g[0] = 1e-3;
  CHECK(!box_qp<n>(Hneg, g, lo, hi, &x, &ws), "n = %d: negative definite H accepted", n);
}

int main() {
  std::mt19937 gen(11);
  check_cholesky<1>(gen);
  check_cholesky<2>(gen);
  check_cholesky<3>(gen);
  check_cholesky<4>(gen);
  check_box_qp<1>(gen);
  check_box_qp<2>(gen);
  check_box_qp<3>(gen);
  check_box_qp<4>(gen);
  return impedance_transfer_test::report();
}
