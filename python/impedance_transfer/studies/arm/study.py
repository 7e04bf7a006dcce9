"""The arm study: the paper's pipeline on two-link arms (docs/studies/arm.md).

For each task (:mod:`.tasks`: hitting in the plane, reaching through a divergent field):

1. **Demonstrations**: ILQG on ``HumanArm`` with signal-dependent noise from seeded random
   starts, the true weights, a bounded iteration budget (the solver's status is recorded).
2. **The weights** (``pipeline.learn_weights``): inverse KKT (the default learner; the
   conditions of the noisy planner the demonstrations come from) and, beside it, MWAL
   (Algorithm 1, pooled, cost convention, footnote-11 normalised values) on the human's
   dynamics, whose forward solve is the same noisy ILQG, warm started per start.
3. **Transfer** from fresh starts to each robot calibrated to the human (:mod:`impedance_transfer.studies.arm.calibration`):
   direct (``CoupledVsaArm`` only), feature (joint space and task space) and inverse optimal
   with each learner's weights (:mod:`impedance_transfer.pipeline.routes`), and the reference
   (ILQG on the robot with the true weights).
4. **Scoring** (:mod:`.scoring`): every trajectory with the true human cost (w_true' psi of the
   robot's own trajectory), the endpoint error, the endpoint stiffness ellipses along the
   movement against the human's from the same start; for the field task, noisy rollouts per
   start (open loop for every route; closed loop through the ILQG gains where a route has
   them) give the success rate and the lateral deviation.

``run`` computes, ``write`` stores DIR/arm.json, DIR/arm.md and the figures. The JSON is a
pure function of the settings (seed included) except its ``seconds``.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass
from dataclasses import field as dc_field
from pathlib import Path
from typing import Any, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray
from tqdm import tqdm

from ... import _checks, ilqg
from ...mwal import MWALResult, MWALSettings, weight_error
from ...pipeline import (
    METHODS,
    FeatureSettings,
    LearnedWeights,
    Trajectory,
    demonstrate,
    direct,
    feature,
    inverse_optimal,
    learn_weights,
)
from ...plants import HumanArm, Plant
from ...reachable import ReachableFeatures, reachable_features
from ..bounds import size
from .calibration import calibrated_arms
from .scoring import (
    compare_ellipses,
    cost_values,
    endpoint_stiffness_along,
    noisy_rollouts,
    simulate,
)
from .tasks import FieldReachingTask, HittingTask2D

__all__ = [
    "ROBOTS",
    "ROUTES",
    "ArmStudyResult",
    "ArmStudySettings",
    "TaskResult",
    "main",
    "markdown",
    "run",
    "write",
]

log = logging.getLogger(__name__)
Task = Union[HittingTask2D, FieldReachingTask]

ROBOTS = ("coupled_vsa_arm", "maccepa_arm")
#: Why the qbmove arm (a registered plant) is not in the study.
QBMOVE_OMITTED = (
    "the qbmove arm's exponential springs (tau = 2 k cosh(a d) sinh(a (r - q))) have no "
    "deflection limit in the model, and no published qbmove figure for one was available to "
    "add it: the hitting cost's speed term is then unbounded below within the command box "
    "(ILQG with the true weights finds hits of 10^7 m/s and more, and diverges)"
)
ROUTES = ("direct", "feature", "feature_task_space", "inverse_optimal")
#: Routes, inverse optimal with the other learner's weights, and the reference (ILQG on the
#: robot with the true weights) in the tables.
ROWS = ROUTES + ("inverse_optimal_alt", "true_weights")
#: Why a robot has no direct route.
NO_DIRECT = (
    "no direct route: four commands (a lever or equilibrium motor and a pretension motor per "
    "joint) with no counterpart in the six muscle activations"
)
DIRECT_MAPPING = (
    "normalised activation of muscle i -> normalised motor command of unit i, "
    "theta_i = theta_max u_i (the units lie on the human's muscle lines, in the same order)"
)


@dataclass(frozen=True)
class ArmStudySettings:
    """Study size and parameters.

    Parameters
    ----------
    seed : int
        Seed of the start states and of the rollout noise.
    n_demonstrations, n_evaluation : int
        Demonstration starts (MWAL) and fresh evaluation starts (the routes), per task.
    mwal_iterations : int
        P of Algorithm 1.
    alpha : float
        MWAL's rate (cost convention: negative).
    demo_iterations : int
        ILQG iteration budget of a cold solve (demonstrations, evaluation, inverse optimal):
        large enough that they converge (the field reach needs hundreds of iterations).
    warm_iterations : int
        ILQG iteration budget of MWAL's warm-started forward solves: MWAL's weights are the
        same at 300 and at 1000 (a tenth of its forward solves stop at 300, a few at 1000),
        and it is most of the study's time.
    reachable_samples : int
        Uniform command samples of each robot's reachable feature set.
    hitting, field : HittingTask2D, FieldReachingTask
        The tasks.
    feature : FeatureSettings
        Tracker use in the feature routes.
    learner : {'kkt', 'mwal'}
        Whose weights the ``inverse_optimal`` route uses; the other's are in the
        ``inverse_optimal_alt`` row.
    mujoco : bool
        Add the MuJoCo column of the hitting task: every route's commands from the first
        evaluation start struck against a real ball in MuJoCo
        (:func:`impedance_transfer.mujoco.ball.hit_ball`), the ball's exit speed beside the
        model's hand speed and both orderings of the routes (the ``[mujoco]`` extra; off by
        default: MuJoCo with the library's torque law at every physics step takes seconds per
        strike).
    robot_noise : float
        The noise level m the robots' planner (inverse optimal and the reference) plans
        under. 0 (the default): the deterministic planner, as in the paper's Sec. IV-A; the
        noisy planner's fixed point does not settle on the robot arms in the field reach
        within thousands of iterations (docs/studies/arm.md).
    """

    seed: int = 0
    n_demonstrations: int = 8
    n_evaluation: int = 10
    mwal_iterations: int = 40
    alpha: float = -300.0
    demo_iterations: int = 5000
    warm_iterations: int = 300
    reachable_samples: int = 4096
    hitting: HittingTask2D = dc_field(default_factory=HittingTask2D)
    field: FieldReachingTask = dc_field(default_factory=FieldReachingTask)
    feature: FeatureSettings = dc_field(default_factory=FeatureSettings.for_arms)
    learner: str = "kkt"
    robot_noise: float = 0.0
    mujoco: bool = False

    @classmethod
    def quick(cls, seed: int = 0, **overrides: Any) -> ArmStudySettings:
        """The reduced study for CI: 3 demonstrations, 2 evaluation starts, P = 10, 40
        rollouts per start, 1024 reachable samples.

        Parameters
        ----------
        seed : int, optional
            The seed.
        **overrides
            Other settings by name.

        Returns
        -------
        ArmStudySettings
        """
        kw: dict[str, Any] = {
            "n_demonstrations": 3,
            "n_evaluation": 2,
            "mwal_iterations": 10,
            "reachable_samples": 1024,
            "field": FieldReachingTask(rollouts=40),
        }
        kw.update(overrides)
        return cls(seed=seed, **kw)

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number or bool setting has the wrong type.
        ValueError
            If a setting is out of range.
        """
        _checks.field_types(self)
        for name in (
            "n_demonstrations",
            "n_evaluation",
            "mwal_iterations",
            "demo_iterations",
            "warm_iterations",
            "reachable_samples",
        ):
            size(name, getattr(self, name))  # studies.bounds.SIZE_BOUNDS
        if not (math.isfinite(self.alpha) and self.alpha < 0):
            raise ValueError(f"alpha must be negative (cost convention), got {self.alpha!r}")
        if self.learner not in METHODS:
            raise ValueError(f"learner must be one of {METHODS}, got {self.learner!r}")

    def ilqg(self, warm: bool = False) -> ilqg.IlqgSettings:
        """ILQG settings: the cold or the warm iteration budget."""
        return ilqg.IlqgSettings(
            max_iterations=self.warm_iterations if warm else self.demo_iterations
        )


