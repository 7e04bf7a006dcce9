"""Figures of the arm study (the conventions of :mod:`impedance_transfer.plotting`: units on
every axis, angles in rad, stiffness in N m/rad or N/m, times in s; a figure is saved and
closed when given a path).

- :func:`plot_hand_paths`: per robot (rows) and route (columns), the hand path in the plane
  with endpoint stiffness ellipses drawn along it (``endpoint.ellipse_points``), the human's
  path and ellipses beside it in grey, start, target and, for the field task, the line and
  noisy open-loop rollouts.
- :func:`plot_joint_profiles`: for one robot, the joint angles with their equilibria, the joint
  stiffness entries K_00, K_01, K_11 and the commands over time, human and each route.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.ticker import MaxNLocator
from numpy.typing import NDArray

from ...endpoint import ellipse_points
from ...plants import Plant

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_hand_paths", "plot_joint_profiles"]

_HUMAN: dict[str, Any] = {"color": "0.45", "lw": 1.0, "ls": "--"}
_ROUTE_COLOURS = {
    "direct": "tab:purple",
    "feature": "tab:blue",
    "feature_task_space": "tab:green",
    "inverse_optimal": "tab:orange",
    "true_weights": "tab:brown",
}
_TITLES = {
    "direct": "direct",
    "feature": "feature (joint)",
    "feature_task_space": "feature (task)",
    "inverse_optimal": "inverse optimal",
    "true_weights": "ILQG, true weights",
}
_ROBOT_TITLES = {
    "coupled_vsa_arm": "coupled VSA arm",
    "maccepa_arm": "MACCEPA arm",
    "qbmove_arm": "qbmove arm",
}


def _save(fig: Figure, path: str | Path) -> None:
    """Write and close (a fixed layout: no tight bounding box, which redraws the figure)."""
    import matplotlib.pyplot as plt

    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=100)
    plt.close(fig)


def _hand(plant: Plant, X: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.asarray(plant.hand(X[:, : plant.P]))


def _ellipses(
    ax: Any, hand: NDArray[np.float64], Kx: NDArray[np.float64], scale: float, style: dict[str, Any]
) -> None:
    idx = np.linspace(0, len(Kx) - 1, 6).round().astype(int)
    for t in idx:
        K = Kx[t]
        if not np.all(np.isfinite(K)) or np.linalg.eigvalsh(0.5 * (K + K.T))[0] <= 1e-9:
            continue
        e = ellipse_points(K, scale=scale) + hand[t]
        ax.plot(e[:, 0], e[:, 1], **style)


def plot_hand_paths(
    task_result: Any, plants: dict[str, Plant], path: str | Path | None = None
) -> Figure:
    """Hand paths with endpoint stiffness ellipses, human beside each robot and route.

    Parameters
    ----------
    task_result : TaskResult
        One task of :func:`impedance_transfer.studies.arm.study.run`.
    plants : dict
        "human_arm" and the robots -> plants.
    path : str or Path, optional
        Where to save the figure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from .scoring import endpoint_stiffness_along

    t = task_result
    human = plants["human_arm"]
    robots = list(t.routes)
    cols = ["direct", "feature", "feature_task_space", "inverse_optimal", "true_weights"]
    fig, axes = plt.subplots(
        len(robots), len(cols), figsize=(3.0 * len(cols), 3.0 * len(robots)), squeeze=False
    )
    h0 = t.human[0]
    hh = _hand(human, h0.states)
    Kh = endpoint_stiffness_along(human, h0.states, h0.controls)
    kmax = float(np.nanmax(np.linalg.eigvalsh(np.nan_to_num(Kh))))
    scale = 0.03 / kmax  # the human's stiffest ellipse is 3 cm across its major semi-axis
    target = np.asarray(t.task.target)
    for i, rname in enumerate(robots):
        robot = plants[rname]
        for j, route in enumerate(cols):
            ax = axes[i, j]
            ax.set_aspect("equal")
            trs = t.routes[rname].get(route)
            ax.set_xlabel("hand x [m]")
            ax.set_ylabel("hand y [m]")
            if trs is None:
                ax.text(
                    0.5,
                    0.5,
                    "no direct route:\nfour commands of\nanother kind",
                    ha="center",
                    va="center",
                    transform=ax.transAxes,
                    fontsize=8,
                )
                ax.set_title(f"{_ROBOT_TITLES[rname]}: {_TITLES[route]}", fontsize=9)
                continue
            key = f"{rname}/{route}/open_loop"
            if key in t.rollouts:
                for r in t.rollouts[key][:20]:
                    ax.plot(r[:, 0], r[:, 1], color="0.8", lw=0.5)
            ax.plot(hh[:, 0], hh[:, 1], label="human", **_HUMAN)
            _ellipses(ax, hh, Kh, scale, {"color": "0.55", "lw": 0.7, "ls": "--"})
            tr = trs[0]
            c = _ROUTE_COLOURS[route]
            if np.all(np.isfinite(tr.states)):
                rh = _hand(robot, tr.states)
                ax.plot(rh[:, 0], rh[:, 1], color=c, lw=1.4, label="robot")
                _ellipses(
                    ax,
                    rh,
                    endpoint_stiffness_along(robot, tr.states, tr.controls),
                    scale,
                    {"color": c, "lw": 0.8},
                )
            else:
                ax.text(0.5, 0.1, "diverged", ha="center", transform=ax.transAxes, color="tab:red")
            ax.plot(*hh[0], "ko", ms=3)
            ax.plot(*target, "r+", ms=9, mew=1.5)
            if t.task.name == "field":
                ax.axvline(t.task.start[0], color="tab:red", lw=0.6, ls=":")
            else:
                d = math.radians(t.task.direction_deg)
                ax.annotate(
                    "",
                    xy=target + 0.05 * np.array([math.cos(d), math.sin(d)]),
                    xytext=target,
                    arrowprops={"arrowstyle": "->", "color": "tab:red"},
                )
            lo = np.minimum(hh.min(axis=0), target) - 0.08
            hi = np.maximum(hh.max(axis=0), target) + 0.08
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            ax.xaxis.set_major_locator(MaxNLocator(3))
            cost = t.summary["robots"][rname][route]["cost"]["mean"]
            ax.set_title(
                f"{_ROBOT_TITLES[rname]}: {_TITLES[route]}\ncost {cost:.3g}"
                if cost is not None
                else f"{_ROBOT_TITLES[rname]}: {_TITLES[route]}",
                fontsize=9,
            )
            if i == 0 and j == 1:
                ax.legend(fontsize=7, loc="lower left")
    fig.suptitle(
        f"{t.task.name} task: hand paths, endpoint stiffness ellipses (1 cm = {0.01 / scale:.0f} N/m) at six "
        f"instants, human dashed grey"
        + ("; grey: 20 noisy open-loop rollouts" if t.task.name == "field" else ""),
        fontsize=10,
    )
    fig.subplots_adjust(left=0.06, right=0.99, top=0.88, bottom=0.06, wspace=0.35, hspace=0.45)
    if path is not None:
        _save(fig, path)
    return fig


