// Second-order forward-mode AD: Jet2<N> carries a value, its gradient and its
// Hessian over N variables, the Hessian packed as its upper triangle
// (N (N + 1) / 2 entries, symmetry used, never stored twice).
//
// The same numbers as nested duals Dual<Dual<double, N>, N> (autodiff.hpp),
// which carry the gradient twice and the full N x N Hessian: for N = 4 a
// product costs ~50 flops here against ~125 nested. ILQG's full-DDP terms
// F_zz and the torque-squared cost Hessians use it (ilqg.hpp, cost.hpp).
//
// Rules (f a scalar function, a, b jets, i <= j):
//   (a b)_ij = a_ij b + a b_ij + a_i b_j + a_j b_i
//   f(a)_ij  = f'(a) a_ij + f''(a) a_i a_j
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "impedance_transfer/autodiff.hpp"
#include "impedance_transfer/inline.hpp"

namespace impedance_transfer {

template <int N>
struct alignas(16) Jet2 {
  static constexpr int kPacked = N * (N + 1) / 2;
  // Derivatives first and 16-byte aligned, so that their loops vectorise
  // with aligned loads; the value last.
  std::array<double, N> g;        // gradient
  std::array<double, kPacked> h;  // Hessian, packed upper triangle (row-major, i <= j)
  double v;                       // value

  struct Uninit {};
  explicit Jet2(Uninit) {}
  Jet2() : v(0.0) {
    g.fill(0.0);
    h.fill(0.0);
  }
  Jet2(double x) : v(x) {  // NOLINT: implicit like a scalar
    g.fill(0.0);
    h.fill(0.0);
  }
  // A seed variable: value x, gradient e_i, zero Hessian.
  static Jet2 variable(double x, int i) {
    Jet2 r(x);
    r.g[i] = 1.0;
    return r;
  }
  // Packed index of (i, j), i <= j.
  static constexpr int index(int i, int j) { return i * N - i * (i - 1) / 2 + (j - i); }
  // Hessian entry (i, j) in either order.
  double hessian(int i, int j) const { return i <= j ? h[index(i, j)] : h[index(j, i)]; }

  inline Jet2& operator+=(const Jet2& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) g[i] += o.g[i];
    for (int k = 0; k < kPacked; ++k) h[k] += o.h[k];
    return *this;
  }
  inline Jet2& operator-=(const Jet2& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) g[i] -= o.g[i];
    for (int k = 0; k < kPacked; ++k) h[k] -= o.h[k];
    return *this;
  }
  inline Jet2& operator*=(const Jet2& o) {
    int k = 0;
    for (int i = 0; i < N; ++i)
      for (int j = i; j < N; ++j, ++k)
        h[k] = h[k] * o.v + v * o.h[k] + g[i] * o.g[j] + g[j] * o.g[i];
    for (int i = 0; i < N; ++i) g[i] = g[i] * o.v + v * o.g[i];
    v *= o.v;
    return *this;
  }
  inline Jet2& operator/=(const Jet2& o);
  inline Jet2& operator*=(double c) {
    v *= c;
    for (int i = 0; i < N; ++i) g[i] *= c;
    for (int k = 0; k < kPacked; ++k) h[k] *= c;
    return *this;
  }
  inline Jet2& operator+=(double c) {
    v += c;
    return *this;
  }
  inline Jet2& operator-=(double c) {
    v -= c;
    return *this;
  }
};

template <int N>
inline double value_of(const Jet2<N>& x) {
  return x.v;
}

// f(a) from f(a.v), f'(a.v), f''(a.v).
template <int N>
inline Jet2<N> chain2(const Jet2<N>& a, double f, double df, double ddf) {
  Jet2<N> r(typename Jet2<N>::Uninit{});
  r.v = f;
  int k = 0;
  for (int i = 0; i < N; ++i)
    for (int j = i; j < N; ++j, ++k) r.h[k] = df * a.h[k] + ddf * a.g[i] * a.g[j];
  for (int i = 0; i < N; ++i) r.g[i] = df * a.g[i];
  return r;
}

