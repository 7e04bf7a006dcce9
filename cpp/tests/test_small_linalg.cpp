// C++ tests of small_linalg.hpp against Eigen's general decompositions: the
// Jacobi eigen-decomposition (eigenvalues, eigenvectors, reconstruction) on
// definite, indefinite, multiple, close, singular and badly scaled spectra,
// and the pivoted LU (determinant, solve) on random and singular matrices.
// Exit status 0 = pass.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "impedance_transfer/plant.hpp"
#include "impedance_transfer/small_linalg.hpp"

#include "check.hpp"
#include "random_orthogonal.hpp"

using namespace impedance_transfer;

template <int n>
void check_symmetric_eigen() {
  std::mt19937 gen(23 + n);
  std::normal_distribution<double> N01;
  const char* kinds[] = {"definite",  "indefinite", "double",       "all equal",
                         "pair 1e-9", "singular",   "scale 1e-300", "scale 1e+300"};
  int most_sweeps = 0;
  for (int kind = 0; kind < 8; ++kind) {
    double worst_value = 0, worst_vector = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      Vec<double, n> mu;
      for (int i = 0; i < n; ++i) mu[i] = std::exp(2 * N01(gen));
      if (kind == 1)
        for (int i = 0; i < n; i += 2) mu[i] = -mu[i];
      std::sort(mu.data(), mu.data() + n);
      if (kind == 2 && n >= 2) mu[1] = mu[0];
      if (kind == 3) mu.setConstant(mu[0]);
      if (kind == 4 && n >= 2) mu[1] = mu[0] * (1 + 1e-9);
      if (kind == 5) mu[0] = 0;
      if (kind == 6) mu *= 1e-300;
      if (kind == 7) mu *= 1e300;
      const Mat<double, n, n> O = impedance_transfer_test::random_orthogonal<n>(gen);
      Mat<double, n, n> A = O * mu.asDiagonal() * O.transpose();
      A = 0.5 * (A + A.transpose()).eval();
      const Eigen::SelfAdjointEigenSolver<Mat<double, n, n>> ref(A);
      SymmetricEigen<n> es;
      const bool ok = es.compute(A);
      CHECK(ok, "n = %d, %s: not converged", n, kinds[kind]);
      most_sweeps = std::max(most_sweeps, es.sweeps);
      const double norm = ref.eigenvalues().cwiseAbs().maxCoeff();
      worst_value =
          std::max(worst_value, (es.values - ref.eigenvalues()).cwiseAbs().maxCoeff() / norm);
      // Eigenvectors: orthonormal and reconstructing A (they are not unique
      // inside a multiple eigenvalue, so compare A, not V).
      const double orth = (es.vectors.transpose() * es.vectors - Mat<double, n, n>::Identity())
                              .cwiseAbs()
                              .maxCoeff();
      const double rec =
          (es.vectors * es.values.asDiagonal() * es.vectors.transpose() - A).cwiseAbs().maxCoeff() /
          norm;
      worst_vector = std::max({worst_vector, orth, rec});
    }
    CHECK(worst_value < 1e-13, "n = %d, %s: eigenvalue error %.3g of max |mu|", n, kinds[kind],
          worst_value);
    CHECK(worst_vector < 1e-13, "n = %d, %s: orthogonality / reconstruction error %.3g", n,
          kinds[kind], worst_vector);
    std::printf("SymmetricEigen<%d> %-12s  eigenvalue error %.2e, vector error %.2e\n", n,
                kinds[kind], worst_value, worst_vector);
  }
  CHECK(most_sweeps <= 12, "n = %d: %d sweeps", n, most_sweeps);
  std::printf("SymmetricEigen<%d>: at most %d sweeps\n", n, most_sweeps);
  Mat<double, n, n> bad = Mat<double, n, n>::Identity();
  bad(0, n - 1) = bad(n - 1, 0) = std::numeric_limits<double>::quiet_NaN();
  SymmetricEigen<n> es;
  CHECK(!es.compute(bad) && std::isnan(es.values[0]), "n = %d: NaN input must fail with NaN", n);
  CHECK(std::isnan(SymmetricEigen<n>::smallest(bad)), "n = %d: smallest of NaN input", n);
  CHECK(SymmetricEigen<n>::smallest(Mat<double, n, n>::Zero()) == 0.0, "n = %d: zero matrix", n);
}

template <int n>
void check_lu() {
  std::mt19937 gen(31 + n);
  std::normal_distribution<double> N01;
  double worst_det = 0, worst_solve = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Mat<double, n, n> A;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = N01(gen);
    if (n > 1 && trial % 4 == 0) A(0, 0) = 0;  // a zero leading entry: pivoting needed
    Mat<double, n, 3> B;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j) B(i, j) = N01(gen);
    const Eigen::PartialPivLU<Mat<double, n, n>> ref(A);
    SmallLU<n> lu;
    CHECK(lu.compute(A), "SmallLU<%d>: random matrix reported singular", n);
    worst_det =
        std::max(worst_det, std::abs(lu.det - ref.determinant()) / std::abs(ref.determinant()));
    const Mat<double, n, 3> X = lu.template solve<3>(B);
    // Backward error of the solve, relative to |A| |X| + |B|.
    const double scale =
        A.cwiseAbs().maxCoeff() * X.cwiseAbs().maxCoeff() + B.cwiseAbs().maxCoeff();
    worst_solve = std::max(worst_solve, (A * X - B).cwiseAbs().maxCoeff() / scale);
  }
  CHECK(worst_det < 1e-10, "SmallLU<%d>: determinant error %.3g", n, worst_det);
  CHECK(worst_solve < 1e-13, "SmallLU<%d>: backward error %.3g", n, worst_solve);
  std::printf("SmallLU<%d>: determinant error %.2e, backward error %.2e\n", n, worst_det,
              worst_solve);
  Mat<double, n, n> singular = Mat<double, n, n>::Ones();  // rank one
  SmallLU<n> lu;
  CHECK(n == 1 ? lu.compute(singular) : (!lu.compute(singular) && lu.det == 0.0),
        "SmallLU<%d>: a rank-one matrix has determinant 0 (got %g)", n, lu.det);
  Mat<double, n, n> bad = Mat<double, n, n>::Identity();
  bad(n - 1, n - 1) = std::numeric_limits<double>::infinity();
  CHECK(!lu.compute(bad), "SmallLU<%d>: a non-finite matrix is not usable", n);
}

int main() {
  check_symmetric_eigen<1>();
  check_symmetric_eigen<2>();
  check_symmetric_eigen<3>();
  check_symmetric_eigen<4>();
  check_symmetric_eigen<5>();
  check_symmetric_eigen<6>();
  check_lu<1>();
  check_lu<2>();
  check_lu<3>();
  check_lu<6>();
  return impedance_transfer_test::report();
}