@dataclass
class TaskResult:
    """One task's computed results.

    Parameters
    ----------
    task : HittingTask2D or FieldReachingTask
        The task.
    summary : dict
        Its part of arm.json.
    human : list of Trajectory
        The human's ILQG trajectories from the evaluation starts.
    routes : dict
        Robot -> route -> trajectories from the evaluation starts.
    mwal : MWALResult
        The pooled MWAL run.
    weights : dict
        "kkt", "mwal" -> the learnt weights with their diagnostics.
    rollouts : dict
        "human/closed_loop", "ROBOT/ROUTE/open_loop", ... -> hand paths of the first start,
        shape (R, T + 1, 2) (field task).
    """

    task: Task
    summary: dict[str, Any]
    human: list[Trajectory]
    routes: dict[str, dict[str, list[Trajectory]]]
    mwal: MWALResult
    weights: dict[str, LearnedWeights] = dc_field(default_factory=dict)
    rollouts: dict[str, NDArray[np.float64]] = dc_field(default_factory=dict)


@dataclass
class ArmStudyResult:
    """Everything the study computed.

    Parameters
    ----------
    settings : ArmStudySettings
    tasks : dict
        "hitting", "field" -> TaskResult.
    calibration : dict
        The robots' calibration record.
    plants : dict
        "human_arm" and the robots' names -> plants.
    seconds : dict
        Wall time of each stage [s].
    """

    settings: ArmStudySettings
    tasks: dict[str, TaskResult]
    calibration: dict[str, Any]
    plants: dict[str, Plant]
    seconds: dict[str, float]

    def summary(self) -> dict[str, Any]:
        """The content of arm.json (without ``seconds``)."""
        s = asdict(self.settings)
        s["hitting"] = self.settings.hitting.as_dict()
        s["field"] = self.settings.field.as_dict()
        s["direct_route"] = {"coupled_vsa_arm": DIRECT_MAPPING, "maccepa_arm": NO_DIRECT}
        s["inverse_optimal"] = (
            "ILQG on the robot's joint dynamics (no servo lag), same bases, planner noise "
            f"m = {self.settings.robot_noise:g}"
        )
        s["omitted_robots"] = {"qbmove_arm": QBMOVE_OMITTED}
        return {
            "tasks": {n: t.summary for n, t in self.tasks.items()},
            "calibration": self.calibration,
            "settings": s,
        }


