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
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, ilqg
from .pipeline.task import Task, solve_by_weights
from .plants import Plant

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

#: Upper bound of a task's steps horizon / dt (the ILQG horizon bound).
MAX_STEPS = 10**6

#: The three bases of eq. (33), in order.
BASIS_NAMES = ("accuracy (q(T)-q*)^2", "speed -qdot(T)", "effort int tau^2 dt")


@dataclass(frozen=True)
class HittingTask(Task):
    """The hitting task of Sec. IV-A: cost (33) with its weights, target and horizon.

    Parameters
    ----------
    weights : tuple of float, optional
        w = (w1, w2, w3) of eq. (33) (the paper: (0.9970, 0.0025, 0.0005)).
    q_target : float, optional
        q* [rad] (30 deg).
    horizon : float, optional
        T [s] (0.18).
    dt : float, optional
        Time step [s] (``docs/models.md``: 0.01; the paper does not give it).
    method : {'rk4', 'euler'}, optional
        The integrator.

    Raises
    ------
    TypeError
        If a field is not a real number (the weights: not 3 real numbers).
    ValueError
        If the weights are not 3 finite values, q_target is not finite (or beyond 10^6 rad),
        dt is not in (0, 10] s, the horizon is not positive, not a whole number of steps or
        more than :data:`MAX_STEPS` steps, or the method is unknown.
    """

    weights: tuple[float, float, float] = (0.9970, 0.0025, 0.0005)
    q_target: float = float(np.deg2rad(30.0))
    horizon: float = 0.18
    dt: float = 0.01
    method: str = "rk4"

    def __post_init__(self) -> None:
        _checks.field_types(self)
        if isinstance(self.weights, str):
            raise TypeError(f"weights must be 3 finite values (eq. 33), got {self.weights!r}")
        w = _checks.real_array("weights", self.weights, ndim=(1,))
        if w.shape != (3,):
            raise ValueError(f"weights must be 3 finite values (eq. 33), got {self.weights!r}")
        _checks.real("q_target", self.q_target, lo=-1e6, hi=1e6)
        dt = _checks.real("dt", self.dt, lo=0.0, lo_open=True, hi=10.0)
        horizon = _checks.real("horizon", self.horizon, lo=0.0, lo_open=True)
        n = horizon / dt
        if n > MAX_STEPS:
            raise ValueError(
                f"horizon = {self.horizon!r} s holds {n:.3g} steps of dt = {self.dt!r} s, above "
                f"the bound {MAX_STEPS:.0e}"
            )
        if round(n) < 1 or abs(n - round(n)) > 1e-9 * max(1.0, n):
            raise ValueError(
                f"horizon = {self.horizon!r} s must be a positive whole number of steps of "
                f"dt = {self.dt!r} s"
            )
        if not isinstance(self.method, str) or self.method not in ("rk4", "euler"):
            raise ValueError(f"method must be 'rk4' or 'euler', got {self.method!r}")

    @property
    def steps(self) -> int:
        """N = T / dt, the number of steps."""
        return round(self.horizon / self.dt)

    def with_weights(self, weights: ArrayLike) -> HittingTask:
        """The same task with other weights.

        Parameters
        ----------
        weights : array_like
            (w1, w2, w3).

        Returns
        -------
        HittingTask

        Raises
        ------
        ValueError
            If ``weights`` is not 3 finite values.
        """
        w = tuple(float(v) for v in _checks.real_array("weights", weights).reshape(-1))
        if len(w) != 3:
            raise ValueError(f"weights must be 3 finite values (eq. 33), got {w!r}")
        return replace(self, weights=(w[0], w[1], w[2]))

    # -- the pipeline's Task interface (pipeline/task.py) ----------------------------------
    name = "wrist_hitting"
    noise = 0.0  # the deterministic planner of Sec. IV-A
    #: Start angles of the demonstrations and evaluations [deg] (Sec. IV-A: U[-20, 0]).
    start_deg = (-20.0, 0.0)

    def cost(self) -> ilqg.Cost:
        """Eq. (33) with the task's weights and target (``ilqg.hitting_cost``)."""
        return ilqg.hitting_cost(self.weights, self.q_target)

    def start_states(self, plant: Plant, rng: np.random.Generator, n: int) -> NDArray[np.float64]:
        """q(0) ~ U[-20, 0] deg at rest (Sec. IV-A), shape ``(n, 2)``."""
        n = _checks.integer("n (start states)", n, lo=0, hi=10**6)
        q = np.deg2rad(rng.uniform(self.start_deg[0], self.start_deg[1], n))
        return np.column_stack([q, np.zeros(n)])

    def simulate(self, plant: Plant, x0: ArrayLike, U: ArrayLike) -> NDArray[np.float64]:
        """``plant.simulate`` with the task's step and integrator."""
        return np.asarray(plant.simulate(np.asarray(x0, dtype=float), U, self.dt, self.method))

    def values(self, plant: Plant, X: ArrayLike, U: ArrayLike) -> NDArray[np.float64]:
        """:func:`hitting_values`."""
        return hitting_values(plant, X, U, self)

    def solve(
        self,
        plant: Plant,
        X0: ArrayLike,
        weights: ArrayLike,
        *,
        settings: ilqg.IlqgSettings | None = None,
        u_init: ArrayLike | None = None,
        noise: float | None = None,
        threads: int = 0,
    ) -> list[ilqg.IlqgResult]:
        """:func:`solve_hitting`'s ILQG results (the noise level m as ``Task.noise_model``)."""
        return list(
            solve_hitting(
                plant,
                X0,
                weights,
                self,
                u_init=u_init,
                settings=settings,
                noise=self.noise_model(plant, noise),
                threads=threads,
                **self.servo_options(),
            ).results
        )

    def servo_options(self) -> dict[str, Any]:
        """The servo keywords of the solve and the dynamics (none: joint dynamics)."""
        return {}


