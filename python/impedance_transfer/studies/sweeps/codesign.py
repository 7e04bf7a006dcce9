"""Robot co-design: which MACCEPA and Edinburgh SEA design reproduces or beats the expert.

Each configuration is one robot design: the robot's parameters calibrated to the expert
(``studies.table1.calibration.calibrated_robots``, the design of Table I) with some of its
design parameters scaled (``scale``) or set (``values``): the MACCEPA's spring constant kappa,
lever lengths B and C, pretension pulley radius r and command ranges u1_max, u2_max; the SEA's
spring constant kappa and rest length s0, lever L, pivot offsets h and d, attachment radius a
and command range u_max. The design's link inertia and damping stay the expert's (Sec. IV-A).
:func:`design_task` transfers the expert's optimal movements from fresh start states to that
design by the feature route and by the inverse-optimal route (ILQG with MWAL's learnt weights),
plus the design's own optimum under the true weights (what the design can do at best), and
scores each with the expert's true cost (33).

The expert, its demonstrations, MWAL's weights and the expert's movements from the evaluation
starts depend only on (expert regime, seed, sizes, alpha): they are computed once per worker
process (:func:`expert_setup`, cached) and are the same in every process, so the results do not
depend on the backend. :func:`report` ranks the designs and draws the trade-off of cost
against the actuator's peak torque.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ... import ilqg
from ...hitting import HittingTask, hitting_values, solve_hitting
from ...mwal import Demonstrations, MWALSettings, mwal
from ...pipeline import feature, inverse_optimal, score
from ...plants import EdinburghSEA, Maccepa, Plant
from ..bounds import size
from ..table1 import REGIME_DEFAULTS, Table1Settings, ilqg_forward, start_states
from ..table1.calibration import calibrated_robots
from ..table1.expert import expert_for

__all__ = ["DESIGN_PARAMETERS", "ExpertSetup", "design_task", "expert_setup", "report"]

#: Design parameters the sweep may change, per robot (units in ``docs/models.md``).
DESIGN_PARAMETERS: dict[str, dict[str, str]] = {
    "maccepa": {
        "kappa": "N/m",
        "B": "m",
        "C": "m",
        "r": "m",
        "u1_max": "rad",
        "u2_max": "rad",
    },
    "edinburgh_sea": {
        "kappa": "N/m",
        "s0": "m",
        "L": "m",
        "h": "m",
        "d": "m",
        "a": "m",
        "u_max": "rad",
    },
}
_CLASSES: dict[str, type[Plant]] = {"maccepa": Maccepa, "edinburgh_sea": EdinburghSEA}


@dataclass(frozen=True)
class ExpertSetup:
    """What every design of one sweep shares.

    Parameters
    ----------
    expert : Plant
        The wrist.
    robots : dict
        The calibrated robots' parameters (the centre of the design space).
    X0 : numpy.ndarray
        Evaluation start states, shape (n, 2).
    expert_controls : numpy.ndarray
        The expert's optimal commands from them, shape (n, T, 2).
    expert_cost : float
        Their mean true cost (33).
    weights : numpy.ndarray
        MWAL's learnt weights (pooled).
    task : HittingTask
        The task.
    settings : IlqgSettings
        The ILQG settings of the study's solves.
    """

    expert: Plant
    robots: dict[str, dict[str, Any]]
    X0: NDArray[np.float64]
    expert_controls: NDArray[np.float64]
    expert_cost: float
    weights: NDArray[np.float64]
    task: HittingTask
    settings: ilqg.IlqgSettings


@lru_cache(maxsize=4)
def expert_setup(
    expert: str = "paper_cost",
    seed: int = 0,
    n_demonstrations: int = 20,
    n_evaluation: int = 20,
    alpha: float | None = None,
    mwal_iterations: int = 150,
) -> ExpertSetup:
    """The expert, the calibrated robots, the evaluation starts and MWAL's weights, as in the
    simulation study (:func:`impedance_transfer.studies.table1.run`, same seeding).

    Parameters
    ----------
    expert : {'printed', 'paper_cost'}, optional
        The expert regime.
    seed : int, optional
        Seed of the start states.
    n_demonstrations, n_evaluation : int, optional
        Demonstrations of MWAL and evaluation starts of the scores.
    alpha : float, optional
        MWAL's rate; None: the regime's.
    mwal_iterations : int, optional
        MWAL's P.

    Returns
    -------
    ExpertSetup

    Raises
    ------
    ValueError
        If the regime is unknown.
    """
    for name, v in (
        ("n_demonstrations", n_demonstrations),
        ("n_evaluation", n_evaluation),
        ("mwal_iterations", mwal_iterations),
    ):
        size(name, v)  # studies.bounds.SIZE_BOUNDS, before any solve
    task = HittingTask()
    ils = Table1Settings().ilqg_settings()  # the study's ILQG tolerance
    w_true = np.asarray(task.weights, dtype=float)
    rng = np.random.default_rng(seed)
    X0_demo = start_states(rng, n_demonstrations, (-20.0, 0.0))
    X0 = start_states(rng, n_evaluation, (-20.0, 0.0))
    wrist, _ = expert_for(expert, (-20.0, 0.0), task, settings=ils)
    robots, _ = calibrated_robots(None, wrist, str(REGIME_DEFAULTS[expert]["maccepa_calibration"]))
    demo = solve_hitting(wrist, X0_demo, w_true, task, settings=ils)
    a = float(REGIME_DEFAULTS[expert]["alpha"] if alpha is None else alpha)

    def bases(X: NDArray[np.float64], U: NDArray[np.float64]) -> NDArray[np.float64]:
        return hitting_values(wrist, X, U, task)

    pooled = mwal(
        Demonstrations(demo.states, demo.controls),
        bases,
        ilqg_forward(wrist, task, ils),
        MWALSettings(alpha=a, iterations=mwal_iterations, convention="cost"),
    )
    ev = solve_hitting(wrist, X0, w_true, task, settings=ils)
    return ExpertSetup(
        expert=wrist,
        robots={k: dict(r.params) for k, r in robots.items()},
        X0=X0,
        expert_controls=ev.controls,
        expert_cost=float(np.mean(ev.cost)),
        weights=np.asarray(pooled.weights, dtype=float),
        task=task,
        settings=ils,
    )


def _design(
    robot: str, base: Mapping[str, Any], scale: Mapping[str, float], values: Mapping[str, float]
) -> dict[str, Any]:
    allowed = DESIGN_PARAMETERS[robot]
    for name in [*scale, *values]:
        if name not in allowed:
            raise ValueError(
                f"{robot} design parameter must be one of {sorted(allowed)}, got {name!r}"
            )
    p = dict(base)
    for k, f in scale.items():
        if not (math.isfinite(f) and f > 0):
            raise ValueError(f"scale.{k} must be positive and finite, got {f!r}")
        p[k] = float(p[k]) * float(f)
    for k, v in values.items():
        p[k] = float(v)
    return p


def _peak_torque(robot: Plant, states: NDArray[np.float64], controls: NDArray[np.float64]) -> float:
    """The largest |tau| along trajectories (N, T+1, 2) under commands (N, T, S) [N m]."""
    q = states[:, :-1, :1].reshape(-1, 1)
    qd = states[:, :-1, 1:2].reshape(-1, 1)
    tau = robot.torque(q, qd, controls.reshape(-1, robot.S))
    return float(np.max(np.abs(tau)))


def design_task(
    robot: str,
    scale: dict[str, float] | None = None,
    values: dict[str, float] | None = None,
    expert: str = "paper_cost",
    seed: int = 0,
    n_demonstrations: int = 20,
    n_evaluation: int = 20,
    alpha: float | None = None,
    mwal_iterations: int = 150,
) -> dict[str, Any]:
    """Score one robot design with the expert's cost (33) on the feature and inverse-optimal
    routes (and the design's own optimum).

    Parameters
    ----------
    robot : {'maccepa', 'edinburgh_sea'}
        The actuator.
    scale : dict, optional
        Design parameter -> factor on its calibrated value.
    values : dict, optional
        Design parameter -> value (replaces the calibrated one).
    expert : {'printed', 'paper_cost'}, optional
        The expert regime.
    seed, n_demonstrations, n_evaluation, alpha, mwal_iterations : optional
        As for :func:`expert_setup`.

    Returns
    -------
    dict
        ``params`` (the design), ``ranges`` (q0, k), ``expert_cost``, per route
        ("feature", "inverse_optimal", "optimal") the mean and sd cost, reached fraction
        (within 2 deg), mean impact velocity; ``peak_torque`` [N m] of the inverse-optimal
        movements; ``beats_expert_by`` (expert cost - inverse-optimal cost).

    Raises
    ------
    ValueError
        If the robot or a design parameter is unknown, a factor is not positive, or the
        design is not a valid plant.
    """
    if robot not in _CLASSES:
        raise ValueError(f"robot must be one of {sorted(_CLASSES)}, got {robot!r}")
    st = expert_setup(
        expert,
        int(seed),
        size("n_demonstrations", n_demonstrations),
        size("n_evaluation", n_evaluation),
        None if alpha is None else float(alpha),
        size("mwal_iterations", mwal_iterations),
    )
    params = _design(robot, st.robots[robot], scale or {}, values or {})
    plant = _CLASSES[robot](**params)
    r = plant.ranges()
    task, n = st.task, st.X0.shape[0]
    tol = np.deg2rad(2.0)

    def summary(costs: list[float], states: NDArray[np.float64]) -> dict[str, Any]:
        err = np.abs(states[:, -1, 0] - task.q_target)
        return {
            "mean": float(np.mean(costs)),
            "sd": float(np.std(costs, ddof=1)) if len(costs) > 1 else 0.0,
            "reached_fraction": float(np.mean(err < tol)),
            "impact_velocity": float(np.mean(states[:, -1, 1])),
        }

    demos = [
        score(st.expert, task, st.X0[i], st.expert_controls[i], "demonstration", "expert")
        for i in range(n)
    ]
    feat = [feature(st.expert, plant, d, task, robot) for d in demos]
    io = inverse_optimal(plant, st.X0, st.weights, task, robot, settings=st.settings)
    warm = np.stack([t.controls for t in io])
    best = inverse_optimal(plant, st.X0, np.asarray(task.weights), task, robot, u_init=warm)
    routes = {}
    for name, trs in (("feature", feat), ("inverse_optimal", io), ("optimal", best)):
        routes[name] = summary([t.cost for t in trs], np.stack([t.states for t in trs]))
        routes[name]["solver_ok_fraction"] = float(np.mean([t.ok for t in trs]))
    return {
        "params": {k: params[k] for k in DESIGN_PARAMETERS[robot]},
        "ranges": {
            "q0": [float(r.q0_min[0]), float(r.q0_max[0])],
            "k": [float(r.k_min[0]), float(r.k_max[0])],
        },
        "expert_cost": st.expert_cost,
        **routes,
        "peak_torque": _peak_torque(plant, np.stack([t.states for t in io]), warm),
        "beats_expert_by": st.expert_cost - routes["inverse_optimal"]["mean"],
    }


# -- report -----------------------------------------------------------------------------------


#: A design whose stiffness goes negative somewhere in its command box (springs in compression
#: past the geometry's fold) is unstable there; it is reported but not ranked.
K_MIN_VALID = -1e-6


def _ok(records: list[dict[str, Any]], robot: str) -> list[dict[str, Any]]:
    return [r for r in records if r["status"] == "ok" and r["config"].get("robot") == robot]


def _valid(record: dict[str, Any]) -> bool:
    return bool(record["result"]["ranges"]["k"][0] >= K_MIN_VALID)


def _pareto(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.int64]:
    """Indices of the points no other point beats in both x and y (lower is better), by x."""
    order = np.argsort(x, kind="stable")
    front, best = [], math.inf
    for i in order:
        if y[i] < best:
            front.append(i)
            best = y[i]
    return np.asarray(front, dtype=np.int64)


def best_designs(records: list[dict[str, Any]], n: int = 5) -> dict[str, Any]:
    """Per robot: the calibrated design's scores and the ``n`` best designs by the
    inverse-optimal and by the feature route (among those with a non-negative stiffness over
    the command box).

    Parameters
    ----------
    records : list of dict
        The sweep's records.
    n : int, optional
        Designs listed per route.

    Returns
    -------
    dict
        robot -> {"count", "negative_stiffness" (designs not ranked), "failed", "calibrated"
        (or None), "inverse_optimal", "feature" (lists of {"config", "result"})}.
    """
    out: dict[str, Any] = {}
    for robot in DESIGN_PARAMETERS:
        rs = _ok(records, robot)
        if not rs:
            continue
        cal = next(
            (r for r in rs if not r["config"].get("scale") and not r["config"].get("values")), None
        )
        block: dict[str, Any] = {
            "count": len(rs),
            "negative_stiffness": sum(1 for r in rs if not _valid(r)),
            "failed": sum(
                1 for r in records if r["status"] != "ok" and r["config"].get("robot") == robot
            ),
            "calibrated": None if cal is None else cal["result"],
        }
        for route in ("inverse_optimal", "feature"):
            top = sorted(filter(_valid, rs), key=lambda r: r["result"][route]["mean"])[:n]
            block[route] = [{"config": r["config"], "result": r["result"]} for r in top]
        out[robot] = block
    return out


def markdown(best: dict[str, Any]) -> str:
    """The best designs as Markdown.

    Parameters
    ----------
    best : dict
        What :func:`best_designs` returns.

    Returns
    -------
    str
    """
    lines = ["# Robot co-design", ""]
    for robot, b in best.items():
        units = DESIGN_PARAMETERS[robot]
        lines += [
            f"## {robot} ({b['count']} designs, {b['failed']} failed, "
            f"{b['negative_stiffness']} with a negative stiffness in the box, not ranked)",
            "",
        ]
        if b["calibrated"] is not None:
            c = b["calibrated"]
            lines += [
                f"Calibrated design (Table I): inverse optimal {c['inverse_optimal']['mean']:.4f}, "
                f"feature {c['feature']['mean']:.4f}, own optimum {c['optimal']['mean']:.4f}; "
                f"expert {c['expert_cost']:.4f}.",
                "",
            ]
        for route in ("inverse_optimal", "feature"):
            lines += [
                f"Best by the {route.replace('_', '-')} route:",
                "",
                "| design | inverse optimal | feature | own optimum | beats expert by | "
                "peak torque [N m] | k range [N m/rad] |",
                "|---|---|---|---|---|---|---|",
            ]
            for d in b[route]:
                res = d["result"]
                design = (
                    ", ".join(
                        f"{k} = {v:.4g} {units[k]}"
                        for k, v in res["params"].items()
                        if k in (d["config"].get("scale") or {})
                        or k in (d["config"].get("values") or {})
                    )
                    or "calibrated"
                )
                lines.append(
                    f"| {design} | {res['inverse_optimal']['mean']:.4f} | {res['feature']['mean']:.4f} | "
                    f"{res['optimal']['mean']:.4f} | {res['beats_expert_by']:.4f} | "
                    f"{res['peak_torque']:.2f} | {res['ranges']['k'][0]:.2f}-{res['ranges']['k'][1]:.2f} |"
                )
            lines.append("")
    return "\n".join(lines)


def plot(records: list[dict[str, Any]], path: Path) -> Path:
    """The trade-off: each design's cost (33) against its peak torque, inverse-optimal (dots,
    Pareto front joined) and feature route (crosses), the calibrated design and the expert
    marked; one panel per robot.

    Parameters
    ----------
    records : list of dict
        The sweep's records.
    path : Path
        The PNG.

    Returns
    -------
    Path
    """
    from ...plotting import _subplots, save

    robots = [r for r in DESIGN_PARAMETERS if _ok(records, r)]
    fig, axes = _subplots(
        1, max(1, len(robots)), figsize=(6.2 * max(1, len(robots)), 4.6), squeeze=False
    )
    for ax, robot in zip(axes[0], robots):
        rs = _ok(records, robot)
        tau = np.array([r["result"]["peak_torque"] for r in rs])
        io = np.array([r["result"]["inverse_optimal"]["mean"] for r in rs])
        fe = np.array([r["result"]["feature"]["mean"] for r in rs])
        ax.plot(tau, fe, "x", color="tab:orange", alpha=0.5, ms=4, label="feature route")
        ax.plot(tau, io, ".", color="tab:blue", alpha=0.6, ms=5, label="inverse-optimal route")
        ok = np.array([_valid(r) for r in rs])
        if (~ok).any():
            ax.plot(
                tau[~ok], io[~ok], ".", color="0.6", ms=5, label="negative stiffness (not ranked)"
            )
        idx = np.flatnonzero(ok)
        front = idx[_pareto(tau[ok], io[ok])]
        ax.plot(
            tau[front], io[front], "-", color="tab:blue", lw=1.2, label="Pareto front (inv. opt.)"
        )
        cal = [
            i
            for i, r in enumerate(rs)
            if not r["config"].get("scale") and not r["config"].get("values")
        ]
        if cal:
            ax.plot(tau[cal], io[cal], "s", mfc="none", mec="k", ms=9, label="calibrated design")
        ax.axhline(rs[0]["result"]["expert_cost"], color="k", ls="--", lw=1, label="expert")
        ax.set_yscale("symlog", linthresh=0.01)
        ax.set_xlabel("peak |torque| of the inverse-optimal movements [N m]")
        ax.set_ylabel("mean cost (33) [-] (symlog)")
        ax.set_title(f"{robot}: {len(rs)} designs")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return save(fig, path)


def report(records: list[dict[str, Any]], out: Path) -> dict[str, Path]:
    """Write OUT/codesign.json (the best designs), .md and codesign.png (the trade-off).

    Parameters
    ----------
    records : list of dict
        The sweep's records.
    out : Path
        The folder.

    Returns
    -------
    dict
        Name -> path.

    Raises
    ------
    ValueError
        If no design succeeded.
    """
    best = best_designs(records)
    if not best:
        raise ValueError("no successful design to report on")
    out = Path(out)
    paths = {"json": out / "codesign.json", "md": out / "codesign.md"}
    paths["json"].write_text(json.dumps(best, indent=1) + "\n")
    paths["md"].write_text(markdown(best))
    paths["figure"] = plot(records, out / "codesign.png")
    return paths
