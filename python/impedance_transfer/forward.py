"""Forward optimal control of the hitting task (eq. 33) for a batch of start states.

One entry point, :func:`solve_hitting_batch`, over two solvers: ILQG (``impedance_transfer.
ilqg``, the paper's choice, used when available) and the independent single-shooting solver
(:mod:`impedance_transfer.shooting`). Both optimise the same discrete problem (RK4, zero-order
hold, running cost dt * sum tau^2), so their solutions certify each other. Optional servo lag
(the robot's motors, MODELS.md) augments the state with the motor positions and velocities.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .hitting import hitting_psi

__all__ = ["ForwardBatch", "available_solver", "ilqg_hitting", "solve_hitting_batch"]


def available_solver(name: str = "auto") -> str:
    """'ilqg' when requested or (for 'auto') importable, else 'shooting'."""
    if name not in ("auto", "ilqg", "shooting"):
        raise ValueError(f"solver must be 'auto', 'ilqg' or 'shooting', got {name!r}")
    if name != "auto":
        return name
    try:
        from . import ilqg  # noqa: F401
    except ImportError:
        return "shooting"
    return "ilqg"


@dataclass
class ForwardBatch:
    """Solutions from each start: states (J, N+1, NX), controls (J, N, S), psi (J, 3) of eq.
    33, cost (J,), ok (J,) converged, status (J,) names, solver used."""

    states: np.ndarray
    controls: np.ndarray
    psi: np.ndarray
    cost: np.ndarray
    ok: np.ndarray
    status: list[str]
    solver: str


def ilqg_hitting(
    plant: Any, x0: Any, weights: Any, q_target: float, horizon: float, dt: float,
    *, servo: bool = False, u_init: np.ndarray | None = None,
) -> Any:
    """One ILQG solve of eq. 33 (the ILQG module's ``solve`` with its ``hitting_cost``)."""
    from . import ilqg

    cost = ilqg.hitting_cost(weights=tuple(float(v) for v in np.asarray(weights).reshape(3)),
                             q_target=q_target)
    kw: dict[str, Any] = {"horizon": horizon, "dt": dt, "u_init": u_init}
    if servo:
        kw["servo"] = True
    return ilqg.solve(plant, np.asarray(x0, dtype=float), cost, **kw)


def solve_hitting_batch(
    plant: Any,
    X0: Any,
    weights: Any,
    q_target: float,
    horizon: float,
    dt: float,
    *,
    servo: bool = False,
    u_init: np.ndarray | None = None,
    solver: str = "auto",
    shooting_settings: Any = None,
) -> ForwardBatch:
    """Optimal commands for eq. 33 from each start state X0 (J, NX), weights (3,) or (J, 3)."""
    name = available_solver(solver)
    X0 = np.atleast_2d(np.asarray(X0, dtype=float))
    J = X0.shape[0]
    W = np.asarray(weights, dtype=float)
    W = np.broadcast_to(W, (J, 3)) if W.ndim == 1 else W
    if W.shape != (J, 3):
        raise ValueError(f"weights must have shape (3,) or ({J}, 3), got {W.shape}")
    dyn = plant.dynamics(servo=servo)
    Xs, Us, ok, status = [], [], [], []
    for j in range(J):
        ui = None if u_init is None else np.asarray(u_init)[j]
        if name == "ilqg":
            r = ilqg_hitting(plant, X0[j], W[j], q_target, horizon, dt, servo=servo, u_init=ui)
            st = getattr(r.status, "name", str(r.status))
            Xs.append(np.asarray(r.states))
            Us.append(np.asarray(r.controls))
            ok.append(st == "converged")
            status.append(st)
        else:
            from .shooting import solve_hitting

            r = solve_hitting(plant, X0[j], W[j], q_target, horizon, dt, servo=servo,
                              u_init=ui, settings=shooting_settings)
            Xs.append(r.states)
            Us.append(r.controls)
            ok.append(r.success)
            status.append("converged" if r.success else r.message)
    psi = np.stack([hitting_psi(plant, X, U, dt, q_target, dyn) for X, U in zip(Xs, Us)])
    return ForwardBatch(
        states=np.stack(Xs), controls=np.stack(Us), psi=psi,
        cost=np.einsum("ji,ji->j", psi, W), ok=np.array(ok), status=status, solver=name,
    )
