"""The transfer routes of Fig. 2 (Sec. III), for any registered pair of plants and any task.

- :func:`direct`: the demonstrator's commands normalised by its command box, mapped onto the
  robot's box (``e_u_hat == l_u_hat``), open loop. Only where the robot has the demonstrator's
  command structure (the paper applies it to the Edinburgh SEA; on the arms, the coupled VSA
  arm, whose six motors sit on the human's muscle lines).
- :func:`feature`: the demonstrator's impedance features phi = (q0, vech K)(u) along its
  trajectory (eqs. 31-32), carried onto the robot and tracked by the eq. (18) tracker. In joint
  space the correspondence is per feature between the admissible ranges
  (``FeatureRanges.map_from``); a feature the robot cannot change (a diagonal arm's K_01) keeps
  the demonstrator's absolute value as a low-priority target, and its residual is reported. In
  task space (arms) the hand equilibrium and the endpoint stiffness are carried in absolute
  units and converted exactly to the robot's joint features
  (``arm.joint_features_from_endpoint``).
- :func:`inverse_optimal`: ILQG on the robot with the learnt weights and the task's bases
  (the robot's own torque in the effort), under the task's noise model.
- :func:`reference`: the same with the true weights; not a transfer route, it separates the
  weights' error from what the robot can do.

Every route returns :class:`~.trajectory.Trajectory` objects with ``psi`` and ``cost`` from
the task's own simulation and bases (:meth:`Task.simulate`, :meth:`Task.values`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _checks, arm, ilqg
from ..plants import Plant
from ..reachable import ReachableFeatures
from ..tracker import Tracker, TrackerResult, TrackerSettings
from .task import Task
from .trajectory import Trajectory

__all__ = [
    "FeatureSettings",
    "direct",
    "feature",
    "feature_targets",
    "inverse_optimal",
    "map_commands",
    "realisable_features",
    "reference",
    "score",
]


def score(
    plant: Plant,
    task: Task,
    x0: ArrayLike,
    U: ArrayLike,
    route: str,
    name: str,
    states: ArrayLike | None = None,
    ok: bool = True,
    policy: Any = None,
    info: dict[str, Any] | None = None,
) -> Trajectory:
    """Simulate (unless ``states`` is given) and score commands on ``plant`` by ``task``.

    Parameters
    ----------
    plant : Plant
        The plant that executes the commands.
    task : Task
        The task that simulates and scores.
    x0 : array_like
        Start state, shape ``(NX,)``.
    U : array_like
        Commands, shape ``(T, S)`` with T the task's steps, in the plant's box.
    route, name : str
        Recorded in the result.
    states : array_like, optional
        The states ``(T + 1, NX)`` when already simulated (e.g. by ILQG).
    ok, policy, info
        Recorded in the result.

    Returns
    -------
    Trajectory
        ``psi`` and ``cost`` NaN where the simulation diverged.

    Raises
    ------
    ValueError
        If ``U`` has the wrong shape or leaves the plant's command box.
    """
    Ua = np.asarray(U, dtype=float)
    if Ua.shape != (task.steps, plant.S):
        raise ValueError(f"controls must have shape {(task.steps, plant.S)}, got {Ua.shape}")
    plant.check_commands(Ua, "controls")
    X = task.simulate(plant, x0, Ua) if states is None else np.asarray(states, dtype=float).copy()
    n_bases = len(task.cost().bases)
    if np.all(np.isfinite(X)):
        psi = np.asarray(task.values(plant, X, Ua), dtype=float)
    else:
        psi = np.full(n_bases, np.nan)
    w = task.true_weights
    cost = float(w @ psi) if w is not None else float("nan")
    imp = plant.impedance(Ua)  # eqs. (14)-(15) of each command
    P = plant.P
    q0 = np.asarray(imp.q0).reshape(task.steps, P)
    K = np.asarray(imp.K).reshape(task.steps, P, P)
    tau = np.full((task.steps, P), np.nan)
    if np.all(np.isfinite(X)):
        tau = np.asarray(plant.torque(X[:-1, :P], X[:-1, P : 2 * P], Ua)).reshape(task.steps, P)
    one = P == 1
    return Trajectory(
        route=route,
        plant=name,
        states=X,
        controls=Ua,
        dt=float(task.dt),
        psi=psi,
        cost=cost,
        q0=q0[:, 0] if one else q0,
        k=K[:, 0, 0] if one else K,
        torque=tau[:, 0] if one else tau,
        ok=bool(ok),
        policy=policy,
        info=dict(info or {}),
    )


# ---------------------------------------------------------------------------------------------
# Direct
# ---------------------------------------------------------------------------------------------


def map_commands(expert: Plant, robot: Plant, u_expert: ArrayLike) -> NDArray[np.float64]:
    """e_u_hat == l_u_hat: normalise by the expert's box, de-normalise by the robot's.

    Parameters
    ----------
    expert, robot : Plant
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


