"""The measures of the Burdet protocol: endpoint stiffness ellipses, co-contraction, success.

- :func:`ellipse`: the endpoint stiffness K_x = J^-T K_q J^-1 at one step of a trajectory
  (posture q_t, command u_t; unloaded hand), with its lateral (x, across the reach) and
  along-movement (y) entries, eigenvalues and the angle of the major axis.
- :func:`cocontraction_index`: the mean over the movement of the antagonists' shared command,
  ``mean_t mean_pairs min(u_f, u_e)`` on the normalised commands (the human's three muscle pairs,
  the coupled VSA arm's three motor pairs); for the MACCEPA and qbmove arms, whose stiffness has
  its own motor, the mean normalised pretension command.
- :func:`rollout_summary`: success rate, lateral spread and endpoint error over noisy rollouts.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...plants import Plant
from .task import BurdetTask

__all__ = ["cocontraction_index", "ellipse", "rollout_summary"]

#: Antagonist pairs of the six-command plants (flexor, extensor): shoulder, elbow, bi-articular.
PAIRS = ((0, 1), (2, 3), (4, 5))


def ellipse(plant: Plant, states: ArrayLike, controls: ArrayLike, t: int) -> dict[str, Any]:
    """The endpoint stiffness at step ``t`` and its ellipse.

    Returns
    -------
    dict
        ``K`` (2 x 2 list, N/m), ``lateral`` K_xx, ``along`` K_yy, ``eigenvalues`` (ascending),
        ``major_axis_deg`` (the major axis's angle from the x axis, in [0, 180)),
        ``area`` (pi l1 l2, (N/m)^2) and ``t``; NaN where the trajectory diverged before
        step t or the posture is singular.
    """
    X = np.asarray(states, dtype=float)
    U = np.asarray(controls, dtype=float)
    q = X[t, : plant.P]
    nan = float("nan")
    missing = {
        "t": int(t),
        "K": [[nan, nan], [nan, nan]],
        "lateral": nan,
        "along": nan,
        "eigenvalues": [nan, nan],
        "major_axis_deg": nan,
        "area": nan,
    }
    if not np.all(np.isfinite(q)):  # the trajectory diverged before step t
        return missing
    Kq = np.asarray(plant.stiffness(q=q, u=U[t]))
    try:
        K = np.asarray(plant.endpoint_stiffness(q, Kq))
    except ValueError:  # a singular posture
        return missing
    K = 0.5 * (K + K.T)
    w, V = np.linalg.eigh(K)
    major = V[:, 1]
    angle = math.degrees(math.atan2(major[1], major[0])) % 180.0
    return {
        "t": int(t),
        "K": K.tolist(),
        "lateral": float(K[0, 0]),
        "along": float(K[1, 1]),
        "eigenvalues": w.tolist(),
        "major_axis_deg": float(angle),
        "area": float(math.pi * max(w[0], 0.0) * max(w[1], 0.0)),
    }


def cocontraction_index(plant: Plant, controls: ArrayLike) -> float:
    """Mean antagonist co-contraction of the normalised commands (module docstring)."""
    U = np.asarray(controls, dtype=float)
    lo, hi = plant.command_bounds
    Un = (U - lo) / (hi - lo)
    if plant.S == 6:
        return float(np.mean([np.minimum(Un[:, a], Un[:, b]) for a, b in PAIRS]))
    stiff = [k for k in range(plant.S) if lo[k] == 0.0]
    return float(np.mean(Un[:, stiff]))


def rollout_summary(
    plant: Plant, task: BurdetTask, states: NDArray[np.float64]
) -> dict[str, float]:
    """Success rate and hand-path spread of rollouts ``(R, N + 1, NX)``.

    Returns
    -------
    dict
        ``success`` (fraction), ``n``, ``lateral_sd_mid`` and ``lateral_sd_end`` (SD of the
        lateral hand position at mid-movement and at T [m], over the finite rollouts),
        ``lateral_max_median`` [m], ``endpoint_error_median`` [m], ``diverged`` (fraction).
    """
    R, T1 = states.shape[0], states.shape[1]
    ok = np.all(np.isfinite(states.reshape(R, -1)), axis=1)
    dyn = plant.dynamics()
    hand = np.full((R, T1, 2), np.nan)
    if ok.any():
        hand[ok] = np.asarray(dyn.hand_position(states[ok].reshape(-1, states.shape[2]))).reshape(
            int(ok.sum()), T1, 2
        )
    lat = task.lateral(hand)
    err = np.linalg.norm(hand[:, -1] - np.asarray(task.target), axis=1)
    lat_max = np.max(np.abs(lat), axis=1)
    success = ok & (err < task.success_radius) & (lat_max < task.lateral_limit)
    fin = ok.any()
    return {
        "n": int(R),
        "success": float(np.mean(success)),
        "diverged": float(np.mean(~ok)),
        "lateral_sd_mid": float(np.std(lat[ok, (T1 - 1) // 2])) if fin else float("nan"),
        "lateral_sd_end": float(np.std(lat[ok, -1])) if fin else float("nan"),
        "lateral_max_median": float(np.median(lat_max[ok])) if fin else float("nan"),
        "endpoint_error_median": float(np.median(err[ok])) if fin else float("nan"),
    }
