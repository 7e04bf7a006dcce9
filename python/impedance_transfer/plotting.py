"""Figures from results (matplotlib, Agg). Plot functions take computed results; they never
compute model quantities themselves."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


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


# -- Table I study (Sec. IV-A): Figs. 5 and 6 -------------------------------------------------


def _steps(t: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Piecewise-constant samples v (T,) over t (T+1,) for a step plot."""
    return t, np.append(v, v[-1])


def plot_fig5(columns: list[tuple[str, Any]], q_target: float, path: Path) -> Path:
    """Fig. 5: joint position, stiffness, torque and velocity for each (title, trajectory).

    Each trajectory is a transfer.RobotTrajectory (t, q, q0, k, torque, qdot, cost).
    """
    fig, axes = plt.subplots(4, len(columns), figsize=(2.6 * len(columns), 8.0), sharex=True,
                             squeeze=False)
    labels = ("q [deg]", "k [N m/rad]", "tau [N m]", "qdot [rad/s]")
    for c, (title, tr) in enumerate(columns):
        ax = axes[:, c]
        ax[0].plot(tr.t, np.rad2deg(tr.q), "k", label="q")
        ax[0].step(*_steps(tr.t, np.rad2deg(tr.q0)), "b--", where="post", lw=0.8, label="q0")
        ax[0].axhline(np.rad2deg(q_target), color="r", lw=0.8, ls=":", label="q*")
        ax[1].step(*_steps(tr.t, tr.k), "k", where="post")
        ax[2].step(*_steps(tr.t, tr.torque), "k", where="post")
        ax[3].plot(tr.t, tr.qdot, "k")
        ax[0].set_title(f"{title}\nJ = {tr.cost:.4f}", fontsize=9)
        ax[3].set_xlabel("t [s]")
    axes[0, 0].legend(fontsize=7)
    for r, lab in enumerate(labels):
        axes[r, 0].set_ylabel(lab)
    ymax = max(float(np.max(tr.k)) for _, tr in columns)
    for c in range(len(columns)):
        axes[1, c].set_ylim(0, 1.05 * ymax)
    fig.tight_layout()
    return save(fig, path)


def plot_fig6(columns: list[tuple[str, Any, tuple[str, str]]], path: Path) -> Path:
    """Fig. 6: command profiles, one column per (title, trajectory, command labels)."""
    fig, axes = plt.subplots(2, len(columns), figsize=(2.8 * len(columns), 4.5), sharex=True,
                             squeeze=False)
    for c, (title, tr, names) in enumerate(columns):
        for r in range(2):
            axes[r, c].step(*_steps(tr.t, tr.controls[:, r]), "k", where="post")
            axes[r, c].set_ylabel(names[r])
        axes[0, c].set_title(title, fontsize=9)
        axes[1, c].set_xlabel("t [s]")
    fig.tight_layout()
    return save(fig, path)


def plot_fig9(
    human: dict[str, Any],
    robot: dict[str, dict[str, Any]],
    q_target: float,
    start_deg: float,
    path: Path,
) -> Path:
    """Fig. 9-style figure: (a)-(c) human EMG, angle, velocity up to impact (aligned trials,
    mean thick); (d)-(f) robot commands, angle, velocity for direct (thick green) and inverse
    optimal (thin black) imitation.

    ``human``: trials (list of dicts tau, q, qdot, u), mean_t, mean_q, mean_qdot;
    ``robot``: route name -> t, q, qdot, u (commands, one row per step), crossing_time,
    crossing_velocity. Angles in rad (drawn in deg).
    """
    fig, ax = plt.subplots(2, 3, figsize=(13, 6.5))
    for tr in human["trials"]:
        ax[0, 0].plot(tr["tau"], tr["u"][:, 0], color="tab:red", lw=0.8, alpha=0.7)
        ax[0, 0].plot(tr["tau"], tr["u"][:, 1], color="tab:blue", lw=0.8, alpha=0.7)
        ax[0, 1].plot(tr["tau"], np.rad2deg(tr["q"]), color="0.6", lw=0.8)
        ax[0, 2].plot(tr["tau"], tr["qdot"], color="0.6", lw=0.8)
    ax[0, 0].plot([], [], color="tab:red", label="flexor ($u_1$)")
    ax[0, 0].plot([], [], color="tab:blue", label="extensor ($u_2$)")
    ax[0, 1].plot(human["mean_t"], np.rad2deg(human["mean_q"]), "k", lw=2, label="mean")
    ax[0, 2].plot(human["mean_t"], human["mean_qdot"], "k", lw=2, label="mean")
    ax[0, 1].axhline(np.rad2deg(q_target), color="k", lw=0.6)
    for a in ax[0]:
        a.axvline(0.0, color="k", ls="--", lw=0.8)
        a.set_xlabel("time to impact [s]")
    ax[0, 2].axhline(float(human["mean_qdot"][-1]), color="k", ls="--", lw=0.8)
    ax[0, 0].set_title(f"(a) filtered EMG, start {start_deg:+.0f} deg")
    ax[0, 1].set_title("(b) human wrist angle [deg]")
    ax[0, 2].set_title("(c) wrist velocity [rad/s]")
    style = {"direct": {"color": "tab:green", "lw": 3.0}, "inverse_optimal": {"color": "k", "lw": 1.0}}
    for name, r in robot.items():
        st = style.get(name, {"lw": 1.5})
        t = np.asarray(r["t"])
        u = np.asarray(r["u"])
        ax[1, 0].step(t[:-1], u[:, 0], where="post", **st, label=f"{name} $u_1$")
        ax[1, 0].step(t[:-1], u[:, 1], where="post", ls=":", **st, label=f"{name} $u_2$")
        ax[1, 1].plot(t, np.rad2deg(r["q"]), **st, label=name)
        ax[1, 2].plot(t, r["qdot"], **st, label=name)
        if r.get("crossing_time") is not None:
            for a in ax[1, 1:]:
                a.axvline(r["crossing_time"], color=st["color"], ls="--", lw=0.8)
            ax[1, 2].axhline(r["crossing_velocity"], color=st["color"], ls="--", lw=0.8)
    ax[1, 1].axhline(np.rad2deg(q_target), color="k", lw=0.6)
    ax[1, 0].set_title("(d) robot motor commands [rad]")
    ax[1, 1].set_title("(e) robot joint angle [deg]")
    ax[1, 2].set_title("(f) robot joint velocity [rad/s]")
    for a in ax[1]:
        a.set_xlabel("time [s]")
    for a in ax.flat:
        a.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, path)


