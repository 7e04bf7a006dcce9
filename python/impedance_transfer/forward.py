"""Forward optimal control of the hitting task (eq. 33) for a batch of start states, by ILQG.

:func:`solve_hitting_batch` solves eq. 33 from every start state with the library's ILQG
(:func:`impedance_transfer.ilqg.solve_batch`: C++ threads, GIL released, optional per-start
warm starts and signal-dependent noise), on the same discrete problem the expert values use
(RK4, zero-order hold, running cost dt * sum tau^2). Rows that share a weight vector are
solved in one batch call; MWAL's pooled mode (one w for all demonstrations) is one call per
iteration. Optional servo lag (the robot's motors, MODELS.md) augments the state with the
motor positions and velocities. The independent certificate (single shooting with an
adjoint gradient and L-BFGS-B) lives in the tests, not here: one solver in the library.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import ilqg

__all__ = ["ForwardBatch", "solve_hitting_batch"]


@dataclass
class ForwardBatch:
    """Solutions from each start: states (J, N+1, NX), controls (J, N, S), psi (J, 3) of eq.
    33 (ILQG's per-basis values), cost (J,) = psi . w, ok (J,) converged, status (J,) names,
    iterations (J,), solve_time_s: wall time of the batch [s]."""

    states: np.ndarray
    controls: np.ndarray
    psi: np.ndarray
    cost: np.ndarray
    ok: np.ndarray
    status: list[str]
    iterations: np.ndarray
    solve_time_s: float


def solve_hitting_batch(
    plant: Any,
    X0: Any,
    weights: Any,
    q_target: float,
    horizon: float,
    dt: float,
    *,
    servo: bool = False,
    servo_alpha: float = 25.0,
    u_init: Any = None,
    noise: ilqg.Noise | None = None,
    settings: ilqg.Settings | None = None,
    threads: int = 0,
) -> ForwardBatch:
    """Optimal commands for eq. 33 from each start state X0 (J, NX), weights (3,) or (J, 3).

    u_init: None, or one warm start per start state (J, N, S) (e.g. the previous MWAL
    iteration's controls); noise: control-multiplicative noise the planner accounts for.
    """
    X0 = np.asarray(X0, dtype=float)
    X0 = X0.reshape(1, -1) if X0.ndim == 1 else X0
    if X0.ndim != 2 or X0.shape[0] == 0:
        raise ValueError(f"X0 must have shape (J, NX) with J >= 1, got {np.shape(X0)}")
    J = X0.shape[0]
    W = np.asarray(weights, dtype=float)
    if W.shape == (3,):
        W = np.broadcast_to(W, (J, 3))
    if W.shape != (J, 3) or not np.all(np.isfinite(W)):
        raise ValueError(f"weights must be finite with shape (3,) or ({J}, 3), got {W.shape}")
    U0 = None if u_init is None else np.asarray(u_init, dtype=float)
    if U0 is not None and (U0.ndim != 3 or U0.shape[0] != J):
        raise ValueError(f"u_init must have shape ({J}, N, S), got {U0.shape}")
    results: list[Any] = [None] * J
    t0 = time.perf_counter()
    # one batch call per distinct weight vector (pooled MWAL: a single call)
    _, first, inverse = np.unique(W, axis=0, return_index=True, return_inverse=True)
    for g, row in enumerate(first):
        idx = np.flatnonzero(inverse.reshape(-1) == g)
        cost = ilqg.hitting_cost(weights=W[row], q_target=float(q_target))
        out = ilqg.solve_batch(
            plant, X0[idx], cost, horizon=horizon, dt=dt,
            u_init=None if U0 is None else U0[idx], settings=settings, servo=servo,
            servo_alpha=servo_alpha, noise=noise, threads=threads,
        )
        for i, r in zip(idx, out):
            results[i] = r
    elapsed = time.perf_counter() - t0
    psi = np.stack([r.psi for r in results])
    return ForwardBatch(
        states=np.stack([r.states for r in results]),
        controls=np.stack([r.controls for r in results]),
        psi=psi,
        cost=np.einsum("ji,ji->j", psi, W),
        ok=np.array([r.converged for r in results]),
        status=[getattr(r.status, "name", str(r.status)) for r in results],
        iterations=np.array([r.iterations for r in results]),
        solve_time_s=elapsed,
    )
