"""`impedance-transfer ranges`: each plant's admissible equilibrium and stiffness ranges
(computed over its command box) and Fig. 3-style maps of q0(u) and k(u) (evaluated at the
equilibrium)."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

from .. import plotting
from ..plants import REGISTRY, Plant
from .bounds import size

log = logging.getLogger(__name__)


def axis_label(plant: Plant, k: int) -> str:
    """Axis label of a command from the registry, e.g. "$u_1$ q0 [rad]".

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The plant.
    k : int
        The command's index.

    Returns
    -------
    str
        Math-mode symbol, name and unit ("[-]" for a dimensionless command such as a muscle
        activation).
    """
    name, unit = plant.command_names[k], plant.command_units[k]
    return f"$u_{k + 1}$ {name} [{unit or '-'}]"


def command_map(plant: Plant, grid: int) -> dict[str, Any]:
    """q0 and k on a grid x grid lattice of a one-joint, two-command plant's box.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        A plant with P = 1 and S = 2.
    grid : int
        Points per command axis, in [2, 1000] (:data:`.bounds.SIZE_BOUNDS`).

    Returns
    -------
    dict
        "name", the axes "u1" ``(grid,)`` and "u2" ``(grid,)``, "q0" [rad] and "k"
        [N m/rad] of shape ``(grid, grid)`` (row i at u2[i]), and the axis "labels": what
        :func:`impedance_transfer.plotting.plot_command_maps` takes.
    """
    grid = size("grid", grid)
    lo, hi = plant.command_bounds
    u1 = np.linspace(lo[0], hi[0], grid)
    u2 = np.linspace(lo[1], hi[1], grid)
    U1, U2 = np.meshgrid(u1, u2)
    imp = plant.impedance(np.column_stack([U1.ravel(), U2.ravel()]))
    return {
        "name": plant.name,
        "u1": u1,
        "u2": u2,
        "q0": np.asarray(imp.q0)[:, 0].reshape(grid, grid),
        "k": np.asarray(imp.K)[:, 0, 0].reshape(grid, grid),
        "labels": (axis_label(plant, 0), axis_label(plant, 1)),
    }


def run(grid: int = 61) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """Each plant's command box and feature ranges, and the maps of the 2-command plants.

    Parameters
    ----------
    grid : int, optional
        Points per command axis of the maps (>= 2).

    Returns
    -------
    report : dict
        Plant name -> P, S, command bounds and the ``FeatureRanges`` fields.
    maps : list of dict
        :func:`command_map` of each single-joint, two-command plant.

    Raises
    ------
    ValueError
        If ``grid`` is not an integer >= 2.
    """
    grid = size("grid", grid)  # points per command axis, in [2, 1000]
    report: dict[str, Any] = {}
    maps = []
    for name, cls in REGISTRY.items():
        plant = cls()
        r = plant.ranges()
        lo, hi = plant.command_bounds
        report[name] = {
            "P": plant.P,
            "S": plant.S,
            "command_lower": lo.tolist(),
            "command_upper": hi.tolist(),
            **r.as_dict(),
        }
        if plant.P == 1 and plant.S == 2:
            maps.append(command_map(plant, int(grid)))
    return report, maps


def table(report: dict[str, Any]) -> str:
    """The ranges of :func:`run` as a text table (q0 in deg).

    Parameters
    ----------
    report : dict
        The report of :func:`run`.

    Returns
    -------
    str
    """
    lines = [f"{'plant':<16}{'P':>2}{'S':>3}  {'q0 range [deg]':<36} k range [N m/rad] (vech K)"]
    for name, r in report.items():
        q0 = ", ".join(
            f"[{np.rad2deg(a):+.1f}, {np.rad2deg(b):+.1f}]"
            for a, b in zip(r["q0_min"], r["q0_max"])
        )
        k = ", ".join(f"[{a + 0.0:.3f}, {b + 0.0:.3f}]" for a, b in zip(r["k_min"], r["k_max"]))
        lines.append(f"{name:<16}{r['P']:>2}{r['S']:>3}  {q0:<36} {k}")
    return "\n".join(lines)


def write(report: dict[str, Any], maps: list[dict[str, Any]], out: Path) -> dict[str, Path]:
    """Write DIR/ranges.json and DIR/ranges.png.

    Parameters
    ----------
    report : dict
        The report of :func:`run`.
    maps : list of dict
        The maps of :func:`run`.
    out : Path
        Output folder (created).

    Returns
    -------
    dict
        "json", "png" -> the paths written.

    Raises
    ------
    OSError
        If the folder or a file cannot be written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"json": out / "ranges.json", "png": out / "ranges.png"}
    paths["json"].write_text(json.dumps(report, indent=2))
    plotting.plot_command_maps(maps, path=paths["png"])
    return paths


def main(out: Path = Path("out"), grid: int = 61) -> dict[str, Any]:
    """Compute the ranges, print their table, write ranges.json and ranges.png into ``out``.

    Parameters
    ----------
    out : Path, optional
        Output folder (created).
    grid : int, optional
        Points per command axis of the maps.

    Returns
    -------
    dict
        The report of :func:`run`.

    Raises
    ------
    ValueError
        If ``grid`` is not an integer >= 2.
    OSError
        If the folder or a file cannot be written.
    """
    size("grid", grid)  # before any work: the maps come last
    report, maps = run(grid)
    print(table(report))
    paths = write(report, maps, out)
    log.info("wrote %s and %s", paths["json"], paths["png"])
    return report