template <int N>
inline Jet2<N>& Jet2<N>::operator/=(const Jet2<N>& o) {
  const double inv = 1.0 / o.v;  // 1/b: f' = -1/b^2, f'' = 2/b^3
  return *this *= chain2(o, inv, -inv * inv, 2.0 * inv * inv * inv);
}

template <int N>
inline Jet2<N> operator-(const Jet2<N>& a) {
  Jet2<N> r(typename Jet2<N>::Uninit{});
  r.v = -a.v;
  for (int i = 0; i < N; ++i) r.g[i] = -a.g[i];
  for (int k = 0; k < Jet2<N>::kPacked; ++k) r.h[k] = -a.h[k];
  return r;
}
template <int N>
inline Jet2<N> operator+(Jet2<N> a, const Jet2<N>& b) {
  return a += b;
}
template <int N>
inline Jet2<N> operator-(Jet2<N> a, const Jet2<N>& b) {
  return a -= b;
}
template <int N>
inline Jet2<N> operator*(Jet2<N> a, const Jet2<N>& b) {
  return a *= b;
}
template <int N>
inline Jet2<N> operator/(Jet2<N> a, const Jet2<N>& b) {
  return a /= b;
}

// Mixed operations with arithmetic scalars, without promotion to a jet.
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator+(Jet2<N> a, S b) {
  return a += static_cast<double>(b);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator+(S a, Jet2<N> b) {
  return b += static_cast<double>(a);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator-(Jet2<N> a, S b) {
  return a -= static_cast<double>(b);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator-(S a, const Jet2<N>& b) {
  Jet2<N> r = -b;
  return r += static_cast<double>(a);
}
// Scaling by a double is most of F_zz's jet arithmetic (DDP on the AD plants):
// kept inline (inline.hpp).
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
IT_ALWAYS_INLINE Jet2<N> operator*(Jet2<N> a, S b) {
  return a *= static_cast<double>(b);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
IT_ALWAYS_INLINE Jet2<N> operator*(S a, Jet2<N> b) {
  return b *= static_cast<double>(a);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator/(Jet2<N> a, S b) {
  return a *= 1.0 / static_cast<double>(b);
}
template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Jet2<N> operator/(S a, const Jet2<N>& b) {
  const double inv = 1.0 / b.v, c = static_cast<double>(a);
  return chain2(b, c * inv, -c * inv * inv, 2.0 * c * inv * inv * inv);
}

#define IT_JET2_COMPARE(OP)                                                         \
  template <int N>                                                                  \
  bool operator OP(const Jet2<N>& a, const Jet2<N>& b) {                            \
    return a.v OP b.v;                                                              \
  }                                                                                 \
  template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>> \
  bool operator OP(const Jet2<N>& a, S b) {                                         \
    return a.v OP static_cast<double>(b);                                           \
  }                                                                                 \
  template <int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>> \
  bool operator OP(S a, const Jet2<N>& b) {                                         \
    return static_cast<double>(a) OP b.v;                                           \
  }
IT_JET2_COMPARE(<)
IT_JET2_COMPARE(>)
IT_JET2_COMPARE(<=)
IT_JET2_COMPARE(>=)
IT_JET2_COMPARE(==)
IT_JET2_COMPARE(!=)
#undef IT_JET2_COMPARE

template <int N>
inline Jet2<N> sin(const Jet2<N>& a) {
  const double s = std::sin(a.v);
  return chain2(a, s, std::cos(a.v), -s);
}
template <int N>
inline Jet2<N> cos(const Jet2<N>& a) {
  const double c = std::cos(a.v);
  return chain2(a, c, -std::sin(a.v), -c);
}
template <int N>
inline Jet2<N> tan(const Jet2<N>& a) {
  const double t = std::tan(a.v), d = 1 + t * t;
  return chain2(a, t, d, 2 * t * d);
}
template <int N>
inline Jet2<N> sqrt(const Jet2<N>& a) {
  const double s = std::sqrt(a.v), d = 0.5 / s;
  return chain2(a, s, d, -0.5 * d / a.v);
}
template <int N>
inline Jet2<N> exp(const Jet2<N>& a) {
  const double e = std::exp(a.v);
  return chain2(a, e, e, e);
}
template <int N>
inline Jet2<N> log(const Jet2<N>& a) {
  const double inv = 1.0 / a.v;
  return chain2(a, std::log(a.v), inv, -inv * inv);
}
template <int N>
inline Jet2<N> sinh(const Jet2<N>& a) {
  const double sh = std::sinh(a.v);
  return chain2(a, sh, std::cosh(a.v), sh);
}
template <int N>
inline Jet2<N> cosh(const Jet2<N>& a) {
  const double ch = std::cosh(a.v);
  return chain2(a, ch, std::sinh(a.v), ch);
}
template <int N>
inline Jet2<N> tanh(const Jet2<N>& a) {
  const double t = std::tanh(a.v), d = 1 - t * t;
  return chain2(a, t, d, -2 * t * d);
}
template <int N>
inline Jet2<N> atan(const Jet2<N>& a) {
  const double d = 1.0 / (1 + a.v * a.v);
  return chain2(a, std::atan(a.v), d, -2 * a.v * d * d);
}
template <int N>
inline Jet2<N> pow(const Jet2<N>& a, double p) {
  const double f2 = std::pow(a.v, p - 2);
  return chain2(a, f2 * a.v * a.v, p * f2 * a.v, p * (p - 1) * f2);
}
template <int N>
inline Jet2<N> abs(const Jet2<N>& a) {
  return a.v < 0 ? -a : a;
}
// atan2(y, x) with r2 = x^2 + y^2: f_y = x / r2, f_x = -y / r2,
// f_yy = -2xy / r2^2 = -f_xx, f_xy = (y^2 - x^2) / r2^2.
template <int N>
inline Jet2<N> atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v, i2 = 1.0 / (r2 * r2);
  const double fy = x.v / r2, fx = -y.v / r2;
  const double fyy = -2 * x.v * y.v * i2, fxy = (y.v * y.v - x.v * x.v) * i2;
  Jet2<N> r(typename Jet2<N>::Uninit{});
  r.v = std::atan2(y.v, x.v);
  int k = 0;
  for (int i = 0; i < N; ++i)
    for (int j = i; j < N; ++j, ++k)
      r.h[k] = fy * y.h[k] + fx * x.h[k] + fyy * (y.g[i] * y.g[j] - x.g[i] * x.g[j]) +
               fxy * (y.g[i] * x.g[j] + x.g[i] * y.g[j]);
  for (int i = 0; i < N; ++i) r.g[i] = fy * y.g[i] + fx * x.g[i];
  return r;
}
template <int N>
inline bool isfinite(const Jet2<N>& a) {
  return std::isfinite(a.v);
}

}  // namespace impedance_transfer

// Let Eigen build fixed-size matrices of jets.
namespace Eigen {
template <int N>
struct NumTraits<impedance_transfer::Jet2<N>> : NumTraits<double> {
  using Real = impedance_transfer::Jet2<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * (N + 1) / 2,
    AddCost = 1 + N + N * (N + 1) / 2,
    MulCost = 3 + 3 * N + 2 * N * (N + 1)
  };
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<impedance_transfer::Jet2<N>, double, BinaryOp> {
  using ReturnType = impedance_transfer::Jet2<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, impedance_transfer::Jet2<N>, BinaryOp> {
  using ReturnType = impedance_transfer::Jet2<N>;
};
}  // namespace Eigen
