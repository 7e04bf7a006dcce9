"""Weight identification on the two-link arm: inverse KKT against MWAL (docs/ioc.md).

One configuration: a task (planar hitting or the field reach), the demonstrator's planner noise
m, a seed. Demonstrations are ILQG on ``HumanArm`` with the true weights under noise m from
seeded starts; the weights are learnt by

- inverse KKT with the conditions of the problem the planner solved (noise columns for m > 0;
  on the demonstrations whose solve converged, where any did),
- inverse KKT with the deterministic conditions (what the noisy demonstrations violate),
- MWAL (pooled, cost convention, the arm study's settings and budgets),

and scored by their angle to the true weights. The report tabulates the mean angle per method
and noise level, the ratio MWAL / inverse KKT, and the bias of inverse KKT against the noise.

    impedance-transfer sweep ioc --out out/sweep-ioc
    impedance-transfer sweep ioc --quick --out out/sweep-ioc-quick    # CI
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from ... import ilqg
from ...mwal import MWALSettings, weight_error
from ...pipeline import demonstrate, learn_weights
from ...plants import HumanArm
from ..arm.tasks import FieldReachingTask, HittingTask2D
from ..bounds import size

__all__ = ["identification_task", "markdown", "report", "summarise"]

#: The methods of a record, in table order.
METHODS = ("kkt", "kkt_deterministic", "mwal")
METHOD_LABELS = {
    "kkt": "inverse KKT (the planner's conditions)",
    "kkt_deterministic": "inverse KKT (deterministic conditions)",
    "mwal": "MWAL",
}


def identification_task(
    task: str = "hitting",
    noise: float = 0.0,
    seed: int = 0,
    n_demonstrations: int = 3,
    demo_iterations: int = 5000,
    mwal_iterations: int = 40,
    warm_iterations: int = 15,
    alpha: float = -300.0,
    mwal: bool = True,
) -> dict[str, Any]:
    """Learn the arm task's weights from noisy-planner demonstrations by each method.

    Parameters
    ----------
    task : {'hitting', 'field'}
        The planar hitting task or the reach through the divergent field (their defaults).
    noise : float
        The demonstrator's planner noise m.
    seed : int
        Seed of the start states.
    n_demonstrations : int
        Demonstrations (start states).
    demo_iterations : int
        ILQG budget of the demonstrations.
    mwal_iterations, warm_iterations, alpha : int, int, float
        MWAL's P, the budget of its warm-started forward solves, and its rate.
    mwal : bool
        Also run MWAL.

    Returns
    -------
    dict
        Per method the learnt weights, the angle to the truth [deg] and the seconds; the
        demonstrations' convergence.

    Raises
    ------
    ValueError
        If ``task`` is unknown or a setting is invalid.
    """
    for name, v in (
        ("n_demonstrations", n_demonstrations),
        ("demo_iterations", demo_iterations),
        ("mwal_iterations", mwal_iterations),
        ("warm_iterations", warm_iterations),
    ):
        size(name, v)  # studies.bounds.SIZE_BOUNDS, before any solve
    tasks = {"hitting": HittingTask2D, "field": FieldReachingTask}
    if task not in tasks:
        raise ValueError(f"task must be one of {sorted(tasks)}, got {task!r}")
    t = tasks[task](noise=float(noise))
    human = HumanArm()
    X0 = t.start_states(human, np.random.default_rng(int(seed)), int(n_demonstrations))
    settings = ilqg.IlqgSettings(max_iterations=int(demo_iterations))
    t0 = time.perf_counter()
    demo = demonstrate(human, t, X0, settings=settings)
    out: dict[str, Any] = {
        "demonstrations": {
            "converged": demo.converged,
            "n": len(demo.trajectories),
            "seconds": time.perf_counter() - t0,
        },
        "true_weights": t.cost().weights.tolist(),
    }
    learned = {
        "kkt": learn_weights(demo, human, t, "kkt", settings=settings),
        "kkt_deterministic": learn_weights(demo, human, t, "kkt", noise=0.0, settings=settings),
    }
    if mwal:
        learned["mwal"] = learn_weights(
            demo,
            human,
            t,
            "mwal",
            mwal_settings=MWALSettings(
                alpha=float(alpha),
                iterations=int(mwal_iterations),
                convention="cost",
                select="min_gap",
            ),
            forward_settings=ilqg.IlqgSettings(max_iterations=int(warm_iterations)),
        )
    w_true = t.cost().weights
    for name, lw in learned.items():
        out[name] = {
            "weights": np.asarray(lw.weights).tolist(),
            "angle_deg": float(weight_error(lw.weights, w_true)[0]),
            "seconds": float(lw.seconds),
        }
        if lw.kkt is not None:
            out[name]["residual"] = lw.kkt.residual
            out[name]["identified"] = lw.kkt.identified
            out[name]["demonstrations_used"] = len(lw.used or [])
    return out


def summarise(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per task and noise level: each method's mean, sd and largest angle, and the ratio of
    MWAL's mean angle to inverse KKT's.

    Parameters
    ----------
    records : list of dict
        The sweep's records (``config`` and ``result``).

    Returns
    -------
    list of dict
        One row per (task, noise), sorted.
    """
    groups: dict[tuple[str, float], list[dict[str, Any]]] = {}
    for r in records:
        if r.get("status") != "ok":
            continue
        c = r["config"]
        groups.setdefault((c.get("task", "hitting"), float(c.get("noise", 0.0))), []).append(
            r["result"]
        )
    rows = []
    for (task, noise), res in sorted(groups.items()):
        row: dict[str, Any] = {"task": task, "noise": noise, "n": len(res)}
        for m in METHODS:
            a = np.array([x[m]["angle_deg"] for x in res if m in x], dtype=float)
            if a.size:
                row[m] = {
                    "mean": float(a.mean()),
                    "sd": float(a.std(ddof=1)) if a.size > 1 else 0.0,
                    "max": float(a.max()),
                    "seconds_mean": float(np.mean([x[m]["seconds"] for x in res if m in x])),
                }
        if "mwal" in row and "kkt" in row:
            row["mwal_over_kkt"] = row["mwal"]["mean"] / max(row["kkt"]["mean"], 1e-12)
        row["demonstrations_converged"] = int(sum(x["demonstrations"]["converged"] for x in res))
        row["demonstrations"] = int(sum(x["demonstrations"]["n"] for x in res))
        rows.append(row)
    return rows


