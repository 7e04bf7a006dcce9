"""Independent plain-NumPy torque formulas of the paper's plants (vectorised over rows).

Written from the equations (the consistent signs of docs/models.md), not from the C++: the tests
check the C++ models against them, and bench/bench_plants.py uses them as the NumPy baseline.
"""

from __future__ import annotations

import numpy as np


def ideal_vsa(q, qdot, u, p):
    return u[:, 1] * (u[:, 0] - q)  # eq. (6)


def maccepa(q, qdot, u, p):
    B, C, r, kappa = p["B"], p["C"], p["r"], p["kappa"]
    phi = u[:, 0] - q
    A = np.sqrt(B**2 + C**2 - 2 * B * C * np.cos(phi))
    return kappa * B * C * np.sin(phi) * (1 + (r * u[:, 1] - (C - B)) / A)  # eq. (7)


def edinburgh_sea(q, qdot, u, p):
    L, h, d, a, kappa, s0 = (p[k] for k in ("L", "h", "d", "a", "kappa", "s0"))
    av = np.stack([a * np.cos(q), a * np.sin(q)], axis=-1)
    s1 = np.stack([-h - L * np.sin(u[:, 0]), -d + L * np.cos(u[:, 0])], axis=-1) + av
    s2 = np.stack([h + L * np.sin(u[:, 1]), -d + L * np.cos(u[:, 1])], axis=-1) - av
    n1 = np.linalg.norm(s1, axis=-1, keepdims=True)
    n2 = np.linalg.norm(s2, axis=-1, keepdims=True)
    F = kappa * (n2 - s0) * s2 / n2 - kappa * (n1 - s0) * s1 / n1
    return av[:, 0] * F[:, 1] - av[:, 1] * F[:, 0]  # eq. (8): z . (a x (F2 - F1))


def human_wrist(q, qdot, u, p):
    A = np.asarray(p["A"]).reshape(-1)  # (M,) for one joint
    km = p["k0"] + p["g_k"] * u
    bm = p["b0"] + p["g_b"] * u
    dl = np.asarray(p["pretension"]) + np.asarray(p["g_r"]) * u - A * q[:, None]
    T = km * dl - bm * (A * qdot[:, None])  # eq. (27)
    return T @ A  # eq. (26), consistent sign


TORQUE = {
    "ideal_vsa": ideal_vsa,
    "maccepa": maccepa,
    "edinburgh_sea": edinburgh_sea,
    "human_wrist": human_wrist,
}
