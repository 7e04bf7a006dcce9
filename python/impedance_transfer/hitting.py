"""The hitting task (eq. 33): per-basis values psi and impact metrics of a trajectory.

J = w1 (q(T) - q*)^2 - w2 qdot(T) + w3 int_0^T tau^2 dt, with psi = ((q(T) - q*)^2,
-qdot(T), int tau^2 dt) the three cost bases (lower is better). The running integral is the
step sum dt * sum_{t=0}^{N-1} tau(x_t, u_t)^2 that the discrete optimal control problem uses,
so expert values (eqs. 22-23) and policy values are computed the same way. tau is the
actuator torque of the plant model (for the human it cannot be measured and is estimated by
the identified model through eq. 26, as Sec. IV-C says).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "BASIS_NAMES",
    "ImpactMetrics",
    "actuator_torque",
    "hitting_psi",
    "impact_metrics",
    "torque_gradients",
]

BASIS_NAMES = ("accuracy (q(T)-q*)^2", "speed -qdot(T)", "effort int tau^2 dt")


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
    return np.array([(X[-1, 0] - q_target) ** 2, -X[-1, 1], dt * float(np.sum(tau**2))])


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
        gx[:, 0] = d["dtau_dq"].reshape(N)
        gx[:, 1] = d["dtau_dqdot"].reshape(N)
        gx[:, 2 : 2 + S] = d["dtau_du"].reshape(N, S)
        return d["tau"].reshape(N), gx, np.zeros_like(U)
    d = plant.torque_derivatives(X[:, :1], X[:, 1:2], U)
    gx = np.column_stack([d["dtau_dq"].reshape(N), d["dtau_dqdot"].reshape(N)])
    return d["tau"].reshape(N), gx, d["dtau_du"].reshape(N, U.shape[1])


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
