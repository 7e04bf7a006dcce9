"""The hitting task of Sec. IV-A: cost (33), its per-basis values psi, the ILQG solve of the
task (:func:`solve_hitting`, one :class:`HittingSolution` for a batch of start states), and
impact metrics of a trajectory. The one owner of the task and of eq. 33: the transfer routes
and every study import it from here.

J = w1 (q(T) - q*)^2 - w2 qdot(T) + w3 int_0^T tau^2 dt, with psi = ((q(T) - q*)^2,
-qdot(T), int tau^2 dt) the three cost bases (lower is better). Discretisation (ILQG's own,
``ilqg.hitting_cost``): N = T / dt steps, commands held over each step, states integrated by
RK4 (default), terminal bases at x_N, the running integral as the left Riemann sum
dt * sum_{t=0}^{N-1} tau(x_t, u_t)^2. So expert values (eqs. 22-23), policy values and the
scores of Table I are computed the same way, and they equal ILQG's ``IlqgResult.psi`` exactly
(tests/test_transfer.py). tau is the actuator torque of the plant model (for the human it
cannot be measured and is estimated by the identified model through eq. 26, Sec. IV-C).
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import ilqg

__all__ = [
    "BASIS_NAMES",
    "HittingSolution",
    "HittingTask",
    "ImpactMetrics",
    "actuator_torque",
    "eq33_cost",
    "hitting_psi",
    "hitting_values",
    "impact_metrics",
    "solve_hitting",
]

#: The three bases of eq. (33), in order.
BASIS_NAMES = ("accuracy (q(T)-q*)^2", "speed -qdot(T)", "effort int tau^2 dt")


@dataclass(frozen=True)
class HittingTask:
    """The hitting task of Sec. IV-A: cost (33) with its weights, target and horizon.

    weights: w = (w1, w2, w3) of eq. (33) (the paper: (0.9970, 0.0025, 0.0005)).
    q_target: q* [rad] (30 deg). horizon: T [s] (0.18). dt: time step [s] (MODELS.md: 0.01,
    the paper does not give it). method: integrator, "rk4" or "euler".
    """

    weights: tuple[float, float, float] = (0.9970, 0.0025, 0.0005)
    q_target: float = float(np.deg2rad(30.0))
    horizon: float = 0.18
    dt: float = 0.01
    method: str = "rk4"

    def __post_init__(self) -> None:
        w = np.asarray(self.weights, dtype=float)
        if w.shape != (3,) or not np.all(np.isfinite(w)):
            raise ValueError(f"weights must be 3 finite values (eq. 33), got {self.weights!r}")
        if not np.isfinite(self.q_target):
            raise ValueError(f"q_target must be finite [rad], got {self.q_target!r}")
        if not (np.isfinite(self.dt) and self.dt > 0):
            raise ValueError(f"dt must be a positive time step [s], got {self.dt!r}")
        if not (np.isfinite(self.horizon) and self.horizon > 0):
            raise ValueError(f"horizon must be a positive duration [s], got {self.horizon!r}")
        n = self.horizon / self.dt
        if round(n) < 1 or abs(n - round(n)) > 1e-9 * max(1.0, n):
            raise ValueError(
                f"horizon = {self.horizon!r} s must be a positive whole number of steps of "
                f"dt = {self.dt!r} s"
            )
        if self.method not in ("rk4", "euler"):
            raise ValueError(f"method must be 'rk4' or 'euler', got {self.method!r}")

    @property
    def steps(self) -> int:
        return round(self.horizon / self.dt)

    def with_weights(self, weights: Any) -> HittingTask:
        w = tuple(float(v) for v in np.asarray(weights, dtype=float).reshape(-1))
        return HittingTask(weights=w, q_target=self.q_target, horizon=self.horizon,  # type: ignore[arg-type]
                           dt=self.dt, method=self.method)


def hitting_values(
    plant: Any, states: np.ndarray, controls: np.ndarray, task: HittingTask
) -> np.ndarray:
    """Per-basis values psi = ((q_N - q*)^2, -qdot_N, dt sum_t tau(x_t, u_t)^2) (eq. 33).

    states (N, T+1, NX) or (T+1, NX) with x = (q, qdot, ...); controls (N, T, S) or (T, S).
    Returns (N, 3) or (3,).
    """
    X = np.asarray(states, dtype=float)
    U = np.asarray(controls, dtype=float)
    single = X.ndim == 2
    if single:
        X, U = X[None], U[None]
    if X.ndim != 3 or U.ndim != 3:
        raise ValueError(f"states and controls must be 2-d or 3-d, got {X.shape}, {U.shape}")
    if X.shape[0] != U.shape[0] or X.shape[1] != U.shape[1] + 1:
        raise ValueError(
            f"states {X.shape} and controls {U.shape} disagree: need (N, T+1, NX) and (N, T, S)"
        )
    if U.shape[1] != task.steps:
        raise ValueError(f"controls hold {U.shape[1]} steps, the task has {task.steps}")
    if U.shape[2] != plant.S or X.shape[2] < 2 * plant.P:
        raise ValueError(
            f"controls need {plant.S} commands and states >= {2 * plant.P} entries for "
            f"{type(plant).__name__}, got {U.shape[2]} and {X.shape[2]}"
        )
    n = U.shape[0]
    P = plant.P
    q = X[:, :-1, :P].reshape(-1, P)
    qd = X[:, :-1, P : 2 * P].reshape(-1, P)
    tau = np.asarray(plant.torque(q, qd, U.reshape(-1, plant.S))).reshape(n, -1)
    psi = _psi(X[:, -1, :P], X[:, -1, P : 2 * P], tau, task.dt, task.q_target)
    return psi[0] if single else psi


def _psi(q_T: np.ndarray, qdot_T: np.ndarray, tau: np.ndarray, dt: float,
         q_target: float) -> np.ndarray:
    """Eq. (33) bases (B, 3) from terminal q, qdot (B, P) and torques tau (B, T * P)."""
    return np.stack([np.sum((q_T - q_target) ** 2, axis=1), -np.sum(qdot_T, axis=1),
                     dt * np.sum(tau**2, axis=1)], axis=1)


def eq33_cost(psi: np.ndarray, weights: Any) -> np.ndarray:
    """J = w' psi (eqs. 21, 33) for values psi (..., 3)."""
    return np.asarray(psi, dtype=float) @ np.asarray(weights, dtype=float)


