// sin x and cos x together on doubles, for the arms' kinematics and flow.
//
// Every RK4 stage of a two-link arm takes the sine and cosine of its joint
// angles. glibc's sincos also saves and restores the floating-point rounding
// mode on each call; this reduction and polynomial pair takes about half its
// time. Here:
//   x = k pi/2 + r, |r| <= pi/4 (Cody-Waite: pi/2 split into two 33-bit parts
//   and a tail, so k p1 and k p2 are exact for |k| < 2^20),
//   sin r, cos r by their Taylor series to r^15 and r^16 (the first omitted
//   terms are below 5e-17 at |r| = pi/4) in Horner form,
// then the quadrant k mod 4 picks and signs them. For |x| <= 1e5 the values
// are within 2 ulp of std::sin and std::cos (test_core); any other argument
// (large, inf, NaN) goes to the standard library.
#pragma once

#include <cmath>

namespace impedance_transfer {

inline void sincos_reduced(double x, double* s, double* c) {
  if (!(std::abs(x) <= 1e5)) {
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  // pi/2 = p1 + p2 + p3: p1, p2 the leading 33-bit pieces, p3 the rest rounded.
  constexpr double p1 = 1.5707963267341256, p2 = 6.077100506303966e-11, p3 = 2.0222662487959506e-21,
                   two_over_pi = 0.6366197723675814;
  // k = nearest integer to x 2/pi by the 1.5 2^52 shift (exact for |k| < 2^51; no
  // SSE4.1 round instruction in the baseline x86-64 target).
  constexpr double shift = 6755399441055744.0;
  const double k = (x * two_over_pi + shift) - shift;
  const double r = ((x - k * p1) - k * p2) - k * p3;
  const double z = r * r;
  // sin r = r - r z (1/3! - z/5! + ... + z^6/15!), cos r = 1 - z/2 + z^2 (1/4! - ... + z^6/16!).
  double ps = 1.0 / 1307674368000.0;
  ps = ps * z - 1.0 / 6227020800.0;
  ps = ps * z + 1.0 / 39916800.0;
  ps = ps * z - 1.0 / 362880.0;
  ps = ps * z + 1.0 / 5040.0;
  ps = ps * z - 1.0 / 120.0;
  ps = ps * z + 1.0 / 6.0;
  double pc = 1.0 / 20922789888000.0;
  pc = pc * z - 1.0 / 87178291200.0;
  pc = pc * z + 1.0 / 479001600.0;
  pc = pc * z - 1.0 / 3628800.0;
  pc = pc * z + 1.0 / 40320.0;
  pc = pc * z - 1.0 / 720.0;
  pc = pc * z + 1.0 / 24.0;
  const double sr = r - r * z * ps;
  const double cr = 1.0 - 0.5 * z + z * z * pc;
  // x = r + q pi/2 (mod 2 pi): q = 1 swaps them (sin = cos r, cos = -sin r), q = 2
  // negates both.
  const long q = static_cast<long>(k) & 3;
  const double s0 = (q & 1) ? cr : sr, c0 = (q & 1) ? sr : cr;
  *s = (q & 2) ? -s0 : s0;
  *c = ((q + 1) & 2) ? -c0 : c0;
}

}  // namespace impedance_transfer
