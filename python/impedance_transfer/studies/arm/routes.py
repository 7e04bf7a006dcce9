"""The three transfer routes of Fig. 2 for the two-link arms (docs/studies/arm.md).

- **direct**: the human's activations normalised by its box, mapped onto the robot's box
  (``transfer.map_commands``), open loop. Only for ``CoupledVsaArm``, whose six motors sit on
  the human's six muscle lines in the same order; the diagonal arms have four commands of
  another kind (a lever and a pretension per joint) with no counterpart in the activations.
- **feature** (joint space): the human's features phi = (q0, vech K) along its trajectory,
  carried onto the robot's ranges per feature (``FeatureRanges.map_from``, the paper's
  correspondence), tracked by the eq. (18) tracker. A diagonal arm cannot realise K_01: its
  range is the single value 0, so its target is the human's own K_01, tracked at low
  priority (``TrackerSettings(low_priority=["K_01"])``: q0 and the diagonal first), and the
  off-diagonal residual is reported.
- **feature_task_space**: the human's hand equilibrium and endpoint stiffness (x0, K_x),
  converted exactly to the robot's joint features (``arm.joint_features_from_endpoint``),
  tracked the same way: the correspondence in task space, in absolute units (the robots are
  calibrated to the human's capabilities).
- **inverse_optimal**: ILQG on the robot with the MWAL weights and the task's bases (the hand
  terms in task space, the effort of the robot's own torque), under the same noise model; no
  servo lag (the human model has none either).

Each route returns :class:`ArmTrajectory`; the feature routes start the tracker at the
projection of the first target onto the robot's sampled reachable set
(:mod:`impedance_transfer.reachable`) and report the targets' distance to that set.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ... import arm, ilqg
from ...plants import Plant
from ...reachable import ReachableFeatures
from ...tracker import Tracker, TrackerSettings
from ...transfer import map_commands
from .scoring import simulate
from .tasks import FieldReachingTask, HittingTask2D, command_noise

__all__ = [
    "ArmTrajectory",
    "FeatureRouteSettings",
    "direct_route",
    "feature_route",
    "feature_targets",
    "inverse_optimal_route",
    "is_diagonal",
]

Task = Union[HittingTask2D, FieldReachingTask]


@dataclass
class ArmTrajectory:
    """A trajectory of an arm over the task horizon.

    Parameters
    ----------
    route : str
        "human", "direct", "feature", "feature_task_space" or "inverse_optimal".
    plant : str
        The plant's registry name.
    states : numpy.ndarray
        (q, qdot), shape ``(T + 1, 4)``.
    controls : numpy.ndarray
        Commands held over each step, shape ``(T, S)``.
    ok : bool
        Whether the solver or tracker reported success.
    policy : IlqgResult, optional
        The ILQG solution whose gains give the closed-loop policy (None for open-loop routes).
    info : dict
        Route extras (solver status, tracking errors, residuals).
    """

    route: str
    plant: str
    states: NDArray[np.float64]
    controls: NDArray[np.float64]
    ok: bool = True
    policy: Any = None
    info: dict[str, Any] = field(default_factory=dict)


def is_diagonal(robot: Plant) -> bool:
    """Whether no command of ``robot`` changes its off-diagonal joint stiffness K_01."""
    r = robot.ranges()
    return bool(abs(r.upper[3] - r.lower[3]) < 1e-9)


def direct_route(
    human: Plant, robot: Plant, name: str, U_human: ArrayLike, x0: ArrayLike, task: Task
) -> ArmTrajectory:
    """Direct imitation: normalised activation -> normalised motor command, open loop.

    Parameters
    ----------
    human, robot : Plant
        The human arm and a robot with the human's command structure (six commands).
    name : str
        The robot's name.
    U_human : array_like
        The human's commands, shape ``(T, 6)``.
    x0 : array_like
        Start state, shape ``(4,)``.
    task : HittingTask2D or FieldReachingTask
        The task.

    Returns
    -------
    ArmTrajectory

    Raises
    ------
    ValueError
        If the robot's number of commands differs from the human's.
    """
    U = map_commands(human, robot, U_human)
    return ArmTrajectory("direct", name, simulate(robot, task, x0, U), U)


@dataclass(frozen=True)
class FeatureRouteSettings:
    """Tracker use in the feature routes.

    Parameters
    ----------
    substeps : int
        Tracker periods per task step (the command at the end of a block is held over that
        step).
    gain : float
        kappa_p times the period, in (0, 1].
    settle_periods : int
        Periods on the first target before the movement (the robot pre-positioned at the
        human's initial impedance).
    """

    substeps: int = 5
    gain: float = 1.0
    settle_periods: int = 200

    def __post_init__(self) -> None:
        if int(self.substeps) != self.substeps or self.substeps < 1:
            raise ValueError(f"substeps must be a positive integer, got {self.substeps!r}")
        if not (np.isfinite(self.gain) and 0 < self.gain <= 1):
            raise ValueError(f"gain must be in (0, 1], got {self.gain!r}")
        if int(self.settle_periods) != self.settle_periods or self.settle_periods < 1:
            raise ValueError(
                f"settle_periods must be a positive integer, got {self.settle_periods!r}"
            )


def feature_targets(
    human: Plant, robot: Plant, U_human: ArrayLike, space: str
) -> NDArray[np.float64]:
    """The robot's feature targets (T, 5) for the human's commands.

    Parameters
    ----------
    human, robot : Plant
        The arms.
    U_human : array_like
        The human's commands, shape ``(T, 6)``.
    space : {'joint', 'task'}
        Per-feature range correspondence in joint space, or the absolute hand equilibrium and
        endpoint stiffness converted to joint features.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ValueError
        If ``space`` is unknown.
    """
    U = np.asarray(U_human, dtype=np.float64)
    if space == "joint":
        phi_h = np.atleast_2d(human.features(U))
        target = robot.ranges().map_from(human.ranges(), phi_h)
        if is_diagonal(robot):
            target[:, 3] = phi_h[:, 3]  # not realisable: kept in absolute units, low priority
        return target
    if space == "task":
        imp = human.impedance(U)
        q0, K = np.asarray(imp.q0), np.asarray(imp.K)
        x0 = human.hand(q0)
        Kx = np.array([human.endpoint_stiffness(q0[t], K[t]) for t in range(len(q0))])
        return np.asarray(arm.joint_features_from_endpoint(robot, x0, Kx))
    raise ValueError(f"space must be 'joint' or 'task', got {space!r}")


def feature_route(
    human: Plant,
    robot: Plant,
    name: str,
    U_human: ArrayLike,
    x0: ArrayLike,
    task: Task,
    reachable: ReachableFeatures,
    space: str = "joint",
    settings: FeatureRouteSettings | None = None,
) -> ArmTrajectory:
    """Feature-based imitation: track the human's features on the robot, then run open loop.

    Parameters
    ----------
    human, robot : Plant
        The arms.
    name : str
        The robot's name.
    U_human : array_like
        The human's commands, shape ``(T, 6)``.
    x0 : array_like
        Start state, shape ``(4,)``.
    task : HittingTask2D or FieldReachingTask
        The task.
    reachable : ReachableFeatures
        The robot's sampled reachable set (start of the tracker, distance of the targets).
    space : {'joint', 'task'}
        The correspondence (:func:`feature_targets`).
    settings : FeatureRouteSettings, optional
        Tracker use.

    Returns
    -------
    ArmTrajectory
        ``info``: the RMS normalised tracking error over the tracked primary features, the
        mean absolute K_01 residual [N m/rad], the targets' mean and largest distance to the reachable
        set, and the union of the tracker's status bits.
    """
    s = FeatureRouteSettings() if settings is None else settings
    target = feature_targets(human, robot, U_human, space)
    diagonal = is_diagonal(robot)
    counted = tuple(n for n in robot.feature_names if not (diagonal and n == "K_01"))
    period = task.dt / s.substeps
    tracker = Tracker(
        robot,
        TrackerSettings(
            kappa_p=s.gain / period, dt=period, low_priority=["K_01"] if diagonal else []
        ),
    )
    proj = reachable.project(target, counted)
    settle = tracker.track(np.repeat(target[:1], s.settle_periods, axis=0), proj.u[0])
    tr = tracker.track(np.repeat(target, s.substeps, axis=0), settle.u_next)
    lo, hi = robot.command_bounds
    U = np.clip(np.asarray(tr.u_after)[s.substeps - 1 :: s.substeps], lo, hi)
    phi = np.atleast_2d(robot.features(U))
    w = robot.ranges().span
    mask = np.array([n in counted for n in robot.feature_names])
    err = (phi - target)[:, mask] / np.where(w[mask] > 1e-12, w[mask], 1.0)
    flags = int(np.bitwise_or.reduce(np.asarray(tr.status, dtype=np.int64)))
    info = {
        "space": space,
        "tracking_error_rms": float(np.sqrt(np.mean(err**2))),
        "off_diagonal_residual": float(np.mean(np.abs(phi[:, 3] - target[:, 3]))),
        "target_off_diagonal": float(np.mean(np.abs(target[:, 3]))),
        "reachable_distance_mean": float(np.mean(proj.distance)),
        "reachable_distance_max": float(np.max(proj.distance)),
        "tracker_flags": flags,
        "targets": target,
    }
    route = "feature" if space == "joint" else "feature_task_space"
    return ArmTrajectory(route, name, simulate(robot, task, x0, U), U, info=info)


def inverse_optimal_route(
    robot: Plant,
    name: str,
    X0: ArrayLike,
    weights: ArrayLike,
    task: Task,
    settings: ilqg.IlqgSettings,
    u_init: ArrayLike | None = None,
) -> list[ArmTrajectory]:
    """Inverse-optimal imitation: ILQG on the robot with the learnt weights, per start.

    Parameters
    ----------
    robot : Plant
        The robot arm.
    name : str
        Its name.
    X0 : array_like
        Start states, shape ``(N, 4)``.
    weights : array_like
        The MWAL weights, one per basis of ``task.cost()``.
    task : HittingTask2D or FieldReachingTask
        The task (bases, horizon, field, noise).
    settings : IlqgSettings
        ILQG settings (the iteration budget).
    u_init : array_like, optional
        Warm start (NU,) or (N, T, NU).

    Returns
    -------
    list of ArmTrajectory
        With the ILQG solution as ``policy`` and its status in ``info``.
    """
    res = ilqg.solve_batch(
        robot,
        X0,
        task.cost().with_weights(weights),
        horizon=task.horizon,
        dt=task.dt,
        u_init=u_init,
        settings=settings,
        noise=command_noise(robot, task.noise),
        force_field=task.force_field(),
        threads=0,
    )
    return [
        ArmTrajectory(
            "inverse_optimal",
            name,
            np.asarray(r.states),
            np.asarray(r.controls),
            ok=bool(r.converged),
            policy=r,
            info={"ilqg_status": r.status.name, "ilqg_iterations": int(r.iterations)},
        )
        for r in res
    ]
