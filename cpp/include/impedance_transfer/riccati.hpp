// One step of the DDP / iLQG backward (Riccati-like) recursion, written as
// explicit loops over the compile-time sizes NX, NU. For the small systems of
// this library (NX, NU <= 6) the compiler unrolls them completely into scalar
// code, while Eigen's fixed-size products spend more on packing 2-vectors and
// on the temporaries of the full symmetric products than on the arithmetic.
// Symmetry is used throughout: Q_xx, Q_uu and V_xx are computed on one
// triangle and mirrored, which also symmetrises them exactly. The operands
// are plain arrays rather than Eigen objects so that they stay in registers
// across the unrolled loops (the Eigen-typed version of the same loops kept
// them in memory; bench/README.md has the measurements).
//
// With z = (x, u), F_z = [A B] and l the cost expansion of the step (Tassa,
// Erez, Todorov 2012, eqs. 5, 11):
//   Q_z  = l_z  + F_z' V_x'
//   Q_zz = l_zz + F_z' V_xx' F_z  [+ sum_i V_x'[i] F_zz[i]]   (full DDP)
//   V_x  = Q_x  + K' Q_uu k + K' Q_u + Q_ux' k
//   V_xx = Q_xx + K' Q_uu K + K' Q_ux + Q_ux' K
// where V' is the value at t + 1 and (k, K) the step's feedforward and gain.
#pragma once

#include <array>

#include "impedance_transfer/cost.hpp"

namespace impedance_transfer {

template <int NX, int NU>
struct QExpansion {
  double Qx[NX], Qu[NU];
  double Qxx[NX][NX], Quu[NU][NU], Qux[NU][NX];
};

// The value function's local expansion V_x, V_xx (symmetric).
template <int NX>
struct ValueExpansion {
  double Vx[NX];
  double Vxx[NX][NX];
};

// Q expansion of one step: the cost gradient from l, its Hessian from lh (the
// same step's, or a problem-wide constant one). Fzz (NX Hessians of the step
// over z) may be null: iLQR, the Gauss-Newton approximation.
template <int NX, int NU>
inline void q_expansion(const ValueExpansion<NX>& V, const Mat<double, NX, NX>& A,
                        const Mat<double, NX, NU>& B, const CostDerivatives<NX, NU>& l,
                        const CostDerivatives<NX, NU>& lh,
                        const std::array<Mat<double, NX + NU, NX + NU>, NX>* Fzz,
                        QExpansion<NX, NU>* q) {
  constexpr int NZ = NX + NU;
  double Fz[NX][NZ];  // [A B]
  for (int r = 0; r < NX; ++r) {
    for (int c = 0; c < NX; ++c) Fz[r][c] = A(r, c);
    for (int c = 0; c < NU; ++c) Fz[r][NX + c] = B(r, c);
  }
  double VF[NX][NZ];  // V_xx' F_z
  for (int i = 0; i < NX; ++i)
    for (int c = 0; c < NZ; ++c) {
      double s = 0.0;
      for (int k = 0; k < NX; ++k) s += V.Vxx[i][k] * Fz[k][c];
      VF[i][c] = s;
    }
  double Qzz[NZ][NZ];  // upper triangle (a <= b) of F_z' V_xx' F_z [+ V_x' . F_zz]
  for (int a = 0; a < NZ; ++a)
    for (int b = a; b < NZ; ++b) {
      double s = 0.0;
      for (int k = 0; k < NX; ++k) s += Fz[k][a] * VF[k][b];
      if (Fzz)
        for (int i = 0; i < NX; ++i) s += V.Vx[i] * (*Fzz)[i](a, b);
      Qzz[a][b] = s;
    }
  for (int i = 0; i < NX; ++i) {
    double s = l.lx[i];
    for (int k = 0; k < NX; ++k) s += Fz[k][i] * V.Vx[k];
    q->Qx[i] = s;
    for (int j = i; j < NX; ++j) q->Qxx[i][j] = q->Qxx[j][i] = lh.lxx(i, j) + Qzz[i][j];
  }
  for (int u = 0; u < NU; ++u) {
    double s = l.lu[u];
    for (int k = 0; k < NX; ++k) s += Fz[k][NX + u] * V.Vx[k];
    q->Qu[u] = s;
    for (int v = u; v < NU; ++v) q->Quu[u][v] = q->Quu[v][u] = lh.luu(u, v) + Qzz[NX + u][NX + v];
    for (int j = 0; j < NX; ++j) q->Qux[u][j] = lh.lux(u, j) + Qzz[j][NX + u];
  }
}

// Value update from the step's policy (k, K) with the unregularised Q_uu
// (Tassa et al. 2012, eq. 11); adds the step's predicted-decrease terms
// k' Q_u and 0.5 k' Q_uu k to dV0, dV1.
template <int NX, int NU>
inline void value_update(const QExpansion<NX, NU>& q, const double (&k)[NU],
                         const double (&K)[NU][NX], ValueExpansion<NX>* V, double* dV0,
                         double* dV1) {
  double Quuk[NU], QuuK[NU][NX];
  for (int u = 0; u < NU; ++u) {
    double s = 0.0;
    for (int v = 0; v < NU; ++v) s += q.Quu[u][v] * k[v];
    Quuk[u] = s;
    for (int j = 0; j < NX; ++j) {
      double t = 0.0;
      for (int v = 0; v < NU; ++v) t += q.Quu[u][v] * K[v][j];
      QuuK[u][j] = t;
    }
  }
  double d0 = 0.0, d1 = 0.0;
  for (int u = 0; u < NU; ++u) {
    d0 += k[u] * q.Qu[u];
    d1 += k[u] * Quuk[u];
  }
  *dV0 += d0;
  *dV1 += 0.5 * d1;
  for (int i = 0; i < NX; ++i) {
    double s = q.Qx[i];
    for (int u = 0; u < NU; ++u) s += K[u][i] * (Quuk[u] + q.Qu[u]) + q.Qux[u][i] * k[u];
    V->Vx[i] = s;
    for (int j = i; j < NX; ++j) {
      double t = q.Qxx[i][j];
      for (int u = 0; u < NU; ++u)
        t += K[u][i] * (QuuK[u][j] + q.Qux[u][j]) + q.Qux[u][i] * K[u][j];
      V->Vxx[i][j] = V->Vxx[j][i] = t;
    }
  }
}

}  // namespace impedance_transfer