def stats(values: Any) -> dict[str, Any]:
    """Mean, sample sd (0 for one value) and n of the finite values (None when none)."""
    v = np.asarray(values, dtype=float).ravel()
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {"mean": None, "sd": None, "n": 0}
    return {
        "mean": float(np.mean(v)),
        "sd": float(np.std(v, ddof=1)) if v.size > 1 else 0.0,
        "n": int(v.size),
    }


def _status_counts(results: list[ilqg.IlqgResult]) -> dict[str, int]:
    out: dict[str, int] = {}
    for r in results:
        out[r.status.name] = out.get(r.status.name, 0) + 1
    return out


def _score(
    plant: Plant,
    tr: Trajectory,
    task: Task,
    w_true: NDArray[np.float64],
    Kx_human: NDArray[np.float64] | None,
) -> dict[str, Any]:
    """Per-trajectory scores: true cost, endpoint error, hit speed, ellipses vs the human.

    The commands are re-simulated with :data:`scoring.SUBSTEPS` RK4 substeps (``simulate``),
    the same for every route; the trajectory's states become the simulated ones. A
    trajectory that diverges scores NaN and counts in ``diverged``.
    """
    cost = task.cost()
    tr.states = simulate(plant, task, tr.states[0], tr.controls)
    nan = float("nan")
    if not np.all(np.isfinite(tr.states)):
        out: dict[str, Any] = {
            "cost": nan,
            "endpoint_error": nan,
            "hit_speed": nan,
            "lateral_max": nan,
        }
        out["Kx"] = np.full((tr.controls.shape[0], 2, 2), nan)
        out["diverged"] = True
        if Kx_human is not None:
            out["ellipses"] = compare_ellipses(out["Kx"], Kx_human)
        return out
    psi = cost_values(plant, cost, tr.states, tr.controls, task.dt)
    dyn = plant.dynamics()
    hand = np.asarray(dyn.hand_position(tr.states))
    v = np.asarray(dyn.hand_velocity(tr.states[-1]))
    out = {
        "psi": psi,
        "cost": float(w_true @ psi),
        "endpoint_error": float(np.linalg.norm(hand[-1] - np.asarray(task.target))),
        "Kx": endpoint_stiffness_along(plant, tr.states, tr.controls),
        "diverged": False,
    }
    if isinstance(task, HittingTask2D):
        d = math.radians(task.direction_deg)
        out["hit_speed"] = float(v[0] * math.cos(d) + v[1] * math.sin(d))
    else:
        out["lateral_max"] = float(np.max(np.abs(task.lateral(hand))))
    if Kx_human is not None:
        out["ellipses"] = compare_ellipses(out["Kx"], Kx_human)
    return out


