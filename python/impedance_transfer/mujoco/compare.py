"""MuJoCo against the library's integrator: the same commands, step and start on every plant.

:data:`STUDY_HORIZONS` lists the horizon, step, servo model and force field with which each
study drives its plants; :func:`deviation_table` executes one seeded command sequence per
(study, plant) on both engines and reports the largest joint-angle and joint-velocity
differences (docs/mujoco.md holds the table; tests/test_mujoco.py checks 1e-4 rad).

The command sequences are smooth random movements over the whole command box with a few steps
in them (:func:`probe_commands`): they visit the stiff and the compliant ends of every
actuator, which the studies' optimised commands do too, without running the studies.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import _checks, arm
from ..plants import REGISTRY, Plant
from .engines import execute

__all__ = ["STUDY_HORIZONS", "StudyHorizon", "deviation", "deviation_table", "probe_commands"]


@dataclass(frozen=True)
class StudyHorizon:
    """How a study drives its plants: horizon [s], step [s], servo lag, force field."""

    study: str
    plants: tuple[str, ...]
    horizon: float
    dt: float
    servo: bool = False
    divergent_field: bool = False


_ARMS = ("human_arm", "maccepa_arm", "qbmove_arm", "coupled_vsa_arm")

STUDY_HORIZONS: tuple[StudyHorizon, ...] = (
    # Table I and its sweeps: the hitting task of Sec. IV-A (hitting.HittingTask defaults)
    StudyHorizon("table1 hitting", ("human_wrist", "maccepa", "edinburgh_sea"), 0.18, 0.01),
    # learning from human hitting: the robot time-scaled to 0.5 s in 20 steps, servo lag
    StudyHorizon("human hitting (robot)", ("edinburgh_sea",), 0.5, 0.025, servo=True),
    # teleoperation: 25 s at the 1 kHz control period, servo lag
    StudyHorizon("teleoperation", ("maccepa", "edinburgh_sea"), 25.0, 1e-3, servo=True),
    # the arm study's two tasks (studies/arm/tasks.py defaults)
    StudyHorizon("arm hitting", _ARMS, 0.3, 0.01),
    StudyHorizon("arm field reaching", _ARMS, 0.5, 0.02, divergent_field=True),
    # plants no study drives, and the servo model of the arms: 1 s at the 1 kHz period
    StudyHorizon("no study", ("ideal_vsa", "ideal_vsa_2dof", "qbmove"), 1.0, 1e-3),
    StudyHorizon(
        "no study, servo lag",
        ("ideal_vsa", "qbmove", "maccepa_arm", "qbmove_arm", "coupled_vsa_arm"),
        1.0,
        1e-3,
        servo=True,
    ),
)

# The field reaching task's defaults (studies/arm/tasks.py FieldReachingTask).
_FIELD_BETA, _FIELD_START, _FIELD_TARGET = 50.0, (0.0, 0.30), (0.0, 0.50)


#: The bound on :func:`probe_commands`' ``steps``: ILQG's and ``simulate``'s horizon bound.
MAX_PROBE_STEPS = 10**6


def probe_commands(plant: Plant, steps: int, dt: float, seed: int = 0) -> NDArray[np.float64]:
    """A seeded command sequence over the plant's whole box, shape ``(steps, S)``.

    Each command is a sum of three sinusoids of random frequency (0.3-3 Hz), amplitude (5-15 %
    of the box) and phase around the box centre, with a step of 15 % of the box at a random
    time, clipped to the box. ``steps`` is at most :data:`MAX_PROBE_STEPS` (the library's
    horizon bound; ``(steps, S)`` doubles, 48 MB for the six-command arm).

    Raises
    ------
    TypeError, ValueError
        If ``steps`` is not an integer in [1, :data:`MAX_PROBE_STEPS`].
    """
    steps = _checks.integer("steps", steps, lo=1, hi=MAX_PROBE_STEPS)
    rng = np.random.default_rng(seed)
    lo, hi = plant.command_bounds
    t = dt * np.arange(steps)[:, None]
    f = rng.uniform(0.3, 3.0, (3, plant.S))
    ph = rng.uniform(0, 2 * np.pi, (3, plant.S))
    a = rng.uniform(0.05, 0.15, (3, plant.S))
    s = 0.5 + sum(a[k] * np.sin(2 * np.pi * f[k] * t + ph[k]) for k in range(3))
    jump = rng.integers(0, steps, plant.S)
    s = s + 0.15 * np.sign(rng.standard_normal(plant.S)) * (np.arange(steps)[:, None] >= jump)
    return lo + (hi - lo) * np.clip(s, 0.0, 1.0)


def start_state(plant: Plant, u0: NDArray[np.float64], servo: bool) -> NDArray[np.float64]:
    """At rest at the equilibrium of the first command (servos settled on it)."""
    q0 = np.atleast_1d(np.asarray(plant.equilibrium(u0), dtype=float))
    parts = [q0, np.zeros(plant.P)]
    if servo:
        parts += [u0, np.zeros(plant.S)]
    return np.concatenate(parts)


def deviation(
    plant: Plant,
    commands: NDArray[np.float64],
    x0: NDArray[np.float64],
    dt: float,
    *,
    servo: bool = False,
    force_field: Any = None,
) -> dict[str, Any]:
    """Execute on both engines: the largest absolute q and qdot differences and the motion's size.

    Where an engine diverges (a non-finite state), the states are compared up to the first
    divergence, and the step of each engine's divergence is reported (None: no divergence).
    """
    a = execute(plant, commands, x0, dt, "mujoco", force_field, servo=servo)
    b = execute(plant, commands, x0, dt, "library", force_field, servo=servo)
    P = plant.P

    def finite_rows(X: NDArray[np.float64]) -> int:
        bad = ~np.all(np.isfinite(X), axis=1)
        return int(np.argmax(bad)) if bad.any() else X.shape[0]

    na, nb = finite_rows(a.states), finite_rows(b.states)
    n = min(na, nb)  # compared up to the first divergence
    Xa, Xb = a.states[:n], b.states[:n]
    return {
        "max_dq": float(np.max(np.abs(Xa[:, :P] - Xb[:, :P]))),
        "max_dqdot": float(np.max(np.abs(Xa[:, P : 2 * P] - Xb[:, P : 2 * P]))),
        "q_range": float(np.max(np.ptp(Xb[:, :P], axis=0))),
        "compared_steps": n - 1,
        "mujoco_diverged_at": None if na == a.states.shape[0] else na - 1,
        "library_diverged_at": None if nb == b.states.shape[0] else nb - 1,
    }


def deviation_table(
    seed: int = 0, max_horizon: float | None = None, plants: tuple[str, ...] | None = None
) -> list[dict[str, Any]]:
    """One row per (study, plant) of :data:`STUDY_HORIZONS`.

    Parameters
    ----------
    seed : int, optional
        Seed of :func:`probe_commands` (per row, ``seed + row index``).
    max_horizon : float, optional
        Cut horizons longer than this [s] (a quick run); None: the studies' horizons.
    plants : tuple of str, optional
        Only these plants (registry names).

    Returns
    -------
    list of dict
        ``study``, ``plant``, ``horizon``, ``dt``, ``steps``, ``servo``, ``field`` and the
        keys of :func:`deviation`.
    """
    rows: list[dict[str, Any]] = []
    for h in STUDY_HORIZONS:
        for name in h.plants:
            if plants is not None and name not in plants:
                continue
            plant = REGISTRY[name]()
            horizon = h.horizon if max_horizon is None else min(h.horizon, max_horizon)
            steps = max(1, round(horizon / h.dt))
            U = probe_commands(plant, steps, h.dt, seed + len(rows))
            x0 = start_state(plant, U[0], h.servo)
            field = (
                arm.divergent_field(_FIELD_BETA, _FIELD_START, _FIELD_TARGET)
                if h.divergent_field
                else None
            )
            d = deviation(plant, U, x0, h.dt, servo=h.servo, force_field=field)
            rows.append(
                {
                    "study": h.study,
                    "plant": name,
                    "horizon": steps * h.dt,
                    "dt": h.dt,
                    "steps": steps,
                    "servo": h.servo,
                    "field": h.divergent_field,
                    **d,
                }
            )
    return rows
