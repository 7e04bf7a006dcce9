"""Figures from results (matplotlib, Agg). Plot functions take computed results; they never
compute model quantities themselves."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save(fig: Any, path: Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def plot_command_maps(maps: list[dict[str, Any]], path: Path) -> Path:
    """Fig. 3 (right)-style maps: equilibrium q0 and stiffness k over the command box.

    ``maps``: one dict per plant with keys name, u1 (n,), u2 (m,), q0 (m, n) [rad], k (m, n)
    [N m/rad] and labels (u1, u2 axis labels).
    """
    fig, axes = plt.subplots(len(maps), 2, figsize=(9, 3.2 * len(maps)), squeeze=False)
    for row, m in zip(axes, maps):
        for ax, key, title, unit in (
            (row[0], "q0", "equilibrium $q_0$", "deg"),
            (row[1], "k", "stiffness $k$", "N m/rad"),
        ):
            z = np.rad2deg(m[key]) if key == "q0" else m[key]
            im = ax.pcolormesh(m["u1"], m["u2"], z, shading="auto", cmap="viridis")
            ax.contour(m["u1"], m["u2"], z, colors="w", linewidths=0.5, levels=8)
            fig.colorbar(im, ax=ax, label=unit)
            ax.set_title(f"{m['name']}: {title}")
            ax.set_xlabel(m["labels"][0])
            ax.set_ylabel(m["labels"][1])
    fig.tight_layout()
    return save(fig, path)


def plot_teleop(result: Any, robot: str, path: Path) -> Path:
    """Fig. 7: (a) EMG and activations, (b) robot commands, (c) q0 and (d) k, desired (red)
    vs realised (black dashed), phases 1 and 3 shaded.

    ``result``: a teleoperation.TeleopResult (fields t_emg, emg, activation_emg, t, phases,
    robots[robot] with phi_target, phi, u, command_lower/upper, rmse, lag).
    """
    r = result.robots[robot]
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    shade = [v for k, v in result.phases.items() if k in ("relaxed", "tensed")]
    colours = ("tab:blue", "tab:orange")
    ax = axes[0]
    for j, name in enumerate(("flexor", "extensor")):
        ax.plot(result.t_emg, result.emg[:, j], lw=0.3, color=colours[j], alpha=0.5)
    ax2 = ax.twinx()
    for j, name in enumerate(("flexor", "extensor")):
        ax2.plot(result.t_emg, result.activation_emg[:, j], lw=1.2, color=colours[j],
                 label=f"{name} activation")
    ax2.set_ylim(-0.05, 1.05)
    ax2.set_ylabel("activation")
    ax2.legend(loc="upper right", fontsize=8)
    ax.set_ylabel("raw EMG")
    ax.set_title(f"(a) EMG  -  {result.description}", fontsize=9)
    ax = axes[1]
    for i in range(r.u.shape[1]):
        ax.plot(result.t, r.u[:, i], lw=1.0, label=f"$u_{i + 1}$")
    ax.set_ylabel("command [rad]")
    ax.set_title(f"(b) {robot} motor commands", fontsize=9)
    ax.legend(loc="upper right", fontsize=8)
    for ax, j, title, unit in ((axes[2], 0, "(c) equilibrium position", "$q_0$ [rad]"),
                               (axes[3], 1, "(d) stiffness", "$k$ [N m/rad]")):
        ax.plot(result.t, r.phi_target[:, j], color="red", lw=1.2, label="desired")
        ax.plot(result.t, r.phi[:, j], "k--", lw=1.0, label="realised")
        ax.set_ylabel(unit)
        ax.set_title(f"{title}: normalised RMSE {r.rmse[j]:.3f}, lag {r.lag[j] * 1e3:.0f} ms",
                     fontsize=9)
        ax.legend(loc="upper right", fontsize=8)
    for ax in axes:
        for a, b in shade:
            ax.axvspan(a, b, color="0.9", zorder=0)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    return save(fig, path)
