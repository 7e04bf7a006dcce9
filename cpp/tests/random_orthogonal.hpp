// A random orthogonal matrix (the Q factor of a Gaussian matrix), for test
// matrices O diag(mu) O' with a prescribed spectrum mu.
#pragma once

#include <Eigen/QR>

#include <random>

namespace impedance_transfer_test {

template <int n>
Eigen::Matrix<double, n, n> random_orthogonal(std::mt19937& gen) {
  std::normal_distribution<double> N01;
  Eigen::Matrix<double, n, n> Q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Q(i, j) = N01(gen);
  const Eigen::HouseholderQR<Eigen::Matrix<double, n, n>> qr(Q);
  return qr.householderQ();
}

}  // namespace impedance_transfer_test
