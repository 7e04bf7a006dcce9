"""ILQG trajectory optimisation (Li & Todorov), the forward optimal control of Sec. III-B.3.

Thin typed layer over the C++ solver (``cpp/include/impedance_transfer/ilqg.hpp``,
``ilqg_rows.hpp``): box limits by a box QP in the backward pass, Levenberg-Marquardt
regularisation, line search, optional second-order (DDP) dynamics terms, control-multiplicative
noise, batch solves over C++ threads with the GIL released and one warm start per problem.
Settings and results are the bound C++ structs (every default lives in C++).

The mode: ``IlqgSettings(second_order=True)`` is DDP, ``False`` iLQR; the default ``None``
chooses by rule (docs/ilqg-modes.md): DDP on the constant-inertia plants; on the arms iLQR
where the cost has a positive command (or command-rate) basis on every command, DDP
otherwise, and an iLQR so chosen that has not converged in half of ``max_iterations``, and in
at least 100 iterations, goes on as DDP. The result's ``second_order`` says which mode the
solve ended in.

A cost is a list of :class:`Basis` (kind, index, target, weight); the per-basis values ``psi``
of the solution are what MWAL needs (eqs. 20-23). Time convention: N = round(horizon / dt)
steps, x_{t+1} = F(x_t, u_t); running bases are summed over t = 0..N-1 (times dt when
``integrate=True``), terminal bases act on x_N.

For example, the hitting task of eq. (33) for the wrist, from q(0) = -10 deg at rest:

>>> import numpy as np
>>> from impedance_transfer import HumanWrist, ilqg
>>> res = ilqg.solve(HumanWrist(), x0=[np.deg2rad(-10), 0.0], cost=ilqg.hitting_cost())
>>> res.converged, res.controls.shape
(True, (18, 2))
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, _core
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
    "hand_running_error",
    "hand_terminal_error",
    "hand_terminal_speed",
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

#: Why a solve stopped: converged, max_iterations, stalled or diverged.
IlqgStatus = _core.IlqgStatus
#: Solver settings (keyword constructor; defaults from ilqg.hpp IlqgSettings).
IlqgSettings = _core.IlqgSettings
#: An ILQG solution: states (N+1, NX), controls (N, NU), gains L (N, NU, NX) with the
#: closed-loop policy u = clamp(controls[t] + L[t] (x - states[t])) (``policy(t, x)``),
#: feedforward, psi per basis, cost, expected_cost, status, converged, iterations, mu,
#: projected_gradient, backward_failures, solve_time_s, history, dt, second_order (the mode
#: the solve ended in: DDP or iLQR), and
#: gains_previous_command (N, NU, NU) with a command-rate cost (else None). With noise:
#: noise_weights W (N, NU), expected_cost = cost + sum W (a + m u)^2 (the policy's feedback
#: unclamped, docs/noisy-ilqg.md), and noise_updates. It pickles and copies (process pools).
IlqgResult = _core.IlqgResult
#: Per-iteration record of a solve (IlqgResult.history).
IlqgHistory = _core.IlqgHistory
#: The cost basis kinds: terminal_squared_error, terminal_negative, running_squared_error,
#: command_squared, command_rate_squared, torque_squared, and for arms
#: hand_terminal_squared_error, hand_terminal_velocity, hand_running_squared_error.
BasisKind = _core.BasisKind
#: The benchmark "VSA pendulum" (closed-form step derivatives; see bench/README.md).
VsaPendulum = _core.VsaPendulum


def _type(v: Any) -> str:
    return type(v).__name__


@dataclass(frozen=True)
class Basis:
    """One cost basis psi_i with its weight w_i.

    Parameters
    ----------
    kind : str
        A :data:`BasisKind` name, e.g. ``"terminal_squared_error"``.
    index : int, optional
        The state, command or joint the basis acts on (-1: all commands or joints, where the
        kind allows it).
    target : float, optional
        The reference r of the squared-error bases.
    weight : float, optional
        The weight w_i.

    Raises
    ------
    TypeError
        If ``kind`` is not a str, ``index`` not an int, or ``target`` or ``weight`` not a real
        number (a bool is none of these). Their values are checked when a solve reads the cost.

    See Also
    --------
    terminal_position_error, negative_terminal_velocity, torque_squared, state_error
    """

    kind: str
    index: int = 0
    target: float = 0.0
    weight: float = 1.0

    def __post_init__(self) -> None:
        # The types when it is built; the values (a known kind, an index the plant has,
        # finite numbers, the sign rule) when a solve checks the cost against its plant.
        kind: Any = self.kind
        index: Any = self.index
        if not isinstance(kind, str):
            raise TypeError(f"Basis.kind must be a str, got {kind!r} ({_type(kind)})")
        if isinstance(index, (bool, np.bool_)) or not isinstance(index, numbers.Integral):
            raise TypeError(f"Basis.index must be an int, got {index!r} ({_type(index)})")
        for name in ("target", "weight"):
            v = getattr(self, name)
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
                raise TypeError(f"Basis.{name} must be a real number, got {v!r} ({_type(v)})")

    def core(self) -> _core.CostBasis:
        """The bound C++ ``CostBasis``.

        Raises
        ------
        ValueError
            If ``kind`` is unknown or ``target`` or ``weight`` is not finite.
        """
        try:
            kind = getattr(BasisKind, self.kind)
        except AttributeError:
            valid = list(BasisKind.__members__)
            raise ValueError(f"unknown basis kind {self.kind!r}; valid: {valid}") from None
        where = f"basis {self.kind}"
        index = _checks.integer(f"{where}: index", self.index, lo=-1, hi=10**6)
        target = _checks.real(f"{where}: target", self.target)
        weight = _checks.real(f"{where}: weight", self.weight)
        # the C++ Cost::validate rejects negative weights of squared bases and out-of-range
        # weights and targets, naming the basis
        return _core.CostBasis(kind, index, target, weight)


@dataclass(frozen=True)
class Cost:
    """A cost: the weighted sum of its bases.

    Parameters
    ----------
    bases : tuple of Basis
        The bases with their weights.
    integrate : bool, optional
        Multiply the running bases by dt (an integral over time) rather than summing them per
        step.
    """

    bases: tuple[Basis, ...]
    integrate: bool = True

    @property
    def weights(self) -> NDArray[np.float64]:
        """The weights w, shape (I,)."""
        return np.array([b.weight for b in self.bases])

    def with_weights(self, weights: ArrayLike) -> Cost:
        """The same bases with new weights (what MWAL varies).

        Parameters
        ----------
        weights : array_like
            One weight per basis.

        Returns
        -------
        Cost

        Raises
        ------
        ValueError
            If the number of weights differs from the number of bases.
        """
        w = np.asarray(weights, dtype=float).reshape(-1)
        if w.shape[0] != len(self.bases):
            raise ValueError(f"weights must have {len(self.bases)} entries, got {w.shape[0]}")
        return Cost(
            tuple(Basis(b.kind, b.index, b.target, float(x)) for b, x in zip(self.bases, w)),
            self.integrate,
        )

    @property
    def names(self) -> list[str]:
        """``kind[index]`` of each basis."""
        return [f"{b.kind}[{b.index}]" for b in self.bases]


# -- basis constructors (joint j of a plant with P joints: q_j = x[j], qdot_j = x[P + j]) ------
def terminal_position_error(target: float, joint: int = 0, weight: float = 1.0) -> Basis:
    """Terminal position error (q_j(T) - target)^2, the first term of eq. (33).

    Parameters
    ----------
    target : float
        Target position q* [rad].
    joint : int, optional
        Joint j (its position is state index j).
    weight : float, optional
        Weight w_1.

    Returns
    -------
    Basis
    """
    return Basis("terminal_squared_error", joint, target, weight)


def negative_terminal_velocity(joint: int = 0, P: int = 1, weight: float = 1.0) -> Basis:
    """Negative terminal velocity -qdot_j(T), the second term of eq. (33).

    Parameters
    ----------
    joint : int, optional
        Joint j.
    P : int, optional
        Number of joints (qdot_j is state index P + j).
    weight : float, optional
        Weight w_2.

    Returns
    -------
    Basis
    """
    return Basis("terminal_negative", P + joint, 0.0, weight)


def terminal_velocity_squared(joint: int = 0, P: int = 1, weight: float = 1.0) -> Basis:
    """Squared terminal velocity qdot_j(T)^2 (reaching tasks: arrive at rest).

    Parameters
    ----------
    joint : int, optional
        Joint j.
    P : int, optional
        Number of joints (qdot_j is state index P + j).
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("terminal_squared_error", P + joint, 0.0, weight)