def plot_joint_profiles(
    task_result: Any, plants: dict[str, Plant], path: str | Path | None = None
) -> Figure:
    """Joint angles and equilibria, joint stiffness entries and commands over time: the human
    and, per robot, its direct (coupled arm), feature (joint space) and inverse-optimal
    trajectories from the first evaluation start.

    Parameters
    ----------
    task_result : TaskResult
        One task of :func:`impedance_transfer.studies.arm.study.run`.
    plants : dict
        "human_arm" and the robots -> plants.
    path : str or Path, optional
        Where to save the figure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    t = task_result
    cols: list[tuple[str, str, Any, Plant]] = [
        ("human_arm", "human", t.human[0], plants["human_arm"])
    ]
    for rname, rr in t.routes.items():
        for route in ("direct", "feature", "inverse_optimal"):
            if route in rr:
                cols.append((rname, route, rr[route][0], plants[rname]))
    fig, axes = plt.subplots(
        3, len(cols), figsize=(2.6 * len(cols), 7.0), squeeze=False, sharex=True
    )
    for j, (rname, route, tr, plant) in enumerate(cols):
        N = tr.controls.shape[0]
        time_s = np.arange(N + 1) * t.task.dt
        ts = np.arange(N) * t.task.dt
        imp = plant.impedance(tr.controls)
        q0 = np.asarray(imp.q0)
        K = np.asarray(imp.K)
        ax = axes[0, j]
        for k, c in enumerate(("tab:blue", "tab:orange")):
            ax.plot(time_s, tr.states[:, k], color=c, label=f"$q_{k + 1}$")
            ax.step(
                ts, q0[:, k], where="post", color=c, ls="--", lw=0.9, label=f"$q_{{0,{k + 1}}}$"
            )
        ax.set_title(
            "human arm" if route == "human" else f"{_ROBOT_TITLES[rname]}\n{_TITLES[route]}",
            fontsize=9,
        )
        ax = axes[1, j]
        for (a, b), c, lab in (
            ((0, 0), "tab:blue", "$K_{00}$"),
            ((0, 1), "tab:green", "$K_{01}$"),
            ((1, 1), "tab:orange", "$K_{11}$"),
        ):
            ax.step(ts, K[:, a, b], where="post", color=c, label=lab)
            if route == "feature":
                tg = tr.info["targets"][:, {(0, 0): 2, (0, 1): 3, (1, 1): 4}[(a, b)]]
                ax.step(ts, tg, where="post", color=c, ls=":", lw=0.9)
        ax = axes[2, j]
        for k in range(tr.controls.shape[1]):
            ax.step(ts, tr.controls[:, k], where="post", lw=0.9, label=plant.info.commands[k].name)
        ax.set_xlabel("time [s]")
        ax.legend(fontsize=6, ncol=2, loc="best")
        if j == 0:
            axes[0, 0].legend(fontsize=7, ncol=2)
            axes[1, 0].legend(fontsize=7)
            axes[0, 0].set_ylabel("joint angle $q$, equilibrium $q_0$ (dashed) [rad]", fontsize=8)
            axes[1, 0].set_ylabel(
                "joint stiffness at $q_0$ [N m/rad]\n(dotted: feature targets)", fontsize=8
            )
            axes[2, 0].set_ylabel("command: activation [-] (human)", fontsize=8)
        elif j == 1:
            axes[2, 1].set_ylabel("command: motor angle [rad] (robots)", fontsize=8)
    fig.suptitle(
        f"{t.task.name} task: joints, stiffness and commands (first evaluation start)", fontsize=10
    )
    fig.subplots_adjust(left=0.05, right=0.99, top=0.9, bottom=0.07, wspace=0.35, hspace=0.12)
    if path is not None:
        _save(fig, path)
    return fig