def _run_task(
    task: Task,
    human: Plant,
    robots: dict[str, Plant],
    reach: dict[str, ReachableFeatures],
    s: ArmStudySettings,
    rng: np.random.Generator,
    tick: Any,
    seconds: dict[str, float],
) -> TaskResult:
    cost = task.cost()
    w_true = cost.weights
    X0_demo = task.start_states(human, rng, s.n_demonstrations)
    X0_eval = task.start_states(human, rng, s.n_evaluation)

    t0 = time.perf_counter()
    demo_set = demonstrate(human, task, X0_demo, settings=s.ilqg(), name="human_arm")
    demo = [t.policy for t in demo_set.trajectories]
    seconds[f"{task.name}/demonstrations"] = time.perf_counter() - t0
    tick()

    # The weights: inverse KKT (the noisy planner's conditions) and MWAL (pooled).
    t0 = time.perf_counter()
    kkt = learn_weights(demo_set, human, task, "kkt", settings=s.ilqg())
    seconds[f"{task.name}/inverse_kkt"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    ms = MWALSettings(
        alpha=s.alpha, iterations=s.mwal_iterations, convention="cost", select="min_gap"
    )
    mw = learn_weights(
        demo_set,
        human,
        task,
        "mwal",
        mwal_settings=ms,
        forward_settings=s.ilqg(warm=True),
        callback=lambda p: tick(),
    )
    assert mw.mwal is not None
    learned = mw.mwal
    seconds[f"{task.name}/mwal"] = time.perf_counter() - t0
    weights = {"kkt": kkt, "mwal": mw}
    alt = "mwal" if s.learner == "kkt" else "kkt"

    # The human from the evaluation starts: the material of the direct and feature routes.
    t0 = time.perf_counter()
    human_set = demonstrate(human, task, X0_eval, settings=s.ilqg(), name="human_arm")
    human_tr = human_set.trajectories
    for h in human_tr:
        h.route = "human"
    ev = [h.policy for h in human_tr]
    seconds[f"{task.name}/human_evaluation"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    routes: dict[str, dict[str, list[Trajectory]]] = {}
    for name, robot in robots.items():
        rr: dict[str, list[Trajectory]] = {}
        if robot.S == human.S:
            rr["direct"] = [direct(human, robot, h, task, name) for h in human_tr]
        for space in ("joint", "task"):
            key = "feature" if space == "joint" else "feature_task_space"
            rr[key] = [
                feature(
                    human, robot, h, task, name, space, settings=s.feature, reachable=reach[name]
                )
                for h in human_tr
            ]
        rn = s.robot_noise
        rr["inverse_optimal"] = inverse_optimal(
            robot, X0_eval, weights[s.learner].weights, task, name, s.ilqg(), noise=rn
        )
        rr["inverse_optimal_alt"] = inverse_optimal(
            robot,
            X0_eval,
            weights[alt].weights,
            task,
            name,
            s.ilqg(),
            route="inverse_optimal_alt",
            noise=rn,
        )
        # Reference, not a transfer route: ILQG on the robot with the true weights, which
        # separates the learner's error from what the robot can do.
        rr["true_weights"] = inverse_optimal(
            robot, X0_eval, w_true, task, name, s.ilqg(), route="true_weights", noise=rn
        )
        routes[name] = rr
        tick()
    seconds[f"{task.name}/transfer"] = time.perf_counter() - t0

    # Scoring.
    t0 = time.perf_counter()
    hs = [_score(human, h, task, w_true, None) for h in human_tr]
    rollouts: dict[str, NDArray[np.float64]] = {}

    def rollout_block(plant: Plant, trs: list[Trajectory], key: str) -> dict[str, Any]:
        assert isinstance(task, FieldReachingTask)  # only the field task is rolled out
        out: dict[str, Any] = {}
        loops = ["open_loop"] + (["closed_loop"] if trs[0].policy is not None else [])
        for loop in loops:
            succ, lat, err = [], [], []
            for i, tr in enumerate(trs):
                ro = noisy_rollouts(
                    plant,
                    task,
                    tr.states[0],
                    tr.controls,
                    rng,
                    task.rollouts,
                    policy=tr.policy if loop == "closed_loop" else None,
                )
                succ.append(ro.success.mean())
                lat.append(ro.lateral_max)
                err.append(ro.endpoint_error)
                if i == 0:
                    rollouts[f"{key}/{loop}"] = ro.hand
            out[loop] = {
                "success_rate": stats(succ),
                "lateral_deviation_max": stats(np.concatenate(lat)),
                "endpoint_error": stats(np.concatenate(err)),
                "rollouts_per_start": task.rollouts,
            }
        return out

    summary: dict[str, Any] = {
        "human": {
            "cost": stats([h["cost"] for h in hs]),
            "endpoint_error": stats([h["endpoint_error"] for h in hs]),
            "ilqg_status": _status_counts(ev),
            "demonstrations": {
                "cost": stats([w_true @ r.psi for r in demo]),
                "ilqg_status": _status_counts(demo),
            },
        }
    }
    if isinstance(task, HittingTask2D):
        summary["human"]["hit_speed"] = stats([h["hit_speed"] for h in hs])
    else:
        summary["human"]["lateral_deviation_max"] = stats([h["lateral_max"] for h in hs])
        summary["human"]["rollouts"] = rollout_block(human, human_tr, "human")
        summary["human"]["lateral_endpoint_stiffness"] = stats(
            [np.nanmean(h["Kx"][:, 0, 0]) for h in hs]
        )
    robots_out: dict[str, Any] = {}
    for name, rr in routes.items():
        robot = robots[name]
        block: dict[str, Any] = {}
        if "direct" not in rr:
            block["direct"] = {"omitted": NO_DIRECT}
        for route, trs in rr.items():
            sc = [_score(robot, tr, task, w_true, hs[i]["Kx"]) for i, tr in enumerate(trs)]
            e = [x["ellipses"] for x in sc]
            b: dict[str, Any] = {
                "cost": stats([x["cost"] for x in sc]),
                "endpoint_error": stats([x["endpoint_error"] for x in sc]),
                "ellipses": {
                    k: stats([getattr(x, k) for x in e])
                    for k in (
                        "area_ratio",
                        "shape_ratio",
                        "orientation_difference_deg",
                        "affine_invariant_distance",
                        "valid_fraction",
                    )
                },
                "ok_fraction": float(np.mean([t.ok for t in trs])),
                "diverged": int(sum(x["diverged"] for x in sc)),
            }
            if route == "direct":
                b["mapping"] = DIRECT_MAPPING
            if isinstance(task, HittingTask2D):
                b["hit_speed"] = stats([x["hit_speed"] for x in sc])
            else:
                b["lateral_deviation_max"] = stats([x["lateral_max"] for x in sc])
                b["rollouts"] = rollout_block(robot, trs, f"{name}/{route}")
                b["lateral_endpoint_stiffness"] = stats([np.nanmean(x["Kx"][:, 0, 0]) for x in sc])
            if route.startswith("feature"):
                for k in (
                    "tracking_error_rms",
                    "off_diagonal_residual",
                    "target_off_diagonal",
                    "reachable_distance_mean",
                    "reachable_distance_max",
                ):
                    b[k] = stats([t.info[k] for t in trs])
                b["tracker_flags"] = int(
                    np.bitwise_or.reduce([t.info["tracker_flags"] for t in trs])
                )
            if route in ("inverse_optimal", "inverse_optimal_alt", "true_weights"):
                b["ilqg_status"] = _status_counts([t.policy for t in trs])
            block[route] = b
        robots_out[name] = block
    summary["robots"] = robots_out
    angle, norm = weight_error(learned.weights, w_true)
    w_hat = w_true / w_true.sum()
    summary["mwal"] = {
        "basis_names": cost.names,
        "true": w_true.tolist(),
        "true_normalised": w_hat.tolist(),
        "learned": np.asarray(learned.weights).tolist(),
        "angle_deg": float(angle),
        "norm_error_normalised": float(np.linalg.norm(learned.weights - w_hat)),
        "alpha": s.alpha,
        "iterations": learned.iterations,
        "selected_iteration": int(learned.selected_iteration[0]),
        "select": "min_gap",
        "value_gap_final": float(learned.history.value_gap[-1, 0]),
        "value_gap_selected": float(
            learned.history.value_gap[int(learned.selected_iteration[0]) - 1, 0]
        )
        if learned.selected_iteration[0] > 0
        else None,
        "angle_deg_history": None
        if learned.history.angle_deg is None
        else learned.history.angle_deg[:, 0].tolist(),
        "forward_not_converged": int(learned.history.forward_failures.sum()),
        "forward_solves": int(learned.iterations * s.n_demonstrations),
    }
    if s.mujoco and isinstance(task, HittingTask2D):
        summary["mujoco_ball"] = _ball_column(routes, robots, task)
    assert kkt.kkt is not None
    summary["learner"] = s.learner
    summary["inverse_kkt"] = {
        "basis_names": cost.names,
        "learned": np.asarray(kkt.weights).tolist(),
        "angle_deg": kkt.angle_deg,
        "norm_error_normalised": float(np.linalg.norm(kkt.weights - w_hat)),
        "residual": kkt.kkt.residual,
        "singular_values": kkt.kkt.singular_values.tolist(),
        "identified": kkt.kkt.identified,
        "undetermined": kkt.kkt.undetermined.tolist(),
        "noise_iterations": kkt.kkt.noise_iterations,
        "scale": kkt.kkt.scale,
    }
    summary["solves"] = _solve_counts(demo, ev, routes, learned, s)
    summary["ordering"] = _ordering(summary, task)
    seconds[f"{task.name}/scoring"] = time.perf_counter() - t0
    tick()
    return TaskResult(task, summary, human_tr, routes, learned, weights, rollouts)


def _ball_column(
    routes: dict[str, dict[str, list[Trajectory]]], robots: dict[str, Plant], task: HittingTask2D
) -> dict[str, Any]:
    """Per robot: every route's commands from the first evaluation start struck against a
    ball in MuJoCo; the exit speeds, the model's hand speeds and both orderings."""
    from ...mujoco.ball import hit_ball

    out: dict[str, Any] = {}
    for name, rr in routes.items():
        commands: dict[str, ArrayLike] = {r: trs[0].controls for r, trs in rr.items() if trs}
        x0 = next(iter(rr.values()))[0].states[0]
        res = hit_ball(robots[name], commands, x0, task)
        out[name] = {
            "routes": {
                r: {
                    "ball_speed": h.ball_speed,
                    "ball_speed_along": h.ball_speed_along,
                    "hand_speed_model": h.hand_speed_model,
                    "hit": h.hit,
                }
                for r, h in res.hits.items()
            },
            "order_by_ball": res.order_by_ball,
            "order_by_hand": res.order_by_hand,
            "kendall_tau": res.kendall_tau,
        }
    return out


def _solve_counts(
    demo: list[Any],
    ev: list[Any],
    routes: dict[str, dict[str, list[Trajectory]]],
    learned: MWALResult,
    s: ArmStudySettings,
) -> dict[str, Any]:
    """Converged and unconverged ILQG solves per stage (MWAL's warm-started forward solves
    counted apart: they are part of MWAL's iteration, not of the transfer)."""

    def count(results: list[Any]) -> dict[str, int]:
        n_ok = int(sum(bool(r.converged) for r in results))
        return {"converged": n_ok, "not_converged": len(results) - n_ok}

    out: dict[str, Any] = {"demonstrations": count(demo), "human_evaluation": count(ev)}
    for route in ("inverse_optimal", "inverse_optimal_alt", "true_weights"):
        out[route] = count([t.policy for rr in routes.values() for t in rr[route]])
    out["total_not_converged"] = int(sum(v["not_converged"] for v in out.values()))
    fails = int(learned.history.forward_failures.sum())
    out["mwal_forward"] = {
        "solves": int(learned.iterations * s.n_demonstrations),
        "not_converged": fails,
    }
    return out


def _ordering(summary: dict[str, Any], task: Task) -> dict[str, Any]:
    """Route orderings by mean true cost, per robot, and checks of the 1-DOF findings."""
    out: dict[str, Any] = {}
    for name, block in summary["robots"].items():
        means = {  # a route whose every trajectory diverged ranks last
            r: (math.inf if b["cost"]["mean"] is None else b["cost"]["mean"])
            for r, b in block.items()
            if "cost" in b and r in ROUTES
        }
        ref = block["true_weights"]["cost"]["mean"]
        others = [means[r] for r in means if r != "inverse_optimal"]
        regret = gap = None
        if ref is not None and others and math.isfinite(means["inverse_optimal"]):
            regret = means["inverse_optimal"] - ref
            gap = min(others) - ref
        o: dict[str, Any] = {
            "best_to_worst": sorted(means, key=means.__getitem__),
            "inverse_optimal_beats_all": all(means["inverse_optimal"] < v for v in others),
            "regret": regret,
            "gap_best_other_to_reference": gap,
            "regret_fraction_of_gap": None if not gap else regret / gap,
            "inverse_optimal_beats_feature": means["inverse_optimal"] < means["feature"],
            "inverse_optimal_beats_direct": means["inverse_optimal"] < means["direct"]
            if "direct" in means
            else None,
        }
        if isinstance(task, FieldReachingTask):
            sr = {
                r: b["rollouts"]["open_loop"]["success_rate"]["mean"] or 0.0
                for r, b in block.items()
                if "rollouts" in b and r in ROUTES
            }
            o["open_loop_success_best_to_worst"] = sorted(sr, key=lambda r: -sr[r])
        out[name] = o
    return out


def run(settings: ArmStudySettings | None = None, progress: bool = False) -> ArmStudyResult:
    """Run the study on both tasks.

    Parameters
    ----------
    settings : ArmStudySettings, optional
        Default ``ArmStudySettings()``.
    progress : bool, optional
        A progress bar on stderr.

    Returns
    -------
    ArmStudyResult

    Raises
    ------
    ValueError
        If the settings are invalid.
    """
    s = ArmStudySettings() if settings is None else settings
    s.validate()
    seconds: dict[str, float] = {}
    total = 2 * (s.mwal_iterations + 2 + len(ROBOTS)) + 1
    bar = tqdm(total=total, desc="arm", unit="step", leave=False) if progress else None

    def tick(n: int = 1) -> None:
        if bar is not None:
            bar.update(n)

    t0 = time.perf_counter()
    human = HumanArm()
    robots, calibration = calibrated_arms(human)
    robots = {n: robots[n] for n in ROBOTS}
    reach = {n: reachable_features(r, s.reachable_samples, seed=s.seed) for n, r in robots.items()}
    calibration["reachable"] = {
        n: {"samples": int(r.u.shape[0]), "ranges": robots[n].ranges().as_dict()}
        for n, r in reach.items()
    }
    seconds["calibration"] = time.perf_counter() - t0
    tick()
    rng = np.random.default_rng(s.seed)
    tasks: dict[str, TaskResult] = {}
    for task in (s.hitting, s.field):
        log.info("arm study: task %s", task.name)
        tasks[task.name] = _run_task(task, human, robots, reach, s, rng, tick, seconds)
    if bar is not None:
        bar.close()
    seconds["total"] = float(sum(seconds.values()))
    return ArmStudyResult(s, tasks, calibration, {"human_arm": human, **robots}, seconds)


def _json_ready(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _json_ready(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_ready(v) for v in x]
    if isinstance(x, np.ndarray):
        return _json_ready(x.tolist())
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


LABELS = {
    "human": "human",
    "direct": "direct",
    "feature": "feature (joint)",
    "feature_task_space": "feature (task space)",
    "inverse_optimal": "inverse optimal",
    "inverse_optimal_alt": "(inverse optimal, the other learner's weights)",
    "true_weights": "(reference: ILQG, true weights)",
    "coupled_vsa_arm": "coupled VSA arm",
    "maccepa_arm": "MACCEPA arm",
    "qbmove_arm": "qbmove arm",
}


def markdown(summary: dict[str, Any], seconds: dict[str, float]) -> str:
    """The study as Markdown (arm.md): per task the cost table, success rates and ellipses.

    Parameters
    ----------
    summary : dict
        ``ArmStudyResult.summary()``.
    seconds : dict
        Wall time of each stage [s].

    Returns
    -------
    str
    """

    def c(d: dict[str, Any] | None, f: str = ".4f") -> str:
        if d is None or d.get("mean") is None:
            return "-"
        return f"{d['mean']:{f}} ± {d['sd']:{f}}"

    lines = ["# Arm study: transfer of two-link arm impedance to three robot arms", ""]
    for tname, t in summary["tasks"].items():
        st = summary["settings"][tname]
        lines += [f"## Task: {tname}", ""]
        h = t["human"]
        lines += [
            f"Human (ILQG, noise m = {st['noise']}): true cost {c(h['cost'])}, endpoint error "
            f"{c(h['endpoint_error'], '.4f')} m, ILQG status {h['ilqg_status']}; demonstrations "
            f"{c(h['demonstrations']['cost'])} (status {h['demonstrations']['ilqg_status']}).",
            "",
        ]
        extra = "hit speed [m/s]" if tname == "hitting" else "open-loop / closed-loop success"
        lines += [
            f"| robot | route | true cost (mean ± sd, n) | endpoint error [m] | {extra} | area ratio | shape ratio | orientation diff [deg] | AI distance |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        if tname == "field":
            ro = h["rollouts"]
            lines.append(
                f"| human | ILQG | {c(h['cost'])} (n={h['cost']['n']}) | {c(h['endpoint_error'])} | "
                f"{ro['open_loop']['success_rate']['mean']:.2f} / {ro['closed_loop']['success_rate']['mean']:.2f} | 1 | 1 | 0 | 0 |"
            )
        else:
            lines.append(
                f"| human | ILQG | {c(h['cost'])} (n={h['cost']['n']}) | {c(h['endpoint_error'])} | "
                f"{c(h['hit_speed'], '.3f')} | 1 | 1 | 0 | 0 |"
            )
        for rname, block in t["robots"].items():
            for route in ROWS:
                b = block.get(route)
                if b is None:
                    continue
                if "omitted" in b:
                    lines.append(f"| {LABELS[rname]} | direct | - ({b['omitted']}) | | | | | | |")
                    continue
                if tname == "field":
                    r = b["rollouts"]
                    cl = r.get("closed_loop")
                    x = f"{r['open_loop']['success_rate']['mean']:.2f} / " + (
                        f"{cl['success_rate']['mean']:.2f}" if cl else "-"
                    )
                else:
                    x = c(b["hit_speed"], ".3f")
                e = b["ellipses"]
                lines.append(
                    f"| {LABELS[rname]} | {LABELS[route]} | {c(b['cost'])} (n={b['cost']['n']}) | "
                    f"{c(b['endpoint_error'])} | {x} | {c(e['area_ratio'], '.2f')} | "
                    f"{c(e['shape_ratio'], '.2f')} | {c(e['orientation_difference_deg'], '.1f')} | "
                    f"{c(e['affine_invariant_distance'], '.2f')} |"
                )
        lines.append("")
        fr = []
        for rname, block in t["robots"].items():
            b = block["feature"]
            fr.append(
                f"{LABELS[rname]}: tracking error {b['tracking_error_rms']['mean']:.3f}, "
                f"|K_01| residual {b['off_diagonal_residual']['mean']:.3f} N m/rad of "
                f"{b['target_off_diagonal']['mean']:.3f}, distance to the reachable set "
                f"{b['reachable_distance_mean']['mean']:.3f} (max {b['reachable_distance_max']['mean']:.3f})"
            )
        lines += ["Feature route (joint space): " + "; ".join(fr) + ".", ""]
        if "mujoco_ball" in t:
            for rname, b in t["mujoco_ball"].items():
                cells = ", ".join(
                    f"{r} {v['ball_speed']:.2f} ({v['hand_speed_model']:.2f})"
                    for r, v in b["routes"].items()
                )
                lines += [
                    f"MuJoCo ball, {LABELS[rname]}, first start: exit speed [m/s] (model hand "
                    f"speed) {cells}; by ball {' > '.join(b['order_by_ball'])}, by hand "
                    f"{' > '.join(b['order_by_hand'])} (Kendall tau {b['kendall_tau']:.2f}).",
                    "",
                ]
        m = t["mwal"]
        k = t["inverse_kkt"]
        learner = "inverse KKT" if t["learner"] == "kkt" else "MWAL"
        lines += [
            f"Inverse optimal uses the weights of {learner}. Inverse KKT (noisy planner's "
            f"conditions, {k['noise_iterations']} gain iterations): learned "
            f"{np.round(k['learned'], 5).tolist()}, angle {k['angle_deg']:.3f} deg, residual "
            f"{k['residual']:.2e}, identified {k['identified']}.",
            "",
            "Inverse optimal's regret (its cost minus the reference's) as a fraction of the gap "
            "from the best other route to the reference: "
            + "; ".join(
                f"{LABELS[n]}: "
                + (
                    "-"
                    if o["regret_fraction_of_gap"] is None
                    else f"{o['regret_fraction_of_gap']:.3f}"
                )
                + (" (beats every other route)" if o["inverse_optimal_beats_all"] else "")
                for n, o in t["ordering"].items()
            ),
            "",
            f"ILQG solves not converged (demonstrations, evaluation, routes, reference): "
            f"{t['solves']['total_not_converged']}.",
            "",
            f"MWAL (pooled, alpha = {m['alpha']:g}, P = {m['iterations']}, iterate {m['selected_iteration']} "
            f"by the smallest value gap): learned {np.round(m['learned'], 5).tolist()}, true (normalised) "
            f"{np.round(m['true_normalised'], 5).tolist()}, angle {m['angle_deg']:.2f} deg; forward solves "
            f"not converged: {m['forward_not_converged']} of {m['forward_solves']}.",
            "",
            "Ordering by mean true cost (best to worst): "
            + "; ".join(
                f"{LABELS[n]}: {' < '.join(o['best_to_worst'])}" for n, o in t["ordering"].items()
            ),
            "",
        ]
    lines += ["Seconds: " + ", ".join(f"{k} {v:.2f}" for k, v in seconds.items()), ""]
    return "\n".join(lines)


def write(result: ArmStudyResult, out: Path, figures: bool = True) -> dict[str, Path]:
    """Write DIR/arm.json, DIR/arm.md and the figures (:mod:`.plots`).

    Parameters
    ----------
    result : ArmStudyResult
        What :func:`run` returns.
    out : Path
        Output folder (created).
    figures : bool, optional
        Also draw the figures.

    Returns
    -------
    dict
        Name -> path written.

    Raises
    ------
    OSError
        If the folder or a file cannot be written.
    """
    from .plots import plot_hand_paths, plot_joint_profiles

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    doc = result.summary()
    doc["seconds"] = {k: round(v, 4) for k, v in result.seconds.items()}
    paths = {"json": out / "arm.json", "md": out / "arm.md"}
    paths["json"].write_text(json.dumps(_json_ready(doc), indent=2, sort_keys=True) + "\n")
    paths["md"].write_text(markdown(result.summary(), result.seconds))
    if figures:
        for tname, t in result.tasks.items():
            p = out / f"arm_{tname}_paths.png"
            plot_hand_paths(t, result.plants, path=p)
            paths[f"{tname}_paths"] = p
            p = out / f"arm_{tname}_joints.png"
            plot_joint_profiles(t, result.plants, path=p)
            paths[f"{tname}_joints"] = p
    return paths


def main(out: Path, quick: bool = False, seed: int = 0, progress: bool = True) -> ArmStudyResult:
    """Run the study and write its files into ``out``.

    Parameters
    ----------
    out : Path
        Output folder.
    quick : bool, optional
        The reduced study (:meth:`ArmStudySettings.quick`).
    seed : int, optional
        The seed.
    progress : bool, optional
        A progress bar on stderr.

    Returns
    -------
    ArmStudyResult
    """
    s = ArmStudySettings.quick(seed) if quick else ArmStudySettings(seed=seed)
    res = run(s, progress=progress)
    write(res, out)
    return res