def hand_terminal_error(axis: int, target: float, weight: float = 1.0) -> Basis:
    """Terminal hand position error (x_h(T)[axis] - target)^2 of an arm (docs/arm.md).

    Parameters
    ----------
    axis : int
        0 for the hand's x coordinate, 1 for y.
    target : float
        Target coordinate [m].
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("hand_terminal_squared_error", axis, target, weight)


def hand_terminal_speed(direction: float, weight: float = 1.0) -> Basis:
    """Negative terminal hand speed along a direction, -v_h(T) . (cos a, sin a).

    Parameters
    ----------
    direction : float
        Direction angle a of the hit in the plane [rad], from the x axis.
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("hand_terminal_velocity", -1, direction, weight)


def hand_running_error(axis: int, target: float, weight: float = 1.0) -> Basis:
    """Running hand position error, the integral of (x_h(t)[axis] - target)^2.

    With the axis normal to a straight reach it penalises the lateral deviation.

    Parameters
    ----------
    axis : int
        0 for the hand's x coordinate, 1 for y.
    target : float
        Reference coordinate [m].
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("hand_running_squared_error", axis, target, weight)


def torque_squared(joint: int = -1, weight: float = 1.0) -> Basis:
    """Effort, the integral of tau_j^2 along the trajectory: the third term of eq. (33).

    Parameters
    ----------
    joint : int, optional
        Joint j; -1 sums over the joints.
    weight : float, optional
        Weight w_3.

    Returns
    -------
    Basis
    """
    return Basis("torque_squared", joint, 0.0, weight)


def command_squared(command: int = -1, target: float = 0.0, weight: float = 1.0) -> Basis:
    """Command effort, the integral of (u_k - target)^2.

    Parameters
    ----------
    command : int, optional
        Command k; -1 sums over the commands.
    target : float, optional
        Reference command.
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("command_squared", command, target, weight)


