"""The expert (human wrist) of the simulation study, in two regimes.

- ``printed``: the wrist with the parameters printed in the paper (``docs/models.md``). Its
  optimal hitting movement for eq. (33) costs about -0.11, not the paper's -0.026: the printed
  muscles are strong enough to wind up to about -85 deg and hit at about 46 rad/s (the paper's
  cost implies about 10).
- ``paper_cost``: the same wrist with the one parameter the paper itself calls free, the muscle
  extension coefficient g_r (Sec. IV-C: "manually adjusted"), chosen so that the expert's mean
  optimal cost over a fixed grid of start states spanning the study's start range equals the
  paper's -0.026 (Brent's method on g_r; the cost rises monotonically as g_r shrinks). The grid,
  not the seeded demonstrations, so that every seed and the quick study share one expert. That
  g_r is about 0.012 m instead of 0.05 m; the equilibrium range shrinks to about +-0.45 rad and
  the movement to a short back-swing and a hit at about 10 rad/s, the regime the paper's
  Table I describes. Some printed value is off (``docs/models.md``); g_r is our choice of
  which, not a claim about the paper.

The regime changes only the expert; the robots are then calibrated to it as in either case
(``calibration.calibrated_robots``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ... import ilqg
from ...hitting import HittingTask, solve_hitting
from ...plants import HumanWrist, Plant
from ..bounds import size

#: The regimes ``expert_for`` knows.
EXPERT_REGIMES = ("printed", "paper_cost")
#: The expert's mean demonstration cost reported by the paper (Table I caption).
PAPER_EXPERT_COST = -0.026


@dataclass(frozen=True)
class ExpertFit:
    """g_r [m] of the wrist whose mean optimal cost over the starts equals ``target``.

    Parameters
    ----------
    g_r : float
        The fitted extension coefficient of both muscles [m].
    mean_cost : float
        The wrist's mean optimal cost (33) at that g_r.
    target : float
        The cost it was fitted to.
    evaluations : int
        Mean-cost evaluations (ILQG batches) of the fit.
    """

    g_r: float
    mean_cost: float
    target: float
    evaluations: int

    def as_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return {
            "g_r": self.g_r,
            "mean_cost": self.mean_cost,
            "target": self.target,
            "evaluations": self.evaluations,
        }


def mean_optimal_cost(
    expert: Plant, X0: ArrayLike, task: HittingTask, settings: ilqg.IlqgSettings | None = None
) -> float:
    """Mean over the start states of the expert's ILQG-optimal cost (33) with the task weights.

    Parameters
    ----------
    expert : impedance_transfer.plants.Plant
        The wrist.
    X0 : array_like
        Start states, shape ``(B, 2)``.
    task : HittingTask
        The task, with its weights.
    settings : IlqgSettings, optional
        ILQG settings.

    Returns
    -------
    float

    Raises
    ------
    RuntimeError
        If ILQG fails from a start state.
    """
    sol = solve_hitting(expert, X0, task.weights, task, settings=settings)
    if not np.all(sol.ok):
        raise RuntimeError(
            f"ILQG failed on the expert for {int(np.sum(~sol.ok))} start(s): "
            f"{sorted(set(sol.status))}"
        )
    return float(np.mean(sol.psi @ np.asarray(task.weights, dtype=float)))


def fit_wrist_to_cost(
    target: float,
    X0: ArrayLike,
    task: HittingTask | None = None,
    bracket: tuple[float, float] = (0.004, 0.05),
    settings: ilqg.IlqgSettings | None = None,
    xtol: float = 1e-7,
    wrist_params: Mapping[str, Any] | None = None,
) -> ExpertFit:
    """g_r (both muscles alike) such that the wrist's mean optimal cost over X0 equals target.

    Parameters
    ----------
    target : float
        The mean cost (33) to reach.
    X0 : array_like
        Start states, shape ``(B, 2)``.
    task : HittingTask, optional
        Default ``HittingTask()``.
    bracket : tuple of float, optional
        The g_r interval [m] searched (Brent's method); the cost at its ends must straddle
        ``target``.
    settings : IlqgSettings, optional
        ILQG settings.
    xtol : float, optional
        Tolerance on g_r [m].
    wrist_params : mapping, optional
        Other ``HumanWrist`` parameters of the fitted wrist (default: the printed ones).

    Returns
    -------
    ExpertFit

    Raises
    ------
    ValueError
        If ``target`` is not finite, the bracket is not 0 < low < high, or the cost does not
        cross ``target`` over the bracket.
    RuntimeError
        If ILQG fails on the expert.
    """
    task = HittingTask() if task is None else task
    X0 = np.atleast_2d(np.asarray(X0, dtype=float))
    if not np.isfinite(target):
        raise ValueError(f"target must be finite, got {target!r}")
    lo, hi = (float(b) for b in bracket)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"bracket must be 0 < low < high [m], got {bracket!r}")
    calls = 0

    def gap(g: float) -> float:
        nonlocal calls
        calls += 1
        wrist = HumanWrist(**{**dict(wrist_params or {}), "g_r": [g, g]})
        return mean_optimal_cost(wrist, X0, task, settings) - target

    f_lo, f_hi = gap(lo), gap(hi)
    if np.sign(f_lo) == np.sign(f_hi):
        raise ValueError(
            f"the expert's mean cost does not cross {target} for g_r in {bracket}: "
            f"{f_lo + target:.4f} .. {f_hi + target:.4f}"
        )
    g = float(brentq(gap, lo, hi, xtol=xtol))
    return ExpertFit(g_r=g, mean_cost=gap(g) + target, target=float(target), evaluations=calls)


def start_grid(start_deg: tuple[float, float] = (-20.0, 0.0), n: int = 21) -> NDArray[np.float64]:
    """Start states at rest evenly spread over a range of angles.

    Parameters
    ----------
    start_deg : tuple of float, optional
        (low, high) [deg].
    n : int, optional
        Number of start states, in [1, 1000] (the bound of ``n_starts``,
        :data:`..bounds.SIZE_BOUNDS`).

    Returns
    -------
    numpy.ndarray
        (q [rad], qdot = 0), shape ``(n, 2)``.
    """
    n = size("n", n, bound="n_starts")
    q = np.deg2rad(np.linspace(float(start_deg[0]), float(start_deg[1]), n))
    return np.stack([q, np.zeros_like(q)], axis=1)


def expert_for(
    regime: str,
    start_deg: tuple[float, float] = (-20.0, 0.0),
    task: HittingTask | None = None,
    settings: ilqg.IlqgSettings | None = None,
    target: float = PAPER_EXPERT_COST,
    wrist_params: Mapping[str, Any] | None = None,
) -> tuple[Plant, dict[str, Any]]:
    """The study's expert in ``regime`` and a JSON-ready record of how it was made.

    Parameters
    ----------
    regime : {'printed', 'paper_cost'}
        See the module docstring.
    start_deg : tuple of float, optional
        The study's start range [deg]; "paper_cost" fits g_r on ``start_grid(start_deg)``.
    task : HittingTask, optional
        Default ``HittingTask()``.
    settings : IlqgSettings, optional
        ILQG settings of the fit.
    target : float, optional
        The mean cost "paper_cost" fits g_r to.
    wrist_params : mapping, optional
        ``HumanWrist`` parameters that replace the printed ones in either regime (for
        sensitivity studies; "paper_cost" then fits g_r of that wrist, so ``g_r`` here is
        only allowed with "printed").

    Returns
    -------
    expert : impedance_transfer.plants.Plant
        The wrist (a ``HumanWrist``).
    record : dict
        The regime and its g_r (with the fit's details for "paper_cost").

    Raises
    ------
    ValueError
        If ``regime`` is unknown, ``wrist_params`` sets g_r in "paper_cost", or as for
        :func:`fit_wrist_to_cost`.
    """
    wp = dict(wrist_params or {})
    extra = {"wrist_params": wp} if wp else {}
    if regime == "printed":
        wrist = HumanWrist(**wp)
        return wrist, {"regime": regime, "g_r": list(wrist.params["g_r"]), **extra}
    if regime == "paper_cost":
        if "g_r" in wp:
            raise ValueError(
                "wrist_params must not set g_r in the 'paper_cost' regime (it is fitted)"
            )
        fit = fit_wrist_to_cost(
            target, start_grid(start_deg), task, settings=settings, wrist_params=wp
        )
        return HumanWrist(**{**wp, "g_r": [fit.g_r, fit.g_r]}), {
            "regime": regime,
            **fit.as_dict(),
            **extra,
        }
    raise ValueError(f"expert regime must be one of {EXPERT_REGIMES}, got {regime!r}")