def _dyn(plant: Any, dynamics: Any) -> Any:
    return plant.dynamics() if dynamics is None else dynamics


def actuator_torque(plant: Any, X: np.ndarray, U: np.ndarray, dynamics: Any = None) -> np.ndarray:
    """tau(x_t, u_t) for t = 0..N-1 (N,), X (N+1, NX) or (N, NX), U (N, S)."""
    d = _dyn(plant, dynamics)
    U = np.ascontiguousarray(U, dtype=float)
    X = np.ascontiguousarray(np.asarray(X, dtype=float)[: U.shape[0]])
    return d.actuator_torque(X, U)[:, 0]


def hitting_psi(
    plant: Any, X: np.ndarray, U: np.ndarray, dt: float, q_target: float, dynamics: Any = None
) -> np.ndarray:
    """psi (3,) of eq. 33 for states X (N+1, NX) (x = (q, qdot, ...)) and commands U (N, S)."""
    X = np.asarray(X, dtype=float)
    U = np.asarray(U, dtype=float)
    if X.ndim != 2 or U.ndim != 2 or X.shape[0] != U.shape[0] + 1:
        raise ValueError(f"X must be (N+1, NX) and U (N, S), got {X.shape} and {U.shape}")
    tau = actuator_torque(plant, X, U, dynamics)
    return _psi(X[-1:, :1], X[-1:, 1:2], tau.reshape(1, -1), dt, q_target)[0]


@dataclass(frozen=True)
class ImpactMetrics:
    """How a hit went: terminal angle and velocity, miss |q(T) - q*| [rad], and the first
    crossing of q* (time [s] and velocity [rad/s]; None when q never reaches q*).

    ``impact_velocity``: the paddle meets the ball at the first crossing of q*, or at T when
    it ends within ``reach_tol`` of q* without crossing; 0 when it never gets there (a miss).
    """

    q_T: float
    qdot_T: float
    miss: float
    crossing_time: float | None
    crossing_velocity: float | None
    peak_velocity: float
    reach_tol: float = math.radians(1.0)

    @property
    def impact_velocity(self) -> float:
        if self.crossing_velocity is not None:
            return self.crossing_velocity
        return self.qdot_T if self.miss <= self.reach_tol else 0.0

    def as_dict(self) -> dict[str, Any]:
        return {
            "q_T_deg": math.degrees(self.q_T),
            "qdot_T": self.qdot_T,
            "miss_deg": math.degrees(self.miss),
            "crossing_time": self.crossing_time,
            "crossing_velocity": self.crossing_velocity,
            "peak_velocity": self.peak_velocity,
            "impact_velocity": self.impact_velocity,
        }


def impact_metrics(t: np.ndarray, X: np.ndarray, q_target: float) -> ImpactMetrics:
    """Impact metrics of states X (N+1, NX) at times t (N+1,)."""
    t = np.asarray(t, dtype=float)
    X = np.asarray(X, dtype=float)
    q, qd = X[:, 0], X[:, 1]
    ct = cv = None
    for k in range(1, len(q)):
        if q[k] >= q_target > q[k - 1]:
            s = (q_target - q[k - 1]) / (q[k] - q[k - 1])
            ct = float(t[k - 1] + s * (t[k] - t[k - 1]))
            cv = float(qd[k - 1] + s * (qd[k] - qd[k - 1]))
            break
    return ImpactMetrics(
        q_T=float(q[-1]),
        qdot_T=float(qd[-1]),
        miss=float(abs(q[-1] - q_target)),
        crossing_time=ct,
        crossing_velocity=cv,
        peak_velocity=float(qd.max()),
    )