def markdown(rows: list[dict[str, Any]]) -> str:
    """The identification table as Markdown."""

    def cell(d: dict[str, Any] | None) -> str:
        return "-" if d is None else f"{d['mean']:.3f} ± {d['sd']:.3f} (max {d['max']:.3f})"

    lines = [
        "# Weight identification on the arm: angle to the true weights [deg]",
        "",
        "| task | noise m | seeds | "
        + " | ".join(METHOD_LABELS[m] for m in METHODS)
        + " | MWAL / inverse KKT | inverse KKT [s] | demonstrations converged |",
        "|---|---|---|" + "---|" * (len(METHODS) + 3),
    ]
    for r in rows:
        ratio = "-" if "mwal_over_kkt" not in r else f"{r['mwal_over_kkt']:.0f}x"
        lines.append(
            f"| {r['task']} | {r['noise']:g} | {r['n']} | "
            + " | ".join(cell(r.get(m)) for m in METHODS)
            + f" | {ratio} | {r['kkt']['seconds_mean']:.2f} | "
            f"{r['demonstrations_converged']} of {r['demonstrations']} |"
        )
    lines.append("")
    return "\n".join(lines)


def report(records: list[dict[str, Any]], out: Path) -> dict[str, Path]:
    """Write OUT/ioc.json and OUT/ioc.md.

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
        If no configuration succeeded.
    """
    rows = summarise(records)
    if not rows:
        raise ValueError("no successful configuration to report on")
    out = Path(out)
    paths = {"json": out / "ioc.json", "md": out / "ioc.md"}
    paths["json"].write_text(json.dumps(rows, indent=1) + "\n")
    paths["md"].write_text(markdown(rows))
    return paths