def direct(
    expert: Plant,
    robot: Plant,
    demonstration: Trajectory,
    task: Task,
    name: str,
    x0: ArrayLike | None = None,
) -> Trajectory:
    """Direct imitation: the renormalised demonstrator commands, open loop on the robot.

    Parameters
    ----------
    expert, robot : Plant
        Plants with the same number of commands.
    demonstration : Trajectory
        The demonstrator's trajectory (its commands are mapped).
    task : Task
        The task that scores the result.
    name : str
        The robot's name in the result.
    x0 : array_like, optional
        The robot's start state (default: the demonstration's).

    Returns
    -------
    Trajectory

    Raises
    ------
    ValueError
        If the plants have different numbers of commands.
    """
    U = map_commands(expert, robot, demonstration.controls)
    start = demonstration.states[0] if x0 is None else x0
    return score(robot, task, start, U, "direct", name)


# ---------------------------------------------------------------------------------------------
# Feature-based
# ---------------------------------------------------------------------------------------------


def _size(name: str, value: Any, lo: int, hi: int) -> int:
    """An integer setting in [lo, hi]; integral floats (a sweep's ``linspace`` value) too."""
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    return _checks.integer(name, value, lo=lo, hi=hi)


@dataclass(frozen=True)
class FeatureSettings:
    """Tracker use in the feature routes.

    Parameters
    ----------
    substeps : int, optional
        Tracker periods per task step: the tracker runs at dt / substeps, and the robot's
        command for step t is the tracker's command at the end of that step's block, which
        tracks the demonstrator's features of step t.
    gain : float, optional
        kappa_p times the tracker period, in (0, 1]; 1 is one full Gauss-Newton correction
        per period.
    settle_periods : int, optional
        Tracker periods spent on the first target before the movement starts (the robot is
        pre-positioned at the demonstrator's initial impedance, as in teleoperation).
    start : {'command_for', 'centre', 'reachable'}, optional
        Where the settling starts: ``Tracker.command_for`` of the first target (the right
        sheet of a folded feature map, e.g. the SEA's), the box centre, or the projection of
        the first target onto the robot's sampled reachable set (``reachable`` must be passed
        to :func:`feature`; the default for the arms' five features).
    start_grid : int, optional
        Grid points per command of ``command_for`` (>= 3).
    reseed_error : float or None, optional
        Eq. (18) is local; where a target jumps across a fold of the feature map (the SEA's in
        the hit) it can stall in a local minimum on the box boundary. When the command of a
        task step misses its target by more than this normalised RMS feature error, it is
        replaced by the global best match of that target (``Tracker.command_for``, refined
        for ``reseed_refine`` periods) if that matches better, and tracking continues from
        there (offline, the route may re-seed its tracker as an operator would). None: the
        tracker alone.
    reseed_refine : int, optional
        Tracker periods that refine a re-seeded command.

    Raises
    ------
    ValueError
        If a setting is out of range.
    """

    substeps: int = 5
    gain: float = 1.0  # a full correction per period: wrist -> wrist reproduces the expert
    settle_periods: int = 200
    start: str = "command_for"
    start_grid: int = 21
    reseed_error: float | None = 0.05
    reseed_refine: int = 200

    def __post_init__(self) -> None:
        _checks.field_types(self)
        if self.start not in ("command_for", "centre", "reachable"):
            raise ValueError(
                f"start must be 'command_for', 'centre' or 'reachable', got {self.start!r}"
            )
        # Bounds (docs/reliability.md): start_grid ** S grid commands at most 10^5 for S = 2
        # (Tracker.command_for bounds the larger S), settle_periods rows of targets.
        _size("start_grid", self.start_grid, 3, 316)
        _size("substeps", self.substeps, 1, 1000)
        if not (np.isfinite(self.gain) and 0 < self.gain <= 1):
            raise ValueError(f"gain must be in (0, 1], got {self.gain!r}")
        _size("settle_periods", self.settle_periods, 0, 10**6)
        if self.reseed_error is not None and not (
            np.isfinite(self.reseed_error) and self.reseed_error > 0
        ):
            raise ValueError(f"reseed_error must be positive or None, got {self.reseed_error!r}")
        _size("reseed_refine", self.reseed_refine, 0, 10**6)  # Tracker.command_for's bound

    @classmethod
    def for_arms(cls) -> FeatureSettings:
        """The arms' defaults: start from the reachable set, no re-seeding."""
        return cls(start="reachable", reseed_error=None)


def realisable_features(robot: Plant, tol: float = 1e-9) -> NDArray[np.bool_]:
    """Which of the robot's features its commands change (a diagonal arm's K_01 is fixed)."""
    r = robot.ranges()
    return np.asarray(np.abs(r.upper - r.lower) >= tol)


