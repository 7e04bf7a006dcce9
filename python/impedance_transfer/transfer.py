"""The three transfer routes of Fig. 2 (Sec. III, IV-A) and the hitting task's cost (eq. 33).

- direct: expert commands normalised by the expert's command box, mapped onto the robot's box,
  fed to the robot open loop (``e_u_hat == l_u_hat``; only meaningful for a biomimetic robot,
  the paper applies it to the Edinburgh SEA only).
- feature-based: the expert's equilibrium q0(u) and stiffness k(u) (eqs. 31-32), normalised by
  the expert's admissible feature ranges and mapped onto the robot's
  (``plants.FeatureRanges.map_from``), tracked on the simulated robot by the eq. (18) tracker.
- inverse optimal: the weights learnt by MWAL on the expert, then ILQG on the robot with the
  corresponding bases ((q(T) - q*)^2, -qdot(T), int tau^2 dt of the robot's own torque).

Every route returns a :class:`RobotTrajectory` (states, commands, q0, k, torque, and the
trajectory's per-basis values and true-cost score), so they are scored and plotted alike.

Discretisation (shared with ILQG so scores and MWAL values are comparable): N = T / dt steps,
commands held over each step, states integrated by ``task.method`` (RK4 by default), terminal
bases at x_N, and the running basis as the left Riemann sum dt * sum_{t<N} tau(x_t, u_t)^2.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .plants import Plant

__all__ = [
    "FeatureTransferSettings",
    "HittingTask",
    "RobotTrajectory",
    "direct_transfer",
    "feature_transfer",
    "hitting_cost",
    "hitting_values",
    "inverse_optimal_transfer",
    "map_commands",
    "solve_hitting",
    "trajectory_from_commands",
]

#: The three bases of eq. (33), in order.
BASIS_NAMES = ("(q(T) - q*)^2", "-qdot(T)", "int tau^2 dt")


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
    plant: Plant, states: np.ndarray, controls: np.ndarray, task: HittingTask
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
    n, T = U.shape[:2]
    P = plant.P
    q = X[:, :-1, :P].reshape(-1, P)
    qd = X[:, :-1, P : 2 * P].reshape(-1, P)
    tau = np.asarray(plant.torque(q, qd, U.reshape(-1, plant.S))).reshape(n, T, -1)
    psi = np.stack(
        [
            np.sum((X[:, -1, :P] - task.q_target) ** 2, axis=1),
            -np.sum(X[:, -1, P : 2 * P], axis=1),
            task.dt * np.sum(tau**2, axis=(1, 2)),
        ],
        axis=1,
    )
    return psi[0] if single else psi


def hitting_cost(psi: np.ndarray, weights: Any) -> np.ndarray:
    """J = w' psi (eq. 21/33) for values psi (..., 3)."""
    return np.asarray(psi, dtype=float) @ np.asarray(weights, dtype=float)


# ---------------------------------------------------------------------------------------------
# One result type for every route
# ---------------------------------------------------------------------------------------------


@dataclass
class RobotTrajectory:
    """A trajectory of a plant over the task horizon, and its score.

    states (T+1, NX) with x = (q, qdot); controls (T, S) held over each step; q0, k (T,)
    equilibrium and stiffness of each command (eqs. 14-15); torque (T,) tau(x_t, u_t);
    psi (3,) the eq. (33) bases; cost the true expert cost w_true' psi; t (T+1,) times [s];
    route and plant names; ok whether the producing solver/tracker reported success;
    info: route-specific extras (solver status, iterations, tracker flags, ...).
    """

    route: str
    plant: str
    t: np.ndarray
    states: np.ndarray
    controls: np.ndarray
    q0: np.ndarray
    k: np.ndarray
    torque: np.ndarray
    psi: np.ndarray
    cost: float
    ok: bool = True
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def q(self) -> np.ndarray:
        return self.states[:, 0]

    @property
    def qdot(self) -> np.ndarray:
        return self.states[:, 1]

    @property
    def terminal_error(self) -> float:
        """q(T) - q* [rad] (needs the task's q*; stored in info by the routes)."""
        return float(self.states[-1, 0] - self.info["q_target"])


