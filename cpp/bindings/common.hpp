// Shared helpers of the binding files: numpy <-> Eigen batch conversion and
// input validation at the Python boundary (shape and NaN errors name the
// argument). Only the bindings include pybind11.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer::bindings {

namespace py = pybind11;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixRef = Eigen::Ref<const RowMatrix>;

// Check a batch input of shape (N, cols); N must equal `rows` unless rows < 0.
inline void check_batch(const char* name, const RowMatrixRef& a, Eigen::Index cols,
                        Eigen::Index rows = -1) {
  if (a.cols() != cols)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(cols) +
                          " columns (shape (N, " + std::to_string(cols) + ")), got shape (" +
                          std::to_string(a.rows()) + ", " + std::to_string(a.cols()) + ")");
  if (rows >= 0 && a.rows() != rows)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(rows) +
                          " rows to match the other inputs, got " + std::to_string(a.rows()));
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!std::isfinite(a(i, j)))
        throw InvalidArgument(std::string(name) + " contains a non-finite value " +
                              format_value(a(i, j)) + " at [" + std::to_string(i) + ", " +
                              std::to_string(j) + "]");
}

// An optional fixed-length vector argument: `fill` when absent; otherwise its
// length and finiteness are checked, and errors name the argument.
template <int N>
Vec<double, N> opt_vec(const std::optional<Eigen::VectorXd>& v, const char* name, double fill) {
  if (!v) return Vec<double, N>::Constant(fill);
  if (v->size() != N)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(N) +
                          " elements, got " + std::to_string(v->size()));
  for (int k = 0; k < N; ++k)
    if (!std::isfinite((*v)[k]))
      throw InvalidArgument(std::string(name) + " contains a non-finite value " +
                            format_value((*v)[k]));
  return *v;
}

template <int R>
Vec<double, R> row(const RowMatrixRef& a, Eigen::Index i) {
  return a.row(i).transpose();
}

// A (N, R, C) float64 array; fill with set(n, matrix).
inline py::array_t<double> new_array3(Eigen::Index n, Eigen::Index r, Eigen::Index c) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(r),
                              static_cast<py::ssize_t>(c)});
}
template <class M>
void set3(py::array_t<double>& arr, Eigen::Index n, const M& m) {
  auto a = arr.mutable_unchecked<3>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) a(n, i, j) = m(i, j);
}

// Release the GIL for batch loops over more than a few rows.
struct MaybeRelease {
  explicit MaybeRelease(Eigen::Index n) {
    if (n > 64) release_.reset(new py::gil_scoped_release());
  }
  std::unique_ptr<py::gil_scoped_release> release_;
};

}  // namespace impedance_transfer::bindings
