"""The Burdet study (docs/studies/burdet.md): selective co-contraction in a divergent field.

For the six-muscle human arm, in the null field and in the divergent field of
:class:`~.task.BurdetTask`:

1. the **deterministic plan** (ILQG without noise: the optimum that ignores the noise), the
   **ILQG plan** with the task's noise (nominal commands and feedback gains), and the **robust
   open-loop plan** (:func:`impedance_transfer.open_loop.solve_task`: the sample average over
   K draws, warm started at the deterministic plan);
2. their endpoint stiffness ellipses at mid-movement and the co-contraction index;
3. ``rollouts`` noisy rollouts of each plan on common draws (RK4, ten substeps per step): open
   loop for every plan, and closed loop through ILQG's gains with a sensorimotor delay of 0, 30,
   60 and 100 ms (:mod:`impedance_transfer.delay`), and the robust plan closed loop through
   the noisy ILQG policy's gains about it;
4. the transfer of the robust plan to the robot arms by the pipeline's routes
   (:mod:`impedance_transfer.pipeline.routes`): direct (the coupled VSA arm), feature-based in
   joint space and in task space (which carries the endpoint stiffness ellipse), and the
   re-plan, the robust open-loop plan on the robot itself with the task's cost (the inverse
   optimal route with the true weights). Each scored by its ellipse and by open-loop noisy
   rollouts.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ... import _checks, arm, delay, ilqg, open_loop
from ...pipeline import routes
from ...pipeline.trajectory import Trajectory
from ...plants import HumanArm, Plant
from ...reachable import reachable_features
from ..arm.calibration import calibrated_arms
from ..bounds import size
from .analysis import cocontraction_index, ellipse, rollout_summary
from .task import BURDET_BETA, BurdetTask, lateral_stiffness_range

__all__ = ["BurdetSettings", "ROBOTS", "markdown", "run", "write"]

#: The robot arms, in table order.
ROBOTS = ("coupled_vsa_arm", "maccepa_arm", "qbmove_arm")
#: Closed-loop delays [s].
DELAYS = (0.0, 0.03, 0.06, 0.1)
#: RK4 substeps per step of the scoring rollouts.
SUBSTEPS = 10
#: w_u of the effort-weight sweep (docs/studies/burdet.md: how w_u is chosen).
EFFORT_WEIGHTS = (0.1, 1.0)
#: Command noise levels m of the noise sweep.
NOISE_LEVELS = (0.2,)
#: Hand-force levels sigma_f [N] of the force sweep.
FORCE_LEVELS = (0.7,)
#: Co-contraction references of the ceiling plans (:func:`_ceiling`).
CEILING_LEVELS = (0.0, 0.25, 0.5, 0.75, 1.0)


@dataclass
class BurdetSettings:
    """Settings of the study.

    Parameters
    ----------
    seed : int
        Seed of the planner's draws (seed) and of the rollouts' draws (seed + 1).
    samples : int
        K of the robust plans (128; the quick study's 64 fit their draws more closely: its
        null-field plan co-contracts about twice as much, docs/studies/burdet.md).
    rollouts : int
        Noisy rollouts per plan and delay.
    max_iterations : int
        Budget of each robust solve.
    robots : tuple of str
        Robot arms to transfer to (a subset of :data:`ROBOTS`).
    task : BurdetTask
        The divergent-field task (its ``beta``); the null field is ``beta = 0``.
    reachable_samples : int
        Samples of each robot's reachable feature set (the feature routes' start).
    effort_weights, noise_levels, force_levels : tuple of float
        w_u, m and sigma_f of the sensitivity sweeps (robust plans in both fields at each; the task's
        own value is the study's plans; empty: none).
    ceiling_levels : tuple of float
        Co-contraction references c of the ceiling plans (:func:`_ceiling`; empty: none).
    """

    seed: int = 0
    samples: int = 128
    rollouts: int = 1000
    max_iterations: int = 200
    robots: tuple[str, ...] = ROBOTS
    task: BurdetTask = field(default_factory=BurdetTask)
    reachable_samples: int = 2048
    effort_weights: tuple[float, ...] = EFFORT_WEIGHTS
    noise_levels: tuple[float, ...] = NOISE_LEVELS
    force_levels: tuple[float, ...] = FORCE_LEVELS
    ceiling_levels: tuple[float, ...] = CEILING_LEVELS

    @classmethod
    def quick(cls, seed: int = 0) -> BurdetSettings:
        """The reduced study for CI: fewer samples, rollouts and iterations, one robot."""
        return cls(
            seed=seed,
            samples=64,
            rollouts=200,
            max_iterations=60,
            robots=("coupled_vsa_arm",),
            reachable_samples=512,
            effort_weights=(),
            noise_levels=(),
            force_levels=(),
        )

    def validate(self) -> None:
        """Raises TypeError on a wrong-typed setting, ValueError on an out-of-range one."""
        _checks.field_types(self)
        for name, lo, hi in (
            ("samples", 1, open_loop.MAX_SAMPLES),
            ("rollouts", 1, 10**6),
            ("max_iterations", 0, 100_000),
        ):
            _checks.integer(name, getattr(self, name), lo=lo, hi=hi)
        size("reachable_samples", self.reachable_samples)  # studies.bounds.SIZE_BOUNDS
        _checks.integer("seed", self.seed, lo=0, hi=2**63 - 1)
        unknown = [r for r in self.robots if r not in ROBOTS]
        if unknown:
            raise ValueError(f"unknown robots {unknown}; valid: {list(ROBOTS)}")
        if not isinstance(self.task, BurdetTask) or self.task.beta <= 0:
            raise ValueError("task must be a BurdetTask with beta > 0")
        for key, bmin, bmax in (
            ("effort_weights", 0.0, 1e6),
            ("noise_levels", 0.0, 100.0),
            ("force_levels", 0.0, 1e4),
            ("ceiling_levels", 0.0, 1.0),
        ):
            vals = getattr(self, key)
            if len(vals) > 20 or not all(
                isinstance(w, (int, float)) and math.isfinite(w) and bmin <= w <= bmax for w in vals
            ):
                raise ValueError(
                    f"{key} must be at most 20 values in [{bmin}, {bmax}], got {vals!r}"
                )


def _start(plant: Plant, task: BurdetTask) -> np.ndarray:
    return np.r_[arm.inverse_kinematics(plant, task.start), 0.0, 0.0]


def _evaluate(
    plant: Plant,
    task: BurdetTask,
    x0: np.ndarray,
    U: np.ndarray,
    eps: np.ndarray,
    feps: np.ndarray,
    gains: np.ndarray | None = None,
    delays: tuple[float, ...] = (0.0,),
) -> dict[str, Any]:
    """Ellipse, co-contraction and rollouts of one plan (open loop, or with gains per delay)."""
    X = task.simulate(plant, x0, U)
    mid = task.steps // 2
    out: dict[str, Any] = {
        "ellipse": ellipse(plant, X, U, mid),
        "cocontraction": cocontraction_index(plant, U),
        "nominal_success": bool(task.success(plant, X)),
    }
    r = delay.rollouts(
        plant,
        x0,
        U,
        eps,
        dt=task.dt,
        noise=task.noise,
        substeps=SUBSTEPS,
        force_field=task.force_field(),
        force_noise=task.force_noise,
        force_eps=feps,
    )
    out["open_loop"] = rollout_summary(plant, task, r.states)
    out["paths"] = r.states
    if gains is not None:
        out["closed_loop"] = {}
        for d in delays:
            rc = delay.rollouts(
                plant,
                x0,
                U,
                eps,
                dt=task.dt,
                noise=task.noise,
                substeps=SUBSTEPS,
                force_field=task.force_field(),
                gains=gains,
                delay_s=d,
                force_noise=task.force_noise,
                force_eps=feps,
            )
            out["closed_loop"][f"{round(d * 1000)} ms"] = rollout_summary(plant, task, rc.states)
    return out


def _robust_plan(
    s: BurdetSettings,
    field_task: BurdetTask,
    plant: Any,
    x0: np.ndarray,
    cost: ilqg.Cost,
    u_init: Any,
) -> open_loop.OpenLoopResult:
    """The robust open-loop plan of ``cost`` on ``plant`` in the task's field, with the task's
    command and hand-force noise, warm started at ``u_init``."""
    return open_loop.solve(
        plant,
        x0,
        cost,
        field_task.horizon,
        field_task.dt,
        noise=field_task.noise_model(plant),
        samples=s.samples,
        seed=s.seed,
        u_init=u_init,
        force_field=field_task.force_field(),
        method=field_task.method,
        max_iterations=s.max_iterations,
        force_noise=field_task.force_noise,
    )


def _human(
    s: BurdetSettings, field_task: BurdetTask, eps: np.ndarray, feps: np.ndarray
) -> dict[str, Any]:
    human = HumanArm()
    x0 = _start(human, field_task)
    cost = field_task.cost_for(human)
    t0 = time.perf_counter()
    det = _ilqg_plan(human, field_task, x0, cost)
    noisy = _ilqg_plan(
        human, field_task, x0, cost, noise=field_task.noise_model(human), u_init=det.controls
    )
    t1 = time.perf_counter()
    rob = _robust_plan(s, field_task, human, x0, cost, det.controls)
    t2 = time.perf_counter()
    plans: dict[str, Any] = {
        "deterministic": _evaluate(human, field_task, x0, np.asarray(det.controls), eps, feps),
        "ilqg": _evaluate(
            human,
            field_task,
            x0,
            np.asarray(noisy.controls),
            eps,
            feps,
            gains=np.asarray(noisy.gains),
            delays=DELAYS,
        ),
        "robust": _evaluate(
            human,
            field_task,
            x0,
            rob.controls,
            eps,
            feps,
            gains=_gains_about(human, field_task, x0, rob.controls),
            delays=DELAYS,
        ),
    }
    plans["deterministic"]["solver"] = {"status": det.status.name, "iterations": det.iterations}
    plans["ilqg"]["solver"] = {"status": noisy.status.name, "iterations": noisy.iterations}
    plans["robust"]["solver"] = _solver_record(rob)
    plans["robust"]["controls"] = rob.controls
    return {"x0": x0, "plans": plans, "seconds": {"ilqg": t1 - t0, "robust": t2 - t1}}


#: The muscle groups of the ceiling plans: every muscle, and the shoulder and bi-articular pairs
#: (at mid-movement the pairs that stiffen the hand across the line; the elbow pair stiffens it
#: along the movement only, docs/studies/burdet.md).
CEILING_GROUPS = {"all": (0, 1, 2, 3, 4, 5), "shoulder_biarticular": (0, 1, 4, 5)}


def _ceiling(
    s: BurdetSettings, field_task: BurdetTask, eps: np.ndarray, feps: np.ndarray
) -> dict[str, list[dict[str, Any]]]:
    """What open-loop co-contraction can buy on the human arm. For each muscle group of
    :data:`CEILING_GROUPS` and each reference c, the deterministic plan of the task's cost with
    the group's effort ``w_u ((u - c) / range)^2`` instead of ``w_u (u / range)^2`` (c = 0: the
    deterministic plan), so that it holds those muscles near c while it reaches; its ellipse,
    co-contraction and open-loop success."""
    human = HumanArm()
    x0 = _start(human, field_task)
    lo, hi = human.command_bounds
    w = field_task.activation_weight
    out: dict[str, list[dict[str, Any]]] = {}
    for group, muscles in CEILING_GROUPS.items():
        out[group] = []
        for c in s.ceiling_levels:
            ref = [float(lo[k] + (c if k in muscles else 0.0) * (hi[k] - lo[k])) for k in range(6)]
            pull = tuple(
                ilqg.command_squared(k, ref[k], w / (hi[k] - lo[k]) ** 2) for k in range(human.S)
            )
            r = _ilqg_plan(human, field_task, x0, ilqg.Cost(field_task.cost().bases + pull))
            e = _evaluate(human, field_task, x0, np.asarray(r.controls), eps, feps)
            out[group].append({"c": float(c), **{k: v for k, v in e.items() if k != "paths"}})
    return out


#: The task settings of the sensitivity sweeps, by BurdetSettings field.
SWEEPS = {
    "effort_weights": "activation_weight",
    "noise_levels": "noise",
    "force_levels": "force_noise",
}


def _sweep(
    s: BurdetSettings,
    fields: dict[str, BurdetTask],
    eps: np.ndarray,
    feps: np.ndarray,
    setting: str,
    values: tuple[float, ...],
) -> list[dict[str, Any]]:
    """The robust plans of the human arm in both fields with the task's ``setting``
    (``activation_weight``, ``noise`` or ``force_noise``, ValueError otherwise) at each of ``values``, the deterministic plans
    beside them: their mid-movement ellipses, co-contraction and open-loop success. The task's
    own value is skipped (the study's plans are that row)."""
    from dataclasses import replace

    if setting not in SWEEPS.values():
        raise ValueError(f"setting must be one of {sorted(SWEEPS.values())}, got {setting!r}")
    human = HumanArm()
    out = []
    for v in values:
        if v == getattr(fields["divergent"], setting):
            continue
        row: dict[str, Any] = {"setting": setting, "value": float(v)}
        for fname, ft in fields.items():
            if setting == "activation_weight":
                t = replace(ft, activation_weight=float(v))
            elif setting == "noise":
                t = replace(ft, noise=float(v))
            else:
                t = replace(ft, force_noise=float(v))
            x0 = _start(human, t)
            cost = t.cost_for(human)
            det = _ilqg_plan(human, t, x0, cost)
            rob = _robust_plan(s, t, human, x0, cost, det.controls)
            row[fname] = {
                name: {
                    k: val
                    for k, val in _evaluate(human, t, x0, U, eps, feps).items()
                    if k != "paths"
                }
                for name, U in (
                    ("deterministic", np.asarray(det.controls)),
                    ("robust", rob.controls),
                )
            }
        row["shift"] = _shift(row["null"]["robust"], row["divergent"]["robust"])
        out.append(row)
    return out


def _ilqg_plan(
    plant: Plant, task: BurdetTask, x0: np.ndarray, cost: ilqg.Cost, **kw: Any
) -> ilqg.IlqgResult:
    """ILQG on ``cost`` over the task's horizon, step and field (noise-free unless ``kw``
    names a noise model), with the study's budget of 500 iterations."""
    return ilqg.solve(
        plant,
        x0,
        cost,
        horizon=task.horizon,
        dt=task.dt,
        force_field=task.force_field(),
        settings=ilqg.IlqgSettings(max_iterations=500),
        **kw,
    )


def _gains_about(plant: Plant, task: BurdetTask, x0: np.ndarray, U: np.ndarray) -> np.ndarray:
    """The noisy ILQG policy's gains about the commands U (one backward pass, U kept): the
    feedback the robust plan gets when it is scored closed loop."""
    r = ilqg.solve(
        plant,
        x0,
        task.cost_for(plant),
        horizon=task.horizon,
        dt=task.dt,
        force_field=task.force_field(),
        noise=task.noise_model(plant),
        u_init=U,
        settings=ilqg.IlqgSettings(max_iterations=0),
    )
    return np.asarray(r.gains)


def _solver_record(r: open_loop.OpenLoopResult) -> dict[str, Any]:
    return {
        "status": r.status,
        "iterations": r.iterations,
        "phi": r.cost,
        "nominal_cost": r.nominal_cost,
        "projected_gradient": r.projected_gradient,
        "samples": r.samples,
        "solve_time_s": r.solve_time_s,
    }


def _robot(
    s: BurdetSettings,
    name: str,
    robot: Plant,
    field_task: BurdetTask,
    demo: Trajectory,
    eps: np.ndarray,
    feps: np.ndarray,
    reach: Any,
) -> dict[str, Any]:
    human = HumanArm()
    x0 = _start(robot, field_task)
    out: dict[str, Any] = {}
    fs = routes.FeatureSettings.for_arms()
    candidates: dict[str, Any] = {}
    if robot.S == human.S:
        candidates["direct"] = lambda: routes.direct(human, robot, demo, field_task, name, x0=x0)
    candidates["feature_joint"] = lambda: routes.feature(
        human, robot, demo, field_task, name, space="joint", settings=fs, reachable=reach, x0=x0
    )
    candidates["feature_task_space"] = lambda: routes.feature(
        human, robot, demo, field_task, name, space="task", settings=fs, reachable=reach, x0=x0
    )
    for route, make in candidates.items():
        try:
            tr = make()
        except ValueError as e:  # a route that cannot run on this robot: say why
            out[route] = {"error": str(e)}
            continue
        U = np.asarray(tr.controls)
        res = _evaluate(robot, field_task, x0, U, eps, feps)
        if "off_diagonal_residual" in tr.info:
            res["off_diagonal_residual"] = float(tr.info["off_diagonal_residual"])
        out[route] = res
    # The re-plan: the robust open-loop plan on the robot, warm started at its deterministic plan.
    cost = field_task.cost_for(robot)
    det = _ilqg_plan(robot, field_task, x0, cost)
    rob = _robust_plan(s, field_task, robot, x0, cost, det.controls)
    out["deterministic"] = _evaluate(robot, field_task, x0, np.asarray(det.controls), eps, feps)
    out["replan"] = _evaluate(robot, field_task, x0, rob.controls, eps, feps)
    out["replan"]["solver"] = _solver_record(rob)
    return out


def run(s: BurdetSettings | None = None) -> dict[str, Any]:
    """Runs the study; the result holds arrays (paths) beside the JSON-ready figures."""
    s = BurdetSettings() if s is None else s
    s.validate()
    t_start = time.perf_counter()
    human = HumanArm()
    fields = {"null": s.task.with_beta(0.0), "divergent": s.task}
    N, S = s.task.steps, human.S
    res: dict[str, Any] = {
        "settings": {
            **{k: v for k, v in asdict(s).items() if k != "task"},
            "task": s.task.as_dict(),
            "delays_ms": [round(d * 1000) for d in DELAYS],
            "substeps": SUBSTEPS,
            "burdet_beta": BURDET_BETA,
        },
        "field_strength": {
            k: v.tolist() for k, v in lateral_stiffness_range(human, s.task).items()
        },
        "human": {},
        "robots": {},
        "seconds": {},
    }
    for fname, ft in fields.items():
        t0 = time.perf_counter()
        eps = np.random.default_rng(s.seed + 1).standard_normal((s.rollouts, N, S))
        feps = np.random.default_rng([s.seed + 1, 2]).standard_normal((s.rollouts, N, 2))
        res["human"][fname] = _human(s, ft, eps, feps)
        res["seconds"][f"human_{fname}"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    res["ceiling"] = _ceiling(s, fields["divergent"], eps, feps)
    res["sweeps"] = {}
    h = res["human"]
    for key, setting in SWEEPS.items():
        rows = _sweep(s, fields, eps, feps, setting, getattr(s, key))
        if rows:
            own = {
                "setting": setting,
                "value": float(getattr(s.task, setting)),
                "study": True,
                **{f: {p: h[f]["plans"][p] for p in ("deterministic", "robust")} for f in fields},
                "shift": _shift(h["null"]["plans"]["robust"], h["divergent"]["plans"]["robust"]),
            }
            rows = sorted(rows + [own], key=lambda r: r["value"])
        res["sweeps"][setting] = rows
    res["seconds"]["ceiling_and_sweeps"] = time.perf_counter() - t0
    robots, _ = calibrated_arms(human)
    for name in s.robots:
        t0 = time.perf_counter()
        robot = robots[name]
        reach = reachable_features(robot, s.reachable_samples, seed=s.seed)
        res["robots"][name] = {}
        for fname, ft in fields.items():
            hp = res["human"][fname]
            demo = Trajectory(
                route="demonstration",
                plant="human",
                states=ft.simulate(human, hp["x0"], hp["plans"]["robust"]["controls"]),
                controls=hp["plans"]["robust"]["controls"],
                dt=ft.dt,
            )
            eps = np.random.default_rng(s.seed + 1).standard_normal((s.rollouts, N, robot.S))
            feps = np.random.default_rng([s.seed + 1, 2]).standard_normal((s.rollouts, N, 2))
            res["robots"][name][fname] = _robot(s, name, robot, ft, demo, eps, feps, reach)
        res["seconds"][name] = time.perf_counter() - t0
    res["summary"] = summary(res)
    res["seconds"]["total"] = time.perf_counter() - t_start
    return res


def _ratio(a: float, b: float) -> float:
    return a / b if b else float("nan")


def _axis_turn(null: dict[str, Any], div: dict[str, Any]) -> float:
    """How far the major axis turned towards the lateral (x) direction [deg], > 0: towards."""

    def off_lateral(a: float) -> float:
        return min(a, 180.0 - a)  # angle between the axis and the x axis, in [0, 90]

    return off_lateral(null["major_axis_deg"]) - off_lateral(div["major_axis_deg"])


def _shift(plan_null: dict[str, Any], plan_div: dict[str, Any]) -> dict[str, float]:
    en, ed = plan_null["ellipse"], plan_div["ellipse"]
    return {
        "lateral_ratio": _ratio(ed["lateral"], en["lateral"]),
        "along_change": _ratio(ed["along"], en["along"]) - 1.0,
        "axis_turn_deg": _axis_turn(en, ed),
        "cocontraction_ratio": _ratio(plan_div["cocontraction"], plan_null["cocontraction"]),
    }


def summary(res: dict[str, Any]) -> dict[str, Any]:
    """The must-show figures: the divergent-vs-null shifts and the success rates."""
    h = res["human"]
    out: dict[str, Any] = {"human": {}}
    for plan in ("deterministic", "ilqg", "robust"):
        out["human"][plan] = {
            **_shift(h["null"]["plans"][plan], h["divergent"]["plans"][plan]),
            "success_divergent": h["divergent"]["plans"][plan]["open_loop"]["success"],
            "success_null": h["null"]["plans"][plan]["open_loop"]["success"],
        }
    out["human"]["null_cocontraction"] = {
        plan: h["null"]["plans"][plan]["cocontraction"] for plan in ("deterministic", "robust")
    }
    out["robots"] = {}
    for name, r in res["robots"].items():
        out["robots"][name] = {}
        for route in r["divergent"]:
            if "error" in r["divergent"][route] or "error" in r["null"].get(route, {"error": 1}):
                out["robots"][name][route] = {"error": r["divergent"][route].get("error", "")}
                continue
            out["robots"][name][route] = {
                **_shift(r["null"][route], r["divergent"][route]),
                "success_divergent": r["divergent"][route]["open_loop"]["success"],
            }
    return out


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items() if k not in ("paths", "controls", "x0")}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    return x


def _f(v: Any, fmt: str = "{:.2f}") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return fmt.format(v)


def markdown(res: dict[str, Any]) -> str:
    """The study's tables as Markdown."""
    st = res["settings"]
    t = st["task"]
    lines = [
        "# Burdet protocol: divergent-field reaching",
        "",
        f"Reach {t['start']} -> {t['target']} m in {t['horizon']} s ({st['task']['dt']} s steps); "
        f"divergent field beta = {t['beta']} N/m (Burdet et al. 2001: {st['burdet_beta']:.0f} N/m "
        f"on human arms); noise m = {t['noise']}; robust plans: K = {st['samples']} draws; "
        f"{st['rollouts']} noisy rollouts per plan (RK4, {st['substeps']} substeps per step).",
        "",
        "Lateral endpoint stiffness of the human arm along the reach [N/m]: relaxed "
        + ", ".join(f"{v:.0f}" for v in res["field_strength"]["relaxed"])
        + "; fully co-contracted "
        + ", ".join(f"{v:.0f}" for v in res["field_strength"]["cocontracted"])
        + ".",
        "",
        "## Human arm",
        "",
        "| field | plan | K_xx lateral [N/m] | K_yy along [N/m] | major axis [deg] | "
        "co-contraction | open-loop success | lateral SD at T [mm] | solver |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for fname in ("null", "divergent"):
        for plan, p in res["human"][fname]["plans"].items():
            e = p["ellipse"]
            lines.append(
                f"| {fname} | {plan} | {_f(e['lateral'], '{:.1f}')} | {_f(e['along'], '{:.1f}')} | "
                f"{_f(e['major_axis_deg'], '{:.0f}')} | {_f(p['cocontraction'], '{:.3f}')} | "
                f"{_f(p['open_loop']['success'])} | "
                f"{_f(1000 * p['open_loop']['lateral_sd_end'], '{:.1f}')} | "
                f"{p['solver']['status']} ({p['solver']['iterations']} it) |"
            )
    lines += [
        "",
        "Divergent vs null field (mid-movement ellipse):",
        "",
        "| plan | lateral stiffness ratio | along-movement change | major axis turned "
        "towards lateral [deg] | co-contraction ratio | success (divergent) | success (null) |",
        "|---|---|---|---|---|---|---|",
    ]
    for plan in ("deterministic", "ilqg", "robust"):
        v = res["summary"]["human"][plan]
        lines.append(
            f"| {plan} | {_f(v['lateral_ratio'])} | {_f(100 * v['along_change'], '{:+.0f} %')} | "
            f"{_f(v['axis_turn_deg'], '{:+.0f}')} | {_f(v['cocontraction_ratio'])} | "
            f"{_f(v['success_divergent'])} | {_f(v['success_null'])} |"
        )
    nc = res["summary"]["human"]["null_cocontraction"]
    lines += [
        "",
        f"Null field: co-contraction index of the robust plan {nc['robust']:.3f}, of the "
        f"deterministic plan {nc['deterministic']:.3f}.",
        "",
        "Closed loop with a sensorimotor delay (success rate): ILQG's plan through its gains, "
        "and the robust plan through the noisy ILQG policy's gains about it:",
        "",
        "| field | plan | " + " | ".join(f"{d} ms" for d in st["delays_ms"]) + " | open loop |",
        "|---|---|" + "---|" * (len(st["delays_ms"]) + 1),
    ]
    for fname in ("null", "divergent"):
        for plan in ("ilqg", "robust"):
            p = res["human"][fname]["plans"][plan]
            lines.append(
                f"| {fname} | {plan} | "
                + " | ".join(_f(p["closed_loop"][f"{d} ms"]["success"]) for d in st["delays_ms"])
                + f" | {_f(p['open_loop']['success'])} |"
            )
    for group, rows in res.get("ceiling", {}).items():
        lines += [
            "",
            f"Ceiling ({group.replace('_', ' and ')} muscles): deterministic plans held near "
            "co-contraction c (effort about c), divergent field:",
            "",
            "| c | co-contraction | K_xx [N/m] | K_yy [N/m] | open-loop success | "
            "lateral SD at T [mm] |",
            "|---|---|---|---|---|---|",
        ]
        for p in rows:
            e = p["ellipse"]
            lines.append(
                f"| {p['c']:.2f} | {_f(p['cocontraction'], '{:.3f}')} | "
                f"{_f(e['lateral'], '{:.1f}')} | {_f(e['along'], '{:.1f}')} | "
                f"{_f(p['open_loop']['success'])} | "
                f"{_f(1000 * p['open_loop']['lateral_sd_end'], '{:.1f}')} |"
            )
    for setting, rows in res.get("sweeps", {}).items():
        if not rows:
            continue
        lines += [
            "",
            f"Sensitivity to {setting} (robust plans; deterministic in brackets):",
            "",
            f"| {setting} | co-contraction null | co-contraction divergent | lateral ratio | "
            "along change | axis turn [deg] | success null | success divergent |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for row in rows:
            n, d, v = row["null"], row["divergent"], row["shift"]
            lines.append(
                f"| {row['value']:g}{' (study)' if row.get('study') else ''} | "
                f"{_f(n['robust']['cocontraction'], '{:.3f}')} "
                f"({_f(n['deterministic']['cocontraction'], '{:.3f}')}) | "
                f"{_f(d['robust']['cocontraction'], '{:.3f}')} | {_f(v['lateral_ratio'])} | "
                f"{_f(100 * v['along_change'], '{:+.0f} %')} | "
                f"{_f(v['axis_turn_deg'], '{:+.0f}')} | "
                f"{_f(n['robust']['open_loop']['success'])} "
                f"({_f(n['deterministic']['open_loop']['success'])}) | "
                f"{_f(d['robust']['open_loop']['success'])} "
                f"({_f(d['deterministic']['open_loop']['success'])}) |"
            )
    lines += [
        "",
        "## Robot arms (transfer of the human's robust plan)",
        "",
        "| robot | route | field | K_xx [N/m] | K_yy [N/m] | major axis [deg] | "
        "co-contraction | open-loop success |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, r in res["robots"].items():
        for route in r["divergent"]:
            for fname in ("null", "divergent"):
                p = r[fname].get(route, {})
                if "error" in p:
                    lines.append(f"| {name} | {route} | {fname} | - ({p['error']}) | | | | |")
                    continue
                e = p["ellipse"]
                lines.append(
                    f"| {name} | {route} | {fname} | {_f(e['lateral'], '{:.1f}')} | "
                    f"{_f(e['along'], '{:.1f}')} | {_f(e['major_axis_deg'], '{:.0f}')} | "
                    f"{_f(p['cocontraction'], '{:.3f}')} | {_f(p['open_loop']['success'])} |"
                )
    lines += [
        "",
        "| robot | route | lateral stiffness ratio | along-movement change | axis turn [deg] | "
        "success (divergent) |",
        "|---|---|---|---|---|---|",
    ]
    for name, r in res["summary"]["robots"].items():
        for route, v in r.items():
            if "error" in v:
                continue
            lines.append(
                f"| {name} | {route} | {_f(v['lateral_ratio'])} | "
                f"{_f(100 * v['along_change'], '{:+.0f} %')} | {_f(v['axis_turn_deg'], '{:+.0f}')} | "
                f"{_f(v['success_divergent'])} |"
            )
    lines += [
        "",
        "Seconds: " + ", ".join(f"{k} {v:.1f}" for k, v in res["seconds"].items()) + ".",
        "",
    ]
    return "\n".join(lines)


def write(res: dict[str, Any], out: str | Path) -> dict[str, Path]:
    """``burdet.json``, ``burdet.md`` and the figures in ``out``."""
    from .figures import plot_ellipses, plot_paths

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    paths = {"json": d / "burdet.json", "md": d / "burdet.md"}
    paths["json"].write_text(json.dumps(_jsonable(res), indent=1))
    paths["md"].write_text(markdown(res))
    paths["ellipses"] = plot_ellipses(res, d / "burdet_ellipses.png")
    paths["paths"] = plot_paths(res, d / "burdet_paths.png")
    return paths
