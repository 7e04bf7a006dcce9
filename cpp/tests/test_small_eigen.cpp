// C++ tests of the tracker's small dense linear algebra: the smallest
// eigenvalue by Laguerre's iteration (small_eigen.hpp) against Eigen's QR
// eigen-solver on simple, double, triple, quadruple, close and near-singular
// spectra, and the damped pseudoinverse (tracker.hpp) against the same formula
// evaluated from a full SVD, with dropped rows, frozen columns and rank below
// the nonzero lines. Exit status 0 = pass.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "impedance_transfer/small_eigen.hpp"
#include "impedance_transfer/tracker.hpp"

#include "check.hpp"
#include "random_orthogonal.hpp"

using namespace impedance_transfer;

template <int n>
void check_smallest_eigenvalue() {
  std::mt19937 gen(11 + n);
  std::normal_distribution<double> N01;
  const char* kinds[] = {"simple",    "double",    "triple",        "all equal",
                         "pair 1e-9", "pair 1e-5", "near singular", "singular"};
  for (int kind = 0; kind < 8; ++kind) {
    double worst = 0;
    int most = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      Vec<double, n> mu;
      for (int i = 0; i < n; ++i) mu[i] = std::exp(2 * N01(gen));
      std::sort(mu.data(), mu.data() + n);
      if (kind == 1) mu[1] = mu[0];
      if (kind == 2 && n >= 3) mu[1] = mu[2] = mu[0];
      if (kind == 3) mu.setConstant(mu[0]);
      if (kind == 4) mu[1] = mu[0] * (1 + 1e-9);
      if (kind == 5) mu[1] = mu[0] * (1 + 1e-5);
      if (kind == 6) mu[0] = mu[n - 1] * 1e-12;
      if (kind == 7) mu[0] = 0;
      const Mat<double, n, n> O = impedance_transfer_test::random_orthogonal<n>(gen);
      Mat<double, n, n> G = O * mu.asDiagonal() * O.transpose();
      G = 0.5 * (G + G.transpose()).eval();
      const Eigen::SelfAdjointEigenSolver<Mat<double, n, n>> es(G, Eigen::EigenvaluesOnly);
      int iterations = 0;
      const double got = smallest_eigenvalue_psd<n>(G, 40, &iterations);
      worst = std::max(
          worst, std::abs(got - std::max(es.eigenvalues()[0], 0.0)) / es.eigenvalues()[n - 1]);
      most = std::max(most, iterations);
    }
    // Close pairs meet the 1e-10 relative stopping rule on the pair's scale.
    CHECK(worst < (kind == 4 ? 1e-9 : 1e-10), "n = %d, %s spectrum: error %.3g of mu_max", n,
          kinds[kind], worst);
    CHECK(most < 40, "n = %d, %s spectrum: %d iterations (budget spent)", n, kinds[kind], most);
    std::printf("n = %d  %-13s  worst error / mu_max %.2e, most iterations %d\n", n, kinds[kind],
                worst, most);
  }
  Mat<double, n, n> bad = Mat<double, n, n>::Identity();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(smallest_eigenvalue_psd<n>(bad)), "n = %d: NaN input must give NaN", n);
}

// The damping rule and pseudoinverse of tracker.hpp from a full SVD: the k
// largest singular values are the meaningful ones.
template <int M, int S>
void reference_pinv(const Mat<double, M, S>& A, int k, double eps, double lmax, double l2e,
                    Mat<double, S, M>* pinv, double* smin, double* lambda) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(A),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();  // descending
  *smin = sv[k - 1];
  double l2 = 0;
  if (*smin < eps) l2 = lmax * lmax * (1 - (*smin / eps) * (*smin / eps));
  l2 += l2e;
  pinv->setZero();
  for (int i = 0; i < k; ++i)
    *pinv += sv[i] / (sv[i] * sv[i] + l2) * svd.matrixV().col(i) * svd.matrixU().col(i).transpose();
  *lambda = std::sqrt(l2);
}

template <int M, int S>
void check_damped_pinv() {
  std::mt19937 gen(5 * M + S);
  std::uniform_real_distribution<double> U(-1, 1), Scale(-3, 1);
  std::bernoulli_distribution drop(0.25);
  int cases = 0;
  double worst = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Mat<double, M, S> A;
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < S; ++j) A(i, j) = U(gen);
    A *= std::pow(10.0, Scale(gen));                       // from well conditioned to damped
    if (trial % 5 == 1) A.col(0) = A.col(1) * (1 + 1e-7);  // nearly singular
    std::vector<bool> row_kept(M, true), col_kept(S, true);
    int rows = M, cols = S;
    for (int i = 0; i < M; ++i)
      if (drop(gen) && rows > 1) row_kept[i] = false, --rows;
    for (int j = 0; j < S; ++j)
      if (drop(gen) && cols > 1) col_kept[j] = false, --cols;
    int k = std::min(rows, cols);
    if (trial % 7 == 3 && k > 1) {  // rank below the nonzero lines (a secondary task)
      --k;
      Eigen::MatrixXd B = Eigen::MatrixXd::Random(M, k), C = Eigen::MatrixXd::Random(k, S);
      A = B * C;
    }
    for (int i = 0; i < M; ++i)
      if (!row_kept[i]) A.row(i).setZero();
    for (int j = 0; j < S; ++j)
      if (!col_kept[j]) A.col(j).setZero();
    if (k <= 0) continue;
    const double eps = 1e-2, lmax = 5e-2, l2e = trial % 3 == 0 ? 0.0 : 1e-6 * std::abs(U(gen));
    Mat<double, S, M> got, want;
    double s_got, s_want, l_got, l_want;
    bool near;
    detail::damped_pinv<M, S>(A, k, eps, lmax, l2e, &got, &s_got, &l_got, &near);
    reference_pinv<M, S>(A, k, eps, lmax, l2e, &want, &s_want, &l_want);
    const double scale = 1.0 + want.cwiseAbs().maxCoeff();
    const double err = (got - want).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, err);
    CHECK(err < 1e-8, "damped_pinv<%d, %d> trial %d (k = %d): pinv error %.3g", M, S, trial, k,
          err);
    // sigma_min from a Gram matrix: sigma^2 to eps |A|^2, so sqrt(eps) |A| near zero.
    const double a2 = A.squaredNorm();
    CHECK(std::abs(s_got * s_got - s_want * s_want) <= 1e-12 * (1e-300 + a2),
          "damped_pinv<%d, %d>: sigma_min %.17g vs %.17g", M, S, s_got, s_want);
    CHECK(std::abs(l_got - l_want) <= 1e-8 * (1 + l_want),
          "damped_pinv<%d, %d>: lambda %.17g vs %.17g", M, S, l_got, l_want);
    CHECK(near == (s_want < eps && lmax > 0), "damped_pinv<%d, %d>: near-singular flag", M, S);
    ++cases;
  }
  std::printf("damped_pinv<%d, %d>: %d cases, worst relative error %.2e\n", M, S, cases, worst);
}

int main() {
  check_smallest_eigenvalue<2>();
  check_smallest_eigenvalue<3>();
  check_smallest_eigenvalue<4>();
  check_smallest_eigenvalue<5>();
  check_smallest_eigenvalue<6>();
  check_damped_pinv<2, 2>();  // one joint: q0, K from two commands
  check_damped_pinv<5, 4>();  // two joints, four commands (column side)
  check_damped_pinv<5, 6>();  // two joints, six commands (row side)
  check_damped_pinv<3, 6>();
  return impedance_transfer_test::report();
}