def hitting_values(
    plant: Plant, states: ArrayLike, controls: ArrayLike, task: HittingTask
) -> NDArray[np.float64]:
    """Per-basis values psi = ((q_N - q*)^2, -qdot_N, dt sum_t tau(x_t, u_t)^2) (eq. 33).

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The plant whose torque enters the effort basis.
    states : array_like
        States x = (q, qdot, ...), shape ``(N, T + 1, NX)`` or ``(T + 1, NX)``.
    controls : array_like
        Commands, shape ``(N, T, S)`` or ``(T, S)``.
    task : HittingTask
        Target, time step and number of steps.

    Returns
    -------
    numpy.ndarray
        psi, shape ``(N, 3)``, or ``(3,)`` for a single trajectory.

    Raises
    ------
    TypeError
        If ``plant`` is not a Plant, ``task`` not a HittingTask, or the states or controls
        do not hold real numbers.
    ValueError
        If the shapes disagree with each other, with the task's steps or with the plant, a
        value is not finite, or the states are so large that a basis overflows (a
        non-finite torque or square).
    """
    if not isinstance(plant, Plant):
        raise TypeError(f"plant must be an impedance_transfer.plants.Plant, got {plant!r}")
    if not isinstance(task, HittingTask):
        raise TypeError(f"task must be a HittingTask, got {task!r}")
    X = _checks.real_array("states", states)
    U = _checks.real_array("controls", controls)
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
    try:
        tau = np.asarray(plant.torque(q, qd, U.reshape(-1, plant.S))).reshape(n, -1)
    except ValueError as e:
        raise ValueError(f"states and controls: no finite torque ({e})") from None
    with np.errstate(over="ignore", invalid="ignore"):
        psi = _psi(X[:, -1, :P], X[:, -1, P : 2 * P], tau, task.dt, task.q_target)
    if not np.all(np.isfinite(psi)):
        k, j = (int(v) for v in np.argwhere(~np.isfinite(psi))[0])
        raise ValueError(
            f"states of trajectory {k} are so large that basis {j} ({BASIS_NAMES[j]}) of "
            "eq. (33) overflows the float range"
        )
    return psi[0] if single else psi


def _psi(
    q_T: NDArray[np.float64],
    qdot_T: NDArray[np.float64],
    tau: NDArray[np.float64],
    dt: float,
    q_target: float,
) -> NDArray[np.float64]:
    """Eq. (33) bases (B, 3) from terminal q, qdot (B, P) and torques tau (B, T * P)."""
    return np.stack(
        [
            np.sum((q_T - q_target) ** 2, axis=1),
            -np.sum(qdot_T, axis=1),
            dt * np.sum(tau**2, axis=1),
        ],
        axis=1,
    )