def feature_targets(
    expert: Plant, robot: Plant, U_expert: ArrayLike, space: str = "joint"
) -> NDArray[np.float64]:
    """The robot's feature targets (T, NF) for the demonstrator's commands.

    Parameters
    ----------
    expert, robot : Plant
        The demonstrator and the robot (same number of joints).
    U_expert : array_like
        The demonstrator's commands, shape ``(T, S_expert)``.
    space : {'joint', 'task'}
        Per-feature range correspondence in joint space, or (arms) the absolute hand
        equilibrium and endpoint stiffness converted to joint features.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ValueError
        If ``space`` is unknown, or 'task' for a plant without a hand.
    """
    U = np.asarray(U_expert, dtype=np.float64)
    if space == "joint":
        phi = np.atleast_2d(expert.features(U))  # eqs. (31)-(32)
        target = np.atleast_2d(robot.ranges().map_from(expert.ranges(), phi))
        fixed = ~realisable_features(robot)
        target[:, fixed] = phi[:, fixed]  # not realisable: absolute units, low priority
        return target
    if space == "task":
        if not (expert.has_hand and robot.has_hand):
            raise ValueError("space='task' needs two arms (plants with a hand)")
        imp = expert.impedance(U)
        q0, K = np.asarray(imp.q0), np.asarray(imp.K)
        x0 = expert.hand(q0)
        Kx = np.array([expert.endpoint_stiffness(q0[t], K[t]) for t in range(len(q0))])
        return np.asarray(arm.joint_features_from_endpoint(robot, x0, Kx))
    raise ValueError(f"space must be 'joint' or 'task', got {space!r}")


def _status_flags(result: TrackerResult) -> int:
    """The union of a tracked block's per-period status bits."""
    return int(np.bitwise_or.reduce(np.asarray(result.status, dtype=np.int64)))


def feature(
    expert: Plant,
    robot: Plant,
    demonstration: Trajectory,
    task: Task,
    name: str,
    space: str = "joint",
    settings: FeatureSettings | None = None,
    reachable: ReachableFeatures | None = None,
    x0: ArrayLike | None = None,
) -> Trajectory:
    """Feature-based imitation: track the demonstrator's features on the robot, then run the
    tracked commands open loop.

    Parameters
    ----------
    expert, robot : Plant
        The demonstrator and the robot.
    demonstration : Trajectory
        The demonstrator's trajectory.
    task : Task
        The task that scores the result.
    name : str
        The robot's name.
    space : {'joint', 'task'}, optional
        The correspondence (:func:`feature_targets`).
    settings : FeatureSettings, optional
        Tracker use; default ``FeatureSettings()`` (``FeatureSettings.for_arms()`` suits arms).
    reachable : ReachableFeatures, optional
        The robot's sampled reachable set: needed by ``start='reachable'``; when given, the
        targets' distance to it is reported.
    x0 : array_like, optional
        The robot's start state (default: the demonstration's).

    Returns
    -------
    Trajectory
        ``info``: ``targets``, the RMS normalised tracking error over the realisable features,
        the mean absolute residual of the others (``off_diagonal_residual`` on an arm), the
        union of the tracker's status bits, the number of re-seeds and, with ``reachable``, the
        targets' mean and largest distance to the reachable set.

    Raises
    ------
    ValueError
        If the demonstration does not fit the task, or ``start='reachable'`` without
        ``reachable``.
    """
    s = FeatureSettings() if settings is None else settings
    U_e = np.asarray(demonstration.controls, dtype=float)
    if U_e.shape != (task.steps, expert.S):
        raise ValueError(
            f"the demonstration's controls must have shape {(task.steps, expert.S)}, "
            f"got {U_e.shape}"
        )
    if s.start == "reachable" and reachable is None:
        raise ValueError("start='reachable' needs the robot's ReachableFeatures (reachable=)")
    target = feature_targets(expert, robot, U_e, space)
    realisable = realisable_features(robot)
    names = list(robot.feature_names)
    fixed = [n for n, r in zip(names, realisable) if not r]
    period = task.dt / s.substeps
    tracker = Tracker(
        robot, TrackerSettings(kappa_p=s.gain / period, dt=period, low_priority=fixed)
    )
    lo, hi = robot.command_bounds
    proj = None
    if reachable is not None:
        proj = reachable.project(target, tuple(n for n in names if n not in fixed))
    if s.start == "reachable":
        assert proj is not None
        u_start = proj.u[0]
    elif s.start == "command_for":
        u_start = tracker.command_for(target[0], grid=s.start_grid)
    else:
        u_start = 0.5 * (lo + hi)
    settle = tracker.track(np.repeat(target[:1], max(s.settle_periods, 1), axis=0), u_start)
    span = robot.ranges().span
    norm = np.where(span[realisable] > 1e-12, span[realisable], 1.0)

    def step_errors(U: NDArray[np.float64], tgt: NDArray[np.float64]) -> NDArray[np.float64]:
        e = (np.atleast_2d(robot.features(U)) - tgt)[:, realisable] / norm
        return np.sqrt(np.mean(e**2, axis=1))

    # Block t of `substeps` periods tracks target t; the command at the block's end is held
    # over task step t (piecewise constant, like the demonstrator's and ILQG's commands).
    tr = tracker.track(np.repeat(target, s.substeps, axis=0), settle.u_next)
    U = np.clip(np.asarray(tr.u_after)[s.substeps - 1 :: s.substeps], lo, hi)
    flags = _status_flags(tr)
    reseeds = 0
    if s.reseed_error is not None:
        bad = np.flatnonzero(step_errors(U, target) > s.reseed_error)
        if bad.size:  # from the first miss on, block by block with re-seeding
            t0 = int(bad[0])
            u = U[t0 - 1] if t0 > 0 else settle.u_next
            for t in range(t0, task.steps):
                b = tracker.track(np.repeat(target[t : t + 1], s.substeps, axis=0), u)
                flags |= _status_flags(b)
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
    phi = np.atleast_2d(robot.features(U))
    info: dict[str, Any] = {
        "space": space,
        "targets": target,
        "tracking_error_rms": float(np.sqrt(np.mean(err**2))),
        "tracker_flags": flags,
        "reseeds": reseeds,
    }
    if robot.P == 1:
        info["target_q0"], info["target_k"] = target[:, 0], target[:, 1]
    if robot.P == 2:
        info["off_diagonal_residual"] = float(np.mean(np.abs(phi[:, 3] - target[:, 3])))
        info["target_off_diagonal"] = float(np.mean(np.abs(target[:, 3])))
    if proj is not None:
        info["reachable_distance_mean"] = float(np.mean(proj.distance))
        info["reachable_distance_max"] = float(np.max(proj.distance))
    route = "feature" if space == "joint" else "feature_task_space"
    start = demonstration.states[0] if x0 is None else x0
    return score(robot, task, start, U, route, name, info=info)