def command_rate_squared(command: int = -1, weight: float = 1.0) -> Basis:
    """Command rate, the integral of ((u_k(t) - u_k(t - dt)) / dt)^2.

    With such a basis the solver carries u_{t-1} in its state; the rate at t = 0 uses
    ``u_previous`` of :func:`solve` when given.

    Parameters
    ----------
    command : int, optional
        Command k; -1 sums over the commands.
    weight : float, optional
        Weight.

    Returns
    -------
    Basis
    """
    return Basis("command_rate_squared", command, 0.0, weight)


def state_error(
    index: int, target: float = 0.0, weight: float = 1.0, terminal: bool = False
) -> Basis:
    """Squared state error (x_i - target)^2, along the trajectory or at its end.

    Parameters
    ----------
    index : int
        State index i.
    target : float, optional
        Reference value.
    weight : float, optional
        Weight.
    terminal : bool, optional
        A terminal basis on x_N instead of a running one.

    Returns
    -------
    Basis
    """
    return Basis(
        "terminal_squared_error" if terminal else "running_squared_error", index, target, weight
    )


def hitting_cost(
    weights: ArrayLike = (0.9970, 0.0025, 0.0005), q_target: float = float(np.deg2rad(30))
) -> Cost:
    """The cost of the hitting task, eq. (33).

    J = w1 (q(T) - q*)^2 - w2 qdot(T) + w3 (integral of tau^2 dt), for a one-joint plant.

    Parameters
    ----------
    weights : array_like, optional
        (w1, w2, w3); default the paper's (0.9970, 0.0025, 0.0005).
    q_target : float, optional
        Target position q* [rad]; default 30 deg.

    Returns
    -------
    Cost

    Raises
    ------
    ValueError
        If ``weights`` does not have three entries.
    """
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
    """The benchmark cost of the VSA pendulum (``bench/ilqg.cpp``).

    Per step (not integrated): (q - 1)^2 + 0.1 qdot^2 + 0.01 (u1^2 + u2^2); terminal:
    100 (q - 1)^2 + 10 qdot^2.

    Returns
    -------
    Cost
    """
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
    """Signal-dependent control noise for ILQG (Li and Todorov).

    The executed command is u + diag(additive + multiplicative * u) eps with eps ~ N(0, I).

    Parameters
    ----------
    additive : float or array_like, optional
        Additive standard deviation, one value or one per command.
    multiplicative : float or array_like, optional
        Standard deviation proportional to the command, one value or one per command.
    """

    additive: ArrayLike = 0.0
    multiplicative: ArrayLike = 0.0