def eq33_cost(psi: ArrayLike, weights: ArrayLike) -> NDArray[np.float64]:
    """J = w' psi (eqs. 21, 33).

    Parameters
    ----------
    psi : array_like
        Per-basis values, shape ``(..., 3)``.
    weights : array_like
        (w1, w2, w3).

    Returns
    -------
    numpy.ndarray
        J, shape ``(...)`` (0-d for a single psi).
    """
    return np.asarray(psi, dtype=float) @ np.asarray(weights, dtype=float)


def _dyn(plant: Plant, dynamics: Any) -> Any:
    return plant.dynamics() if dynamics is None else dynamics


def actuator_torque(
    plant: Plant, X: ArrayLike, U: ArrayLike, dynamics: Any = None
) -> NDArray[np.float64]:
    """The actuator torque tau(x_t, u_t) of joint 0 for t = 0..N-1.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The plant.
    X : array_like
        States, shape ``(N + 1, NX)`` or ``(N, NX)``.
    U : array_like
        Commands, shape ``(N, S)``.
    dynamics : object, optional
        The plant's dynamics (``plant.dynamics(...)``) to evaluate, e.g. with servo lag;
        default ``plant.dynamics()``.

    Returns
    -------
    numpy.ndarray
        tau [N m], shape ``(N,)``.
    """
    d = _dyn(plant, dynamics)
    U = np.ascontiguousarray(U, dtype=float)
    X = np.ascontiguousarray(np.asarray(X, dtype=float)[: U.shape[0]])
    return d.actuator_torque(X, U)[:, 0]


def hitting_psi(
    plant: Plant, X: ArrayLike, U: ArrayLike, dt: float, q_target: float, dynamics: Any = None
) -> NDArray[np.float64]:
    """psi of eq. 33 for one trajectory, with the actuator torque of ``dynamics``.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The plant.
    X : array_like
        States x = (q, qdot, ...), shape ``(N + 1, NX)``.
    U : array_like
        Commands, shape ``(N, S)``.
    dt : float
        Time step [s].
    q_target : float
        q* [rad].
    dynamics : object, optional
        As for :func:`actuator_torque`.

    Returns
    -------
    numpy.ndarray
        psi, shape ``(3,)``.

    Raises
    ------
    ValueError
        If ``X`` is not ``(N + 1, NX)`` for ``U`` of shape ``(N, S)``.
    """
    X = np.asarray(X, dtype=float)
    U = np.asarray(U, dtype=float)
    if X.ndim != 2 or U.ndim != 2 or X.shape[0] != U.shape[0] + 1:
        raise ValueError(f"X must be (N+1, NX) and U (N, S), got {X.shape} and {U.shape}")
    tau = actuator_torque(plant, X, U, dynamics)
    return _psi(X[-1:, :1], X[-1:, 1:2], tau.reshape(1, -1), dt, q_target)[0]


