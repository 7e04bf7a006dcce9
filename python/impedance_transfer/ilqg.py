"""ILQG trajectory optimisation (Li & Todorov), the forward optimal control of Sec. III-B.3.

Thin typed layer over the C++ solver (``cpp/include/impedance_transfer/ilqg.hpp``,
``ilqg_rows.hpp``): box limits by a box QP in the backward pass, Levenberg-Marquardt
regularisation, line search, optional second-order (DDP) dynamics terms, control-multiplicative
noise, batch solves over C++ threads with the GIL released and one warm start per problem.
Settings and results are the bound C++ structs (every default lives in C++).

A cost is a list of :class:`Basis` (kind, index, target, weight); the per-basis values ``psi``
of the solution are what MWAL needs (eqs. 20-23). Time convention: N = round(horizon / dt)
steps, x_{t+1} = F(x_t, u_t); running bases are summed over t = 0..N-1 (times dt when
``integrate=True``), terminal bases act on x_N.

Example (the hitting task of eq. 33 for the wrist)::

    from impedance_transfer import HumanWrist, ilqg
    res = ilqg.solve(HumanWrist(), x0=[np.deg2rad(-10), 0.0], cost=ilqg.hitting_cost())
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .plants import Plant, integrator

__all__ = [
    "Basis",
    "Cost",
    "IlqgHistory",
    "IlqgResult",
    "IlqgSettings",
    "IlqgStatus",
    "Noise",
    "VsaPendulum",
    "command_rate_squared",
    "command_squared",
    "hitting_cost",
    "negative_terminal_velocity",
    "pendulum_cost",
    "solve",
    "solve_batch",
    "state_error",
    "terminal_position_error",
    "terminal_velocity_squared",
    "torque_squared",
]

IlqgStatus = _core.IlqgStatus
#: Solver settings (keyword constructor; defaults from ilqg.hpp IlqgSettings).
IlqgSettings = _core.IlqgSettings
#: An ILQG solution: states (N+1, NX), controls (N, NU), gains L (N, NU, NX) with the
#: closed-loop policy u = clamp(controls[t] + L[t] (x - states[t])) (``policy(t, x)``),
#: feedforward, psi per basis, cost, expected_cost, status, converged, iterations, mu,
#: projected_gradient, backward_failures, solve_time_s, history, dt, and
#: gains_previous_command (N, NU, NU) with a command-rate cost (else None).
IlqgResult = _core.IlqgResult
IlqgHistory = _core.IlqgHistory
BasisKind = _core.BasisKind
VsaPendulum = _core.VsaPendulum


@dataclass(frozen=True)
class Basis:
    """One cost basis. ``kind`` is a :class:`BasisKind` name; ``index`` a state, command or
    joint index (-1: all commands / joints where allowed); ``target`` the reference r of the
    squared-error bases; ``weight`` w_i."""

    kind: str
    index: int = 0
    target: float = 0.0
    weight: float = 1.0

    def core(self) -> Any:
        try:
            kind = getattr(BasisKind, self.kind)
        except AttributeError:
            valid = [k for k in BasisKind.__members__]
            raise ValueError(f"unknown basis kind {self.kind!r}; valid: {valid}") from None
        for name in ("target", "weight"):
            v = float(getattr(self, name))
            if not np.isfinite(v):
                raise ValueError(f"basis {self.kind}: {name} must be finite, got {v!r}")
        return _core.CostBasis(kind, int(self.index), float(self.target), float(self.weight))


@dataclass(frozen=True)
class Cost:
    """A weighted sum of bases. ``integrate=True``: running bases are integrated (times dt)."""

    bases: tuple[Basis, ...]
    integrate: bool = True

    @property
    def weights(self) -> np.ndarray:
        return np.array([b.weight for b in self.bases])

    def with_weights(self, weights: Sequence[float]) -> Cost:
        w = np.asarray(weights, dtype=float).reshape(-1)
        if w.shape[0] != len(self.bases):
            raise ValueError(f"weights must have {len(self.bases)} entries, got {w.shape[0]}")
        return Cost(
            tuple(Basis(b.kind, b.index, b.target, float(x)) for b, x in zip(self.bases, w)),
            self.integrate,
        )

    @property
    def names(self) -> list[str]:
        return [f"{b.kind}[{b.index}]" for b in self.bases]


# -- basis constructors (joint j of a plant with P joints: q_j = x[j], qdot_j = x[P + j]) ------
def terminal_position_error(target: float, joint: int = 0, weight: float = 1.0) -> Basis:
    """(q_j(T) - target)^2 (eq. 33, first term); for P > 1 use state_error(..., terminal=True)."""
    return Basis("terminal_squared_error", joint, target, weight)


def negative_terminal_velocity(joint: int = 0, P: int = 1, weight: float = 1.0) -> Basis:
    """-qdot_j(T) (eq. 33, second term)."""
    return Basis("terminal_negative", P + joint, 0.0, weight)


def terminal_velocity_squared(joint: int = 0, P: int = 1, weight: float = 1.0) -> Basis:
    """qdot_j(T)^2 (reaching tasks: arrive at rest)."""
    return Basis("terminal_squared_error", P + joint, 0.0, weight)


def torque_squared(joint: int = -1, weight: float = 1.0) -> Basis:
    """int tau_j^2 dt along the trajectory (eq. 33, effort); joint -1: sum over joints."""
    return Basis("torque_squared", joint, 0.0, weight)


def command_squared(command: int = -1, target: float = 0.0, weight: float = 1.0) -> Basis:
    """int (u_k - target)^2 dt; command -1: sum over commands."""
    return Basis("command_squared", command, target, weight)


def command_rate_squared(command: int = -1, weight: float = 1.0) -> Basis:
    """int ((u_k(t) - u_k(t - dt)) / dt)^2 dt (the solver then carries u_{t-1} in the state)."""
    return Basis("command_rate_squared", command, 0.0, weight)


def state_error(index: int, target: float = 0.0, weight: float = 1.0, terminal: bool = False) -> Basis:
    """(x_i - target)^2, running (integrated) or terminal."""
    return Basis("terminal_squared_error" if terminal else "running_squared_error", index, target, weight)


def hitting_cost(
    weights: Sequence[float] = (0.9970, 0.0025, 0.0005), q_target: float = float(np.deg2rad(30))
) -> Cost:
    """The hitting task of eq. (33): w1 (q(T) - q*)^2 - w2 qdot(T) + w3 int tau^2 dt."""
    w = np.asarray(weights, dtype=float).reshape(-1)
    if w.shape != (3,):
        raise ValueError(f"weights must have 3 entries (w1, w2, w3), got shape {w.shape}")
    return Cost(
        (
            terminal_position_error(float(q_target), 0, float(w[0])),
            negative_terminal_velocity(0, 1, float(w[1])),
            torque_squared(-1, float(w[2])),
        )
    )


def pendulum_cost() -> Cost:
    """The benchmark cost of the VSA pendulum (bench/ilqg.cpp): per-step sum of
    (q - 1)^2 + 0.1 qdot^2 + 0.01 |u|^2, terminal 100 (q - 1)^2 + 10 qdot^2."""
    return Cost(
        (
            state_error(0, 1.0, 1.0),
            state_error(1, 0.0, 0.1),
            command_squared(-1, 0.0, 0.01),
            state_error(0, 1.0, 100.0, terminal=True),
            state_error(1, 0.0, 10.0, terminal=True),
        ),
        integrate=False,
    )


@dataclass(frozen=True)
class Noise:
    """Control-multiplicative noise: u + diag(additive + multiplicative * u) eps, eps ~ N(0, I)."""

    additive: Any = 0.0
    multiplicative: Any = 0.0


def _steps(horizon: float, dt: float) -> int:
    horizon, dt = float(horizon), float(dt)
    if not np.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt must be a positive finite time step [s], got {dt!r}")
    if not np.isfinite(horizon) or horizon <= 0:
        raise ValueError(f"horizon must be a positive finite duration [s], got {horizon!r}")
    n = round(horizon / dt)
    if n < 1 or abs(n * dt - horizon) > 1e-9 * max(1.0, horizon):
        raise ValueError(f"horizon = {horizon!r} s must be a whole number of steps dt = {dt!r} s")
    return n


def _model(plant: Any, servo: bool, servo_alpha: float) -> tuple[Any, int, int, int]:
    """(C++ model, NX, NU, P)."""
    if isinstance(plant, _core.VsaPendulum):
        return plant, 2, 2, 1
    if not isinstance(plant, Plant):
        raise TypeError(
            f"plant must be an impedance_transfer.plants.Plant or ilqg.VsaPendulum, got {type(plant)!r}"
        )
    dyn = plant.dynamics(servo=servo, servo_alpha=servo_alpha)
    return dyn, int(dyn.NX), int(dyn.NU), plant.P


def _problem(cost: Cost, n: int, dt: float, settings: Any, noise: Noise | None,
             u_previous: Any) -> Any:
    if not isinstance(cost, Cost):
        raise TypeError(f"cost must be an ilqg.Cost, got {type(cost)!r}")
    if settings is not None and not isinstance(settings, IlqgSettings):
        raise TypeError(f"settings must be an ilqg.IlqgSettings, got {type(settings).__name__}")
    a = _core.IlqgProblemSpec()
    a.bases = [b.core() for b in cost.bases]
    a.horizon = n
    a.dt = dt
    a.integrate_running = bool(cost.integrate)
    a.settings = settings if settings is not None else IlqgSettings()
    if noise is not None:
        a.noise_additive = np.atleast_1d(np.asarray(noise.additive, dtype=float))
        a.noise_multiplicative = np.atleast_1d(np.asarray(noise.multiplicative, dtype=float))
    if u_previous is not None:
        a.u_previous = np.atleast_1d(np.asarray(u_previous, dtype=float))
    return a


def solve_batch(
    plant: Any,
    X0: Any,
    cost: Cost,
    horizon: float = 0.18,
    dt: float = 0.01,
    method: str = "rk4",
    u_init: Any = None,
    settings: Any = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: Noise | None = None,
    u_previous: Any = None,
    threads: int = 0,
) -> list[Any]:
    """Solve from every start state (rows of X0, (B, NX)) in parallel C++ threads (0: all
    cores); identical to serial solves. u_init: None, (NU,) held, (N, NU) shared, or
    (B, N, NU) one warm start per start state. Other arguments as :func:`solve`."""
    model, NX, NU, _ = _model(plant, servo, servo_alpha)
    if isinstance(model, _core.VsaPendulum):
        dt = model.dt
        method = "euler"
    n = _steps(horizon, dt)
    if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool) or threads < 0:
        raise ValueError(f"threads must be an integer >= 0, got {threads!r}")
    warm: list[Any] = []
    if u_init is not None:
        U = np.asarray(u_init, dtype=float)
        if U.ndim == 1:
            U = np.broadcast_to(U, (n, U.shape[0]))
        warm = list(U) if U.ndim == 3 else [U]
    spec = _problem(cost, n, dt, settings, noise, u_previous)
    return _core.ilqg_solve(model, X0, spec, warm, integrator(method), int(threads))


def solve(
    plant: Any,
    x0: Any,
    cost: Cost,
    horizon: float = 0.18,
    dt: float = 0.01,
    method: str = "rk4",
    u_init: Any = None,
    settings: Any = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: Noise | None = None,
    u_previous: Any = None,
) -> Any:
    """Solve one ILQG problem for ``plant`` (a plants.Plant or ilqg.VsaPendulum) from x0.

    horizon [s] and dt [s] give N = horizon / dt steps of the integrator ``method``
    ('rk4' or 'euler'); u_init (N, NU) or (NU,) warm start (default: box midpoint);
    servo: include the servo lag (x then has 2P + 2S entries); noise: control-multiplicative
    noise (ILQG proper); u_previous: u_{-1} for command-rate costs (default: rate from t = 1).
    Returns an IlqgResult.
    """
    x = np.asarray(x0, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"x0 must be one state (NX,), got shape {x.shape}; see solve_batch")
    return solve_batch(plant, x, cost, horizon, dt, method, u_init, settings,
                       servo, servo_alpha, noise, u_previous, threads=1)[0]
