"""Robustness of Table I: the study over seeds, both expert regimes and MWAL's rate.

:func:`table1_task` runs the simulation study (:func:`impedance_transfer.studies.table1.run`)
for one configuration and returns its cells (mean cost (33) over the evaluation starts per
robot and route, with reach and impact statistics), the expert's cost, MWAL's learnt weights
and the paper's ordering claims (:data:`CLAIMS`) evaluated on that run. :func:`report` turns
the records of a sweep into every cell's mean and spread over seeds, the fraction of seeds on
which each claim holds, a Markdown table and two figures.
"""

from __future__ import annotations

import json
from collections import defaultdict
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ...hitting import HittingTask
from ..bounds import size
from ..table1 import PAPER, Table1Settings
from ..table1 import run as run_table1

__all__ = ["CELLS", "CLAIMS", "aggregate", "claims_of", "report", "table1_task", "task_from"]

#: The cells of Table I, in the paper's order: (robot, route).
CELLS = (
    ("edinburgh_sea", "direct"),
    ("edinburgh_sea", "feature"),
    ("edinburgh_sea", "inverse_optimal"),
    ("maccepa", "feature"),
    ("maccepa", "inverse_optimal"),
)
CELL_LABELS = {
    "expert": "expert",
    "edinburgh_sea.direct": "SEA direct",
    "edinburgh_sea.feature": "SEA feature",
    "edinburgh_sea.inverse_optimal": "SEA inv. opt.",
    "maccepa.feature": "MACCEPA feature",
    "maccepa.inverse_optimal": "MACCEPA inv. opt.",
}


def _mean(r: Mapping[str, Any], cell: str) -> float:
    return float(r["expert"]["mean"] if cell == "expert" else r["cells"][cell]["mean"])


#: The paper's claims about Table I (Sec. IV-A), each a predicate of one run's result. Lower
#: cost is better. "not worse than the expert" allows the expert's spread over starts.
CLAIMS: dict[str, tuple[str, Callable[[Mapping[str, Any]], bool]]] = {
    "sea_io_beats_feature": (
        "SEA: inverse optimal < feature",
        lambda r: _mean(r, "edinburgh_sea.inverse_optimal") < _mean(r, "edinburgh_sea.feature"),
    ),
    "sea_io_beats_direct": (
        "SEA: inverse optimal < direct",
        lambda r: _mean(r, "edinburgh_sea.inverse_optimal") < _mean(r, "edinburgh_sea.direct"),
    ),
    "sea_feature_beats_direct": (
        "SEA: feature < direct",
        lambda r: _mean(r, "edinburgh_sea.feature") < _mean(r, "edinburgh_sea.direct"),
    ),
    "sea_io_not_worse_than_expert": (
        "SEA: inverse optimal <= expert + expert sd",
        lambda r: (
            _mean(r, "edinburgh_sea.inverse_optimal") <= r["expert"]["mean"] + r["expert"]["sd"]
        ),
    ),
    "maccepa_io_beats_feature": (
        "MACCEPA: inverse optimal < feature",
        lambda r: _mean(r, "maccepa.inverse_optimal") < _mean(r, "maccepa.feature"),
    ),
    "maccepa_io_beats_expert": (
        "MACCEPA: inverse optimal < expert",
        lambda r: _mean(r, "maccepa.inverse_optimal") < r["expert"]["mean"],
    ),
    "maccepa_io_beats_sea_io": (
        "MACCEPA inverse optimal < SEA inverse optimal",
        lambda r: _mean(r, "maccepa.inverse_optimal") < _mean(r, "edinburgh_sea.inverse_optimal"),
    ),
    "sea_feature_reaches_target": (
        "SEA feature reaches q* (>= half the starts within the tolerance)",
        lambda r: r["cells"]["edinburgh_sea.feature"]["reached_fraction"] >= 0.5,
    ),
    "maccepa_feature_reaches_target": (
        "MACCEPA feature reaches q* (>= half the starts within the tolerance)",
        lambda r: r["cells"]["maccepa.feature"]["reached_fraction"] >= 0.5,
    ),
}


def claims_of(result: Mapping[str, Any]) -> dict[str, bool]:
    """Every claim of :data:`CLAIMS` on one run's result (:func:`table1_task`).

    Parameters
    ----------
    result : mapping
        What :func:`table1_task` returns.

    Returns
    -------
    dict
        Claim name -> whether it holds.
    """
    return {k: bool(f(result)) for k, (_, f) in CLAIMS.items()}