# ---------------------------------------------------------------------------------------------
# Inverse optimal and the reference
# ---------------------------------------------------------------------------------------------


def inverse_optimal(
    robot: Plant,
    X0: ArrayLike,
    weights: ArrayLike,
    task: Task,
    name: str,
    settings: ilqg.IlqgSettings | None = None,
    u_init: ArrayLike | None = None,
    route: str = "inverse_optimal",
    noise: float | None = None,
) -> list[Trajectory]:
    """Inverse-optimal imitation: ILQG on the robot with the learnt weights, from each start.

    The bases are the task's, on the robot (its own torque in the effort, its own hand); the
    noise model is the task's on the robot's command box.

    Parameters
    ----------
    robot : Plant
        The robot.
    X0 : array_like
        Start states, shape ``(B, NX)``.
    weights : array_like
        The weights, shape ``(I,)`` or ``(B, I)`` (per start).
    task : Task
        The task solved and scored.
    name : str
        The robot's name.
    settings : ilqg.IlqgSettings, optional
        ILQG settings.
    u_init : array_like, optional
        Warm starts.
    route : str, optional
        The route's name in the results.
    noise : float, optional
        The robot planner's noise level m (default: the task's).

    Returns
    -------
    list of Trajectory
        With the ILQG solution as ``policy`` and its status and iterations in ``info``.
    """
    X = np.atleast_2d(np.asarray(X0, dtype=float))
    res = task.solve(robot, X, weights, settings=settings, u_init=u_init, noise=noise)
    return [
        score(
            robot,
            task,
            X[i],
            np.asarray(r.controls),
            route,
            name,
            states=np.asarray(r.states),
            ok=bool(r.converged),
            policy=r,
            info={"ilqg_status": r.status.name, "ilqg_iterations": int(r.iterations)},
        )
        for i, r in enumerate(res)
    ]


def reference(
    robot: Plant,
    X0: ArrayLike,
    task: Task,
    name: str,
    settings: ilqg.IlqgSettings | None = None,
    u_init: ArrayLike | None = None,
    noise: float | None = None,
) -> list[Trajectory]:
    """ILQG on the robot with the task's true weights (route ``"reference"``).

    Raises
    ------
    ValueError
        If the task's true weights are unknown.
    """
    w = task.true_weights
    if w is None:
        raise ValueError(f"task {task.name!r} has no known true weights")
    return inverse_optimal(robot, X0, w, task, name, settings, u_init, "reference", noise)
