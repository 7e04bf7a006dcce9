"""Test-side certificate: a single-shooting solver of the hitting problem (eq. 33), independent
of ILQG (not part of the library: the library has one optimal-control solver, ILQG).

Minimises J(U) = w . psi(X(U), U) over the open-loop command sequence U (N, S) inside the
command box, with X(U) the C++ RK4 rollout and the exact gradient by the adjoint recursion
over the C++ step Jacobians (A_t, B_t) and the AD torque derivatives:

    lambda_N = dh/dx_N,   lambda_t = dl_t/dx_t + A_t' lambda_{t+1},
    dJ/du_t  = dl_t/du_t + B_t' lambda_{t+1},

and scipy's L-BFGS-B for the box. The tests use it to certify ILQG's solutions of the
problems the human-hitting study solves (wrist; Edinburgh SEA with servo lag). Its cost,
torques and gradients are computed here from the plant bindings, not by ILQG or hitting.py.
Several seeded starting guesses guard against poor local optima; the best is returned.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from impedance_transfer.plants import integrator
from scipy import optimize

__all__ = [
    "ShootingResult",
    "ShootingSettings",
    "hitting_objective",
    "hitting_psi",
    "solve_hitting",
    "torque_gradients",
]


def torque_gradients(
    plant: Any, X: np.ndarray, U: np.ndarray, servo: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(tau (N,), dtau/dx (N, NX), dtau/du (N, S)) along a trajectory, exact (C++ AD).

    Without servo x = (q, qdot) and the motor command is u; with servo lag x = (q, qdot,
    theta, thetadot) and the springs see the motor positions theta, so dtau/du = 0.
    """
    N = U.shape[0]
    X = np.asarray(X, dtype=float)[:N]
    if servo:
        S = U.shape[1]
        d = plant.torque_derivatives(X[:, :1], X[:, 1:2], X[:, 2 : 2 + S])
        gx = np.zeros((N, X.shape[1]))
        gx[:, 0] = d.dtau_dq.reshape(N)
        gx[:, 1] = d.dtau_dqdot.reshape(N)
        gx[:, 2 : 2 + S] = d.dtau_du.reshape(N, S)
        return d.tau.reshape(N), gx, np.zeros_like(U)
    d = plant.torque_derivatives(X[:, :1], X[:, 1:2], U)
    gx = np.column_stack([d.dtau_dq.reshape(N), d.dtau_dqdot.reshape(N)])
    return d.tau.reshape(N), gx, d.dtau_du.reshape(N, U.shape[1])


def hitting_psi(
    plant: Any, X: np.ndarray, U: np.ndarray, dt: float, q_target: float, servo: bool
) -> np.ndarray:
    """psi (3,) of eq. 33 from the plant's torque derivatives (its own evaluation)."""
    tau, _, _ = torque_gradients(plant, X, U, servo)
    return np.array([(X[-1, 0] - q_target) ** 2, -X[-1, 1], dt * float(np.sum(tau**2))])


@dataclass(frozen=True)
class ShootingSettings:
    """max_iterations: L-BFGS-B iterations per start; gtol/ftol: its tolerances;
    starts: number of starting guesses (constant mid-box, wind-up-then-hit profiles, seeded
    random ones); seed: for the random starts; method: integrator ('rk4' or 'euler')."""

    max_iterations: int = 400
    gtol: float = 1e-9
    ftol: float = 1e-12
    starts: int = 3
    seed: int = 0
    method: str = "rk4"


@dataclass
class ShootingResult:
    """controls (N, S), states (N+1, NX), cost J, psi (3,), success, message, iterations,
    gradient norm (projected onto the box) at the solution, and the cost of every start."""

    controls: np.ndarray
    states: np.ndarray
    cost: float
    psi: np.ndarray
    success: bool
    message: str
    iterations: int
    projected_gradient: float
    start_costs: list[float] = field(default_factory=list)