def trajectory_from_commands(
    plant: Plant,
    x0: Any,
    controls: Any,
    task: HittingTask,
    route: str,
    name: str,
    states: np.ndarray | None = None,
    ok: bool = True,
    info: dict[str, Any] | None = None,
) -> RobotTrajectory:
    """Simulate (unless ``states`` is given) and score a command sequence on ``plant``."""
    U = np.asarray(controls, dtype=float)
    if U.shape != (task.steps, plant.S):
        raise ValueError(f"controls must have shape {(task.steps, plant.S)}, got {U.shape}")
    plant.check_commands(U, "controls")
    if states is None:
        X = plant.simulate(np.asarray(x0, dtype=float), U, task.dt, task.method)
    else:
        X = np.asarray(states, dtype=float)
    imp = plant.impedance(U)
    q = X[:-1, : plant.P]
    qd = X[:-1, plant.P : 2 * plant.P]
    tau = np.asarray(plant.torque(q, qd, U)).reshape(task.steps)
    psi = hitting_values(plant, X, U, task)
    inf = {"q_target": task.q_target}
    inf.update(info or {})
    return RobotTrajectory(
        route=route,
        plant=name,
        t=task.dt * np.arange(task.steps + 1),
        states=X,
        controls=U,
        q0=np.asarray(imp.q0).reshape(task.steps),
        k=np.asarray(imp.K).reshape(task.steps),
        torque=tau,
        psi=psi,
        cost=float(hitting_cost(psi, task.weights)),
        ok=bool(ok),
        info=inf,
    )


# ---------------------------------------------------------------------------------------------
# Forward optimal control on a plant (ILQG), the expert's and the inverse-optimal route's solver
# ---------------------------------------------------------------------------------------------


def solve_hitting(
    plant: Plant,
    X0: Any,
    weights: Any,
    task: HittingTask,
    u_init: np.ndarray | None = None,
    settings: Any = None,
) -> dict[str, np.ndarray]:
    """ILQG on ``plant`` for cost (33) with per-start weights, from each start state.

    X0 (N, NX); weights (3,) shared or (N, 3) per start; u_init (N, T, S) warm start or None.
    Returns states (N, T+1, NX), controls (N, T, S), psi (N, 3), cost (N,) under the given
    weights, ok (N,) (ILQG converged), iterations (N,), status (N,) names.
    """
    from . import ilqg

    X0 = np.atleast_2d(np.asarray(X0, dtype=float))
    W = np.asarray(weights, dtype=float)
    W = np.broadcast_to(W, (X0.shape[0], 3)) if W.ndim == 1 else W
    if W.shape != (X0.shape[0], 3):
        raise ValueError(f"weights must have shape (3,) or ({X0.shape[0]}, 3), got {W.shape}")
    return ilqg_hitting_batch(ilqg, plant, X0, W, task, u_init, settings)


def ilqg_hitting_batch(
    ilqg: Any,
    plant: Plant,
    X0: np.ndarray,
    W: np.ndarray,
    task: HittingTask,
    u_init: np.ndarray | None,
    settings: Any,
) -> dict[str, np.ndarray]:
    """Adapter onto the ILQG module's batch solver (one call per distinct weight vector)."""
    n, T = X0.shape[0], task.steps
    out_X = np.empty((n, T + 1, X0.shape[1]))
    out_U = np.empty((n, T, plant.S))
    ok = np.zeros(n, dtype=bool)
    iters = np.zeros(n, dtype=int)
    status: list[str] = [""] * n
    uniq, inverse = np.unique(W, axis=0, return_inverse=True)
    inverse = np.asarray(inverse).reshape(-1)
    for g, w in enumerate(uniq):
        rows = np.flatnonzero(inverse == g)
        cost = ilqg.hitting_cost(weights=tuple(float(v) for v in w), q_target=task.q_target)
        res = ilqg.solve_batch(
            plant,
            X0[rows],
            cost,
            horizon=task.horizon,
            dt=task.dt,
            method=task.method,
            u_init=None if u_init is None else np.ascontiguousarray(u_init[rows]),
            settings=settings,
        )
        for i, r in zip(rows, res):
            out_X[i] = r.states
            out_U[i] = r.controls
            name = getattr(r.status, "name", str(r.status))
            status[i] = name
            ok[i] = name in ("converged",)
            iters[i] = int(r.iterations)
    psi = hitting_values(plant, out_X, out_U, task)
    return {
        "states": out_X,
        "controls": out_U,
        "psi": psi,
        "cost": np.einsum("ni,ni->n", psi, W),
        "ok": ok,
        "iterations": iters,
        "status": np.array(status),
    }


# ---------------------------------------------------------------------------------------------
# The routes
# ---------------------------------------------------------------------------------------------


def map_commands(expert: Plant, robot: Plant, u_expert: Any) -> np.ndarray:
    """e_u_hat == l_u_hat: normalise by the expert's box, de-normalise by the robot's."""
    if expert.S != robot.S:
        raise ValueError(
            f"direct transfer needs as many commands on both plants: {type(expert).__name__} "
            f"has {expert.S}, {type(robot).__name__} has {robot.S}"
        )
    U = np.asarray(u_expert, dtype=float)
    elo, ehi = expert.command_bounds
    rlo, rhi = robot.command_bounds
    return rlo + (U - elo) / (ehi - elo) * (rhi - rlo)