def task_from(
    horizon: float | None = None,
    dt: float | None = None,
    q_target_deg: float | None = None,
    weights: list[float] | None = None,
) -> HittingTask:
    """The hitting task (33) with some of its printed values replaced.

    Parameters
    ----------
    horizon : float, optional
        T [s].
    dt : float, optional
        Time step [s].
    q_target_deg : float, optional
        q* [deg].
    weights : list of float, optional
        (w1, w2, w3).

    Returns
    -------
    HittingTask

    Raises
    ------
    ValueError
        As for :class:`impedance_transfer.hitting.HittingTask`.
    """
    t = HittingTask()
    kw: dict[str, Any] = {}
    if horizon is not None:
        kw["horizon"] = float(horizon)
    if dt is not None:
        kw["dt"] = float(dt)
    if q_target_deg is not None:
        kw["q_target"] = float(np.deg2rad(q_target_deg))
    if weights is not None:
        kw["weights"] = tuple(float(w) for w in weights)
    return HittingTask(**{**t.__dict__, **kw})


def table1_task(
    seed: int = 0,
    expert: str = "printed",
    alpha: float | None = None,
    quick: bool = False,
    n_demonstrations: int | None = None,
    n_evaluation: int | None = None,
    mwal_iterations: int | None = None,
    per_demonstration: bool = False,
    maccepa_calibration: str | None = None,
    wrist: dict[str, Any] | None = None,
    task: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """One run of the simulation study, summarised for a sweep.

    Parameters
    ----------
    seed : int, optional
        Seed of the start states.
    expert : {'printed', 'paper_cost'}, optional
        The expert regime.
    alpha : float, optional
        MWAL's rate; None: the regime's.
    quick : bool, optional
        The reduced study's sizes (6 demonstrations, 12 evaluation starts).
    n_demonstrations, n_evaluation, mwal_iterations : int, optional
        Override the sizes.
    per_demonstration : bool, optional
        Also run the per-demonstration MWAL chains (off by default: Table I uses the pooled
        weights, and the chains double MWAL's cost).
    maccepa_calibration : {'torque', 'stiffness'}, optional
        None: the regime's.
    wrist : dict, optional
        ``HumanWrist`` parameters replacing the printed ones.
    task : dict, optional
        Replacements of the task's printed values (:func:`task_from` keywords).

    Returns
    -------
    dict
        ``expert`` (mean, sd over the demonstrations), ``cells`` ("robot.route" -> mean, sd,
        reached_fraction, terminal_error_deg, impact_velocity, solver_ok_fraction),
        ``claims`` (:func:`claims_of`), ``weights`` (learnt, angle_deg, value_gap_final),
        ``alpha``, ``maccepa_calibration``, ``g_r`` (the expert's).

    Raises
    ------
    ValueError
        If a setting is invalid.
    """
    kw: dict[str, Any] = {
        "seed": int(seed),
        "expert": expert,
        "alpha": None if alpha is None else float(alpha),
        "per_demonstration": bool(per_demonstration),
        "maccepa_calibration": maccepa_calibration,
        "wrist": dict(wrist or {}),
        "task": task_from(**(task or {})),
    }
    for name, v in (
        ("n_demonstrations", n_demonstrations),
        ("n_evaluation", n_evaluation),
        ("mwal_iterations", mwal_iterations),
    ):
        if v is not None:
            kw[name] = size(name, v)  # studies.bounds.SIZE_BOUNDS
    s = Table1Settings.quick(**kw) if quick else Table1Settings(**kw)
    res = run_table1(s)
    sm = res.summary
    cells: dict[str, Any] = {}
    for robot, route in CELLS:
        b = sm[robot][route]
        cells[f"{robot}.{route}"] = {
            "mean": b["mean"],
            "sd": b["sd"],
            "reached_fraction": b["reached_fraction"],
            "terminal_error_deg": b["terminal_error_deg_mean"],
            "impact_velocity": b["impact_velocity_mean"],
            "solver_ok_fraction": b["solver_ok_fraction"],
        }
    ex = sm["settings"]["robots"]["expert"]
    out: dict[str, Any] = {
        "expert": {"mean": sm["expert"]["mean"], "sd": sm["expert"]["sd"]},
        "cells": cells,
        "weights": {
            "learned": sm["weights"]["learned"],
            "angle_deg": sm["weights"]["angle_deg"],
            "value_gap_final": sm["settings"]["mwal"]["value_gap_final"],
        },
        "alpha": sm["settings"]["alpha"],
        "maccepa_calibration": sm["settings"]["maccepa_calibration"],
        "g_r": ex["g_r"][0] if isinstance(ex["g_r"], list) else ex["g_r"],
    }
    out["claims"] = claims_of(out)
    return out


# -- report -----------------------------------------------------------------------------------


def _group_key(config: Mapping[str, Any], result: Mapping[str, Any]) -> tuple[str, float]:
    return (str(config.get("expert", "printed")), float(result["alpha"]))


def aggregate(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Every cell's mean and spread over seeds, and each claim's fraction of seeds, per
    (expert regime, alpha).

    Parameters
    ----------
    records : list of dict
        Sweep records of :func:`table1_task` (failed ones are counted, not used).

    Returns
    -------
    list of dict
        One per group: ``expert``, ``alpha``, ``seeds`` (used), ``failed``, ``cells`` (cell
        -> mean, sd, min, max of the per-seed means over seeds, and the mean within-seed sd),
        ``claims`` (claim -> fraction of seeds), ``weights_angle_deg`` (mean, sd).
    """
    groups: dict[tuple[str, float], list[dict[str, Any]]] = defaultdict(list)
    failed: dict[str, int] = defaultdict(int)
    for r in records:
        if r["status"] != "ok":
            failed[str(r["config"].get("expert", "printed"))] += 1
            continue
        groups[_group_key(r["config"], r["result"])].append(r)
    out = []
    for (expert, alpha), rs in sorted(groups.items()):
        res = [r["result"] for r in rs]
        cells = {}
        for cell in ["expert", *(f"{a}.{b}" for a, b in CELLS)]:
            v = np.array([_mean(x, cell) for x in res])
            within = np.array(
                [x["expert"]["sd"] if cell == "expert" else x["cells"][cell]["sd"] for x in res]
            )
            cells[cell] = {
                "mean": float(v.mean()),
                "sd": float(v.std(ddof=1)) if v.size > 1 else 0.0,
                "min": float(v.min()),
                "max": float(v.max()),
                "within_seed_sd": float(within.mean()),
            }
            if cell != "expert":
                cells[cell]["reached_fraction"] = float(
                    np.mean([x["cells"][cell]["reached_fraction"] for x in res])
                )
        angles = np.array([x["weights"]["angle_deg"] for x in res])
        out.append(
            {
                "expert": expert,
                "alpha": alpha,
                "seeds": sorted(int(r["config"].get("seed", 0)) for r in rs),
                "failed": failed.get(expert, 0),
                "cells": cells,
                "claims": {k: float(np.mean([x["claims"][k] for x in res])) for k in CLAIMS},
                "weights_angle_deg": {
                    "mean": float(angles.mean()),
                    "sd": float(angles.std(ddof=1)) if angles.size > 1 else 0.0,
                },
            }
        )
    return out


def _paper(cell: str) -> tuple[float, float] | None:
    if cell == "expert":
        p = PAPER["expert"]
        return (float(p[0]), float(p[1]))
    robot, route = cell.split(".")
    v = PAPER[robot].get(route)
    return None if v is None else (float(v[0]), float(v[1]))


def markdown(groups: list[dict[str, Any]]) -> str:
    """The aggregated sweep as Markdown: one cost table and one claims table.

    Parameters
    ----------
    groups : list of dict
        What :func:`aggregate` returns.

    Returns
    -------
    str
    """
    cells = ["expert", *(f"{a}.{b}" for a, b in CELLS)]
    lines = [
        "# Table I over seeds",
        "",
        "Mean over seeds of each cell's mean cost (33), ± its sd over seeds [min, max]; the "
        "paper's value in brackets.",
        "",
        "| expert regime | alpha | seeds | " + " | ".join(CELL_LABELS[c] for c in cells) + " |",
        "|---|---|---|" + "---|" * len(cells),
    ]
    for g in groups:
        row = [g["expert"], f"{g['alpha']:g}", str(len(g["seeds"]))]
        for c in cells:
            d = g["cells"][c]
            p = _paper(c)
            row.append(
                f"{d['mean']:.4g} ± {d['sd']:.2g} [{d['min']:.4g}, {d['max']:.4g}]"
                + ("" if p is None else f" ({p[0]:g})")
            )
        lines.append("| " + " | ".join(row) + " |")
    lines += [
        "",
        "Fraction of seeds on which each of the paper's claims holds:",
        "",
        "| claim | " + " | ".join(f"{g['expert']}, {g['alpha']:g}" for g in groups) + " |",
        "|---|" + "---|" * len(groups),
    ]
    for k, (label, _) in CLAIMS.items():
        lines.append(f"| {label} | " + " | ".join(f"{g['claims'][k]:.2f}" for g in groups) + " |")
    lines += [
        "",
        "MWAL weight error [deg], mean ± sd over seeds: "
        + "; ".join(
            f"{g['expert']}, {g['alpha']:g}: {g['weights_angle_deg']['mean']:.2f} ± "
            f"{g['weights_angle_deg']['sd']:.2f}"
            for g in groups
        ),
        "",
    ]
    return "\n".join(lines)


def plot(groups: list[dict[str, Any]], records: list[dict[str, Any]], path: Path) -> Path:
    """Per-seed cell means (dots), their mean ± sd over seeds (bars) and the paper's values
    (black diamonds), one panel per expert regime; symlog cost axis.

    Parameters
    ----------
    groups : list of dict
        What :func:`aggregate` returns.
    records : list of dict
        The sweep's records (the dots).
    path : Path
        The PNG.

    Returns
    -------
    Path
    """
    from ...plotting import _subplots, save

    regimes = sorted({g["expert"] for g in groups})
    alphas = sorted({g["alpha"] for g in groups})
    cells = ["expert", *(f"{a}.{b}" for a, b in CELLS)]
    fig, axes = _subplots(1, len(regimes), figsize=(6.5 * len(regimes), 4.6), squeeze=False)
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    for ax, regime in zip(axes[0], regimes):
        for j, alpha in enumerate(alphas):
            g = next((g for g in groups if g["expert"] == regime and g["alpha"] == alpha), None)
            if g is None:
                continue
            off = (j - (len(alphas) - 1) / 2) * 0.18
            rs = [
                r["result"]
                for r in records
                if r["status"] == "ok"
                and r["config"].get("expert", "printed") == regime
                and float(r["result"]["alpha"]) == alpha
            ]
            for i, c in enumerate(cells):
                v = [_mean(x, c) for x in rs]
                ax.plot(np.full(len(v), i + off), v, ".", color=colours[j % 5], alpha=0.35, ms=4)
                d = g["cells"][c]
                ax.errorbar(
                    i + off,
                    d["mean"],
                    yerr=d["sd"],
                    fmt="o",
                    color=colours[j % 5],
                    capsize=3,
                    ms=5,
                    label=f"alpha = {alpha:g}" if i == 0 else None,
                )
        for i, c in enumerate(cells):
            p = _paper(c)
            if p is not None:
                ax.plot(i, p[0], "kD", ms=6, label="paper" if i == 0 else None)
        ax.set_yscale("symlog", linthresh=0.01)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xticks(range(len(cells)), [CELL_LABELS[c] for c in cells], rotation=30, ha="right")
        ax.set_ylabel("mean cost (33) over evaluation starts [-] (symlog)")
        ax.set_title(f"expert regime: {regime}")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    return save(fig, path)


def plot_claims(groups: list[dict[str, Any]], path: Path) -> Path:
    """The fraction of seeds on which each claim holds, per (regime, alpha), as a heat map.

    Parameters
    ----------
    groups : list of dict
        What :func:`aggregate` returns.
    path : Path
        The PNG.

    Returns
    -------
    Path
    """
    from ...plotting import _subplots, save

    keys = list(CLAIMS)
    m = np.array([[g["claims"][k] for g in groups] for k in keys])
    fig, ax = _subplots(figsize=(2.0 + 1.3 * len(groups), 0.45 * len(keys) + 1.6))
    im = ax.imshow(m, vmin=0, vmax=1, cmap="RdYlGn", aspect="auto")
    for i in range(m.shape[0]):
        for j in range(m.shape[1]):
            ax.text(j, i, f"{m[i, j]:.2f}", ha="center", va="center", fontsize=8)
    ax.set_yticks(range(len(keys)), [CLAIMS[k][0] for k in keys], fontsize=8)
    ax.set_xticks(
        range(len(groups)),
        [f"{g['expert']}\nalpha {g['alpha']:g}" for g in groups],
        fontsize=8,
    )
    fig.colorbar(im, ax=ax, label="fraction of seeds on which the claim holds [-]")
    ax.set_title("The paper's Table I claims over seeds")
    return save(fig, path)


def report(records: list[dict[str, Any]], out: Path) -> dict[str, Path]:
    """Write OUT/robustness.json, .md, robustness.png (costs) and robustness_claims.png.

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
        If no record succeeded.
    """
    groups = aggregate(records)
    if not groups:
        raise ValueError("no successful table1 run to report on")
    out = Path(out)
    paths = {"json": out / "robustness.json", "md": out / "robustness.md"}
    paths["json"].write_text(json.dumps(groups, indent=1) + "\n")
    paths["md"].write_text(markdown(groups))
    paths["figure"] = plot(groups, records, out / "robustness.png")
    paths["claims_figure"] = plot_claims(groups, out / "robustness_claims.png")
    return paths
