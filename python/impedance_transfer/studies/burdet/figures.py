"""Figures of the Burdet study: stiffness ellipses and the hand paths of noisy rollouts."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ...plants import HumanArm

__all__ = ["plot_ellipses", "plot_paths"]


def _ellipse_xy(K: Any, scale: float) -> np.ndarray:
    """Points of the stiffness ellipse {K v : |v| = 1}, times ``scale`` [m per N/m]."""
    a = np.linspace(0, 2 * np.pi, 100)
    return (np.asarray(K) @ np.vstack([np.cos(a), np.sin(a)])).T * scale


def plot_ellipses(res: dict[str, Any], path: Path) -> Path:
    """Mid-movement ellipses in the null (grey) and divergent (red) fields: the human's plans
    and each robot's routes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels: list[tuple[str, dict[str, Any], dict[str, Any]]] = []
    for plan in ("deterministic", "robust"):
        h = res["human"]
        panels.append((f"human: {plan}", h["null"]["plans"][plan], h["divergent"]["plans"][plan]))
    for name, r in res["robots"].items():
        for route in r["divergent"]:
            if "error" in r["divergent"][route] or "error" in r["null"].get(route, {"error": 1}):
                continue
            pair = (r["null"][route], r["divergent"][route])
            if all(np.all(np.isfinite(p["ellipse"]["K"])) for p in pair):  # not diverged
                panels.append((f"{name}: {route}", *pair))
    cols = min(4, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.2 * rows), squeeze=False)
    for ax, (title, pn, pd) in zip(axes.ravel(), panels):
        m = max(max(abs(v) for v in np.ravel(p["ellipse"]["K"])) for p in (pn, pd))
        for p, c, lab in ((pn, "0.5", "null"), (pd, "tab:red", "divergent")):
            xy = _ellipse_xy(p["ellipse"]["K"], 1.0 / m)
            ax.plot(xy[:, 0], xy[:, 1], color=c, label=lab)
        ax.set_title(title, fontsize=8)
        ax.set_aspect("equal")
        ax.set_xlim(-1.1, 1.1)
        ax.set_ylim(-1.1, 1.1)
        ax.set_xlabel("x (lateral)", fontsize=7)
        ax.set_ylabel("y (movement)", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in axes.ravel()[len(panels) :]:
        ax.axis("off")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "endpoint stiffness at mid-movement (each panel scaled to its largest entry)", fontsize=9
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_paths(res: dict[str, Any], path: Path, n: int = 40) -> Path:
    """Hand paths of ``n`` noisy open-loop rollouts of the human's plans in both fields."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    human = HumanArm()
    dyn = human.dynamics()
    plans = ("deterministic", "ilqg", "robust")
    fig, axes = plt.subplots(2, 3, figsize=(9, 6), sharex=True, sharey=True)
    for i, fname in enumerate(("null", "divergent")):
        for j, plan in enumerate(plans):
            ax = axes[i, j]
            X = res["human"][fname]["plans"][plan]["paths"][:n]
            for x in X:
                ok = np.all(np.isfinite(x), axis=1)
                if ok.sum() < 2:
                    continue
                hnd = np.asarray(dyn.hand_position(x[ok]))
                ax.plot(hnd[:, 0] * 100, hnd[:, 1] * 100, lw=0.6, color="tab:blue", alpha=0.5)
            ax.axvline(-3, color="0.7", lw=0.5)
            ax.axvline(3, color="0.7", lw=0.5)
            ax.set_xlim(-8, 8)
            ax.set_title(f"{fname}: {plan} (open loop)", fontsize=8)
            ax.set_xlabel("x [cm]", fontsize=7)
            ax.set_ylabel("y [cm]", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