@dataclass(frozen=True)
class ImpactMetrics:
    """How a hit went (:func:`impact_metrics`).

    Parameters
    ----------
    q_T, qdot_T : float
        Terminal angle [rad] and velocity [rad/s].
    miss : float
        The distance of q(T) from q* [rad].
    crossing_time, crossing_velocity : float or None
        Time [s] and velocity [rad/s] of the first crossing of q*; None when q never reaches
        q*.
    peak_velocity : float
        The largest velocity [rad/s].
    reach_tol : float, optional
        How close to q* [rad] an end without a crossing counts as reaching it.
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
        """The velocity [rad/s] at which the paddle meets the ball: at the first crossing of
        q*, or at T when it ends within ``reach_tol`` of q* without crossing; 0 when it never
        gets there (a miss)."""
        if self.crossing_velocity is not None:
            return self.crossing_velocity
        return self.qdot_T if self.miss <= self.reach_tol else 0.0

    def as_dict(self) -> dict[str, Any]:
        """The metrics as a JSON-ready dict (angles in deg)."""
        return {
            "q_T_deg": math.degrees(self.q_T),
            "qdot_T": self.qdot_T,
            "miss_deg": math.degrees(self.miss),
            "crossing_time": self.crossing_time,
            "crossing_velocity": self.crossing_velocity,
            "peak_velocity": self.peak_velocity,
            "impact_velocity": self.impact_velocity,
        }


def impact_metrics(t: ArrayLike, X: ArrayLike, q_target: float) -> ImpactMetrics:
    """Impact metrics of a trajectory.

    Parameters
    ----------
    t : array_like
        Times [s], shape ``(N + 1,)``.
    X : array_like
        States (q, qdot, ...), shape ``(N + 1, NX)``.
    q_target : float
        q* [rad].

    Returns
    -------
    ImpactMetrics

    Raises
    ------
    TypeError
        If an input is not real.
    ValueError
        If an input is not finite, or t and X are not one trajectory of N + 1 >= 1 samples.
    """
    t = _checks.real_array("t", t, ndim=(1,))
    X = _checks.real_array("X", X, ndim=(2,))
    q_target = _checks.real("q_target", q_target)
    if X.shape[0] < 1 or X.shape[1] < 2 or t.shape[0] != X.shape[0]:
        raise ValueError(
            f"impact_metrics needs a trajectory of N >= 1 samples: t (N,) and X (N, >= 2) "
            f"with columns (q, qdot), got t {t.shape} and X {X.shape}"
        )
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
    """ILQG optima of eq. 33 from B start states (:func:`solve_hitting`).

    Parameters
    ----------
    states : numpy.ndarray
        Shape ``(B, T + 1, NX)``.
    controls : numpy.ndarray
        Shape ``(B, T, S)``.
    psi : numpy.ndarray
        ILQG's own per-basis values, shape ``(B, 3)`` (equal to :func:`hitting_values`).
    cost : numpy.ndarray
        psi . w under each row's weights, shape ``(B,)``.
    ok : numpy.ndarray
        Whether each solve converged, shape ``(B,)``.
    status : list of str
        The ``ilqg.IlqgStatus`` name of each solve.
    iterations : numpy.ndarray
        ILQG iterations of each solve, shape ``(B,)``.
    solve_time_s : float
        Wall time of the whole solve [s].
    results : list of IlqgResult
        The per-start results (feedback gains, history, the closed-loop policy).
    """

    states: NDArray[np.float64]
    controls: NDArray[np.float64]
    psi: NDArray[np.float64]
    cost: NDArray[np.float64]
    ok: NDArray[np.bool_]
    status: list[str]
    iterations: NDArray[np.int_]
    solve_time_s: float
    results: list[ilqg.IlqgResult]


def solve_hitting(
    plant: Plant,
    X0: ArrayLike,
    weights: ArrayLike,
    task: HittingTask,
    *,
    u_init: ArrayLike | None = None,
    settings: ilqg.IlqgSettings | None = None,
    servo: bool = False,
    servo_alpha: float = 25.0,
    noise: ilqg.Noise | None = None,
    threads: int = 0,
) -> HittingSolution:
    """ILQG on ``plant`` for cost (33) of ``task``, from each start state with its weights.

    The solve is ``ilqg.solve_batch`` with the cost ``ilqg.hitting_cost`` and the task's
    target, horizon, dt and integrator. Rows with equal weights share one batched call;
    distinct weight vectors (per-demonstration MWAL) are solved in parallel threads. Results
    equal serial solves.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The model.
    X0 : array_like
        Start states, shape ``(B, NX)`` (with ``servo``, x = (q, qdot, theta, thetadot)).
    weights : array_like
        (w1, w2, w3), shape ``(3,)`` shared or ``(B, 3)`` per start.
    task : HittingTask
        Target, horizon, time step and integrator.
    u_init : array_like, optional
        One warm start per start, shape ``(B, T, S)`` (e.g. the previous MWAL iteration's
        controls); default: the box midpoint.
    settings : IlqgSettings, optional
        Default: its defaults (second-order DDP).
    servo : bool, optional
        Include the motors' servo lag (``docs/models.md``).
    servo_alpha : float, optional
        Servo bandwidth alpha [1/s].
    noise : Noise, optional
        Control-multiplicative noise the plan accounts for.
    threads : int, optional
        As for ``ilqg.solve_batch``.

    Returns
    -------
    HittingSolution

    Raises
    ------
    ValueError
        If ``weights`` or ``u_init`` has the wrong shape, a weight is not finite, or ILQG
        rejects an input.
    """
    threads = _checks.threads(threads)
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

    def solve_rows(rows: NDArray[np.int_], w: NDArray[np.float64], th: int) -> list[Any]:
        return ilqg.solve_batch(
            plant,
            X[rows],
            base.with_weights(w),
            horizon=task.horizon,
            dt=task.dt,
            method=task.method,
            u_init=None if U0 is None else U0[rows],
            settings=settings,
            servo=servo,
            servo_alpha=servo_alpha,
            noise=noise,
            threads=th,
        )

    res = solve_by_weights(W, solve_rows, threads)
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