def direct_transfer(
    expert: Plant,
    robot: Plant,
    expert_controls: Any,
    x0: Any,
    task: HittingTask,
    name: str,
) -> RobotTrajectory:
    """Direct imitation: the renormalised expert command sequence, open loop on the robot."""
    U = map_commands(expert, robot, expert_controls)
    return trajectory_from_commands(robot, x0, U, task, "direct", name)


@dataclass(frozen=True)
class FeatureTransferSettings:
    """Tracker use in the feature route.

    substeps: tracker periods per task step (the tracker runs at dt / substeps; the robot's
        command for step t is the tracker's command at the end of that step's block, which
        tracks the expert's features of step t). gain: kappa_p * (tracker period), 1 = one
        full Gauss-Newton correction per period. settle_periods: tracker periods spent from
        the box centre on the first target before the movement starts (the robot is
        pre-positioned at the expert's initial impedance, as it would be in teleoperation).
    """

    substeps: int = 5
    gain: float = 0.5
    settle_periods: int = 200

    def __post_init__(self) -> None:
        if int(self.substeps) != self.substeps or self.substeps < 1:
            raise ValueError(f"substeps must be a positive integer, got {self.substeps!r}")
        if not (np.isfinite(self.gain) and 0 < self.gain <= 1):
            raise ValueError(f"gain must be in (0, 1], got {self.gain!r}")
        if int(self.settle_periods) != self.settle_periods or self.settle_periods < 0:
            raise ValueError(f"settle_periods must be >= 0, got {self.settle_periods!r}")


def feature_transfer(
    expert: Plant,
    robot: Plant,
    expert_controls: Any,
    x0: Any,
    task: HittingTask,
    name: str,
    settings: FeatureTransferSettings | None = None,
) -> RobotTrajectory:
    """Feature-based imitation: expert (q0, k)(u) -> normalised -> robot ranges -> tracker."""
    from .tracker import Tracker, TrackerSettings

    s = FeatureTransferSettings() if settings is None else settings
    U_e = np.asarray(expert_controls, dtype=float)
    if U_e.shape != (task.steps, expert.S):
        raise ValueError(f"expert_controls must have shape {(task.steps, expert.S)}, got "
                         f"{U_e.shape}")
    phi_e = np.atleast_2d(expert.features(U_e))  # eqs. (31)-(32), (T, NF)
    target = robot.ranges().map_from(expert.ranges(), phi_e)
    period = task.dt / s.substeps
    tracker = Tracker(robot, TrackerSettings(kappa_p=s.gain / period, dt=period))
    lo, hi = robot.command_bounds
    settle = tracker.track(np.repeat(target[:1], max(s.settle_periods, 1), axis=0),
                           0.5 * (lo + hi))
    # Block t of `substeps` periods tracks target t; the command at the block's end is held
    # over task step t (piecewise constant, like the expert's and ILQG's commands).
    fine = np.repeat(target, s.substeps, axis=0)
    tr = tracker.track(fine, settle.u_next)
    after = np.vstack([tr.u[1:], tr.u_next[None]])  # after[i]: command once target i is processed
    U = after[s.substeps - 1 :: s.substeps]
    U = np.clip(U, lo, hi)
    phi = np.atleast_2d(robot.features(U))
    err = (phi - target) / (robot.ranges().upper - robot.ranges().lower)
    info = {
        "target_q0": target[:, 0],
        "target_k": target[:, 1],
        "tracking_error_rms": float(np.sqrt(np.mean(err**2))),
        "tracker_flags": int(np.bitwise_or.reduce(np.asarray(tr.status, dtype=np.int64))),
    }
    return trajectory_from_commands(robot, x0, U, task, "feature", name, info=info)


def inverse_optimal_transfer(
    robot: Plant,
    X0: Any,
    weights: Any,
    task: HittingTask,
    name: str,
    u_init: np.ndarray | None = None,
    settings: Any = None,
) -> list[RobotTrajectory]:
    """Inverse-optimal imitation: ILQG on the robot with the learnt weights, from each start.

    weights (3,) or (N, 3) (per start, e.g. per-demonstration MWAL). The robot's bases are its
    own: (q(T) - q*)^2, -qdot(T), int tau^2 dt of the robot's torque.
    """
    X0 = np.atleast_2d(np.asarray(X0, dtype=float))
    sol = solve_hitting(robot, X0, weights, task, u_init=u_init, settings=settings)
    out = []
    for i in range(X0.shape[0]):
        out.append(
            trajectory_from_commands(
                robot, X0[i], sol["controls"][i], task, "inverse_optimal", name,
                states=sol["states"][i], ok=bool(sol["ok"][i]),
                info={"ilqg_status": str(sol["status"][i]),
                      "ilqg_iterations": int(sol["iterations"][i])},
            )
        )
    return out
