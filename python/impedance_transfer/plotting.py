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