# ---------------------------------------------------------------------------------------------
# Forward optimal control of the task (ILQG): the expert's demonstrations, MWAL's step 6, the
# inverse-optimal route and the synthetic subject's plans
# ---------------------------------------------------------------------------------------------


@dataclass
class HittingSolution:
    """ILQG optima of eq. 33 from B start states.

    states (B, T+1, NX), controls (B, T, S); psi (B, 3) ILQG's own per-basis values (equal to
    :func:`hitting_values`); cost (B,) = psi . w under each row's weights; ok (B,) converged;
    status (B,) the ``ilqg.IlqgStatus`` names; iterations (B,); solve_time_s: wall time of the
    whole solve [s]; results: the per-start ``ilqg.IlqgResult`` (feedback gains, history, the
    closed-loop policy).
    """

    states: np.ndarray
    controls: np.ndarray
    psi: np.ndarray
    cost: np.ndarray
    ok: np.ndarray
    status: list[str]
    iterations: np.ndarray
    solve_time_s: float
    results: list[ilqg.IlqgResult]


def solve_hitting(
    plant: Any,
    X0: Any,
    weights: Any,
    task: HittingTask,
    *,
    u_init: np.ndarray | None = None,
    settings: ilqg.IlqgSettings | None = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: ilqg.Noise | None = None,
    threads: int = 0,
) -> HittingSolution:
    """ILQG (``ilqg.solve_batch``, cost ``ilqg.hitting_cost``) on ``plant`` for cost (33)
    of ``task`` (target, horizon, dt, integrator) with per-start weights, from each start state.

    X0 (B, NX) (with ``servo``, x = (q, qdot, theta, thetadot)); weights (3,) shared or (B, 3)
    per start; u_init (B, T, S) one warm start per start (e.g. the previous MWAL iteration's
    controls) or None (box midpoint); settings an ``ilqg.IlqgSettings`` (None: its defaults,
    second-order DDP); servo, servo_alpha: the motors' lag (MODELS.md); noise:
    control-multiplicative noise the plan accounts for; threads as ``solve_batch``. Rows with
    equal weights share one batched call; distinct weight vectors (per-demonstration MWAL) are
    solved in parallel threads. Results equal serial solves.
    """
    X = np.atleast_2d(np.asarray(X0, dtype=float))
    n, T = X.shape[0], task.steps
    W = np.asarray(weights, dtype=float)
    if W.ndim == 1:
        W = np.broadcast_to(W, (n, W.shape[0]))
    if W.shape != (n, 3):
        raise ValueError(f"weights must have shape (3,) or ({n}, 3), got {np.shape(weights)}")
    if not np.all(np.isfinite(W)):
        raise ValueError(f"weights contain a non-finite value: {W.tolist()}")
    U0 = None
    if u_init is not None:
        U0 = np.asarray(u_init, dtype=float)
        if U0.shape != (n, T, plant.S):
            raise ValueError(f"u_init must have shape ({n}, {T}, {plant.S}), got {U0.shape}")
    t0 = time.perf_counter()
    base = ilqg.hitting_cost(q_target=task.q_target)
    uniq, inverse = np.unique(W, axis=0, return_inverse=True)
    groups = [np.flatnonzero(np.asarray(inverse).reshape(-1) == g) for g in range(len(uniq))]

    def one(g: int) -> list[Any]:
        rows = groups[g]
        return ilqg.solve_batch(
            plant, X[rows], base.with_weights(uniq[g]), horizon=task.horizon, dt=task.dt,
            method=task.method, u_init=None if U0 is None else U0[rows], settings=settings,
            servo=servo, servo_alpha=servo_alpha, noise=noise,
            threads=threads if len(groups) == 1 else 1,
        )

    if len(groups) == 1 or threads == 1:
        solved = [one(g) for g in range(len(groups))]
    else:
        workers = min(len(groups), threads or (os.cpu_count() or 1))
        with ThreadPoolExecutor(max_workers=workers) as pool:
            solved = list(pool.map(one, range(len(groups))))
    res: list[Any] = [None] * n
    for rows, rs in zip(groups, solved):
        for i, r in zip(rows, rs):
            res[i] = r
    elapsed = time.perf_counter() - t0
    psi = np.stack([r.psi for r in res])
    return HittingSolution(
        states=np.stack([r.states for r in res]),
        controls=np.stack([r.controls for r in res]),
        psi=psi,
        cost=np.einsum("ni,ni->n", psi, W),
        ok=np.array([r.converged for r in res]),
        status=[r.status.name for r in res],
        iterations=np.array([r.iterations for r in res], dtype=int),
        solve_time_s=elapsed,
        results=res,
    )