#: Most steps N = horizon / dt of one problem (the C++ bound).
MAX_HORIZON_STEPS = 1_000_000


def _steps(horizon: float, dt: float) -> int:
    dt = _checks.real("dt (time step [s])", dt, lo=0.0, lo_open=True, hi=10.0)
    horizon = _checks.real("horizon [s]", horizon, lo=0.0, lo_open=True)
    if horizon / dt > MAX_HORIZON_STEPS:
        raise ValueError(
            f"horizon = {horizon!r} s at dt = {dt!r} s is {horizon / dt:.3g} steps; at most "
            f"{MAX_HORIZON_STEPS} are allowed"
        )
    n = round(horizon / dt)
    if n < 1 or abs(n * dt - horizon) > 1e-9 * max(1.0, horizon):
        raise ValueError(f"horizon = {horizon!r} s must be a whole number of steps dt = {dt!r} s")
    return n


def _model(
    plant: Plant | VsaPendulum, servo: bool, servo_alpha: float, force_field: Any = None
) -> tuple[Any, int, int, int]:
    """(C++ model, NX, NU, P)."""
    if isinstance(plant, _core.VsaPendulum):
        if force_field is not None:
            raise ValueError("force_field needs an arm plant, not the VSA pendulum")
        return plant, 2, 2, 1
    if not isinstance(plant, Plant):
        raise TypeError(
            f"plant must be an impedance_transfer.plants.Plant or ilqg.VsaPendulum, got {type(plant)!r}"
        )
    if servo and plant.has_hand:
        raise ValueError(
            f"servo=True: ILQG with servo lag is available for the one-joint robots, not for "
            f"the arm {type(plant).__name__} (ILQG on an arm runs on its joint dynamics)"
        )
    dyn = plant.dynamics(servo=servo, servo_alpha=servo_alpha, force_field=force_field)
    return dyn, int(dyn.NX), int(dyn.NU), plant.P


def _problem(
    cost: Cost,
    n: int,
    dt: float,
    settings: IlqgSettings | None,
    noise: Noise | None,
    u_previous: ArrayLike | None,
) -> _core.IlqgProblemSpec:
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
        if not isinstance(noise, Noise):
            raise TypeError(f"noise must be an ilqg.Noise, got {type(noise).__name__}")
        for name in ("additive", "multiplicative"):
            v = _checks.real_array(f"noise.{name}", getattr(noise, name), ndim=(0, 1))
            if np.any(v < 0):
                raise ValueError(f"noise.{name} must be >= 0 (standard deviations), got {v}")
            setattr(a, f"noise_{name}", np.atleast_1d(v))
    if u_previous is not None:
        a.u_previous = np.atleast_1d(_checks.real_array("u_previous", u_previous, ndim=(0, 1)))
    return a


def solve_batch(
    plant: Plant | VsaPendulum,
    X0: ArrayLike,
    cost: Cost,
    horizon: float = 0.18,
    dt: float = 0.01,
    method: str = "rk4",
    u_init: ArrayLike | None = None,
    settings: IlqgSettings | None = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: Noise | None = None,
    u_previous: ArrayLike | None = None,
    threads: int = 0,
    force_field: Any = None,
) -> list[IlqgResult]:
    """Solve one problem per start state, in parallel C++ threads.

    The results are identical to serial :func:`solve` calls.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant or VsaPendulum
        The model (for the pendulum its own dt and explicit Euler are used).
    X0 : array_like
        Start states, shape ``(B, NX)``.
    cost : Cost
        The cost.
    horizon, dt, method, settings, servo, servo_alpha, noise, u_previous
        As for :func:`solve`.
    u_init : array_like, optional
        Warm start: ``(NU,)`` held over the horizon, ``(N, NU)`` shared by all problems, or
        ``(B, N, NU)`` one per start state; default: the box midpoint.
    threads : int, optional
        Number of C++ threads in [0, 1024]; 0 (default) uses all cores. With fewer start
        states than threads, the rest go to each solve's gradient of
        ``minimise_expected_cost``.
    force_field : HandForceField, optional
        As for :func:`solve`.

    Returns
    -------
    list of IlqgResult
        One result per start state, in order.

    Raises
    ------
    TypeError
        If ``plant``, ``cost`` or ``settings`` has the wrong type, or ``threads`` is not an
        integer.
    ValueError
        If the horizon is not a whole number of positive steps, ``threads`` is outside
        [0, 1024], or an input is misshapen or not finite.
    """
    model, NX, NU, _ = _model(plant, servo, servo_alpha, force_field)
    if isinstance(model, _core.VsaPendulum):
        dt = model.dt
        method = "euler"
    n = _steps(horizon, dt)
    threads = _checks.threads(threads)
    warm: list[NDArray[np.float64]] = []
    if u_init is not None:
        U = _checks.real_array("u_init", u_init, ndim=(1, 2, 3))
        if U.ndim == 1:
            U = np.broadcast_to(U, (n, U.shape[0]))
        warm = list(U) if U.ndim == 3 else [U]
    spec = _problem(cost, n, dt, settings, noise, u_previous)
    return _core.ilqg_solve(model, X0, spec, warm, integrator(method), int(threads))