def plot_teleop(result: Any, robot: str, path: Path) -> Path:
    """Fig. 7: (a) EMG and activations, (b) robot commands (and servo positions), (c) q0 and
    (d) k, desired (red) vs realised (black dashed), protocol phases shaded and labelled.

    ``result``: a teleoperation.TeleopResult (fields t_emg, emg, activation_emg, t, phases,
    settings.skip, robots[robot] with phi_target, phi, u, theta, phi_reachable,
    command_lower/upper, rmse, rmse_aligned, reach_rmse, lag).
    """
    r = result.robots[robot]
    fig, axes = plt.subplots(4, 1, figsize=(11, 10), sharex=True)
    colours = ("tab:blue", "tab:orange")
    legend = {"loc": "upper left", "bbox_to_anchor": (1.01, 1.0), "fontsize": 8, "frameon": False}
    labels = {"relaxed": "1) relaxed", "cocontraction": "2) co-contraction", "tensed": "3) tensed"}
    phases = list(result.phases.items())
    ax = axes[0]
    for j, name in enumerate(("flexor", "extensor")):
        ax.plot(result.t_emg, result.emg[:, j], lw=0.2, color=colours[j], alpha=0.3)
    ax.set_ylabel("raw EMG")
    lim = np.percentile(np.abs(result.emg), 99.9) if result.emg.size else 1.0
    ax.set_ylim(-1.1 * lim, 1.1 * lim)
    ax2 = ax.twinx()
    for j, name in enumerate(("flexor", "extensor")):
        ax2.plot(result.t_emg, result.activation_emg[:, j], lw=1.4, color=colours[j],
                 label=f"{name} activation")
    ax2.set_ylim(-0.05, 1.15)
    ax2.set_ylabel("activation")
    ax2.legend(**{**legend, "bbox_to_anchor": (1.07, 1.0)})
    ax.set_title(f"(a) EMG (raw, faint) and activations  -  {result.description}", fontsize=9)
    for name, (a, b) in phases:
        ax2.text(0.5 * (a + b), 1.1, labels.get(name, name), ha="center", va="center", fontsize=8)
    ax = axes[1]
    for i in range(r.u.shape[1]):
        c = f"C{i}"
        ax.plot(result.t, r.u[:, i], lw=1.1, color=c, label=f"$u_{i + 1}$ command")
        if r.theta is not r.u:
            ax.plot(result.t, r.theta[:, i], ":", lw=1.0, color=c, label=f"servo $\\theta_{i + 1}$")
        for v in (r.command_lower[i], r.command_upper[i]):
            ax.axhline(v, color=c, lw=0.6, alpha=0.4)
    ax.set_ylabel("command [rad]")
    ax.set_title(f"(b) {robot} motor commands (thin lines: command box)", fontsize=9)
    ax.legend(**legend)
    for ax, j, title, unit in ((axes[2], 0, "(c) equilibrium position", "$q_0$ [rad]"),
                               (axes[3], 1, "(d) stiffness", "$k$ [N m/rad]")):
        if getattr(r, "reach_rmse", 0.0) > 0.01:  # only where it differs visibly
            ax.plot(result.t, r.phi_reachable[:, j], color="tab:green", lw=3.0, alpha=0.35,
                    label="nearest reachable", zorder=1)
        ax.plot(result.t, r.phi_target[:, j], color="red", lw=1.3, label="desired", zorder=2)
        ax.plot(result.t, r.phi[:, j], "k--", lw=1.0, label="realised", zorder=3)
        lo, hi = r.ranges.lower[j], r.ranges.upper[j]
        ax.axhline(lo, color="0.5", lw=0.6)
        ax.axhline(hi, color="0.5", lw=0.6)
        ax.set_ylabel(unit)
        ax.set_title(
            f"{title}: normalised RMSE {r.rmse[j]:.3f} (after {result.settings.skip:g} s), "
            f"lag {r.lag[j] * 1e3:.0f} ms, RMSE without lag {r.rmse_aligned[j]:.3f}; "
            f"grey: robot range", fontsize=9)
        ax.legend(**legend)
    for ax in axes:
        for n, (a, b) in phases[0::2]:
            ax.axvspan(a, b, color="0.9", zorder=0)
        ax.axvline(result.t[0] + result.settings.skip, color="0.6", lw=0.6, ls=":")
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(result.t[0], result.t[-1])
    fig.tight_layout()
    return save(fig, path)