def hitting_objective(
    plant: Any,
    dyn: Any,
    x0: np.ndarray,
    weights: np.ndarray,
    q_target: float,
    dt: float,
    N: int,
    servo: bool,
    method: Any,
):
    """Returns fun(z) -> (J, dJ/dz) for z = U.ravel(), with the adjoint gradient."""
    w = np.asarray(weights, dtype=float)
    S = plant.S

    def fun(z: np.ndarray) -> tuple[float, np.ndarray]:
        U = z.reshape(N, S)
        X = dyn.rollout(x0, U, dt, method)
        _, A, B = dyn.step_jacobians(np.ascontiguousarray(X[:-1]), U, dt, method)
        tau, gx, gu = torque_gradients(plant, X, U, servo)
        J = w[0] * (X[-1, 0] - q_target) ** 2 - w[1] * X[-1, 1] + w[2] * dt * np.sum(tau**2)
        lam = np.zeros(X.shape[1])
        lam[0] = 2 * w[0] * (X[-1, 0] - q_target)
        lam[1] = -w[1]
        g = np.empty((N, S))
        for t in range(N - 1, -1, -1):
            c = 2 * w[2] * dt * tau[t]
            g[t] = c * gu[t] + B[t].T @ lam
            lam = c * gx[t] + A[t].T @ lam
        return float(J), g.ravel()

    return fun


def _starts(N: int, S: int, lo: np.ndarray, hi: np.ndarray, n: int, seed: int) -> list[np.ndarray]:
    mid = 0.5 * (lo + hi)
    out = [np.tile(mid, (N, 1))]
    # wind-up then hit: command 2 (away from the target) first, then command 1
    k = max(1, N // 3)
    w = np.tile(lo + 0.2 * (hi - lo), (N, 1))
    w[:k, 1] = hi[1] * 0.8 + lo[1] * 0.2
    w[k:, 0] = hi[0] * 0.8 + lo[0] * 0.2
    out.append(w)
    rng = np.random.default_rng(seed)
    while len(out) < n:
        out.append(lo + rng.uniform(0.1, 0.9, size=(N, S)) * (hi - lo))
    return out[:n]


def solve_hitting(
    plant: Any,
    x0: Any,
    weights: Any,
    q_target: float,
    horizon: float,
    dt: float,
    *,
    servo: bool = False,
    servo_alpha: float = 25.0,
    u_init: np.ndarray | None = None,
    settings: ShootingSettings | None = None,
) -> ShootingResult:
    """Optimal open-loop commands for eq. 33 on ``plant`` from x0 over ``horizon`` [s]."""
    s = settings or ShootingSettings()
    w = np.asarray(weights, dtype=float).reshape(-1)
    if w.shape != (3,) or not np.all(np.isfinite(w)):
        raise ValueError(f"weights must be 3 finite numbers (eq. 33), got {weights!r}")
    if not (np.isfinite(horizon) and horizon > 0 and np.isfinite(dt) and dt > 0):
        raise ValueError(f"horizon and dt must be positive, got {horizon!r}, {dt!r}")
    N = round(horizon / dt)
    if N < 1 or abs(N * dt - horizon) > 1e-9 * max(1.0, horizon):
        raise ValueError(f"horizon / dt must be a positive integer, got {horizon!r} / {dt!r}")
    method = integrator(s.method)
    dyn = plant.dynamics(servo=servo, servo_alpha=servo_alpha)
    x0 = np.asarray(x0, dtype=float).reshape(-1)
    if x0.shape[0] != dyn.NX:
        raise ValueError(f"x0 must have {dyn.NX} elements, got {x0.shape[0]}")
    lo, hi = plant.command_bounds
    S = plant.S
    fun = hitting_objective(plant, dyn, x0, w, q_target, dt, N, servo, method)
    bounds = list(zip(np.tile(lo, N), np.tile(hi, N)))
    guesses = _starts(N, S, lo, hi, s.starts, s.seed)
    if u_init is not None:
        guesses.insert(0, np.clip(np.asarray(u_init, dtype=float).reshape(N, S), lo, hi))
    best = None
    costs = []
    for g in guesses:
        r = optimize.minimize(
            fun,
            g.ravel(),
            jac=True,
            method="L-BFGS-B",
            bounds=bounds,
            options={"maxiter": s.max_iterations, "gtol": s.gtol, "ftol": s.ftol},
        )
        costs.append(float(r.fun))
        if best is None or r.fun < best.fun:
            best = r
    if best is None:
        raise ValueError("no starting guess (settings.starts < 1 and no u_init)")
    U = np.clip(best.x.reshape(N, S), lo, hi)
    X = dyn.rollout(x0, U, dt, method)
    J, g = fun(U.ravel())
    z = U.ravel()
    pg = np.where((z <= np.tile(lo, N)) & (g > 0) | (z >= np.tile(hi, N)) & (g < 0), 0.0, g)
    return ShootingResult(
        controls=U,
        states=X,
        cost=J,
        psi=hitting_psi(plant, X, U, dt, q_target, servo),
        success=bool(best.success),
        message=str(best.message),
        iterations=int(best.nit),
        projected_gradient=float(np.max(np.abs(pg))),
        start_costs=costs,
    )