def solve(
    plant: Plant | VsaPendulum,
    x0: ArrayLike,
    cost: Cost,
    horizon: float = 0.18,
    dt: float = 0.01,
    method: str = "rk4",
    u_init: ArrayLike | None = None,
    settings: IlqgSettings | None = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: Noise | None = None,
    u_previous: ArrayLike | None = None,
    force_field: Any = None,
    threads: int = 1,
) -> IlqgResult:
    """Solve one ILQG problem from a start state.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant or VsaPendulum
        The model.
    x0 : array_like
        Start state, shape ``(NX,)``: (q, qdot), or (q, qdot, theta, thetadot) with ``servo``.
    cost : Cost
        The cost.
    horizon : float, optional
        Duration [s]; default 0.18 s (the hitting task).
    dt : float, optional
        Time step [s]; N = horizon / dt must be a whole number of steps.
    method : {'rk4', 'euler'}, optional
        Integrator of the discrete dynamics.
    u_init : array_like, optional
        Warm start, ``(N, NU)`` or ``(NU,)`` held; default: the box midpoint.
    settings : IlqgSettings, optional
        Tolerances, regularisation, line search, mode; default ``IlqgSettings()`` (the mode
        by rule, see the module docstring).
    servo : bool, optional
        Include the servo lag (x then has 2 P + 2 S entries); for the one-joint robots (ILQG
        on an arm runs on its joint dynamics).
    servo_alpha : float, optional
        Servo bandwidth alpha [1/s].
    noise : Noise, optional
        Control-multiplicative noise (ILQG proper); default: none (iLQG/DDP on the
        deterministic model).
    u_previous : array_like, optional
        u_{-1} for command-rate costs; default: the rate is counted from t = 1.
    force_field : HandForceField, optional
        A hand force field on an arm plant (e.g. :func:`impedance_transfer.arm.divergent_field`).
    threads : int, optional
        C++ threads for the gradient of ``settings.minimise_expected_cost`` with noise (2 N NU
        perturbed backward passes), in [0, 1024]; 0 uses all cores. The result does not depend
        on it.

    Returns
    -------
    IlqgResult
        States (N + 1, NX), controls (N, NU), feedback gains, per-basis values ``psi``,
        ``cost``, ``status`` and iteration counts.

    Raises
    ------
    TypeError
        If ``plant``, ``cost`` or ``settings`` has the wrong type, or ``threads`` is not an
        integer.
    ValueError
        If ``x0`` is not one state, the horizon is not a whole number of positive steps,
        ``threads`` is outside [0, 1024], or an input is misshapen or not finite.

    See Also
    --------
    solve_batch : many start states at once.
    """
    x = _checks.real_array("x0", x0, finite=False)
    if x.ndim != 1:
        raise ValueError(f"x0 must be one state (NX,), got shape {x.shape}; see solve_batch")
    return solve_batch(
        plant,
        x,
        cost,
        horizon,
        dt,
        method,
        u_init,
        settings,
        servo,
        servo_alpha,
        noise,
        u_previous,
        threads=threads,
        force_field=force_field,
    )[0]
