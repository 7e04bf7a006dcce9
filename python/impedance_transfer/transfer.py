"""The three transfer routes of Fig. 2 (Sec. III, IV-A), scored by the hitting task of eq. (33).

- direct: expert commands normalised by the expert's command box, mapped onto the robot's box,
  fed to the robot open loop (``e_u_hat == l_u_hat``; only meaningful for a biomimetic robot,
  the paper applies it to the Edinburgh SEA only).
- feature-based: the expert's equilibrium q0(u) and stiffness k(u) (eqs. 31-32), normalised by
  the expert's admissible feature ranges and mapped onto the robot's
  (``plants.FeatureRanges.map_from``), tracked on the simulated robot by the eq. (18) tracker,
  re-seeded from the global best match of a target where it stalls on a folded feature map.
- inverse optimal: the weights learnt by MWAL on the expert, then ILQG on the robot with the
  corresponding bases ((q(T) - q*)^2, -qdot(T), int tau^2 dt of the robot's own torque).

The task, eq. (33) and its ILQG solve live in :mod:`impedance_transfer.hitting`. Every route
returns a :class:`RobotTrajectory` (states, commands, q0, k, torque, and the trajectory's
per-basis values and true-cost score), so they are scored and plotted alike.

Discretisation (shared with ILQG so scores and MWAL values are comparable): N = T / dt steps,
commands held over each step, states integrated by ``task.method`` (RK4 by default), terminal
bases at x_N, and the running basis as the left Riemann sum dt * sum_{t<N} tau(x_t, u_t)^2.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, ilqg
from .hitting import HittingTask, eq33_cost, hitting_values, solve_hitting
from .plants import Plant
from .tracker import Tracker, TrackerResult, TrackerSettings

__all__ = [
    "FeatureTransferSettings",
    "RobotTrajectory",
    "direct_transfer",
    "feature_transfer",
    "inverse_optimal_transfer",
    "map_commands",
    "trajectory_from_commands",
]

# ---------------------------------------------------------------------------------------------
# One result type for every route
# ---------------------------------------------------------------------------------------------


@dataclass
class RobotTrajectory:
    """A trajectory of a plant over the task horizon, and its score.

    Parameters
    ----------
    route : str
        The route that produced it ("direct", "feature", "inverse_optimal", "expert").
    plant : str
        The plant's name.
    t : numpy.ndarray
        Times [s], shape ``(T + 1,)``.
    states : numpy.ndarray
        x = (q, qdot), shape ``(T + 1, NX)``.
    controls : numpy.ndarray
        Commands held over each step, shape ``(T, S)``.
    q0, k : numpy.ndarray
        Equilibrium [rad] and stiffness [N m/rad] of each command (eqs. 14-15), shape
        ``(T,)``.
    torque : numpy.ndarray
        tau(x_t, u_t) [N m], shape ``(T,)``.
    psi : numpy.ndarray
        The eq. (33) bases, shape ``(3,)``.
    cost : float
        The true expert cost w_true' psi.
    ok : bool, optional
        Whether the producing solver or tracker reported success.
    info : dict, optional
        Route-specific extras (solver status, iterations, tracker flags, ...).
    """

    route: str
    plant: str
    t: NDArray[np.float64]
    states: NDArray[np.float64]
    controls: NDArray[np.float64]
    q0: NDArray[np.float64]
    k: NDArray[np.float64]
    torque: NDArray[np.float64]
    psi: NDArray[np.float64]
    cost: float
    ok: bool = True
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def q(self) -> NDArray[np.float64]:
        """Joint angle [rad], shape ``(T + 1,)``."""
        return self.states[:, 0]

    @property
    def qdot(self) -> NDArray[np.float64]:
        """Joint velocity [rad/s], shape ``(T + 1,)``."""
        return self.states[:, 1]


def trajectory_from_commands(
    plant: Plant,
    x0: ArrayLike,
    controls: ArrayLike,
    task: HittingTask,
    route: str,
    name: str,
    states: ArrayLike | None = None,
    ok: bool = True,
    info: dict[str, Any] | None = None,
) -> RobotTrajectory:
    """Simulate (unless ``states`` is given) and score a command sequence on ``plant``.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The plant that executes the commands.
    x0 : array_like
        Start state, shape ``(NX,)``.
    controls : array_like
        Commands, shape ``(T, S)`` with T the task's steps.
    task : HittingTask
        The task that scores the trajectory.
    route, name : str
        Route and plant names recorded in the result.
    states : array_like, optional
        The states, shape ``(T + 1, NX)``, when already simulated (e.g. by ILQG).
    ok : bool, optional
        Recorded as ``RobotTrajectory.ok``.
    info : dict, optional
        Recorded as ``RobotTrajectory.info``.

    Returns
    -------
    RobotTrajectory

    Raises
    ------
    ValueError
        If ``controls`` has the wrong shape or leaves the plant's command box.
    """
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
    return RobotTrajectory(
        route=route,
        plant=name,
        t=task.dt * np.arange(task.steps + 1, dtype=float),
        states=X,
        controls=U,
        q0=np.asarray(imp.q0).reshape(task.steps),
        k=np.asarray(imp.K).reshape(task.steps),
        torque=tau,
        psi=psi,
        cost=float(eq33_cost(psi, task.weights)),
        ok=bool(ok),
        info=dict(info or {}),
    )


# ---------------------------------------------------------------------------------------------
# The routes
# ---------------------------------------------------------------------------------------------


def map_commands(expert: Plant, robot: Plant, u_expert: ArrayLike) -> NDArray[np.float64]:
    """e_u_hat == l_u_hat: normalise by the expert's box, de-normalise by the robot's.

    Parameters
    ----------
    expert, robot : impedance_transfer.plants.Plant
        Plants with the same number of commands.
    u_expert : array_like
        The expert's commands, shape ``(S,)`` or ``(T, S)``.

    Returns
    -------
    numpy.ndarray
        The robot's commands, same shape.

    Raises
    ------
    TypeError
        If ``u_expert`` is not real.
    ValueError
        If the plants have different numbers of commands, or ``u_expert`` is misshapen, not
        finite or outside the expert's command box.
    """
    if expert.S != robot.S:
        raise ValueError(
            f"direct transfer needs as many commands on both plants: {type(expert).__name__} "
            f"has {expert.S}, {type(robot).__name__} has {robot.S}"
        )
    U = _checks.real_array("u_expert", u_expert, ndim=(1, 2))
    if U.shape[-1] != expert.S:
        raise ValueError(
            f"u_expert must have shape (S,) or (T, S) with S = {expert.S}, got {U.shape}"
        )
    expert.check_commands(U, "u_expert")
    elo, ehi = expert.command_bounds
    rlo, rhi = robot.command_bounds
    return rlo + (U - elo) / (ehi - elo) * (rhi - rlo)


def direct_transfer(
    expert: Plant,
    robot: Plant,
    expert_controls: ArrayLike,
    x0: ArrayLike,
    task: HittingTask,
    name: str,
) -> RobotTrajectory:
    """Direct imitation: the renormalised expert command sequence, open loop on the robot.

    Parameters
    ----------
    expert, robot : impedance_transfer.plants.Plant
        Plants with the same number of commands.
    expert_controls : array_like
        The expert's commands, shape ``(T, S)``.
    x0 : array_like
        The robot's start state, shape ``(NX,)``.
    task : HittingTask
        The task that scores the trajectory.
    name : str
        The robot's name in the result.

    Returns
    -------
    RobotTrajectory

    Raises
    ------
    ValueError
        If the plants have different numbers of commands or the commands have the wrong
        shape.
    """
    U = map_commands(expert, robot, expert_controls)
    return trajectory_from_commands(robot, x0, U, task, "direct", name)


@dataclass(frozen=True)
class FeatureTransferSettings:
    """Tracker use in the feature route.

    Parameters
    ----------
    substeps : int, optional
        Tracker periods per task step: the tracker runs at dt / substeps, and the robot's
        command for step t is the tracker's command at the end of that step's block, which
        tracks the expert's features of step t.
    gain : float, optional
        kappa_p times the tracker period, in (0, 1]; 1 is one full Gauss-Newton correction
        per period.
    settle_periods : int, optional
        Tracker periods spent on the first target before the movement starts (the robot is
        pre-positioned at the expert's initial impedance, as it would be in teleoperation).
    start : {'command_for', 'centre'}, optional
        Where the settling starts: ``Tracker.command_for`` of the first target (the right
        sheet of a folded feature map, e.g. the SEA's) or the box centre.
    start_grid : int, optional
        Grid points per command of that search (>= 3).
    reseed_error : float or None, optional
        Eq. (18) is local; where a target jumps across a fold of the feature map (the SEA's in
        the hit) it can stall in a local minimum of the feature error on the box boundary.
        When the command of a task step misses its target by more than this normalised RMS
        feature error, it is replaced by the global best match of that target
        (``Tracker.command_for``, refined for ``reseed_refine`` periods) if that matches
        better, and tracking continues from there: offline, the route may re-seed its tracker
        as an operator would. None: the tracker alone.
    reseed_refine : int, optional
        Tracker periods that refine a re-seeded command.

    Raises
    ------
    ValueError
        If a setting is out of range.
    """

    substeps: int = 5
    gain: float = 1.0  # a full correction per period: wrist -> wrist reproduces the expert exactly
    settle_periods: int = 200
    start: str = "command_for"
    start_grid: int = 21
    reseed_error: float | None = 0.05
    reseed_refine: int = 200

    def __post_init__(self) -> None:
        if self.start not in ("command_for", "centre"):
            raise ValueError(f"start must be 'command_for' or 'centre', got {self.start!r}")
        if int(self.start_grid) != self.start_grid or self.start_grid < 3:
            raise ValueError(f"start_grid must be an integer >= 3, got {self.start_grid!r}")
        if int(self.substeps) != self.substeps or self.substeps < 1:
            raise ValueError(f"substeps must be a positive integer, got {self.substeps!r}")
        if not (np.isfinite(self.gain) and 0 < self.gain <= 1):
            raise ValueError(f"gain must be in (0, 1], got {self.gain!r}")
        if int(self.settle_periods) != self.settle_periods or self.settle_periods < 0:
            raise ValueError(f"settle_periods must be >= 0, got {self.settle_periods!r}")
        if self.reseed_error is not None and not (
            np.isfinite(self.reseed_error) and self.reseed_error > 0
        ):
            raise ValueError(f"reseed_error must be positive or None, got {self.reseed_error!r}")
        if int(self.reseed_refine) != self.reseed_refine or self.reseed_refine < 0:
            raise ValueError(f"reseed_refine must be an integer >= 0, got {self.reseed_refine!r}")


def feature_transfer(
    expert: Plant,
    robot: Plant,
    expert_controls: ArrayLike,
    x0: ArrayLike,
    task: HittingTask,
    name: str,
    settings: FeatureTransferSettings | None = None,
) -> RobotTrajectory:
    """Feature-based imitation: expert (q0, k)(u) -> normalised -> robot ranges -> tracker.

    Parameters
    ----------
    expert, robot : impedance_transfer.plants.Plant
        The demonstrator and the robot.
    expert_controls : array_like
        The expert's commands, shape ``(T, S_expert)``.
    x0 : array_like
        The robot's start state, shape ``(NX,)``.
    task : HittingTask
        The task that scores the trajectory.
    name : str
        The robot's name in the result.
    settings : FeatureTransferSettings, optional
        Default ``FeatureTransferSettings()``.

    Returns
    -------
    RobotTrajectory
        With ``info`` holding the targets (``target_q0``, ``target_k``), the RMS tracking
        error, the union of the tracker's status flags and the number of re-seeds.

    Raises
    ------
    ValueError
        If ``expert_controls`` has the wrong shape or the plants' feature dimensions differ.
    """
    s = FeatureTransferSettings() if settings is None else settings
    U_e = np.asarray(expert_controls, dtype=float)
    if U_e.shape != (task.steps, expert.S):
        raise ValueError(
            f"expert_controls must have shape {(task.steps, expert.S)}, got {U_e.shape}"
        )
    phi_e = np.atleast_2d(expert.features(U_e))  # eqs. (31)-(32), (T, NF)
    target = robot.ranges().map_from(expert.ranges(), phi_e)
    period = task.dt / s.substeps
    tracker = Tracker(robot, TrackerSettings(kappa_p=s.gain / period, dt=period))
    lo, hi = robot.command_bounds
    u_start = (
        tracker.command_for(target[0], grid=s.start_grid)
        if s.start == "command_for"
        else 0.5 * (lo + hi)
    )
    settle = tracker.track(np.repeat(target[:1], max(s.settle_periods, 1), axis=0), u_start)
    # Block t of `substeps` periods tracks target t; the command at the block's end is held
    # over task step t (piecewise constant, like the expert's and ILQG's commands).
    width = robot.ranges().upper - robot.ranges().lower

    def step_errors(U: NDArray[np.float64], tgt: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.sqrt(np.mean(((np.atleast_2d(robot.features(U)) - tgt) / width) ** 2, axis=1))

    def status_flags(result: TrackerResult) -> int:  # union of the tracker's per-period status bits
        return int(np.bitwise_or.reduce(np.asarray(result.status, dtype=np.int64)))

    fine = np.repeat(target, s.substeps, axis=0)
    tr = tracker.track(fine, settle.u_next)
    U = np.clip(tr.u_after[s.substeps - 1 :: s.substeps], lo, hi)  # u_after[i]: after target i
    flags = status_flags(tr)
    reseeds = 0
    if s.reseed_error is not None:
        bad = np.flatnonzero(step_errors(U, target) > s.reseed_error)
        if bad.size:  # from the first miss on, block by block with re-seeding
            t0 = int(bad[0])
            u = U[t0 - 1] if t0 > 0 else settle.u_next
            for t in range(t0, task.steps):
                b = tracker.track(np.repeat(target[t : t + 1], s.substeps, axis=0), u)
                flags |= status_flags(b)
                ut = np.clip(b.u_after[-1], lo, hi)
                e = step_errors(ut[None], target[t : t + 1])[0]
                if e > s.reseed_error:
                    ug = np.clip(
                        tracker.command_for(
                            target[t], grid=s.start_grid, refine_steps=s.reseed_refine
                        ),
                        lo,
                        hi,
                    )
                    if step_errors(ug[None], target[t : t + 1])[0] < e:
                        ut, reseeds = ug, reseeds + 1
                U[t] = u = ut
    err = step_errors(U, target)
    info = {
        "target_q0": target[:, 0],
        "target_k": target[:, 1],
        "tracking_error_rms": float(np.sqrt(np.mean(err**2))),
        "tracker_flags": flags,
        "reseeds": reseeds,
    }
    return trajectory_from_commands(robot, x0, U, task, "feature", name, info=info)


def inverse_optimal_transfer(
    robot: Plant,
    X0: ArrayLike,
    weights: ArrayLike,
    task: HittingTask,
    name: str,
    u_init: ArrayLike | None = None,
    settings: ilqg.IlqgSettings | None = None,
) -> list[RobotTrajectory]:
    """Inverse-optimal imitation: ILQG on the robot with the learnt weights, from each start.

    The robot's bases are its own: (q(T) - q*)^2, -qdot(T), int tau^2 dt of the robot's
    torque.

    Parameters
    ----------
    robot : impedance_transfer.plants.Plant
        The robot.
    X0 : array_like
        Start states, shape ``(N, NX)``.
    weights : array_like
        The learnt weights, shape ``(3,)`` or ``(N, 3)`` (per start, e.g. per-demonstration
        MWAL).
    task : HittingTask
        The task (target, horizon, dt) solved and scored.
    name : str
        The robot's name in the results.
    u_init : array_like, optional
        ILQG warm starts, shape ``(N, T, S)``.
    settings : IlqgSettings, optional
        ILQG settings.

    Returns
    -------
    list of RobotTrajectory
        One per start state, with the ILQG status and iterations in ``info``.

    Raises
    ------
    ValueError
        If ``weights`` or ``u_init`` has the wrong shape.
    """
    X0 = np.atleast_2d(np.asarray(X0, dtype=float))
    sol = solve_hitting(robot, X0, weights, task, u_init=u_init, settings=settings)
    out = []
    for i in range(X0.shape[0]):
        out.append(
            trajectory_from_commands(
                robot,
                X0[i],
                sol.controls[i],
                task,
                "inverse_optimal",
                name,
                states=sol.states[i],
                ok=bool(sol.ok[i]),
                info={"ilqg_status": sol.status[i], "ilqg_iterations": int(sol.iterations[i])},
            )
        )
    return out
