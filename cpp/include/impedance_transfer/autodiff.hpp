// Forward-mode automatic differentiation with fixed-size gradients.
//
// Dual<T, N> carries a value and N directional derivatives. Nesting
// (Dual<Dual<double, M>, N>) gives exact second derivatives. Everything is
// fixed size, so evaluating a plant on Duals never touches the heap; this is
// what lets the real-time tracker use exact derivatives.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <type_traits>

#include "impedance_transfer/sincos.hpp"

// Inlining is left to the compiler: forcing it (always_inline, flatten) cost
// compile time and measured within 4 % in the ILQG and tracker benchmarks.
namespace impedance_transfer {

template <class T, int N>
struct Dual {
  T v;                 // value
  std::array<T, N> d;  // d[i] = d value / d z_i

  struct Uninit {};
  explicit Dual(Uninit) {}  // for results whose every entry is written next
  Dual() : v(0.0) { d.fill(T(0)); }
  Dual(double x) : v(x) { d.fill(T(0)); }  // NOLINT: implicit like a scalar
  template <class U = T, class = std::enable_if_t<!std::is_arithmetic<U>::value>>
  Dual(const T& x) : v(x) {  // NOLINT
    d.fill(T(0));
  }

  // A seed variable: value x, derivative 1 in direction i.
  static Dual variable(const T& x, int i) {
    Dual r(x);
    r.d[i] = T(1);
    return r;
  }

  inline Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  inline Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  inline Dual& operator*=(const Dual& o) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
  inline Dual& operator/=(const Dual& o) {
    const T inv = T(1) / o.v;
    v *= inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - v * o.d[i]) * inv;
    return *this;
  }
};

// Value of a (possibly nested) dual, down to double.
inline double value_of(double x) { return x; }
template <class T, int N>
inline double value_of(const Dual<T, N>& x) {
  return value_of(x.v);
}

// Chain rule helper: f(a) with f'(a) = df.
template <class T, int N>
inline Dual<T, N> chain(const Dual<T, N>& a, const T& f, const T& df) {
  Dual<T, N> r(typename Dual<T, N>::Uninit{});
  r.v = f;
  for (int i = 0; i < N; ++i) r.d[i] = df * a.d[i];
  return r;
}

template <class T, int N>
inline Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r(typename Dual<T, N>::Uninit{});
  r.v = -a.v;
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <class T, int N>
inline Dual<T, N> operator+(Dual<T, N> a, const Dual<T, N>& b) {
  return a += b;
}
template <class T, int N>
inline Dual<T, N> operator-(Dual<T, N> a, const Dual<T, N>& b) {
  return a -= b;
}
template <class T, int N>
inline Dual<T, N> operator*(Dual<T, N> a, const Dual<T, N>& b) {
  return a *= b;
}
template <class T, int N>
inline Dual<T, N> operator/(Dual<T, N> a, const Dual<T, N>& b) {
  return a /= b;
}

