"""The studies' size settings and their bounds (docs/reliability.md, "Bounds").

Every count a study takes (demonstrations, evaluation starts, MWAL's P, ILQG budgets, scan
points, grids, rollouts) is checked here before the study does any work, so a size past its
bound raises a ``ValueError`` naming the setting at once instead of running for days. The
bounds of the counts that reach the library are the library's own (MWAL's iterations, ILQG's
``max_iterations``, ``reachable_features(n)``); the study-level counts are bounded where a
call at the bound still finishes in hours on one core, their cost linear in the count.
"""

from __future__ import annotations

import numbers
from typing import Any

from .._checks import integer

__all__ = ["SIZE_BOUNDS", "size"]

#: Inclusive [low, high] of each size setting of the studies, by name.
SIZE_BOUNDS: dict[str, tuple[int, int]] = {
    "n_demonstrations": (1, 1000),
    "n_evaluation": (1, 1000),
    "mwal_iterations": (1, 10**5),  # MWALSettings.iterations
    "demo_iterations": (1, 10**5),  # IlqgSettings.max_iterations
    "warm_iterations": (1, 10**5),
    "reachable_samples": (1, 10**5),  # reachable_features(n)
    "rollouts": (1, 10**4),
    "n_starts": (1, 1000),
    "n_scan": (2, 1000),
    "n_first": (2, 1000),
    "trials_per_start": (1, 1000),
    "max_nfev": (1, 10**5),
    "max_evaluations": (1, 10**6),
    "reach_grid": (2, 1000),
    "grid": (2, 1000),  # studies.ranges: per command axis
    "calibration_grid": (3, 201),  # grid^3 torque evaluations
    "fit_grid": (2, 100),  # per command axis of each range computation in the SEA fit
}


def size(name: str, value: Any, *, bound: str | None = None) -> int:
    """``value`` as an ``int`` within the bounds of ``bound`` (default ``name``).

    Integral floats (``8.0``: a sweep's ``linspace`` value) are accepted; any other float,
    a bool, a string or None is not.

    Parameters
    ----------
    name : str
        The setting's name in the error message.
    value : object
        The value to check.
    bound : str, optional
        The key of :data:`SIZE_BOUNDS` when it differs from ``name``.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``value`` is not an integer.
    ValueError
        If it is outside its bounds.
    """
    lo, hi = SIZE_BOUNDS[bound or name]
    if (
        isinstance(value, numbers.Real)
        and not isinstance(value, (bool, numbers.Integral))
        and float(value).is_integer()
    ):
        value = int(float(value))
    return integer(name, value, lo=lo, hi=hi)