// Mixed operations with plain arithmetic scalars (double, int): no promotion
// to a Dual, so a constant costs N (not 2N) operations.
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator+(Dual<T, N> a, S b) {
  a.v += static_cast<double>(b);
  return a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator+(S a, Dual<T, N> b) {
  b.v += static_cast<double>(a);
  return b;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator-(Dual<T, N> a, S b) {
  a.v -= static_cast<double>(b);
  return a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator-(S a, const Dual<T, N>& b) {
  Dual<T, N> r = -b;
  r.v += static_cast<double>(a);
  return r;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator*(Dual<T, N> a, S b) {
  const double c = static_cast<double>(b);
  a.v *= c;
  for (int i = 0; i < N; ++i) a.d[i] *= c;
  return a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator*(S a, Dual<T, N> b) {
  return b * a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator/(Dual<T, N> a, S b) {
  return a * (1.0 / static_cast<double>(b));
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N> operator/(S a, const Dual<T, N>& b) {
  const T inv = T(1) / b.v;
  const T f = static_cast<double>(a) * inv;
  return chain(b, f, T(-(f * inv)));
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N>& operator*=(Dual<T, N>& a, S b) {
  const double c = static_cast<double>(b);
  a.v *= c;
  for (int i = 0; i < N; ++i) a.d[i] *= c;
  return a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N>& operator+=(Dual<T, N>& a, S b) {
  a.v += static_cast<double>(b);
  return a;
}
template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
inline Dual<T, N>& operator-=(Dual<T, N>& a, S b) {
  a.v -= static_cast<double>(b);
  return a;
}

#define IT_DUAL_COMPARE(OP)                                                                  \
  template <class T, int N>                                                                  \
  bool operator OP(const Dual<T, N>& a, const Dual<T, N>& b) {                               \
    return value_of(a) OP value_of(b);                                                       \
  }                                                                                          \
  template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>> \
  bool operator OP(const Dual<T, N>& a, S b) {                                               \
    return value_of(a) OP static_cast<double>(b);                                            \
  }                                                                                          \
  template <class T, int N, class S, class = std::enable_if_t<std::is_arithmetic<S>::value>> \
  bool operator OP(S a, const Dual<T, N>& b) {                                               \
    return static_cast<double>(a) OP value_of(b);                                            \
  }
IT_DUAL_COMPARE(<)
IT_DUAL_COMPARE(>)
IT_DUAL_COMPARE(<=)
IT_DUAL_COMPARE(>=)
IT_DUAL_COMPARE(==)
IT_DUAL_COMPARE(!=)
#undef IT_DUAL_COMPARE

// Elementary functions; `using std::sin` etc. inside keeps nesting working.
template <class T, int N>
inline Dual<T, N> sin(const Dual<T, N>& a) {
  using std::cos;
  using std::sin;
  return chain(a, T(sin(a.v)), T(cos(a.v)));
}
template <class T, int N>
inline Dual<T, N> cos(const Dual<T, N>& a) {
  using std::cos;
  using std::sin;
  return chain(a, T(cos(a.v)), T(-sin(a.v)));
}
// sin a and cos a together: for a double one reduction and two polynomials
// (sincos.hpp), and for a dual the pair of its value shared by both derivatives.
// Any other scalar (jets, nested duals) uses its own sin and cos.
inline void sin_cos(double a, double* s, double* c) { sincos_reduced(a, s, c); }
template <int N>
inline void sin_cos(const Dual<double, N>& a, Dual<double, N>* s, Dual<double, N>* c) {
  double sv, cv;
  sin_cos(a.v, &sv, &cv);
  *s = chain(a, sv, cv);
  *c = chain(a, cv, -sv);
}
template <class T>
inline void sin_cos(const T& a, T* s, T* c) {
  using std::cos;
  using std::sin;
  *s = sin(a);
  *c = cos(a);
}
// sin and cos of a + b from those of a and b: on doubles and duals the angle-sum
// formulas, four products in place of another libm call; any other scalar takes
// sin_cos of the sum (products of its derivative parts would cost more).
inline void sin_cos_sum(double, double, double sa, double ca, double sb, double cb, double* s,
                        double* c) {
  *s = sa * cb + ca * sb;
  *c = ca * cb - sa * sb;
}
template <int N>
inline void sin_cos_sum(const Dual<double, N>& a, const Dual<double, N>& b,
                        const Dual<double, N>& sa, const Dual<double, N>& ca,
                        const Dual<double, N>& sb, const Dual<double, N>& cb, Dual<double, N>* s,
                        Dual<double, N>* c) {
  const double sv = sa.v * cb.v + ca.v * sb.v, cv = ca.v * cb.v - sa.v * sb.v;
  const Dual<double, N> ab = a + b;
  *s = chain(ab, sv, cv);
  *c = chain(ab, cv, -sv);
}
template <class T>
inline void sin_cos_sum(const T& a, const T& b, const T&, const T&, const T&, const T&, T* s,
                        T* c) {
  sin_cos(T(a + b), s, c);
}
template <class T, int N>
inline Dual<T, N> tan(const Dual<T, N>& a) {
  using std::tan;
  const T t = tan(a.v);
  return chain(a, t, T(1 + t * t));
}
template <class T, int N>
inline Dual<T, N> sqrt(const Dual<T, N>& a) {
  using std::sqrt;
  const T s = sqrt(a.v);
  return chain(a, s, T(0.5 / s));
}
template <class T, int N>
inline Dual<T, N> exp(const Dual<T, N>& a) {
  using std::exp;
  const T e = exp(a.v);
  return chain(a, e, e);
}
template <class T, int N>
inline Dual<T, N> log(const Dual<T, N>& a) {
  using std::log;
  return chain(a, T(log(a.v)), T(1 / a.v));
}
template <class T, int N>
inline Dual<T, N> sinh(const Dual<T, N>& a) {
  using std::cosh;
  using std::sinh;
  return chain(a, T(sinh(a.v)), T(cosh(a.v)));
}
template <class T, int N>
inline Dual<T, N> cosh(const Dual<T, N>& a) {
  using std::cosh;
  using std::sinh;
  return chain(a, T(cosh(a.v)), T(sinh(a.v)));
}
template <class T, int N>
inline Dual<T, N> tanh(const Dual<T, N>& a) {
  using std::tanh;
  const T t = tanh(a.v);
  return chain(a, t, T(1 - t * t));
}
template <class T, int N>
inline Dual<T, N> atan(const Dual<T, N>& a) {
  using std::atan;
  return chain(a, T(atan(a.v)), T(1 / (1 + a.v * a.v)));
}
template <class T, int N>
inline Dual<T, N> atan2(const Dual<T, N>& y, const Dual<T, N>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  Dual<T, N> r(typename Dual<T, N>::Uninit{});
  r.v = T(atan2(y.v, x.v));
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <class T, int N>
inline Dual<T, N> abs(const Dual<T, N>& a) {
  return a < 0 ? -a : a;
}
template <class T, int N>
inline Dual<T, N> pow(const Dual<T, N>& a, double p) {
  using std::pow;
  return chain(a, T(pow(a.v, p)), T(p * pow(a.v, p - 1)));
}
template <class T, int N>
inline bool isfinite(const Dual<T, N>& a) {
  return std::isfinite(value_of(a));
}

}  // namespace impedance_transfer

// Let Eigen build fixed-size matrices of Duals.
namespace Eigen {
template <class T, int N>
struct NumTraits<impedance_transfer::Dual<T, N>> : NumTraits<double> {
  using Real = impedance_transfer::Dual<T, N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = (N + 1) * NumTraits<T>::ReadCost,
    AddCost = (N + 1) * NumTraits<T>::AddCost,
    MulCost = (2 * N + 1) * NumTraits<T>::MulCost
  };
};
template <class T, int N, typename BinaryOp>
struct ScalarBinaryOpTraits<impedance_transfer::Dual<T, N>, double, BinaryOp> {
  using ReturnType = impedance_transfer::Dual<T, N>;
};
template <class T, int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, impedance_transfer::Dual<T, N>, BinaryOp> {
  using ReturnType = impedance_transfer::Dual<T, N>;
};
}  // namespace Eigen
