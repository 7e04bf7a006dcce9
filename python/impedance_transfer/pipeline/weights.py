"""Learning the task's cost weights from demonstrations: inverse KKT or MWAL.

- ``method="kkt"`` (:mod:`impedance_transfer.inverse_kkt`): the weights under which the
  demonstrations satisfy the first-order optimality conditions of the problem the planner
  solves (box limits and, for the noisy planner's demonstrations, its noise term included).
  One linear solve; no forward solves.
- ``method="mwal"`` (:mod:`impedance_transfer.mwal`, Algorithm 1): multiplicative updates driven
  by the gap between the demonstrations' and the forward solver's per-basis values, with ILQG
  on the demonstrator as the forward solver (the task's :meth:`~.task.Task.solve`).

Both return :class:`LearnedWeights`, normalised to sum 1, with the method's own diagnostics.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Literal

import numpy as np
from numpy.typing import NDArray

from .. import _checks, ilqg
from ..inverse_kkt import InverseKktResult, inverse_kkt
from ..mwal import Demonstrations, ForwardResult, MWALResult, MWALSettings, mwal, weight_error
from ..plants import Plant
from .demonstrations import DemonstrationSet
from .task import Task

__all__ = ["METHODS", "LearnedWeights", "learn_weights"]

#: The weight-learning methods.
METHODS = ("kkt", "mwal")


@dataclass
class LearnedWeights:
    """Weights learnt from demonstrations.

    Parameters
    ----------
    method : {'kkt', 'mwal'}
        The method.
    weights : numpy.ndarray
        Nonnegative, summing to 1, shape ``(I,)`` (MWAL per demonstration: ``(J, I)``).
    angle_deg : float or None
        The angle to the task's true weights [deg] (None where unknown; the mean over the
        chains for per-demonstration MWAL).
    seconds : float
        Wall time.
    kkt : InverseKktResult, optional
        Inverse KKT's diagnostics (singular values, undetermined directions, residual).
    mwal : MWALResult, optional
        MWAL's history.
    used : list of int, optional
        The demonstrations inverse KKT read (those whose solve converged, see
        :func:`learn_weights`).
    """

    method: str
    weights: NDArray[np.float64]
    angle_deg: float | None
    seconds: float
    kkt: InverseKktResult | None = None
    mwal: MWALResult | None = None
    used: list[int] | None = None

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready summary."""
        d: dict[str, Any] = {
            "method": self.method,
            "weights": np.asarray(self.weights).tolist(),
            "angle_deg": self.angle_deg,
            "seconds": float(self.seconds),
        }
        if self.used is not None:
            d["demonstrations_used"] = list(self.used)
        if self.kkt is not None:
            d["kkt"] = self.kkt.as_dict()
        if self.mwal is not None:
            m = self.mwal
            d["mwal"] = {
                "iterations": int(m.iterations),
                "status": m.status.value,
                "selected_iteration": np.asarray(m.selected_iteration).tolist(),
                "forward_not_converged": int(m.history.forward_failures.sum()),
            }
        return d


def _data(demonstrations: DemonstrationSet | Demonstrations) -> tuple[Demonstrations, float]:
    if isinstance(demonstrations, DemonstrationSet):
        return demonstrations.data, demonstrations.noise
    if isinstance(demonstrations, Demonstrations):
        return demonstrations, float("nan")
    raise TypeError(
        "demonstrations must be a pipeline.DemonstrationSet or mwal.Demonstrations, got "
        f"{type(demonstrations).__name__}"
    )


def learn_weights(
    demonstrations: DemonstrationSet | Demonstrations,
    expert: Plant,
    task: Task,
    method: Literal["kkt", "mwal"] = "kkt",
    *,
    noise: float | None = None,
    settings: ilqg.IlqgSettings | None = None,
    mwal_settings: MWALSettings | None = None,
    forward_settings: ilqg.IlqgSettings | None = None,
    callback: Callable[[int], None] | None = None,
    warm_start: bool = True,
    on_forward: Callable[[list[ilqg.IlqgResult]], None] | None = None,
    only_converged: bool = True,
    **kkt_options: Any,
) -> LearnedWeights:
    """Learn the weights of ``task``'s bases from demonstrations by ``expert``.

    Parameters
    ----------
    demonstrations : DemonstrationSet or Demonstrations
        From :func:`~.demonstrations.demonstrate`, recordings, or any source.
    expert : Plant
        The demonstrator's model.
    task : Task
        The task (its bases; its true weights only for the reported angle).
    method : {'kkt', 'mwal'}, optional
        Inverse KKT (default) or MWAL.
    noise : float, optional
        The planner noise level m the demonstrations were planned under: inverse KKT uses the
        noisy planner's conditions for m > 0, MWAL's forward solves plan under it. Default: the
        :class:`DemonstrationSet`'s level, else the task's.
    settings : ilqg.IlqgSettings, optional
        The planner's settings (inverse KKT: its DDP terms and gain regularisation; MWAL: the
        forward solves, unless ``forward_settings`` is given).
    mwal_settings : MWALSettings, optional
        Algorithm 1's settings (default ``MWALSettings()``). With ``convention="reward"`` the
        bases enter as rewards -psi (Sec. IV-C's alpha > 0).
    forward_settings : ilqg.IlqgSettings, optional
        MWAL's warm-started forward solves.
    callback : callable, optional
        MWAL: called with the iteration number after each iteration.
    warm_start : bool, optional
        MWAL: warm start each forward solve from the previous iteration's commands.
    on_forward : callable, optional
        MWAL: called with each forward solve's ILQG results (solver statistics).
    only_converged : bool, optional
        Inverse KKT on a :class:`DemonstrationSet` from ILQG: read only the demonstrations
        whose solve converged, where at least one did. The first-order conditions hold at a
        converged solve; one stopped at its budget violates them by its projected gradient,
        and a single such demonstration can move the weights tens of degrees (docs/ioc.md).
    **kkt_options
        Passed to :func:`impedance_transfer.inverse_kkt.inverse_kkt` (``bound_tolerance``,
        ``noise_iterations``, ``noise_tolerance``).

    Returns
    -------
    LearnedWeights

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If ``method`` is unknown or the demonstrations do not fit the expert and task.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    D, level = _data(demonstrations)
    if noise is not None:
        level = _checks.real("noise", noise, lo=0.0)
    elif not math.isfinite(level):
        level = float(task.noise)
    w_true = task.true_weights
    t0 = time.perf_counter()
    if method == "kkt":
        used = list(range(D.J))
        if only_converged and isinstance(demonstrations, DemonstrationSet):
            ok = [j for j, t in enumerate(demonstrations.trajectories) if t.ok]
            if demonstrations.source == "ilqg" and ok:
                used = ok
        if len(used) < D.J:
            D = Demonstrations(D.states[used], D.controls[used])
        r = inverse_kkt(
            expert,
            D,
            task.cost(),
            task.dt,
            method=task.method,
            noise=task.noise_model(expert, level),
            force_field=task.force_field(),
            settings=settings,
            w_true=w_true,
            **kkt_options,
        )
        return LearnedWeights(
            "kkt", r.weights, r.angle_deg, time.perf_counter() - t0, kkt=r, used=used
        )
    if kkt_options:
        raise TypeError(f"options {sorted(kkt_options)} apply to method='kkt' only")
    ms = MWALSettings() if mwal_settings is None else mwal_settings
    fs = settings if forward_settings is None else forward_settings

    sign = -1.0 if ms.convention == "reward" else 1.0

    def bases(X: NDArray[np.float64], U: NDArray[np.float64]) -> NDArray[np.float64]:
        return sign * np.asarray(task.values(expert, X, U))

    def forward(W: NDArray[np.float64], x0: NDArray[np.float64], warm: Any) -> ForwardResult:
        res = task.solve(
            expert, x0, W, settings=fs, u_init=warm if warm_start else None, noise=level
        )
        if on_forward is not None:
            on_forward(res)
        U = np.stack([np.asarray(r.controls) for r in res])
        return ForwardResult(
            psi=sign * np.stack([np.asarray(r.psi) for r in res]),
            warm_start=U,
            states=np.stack([np.asarray(r.states) for r in res]),
            controls=U,
            ok=np.array([r.converged for r in res]),
        )

    m = mwal(D, bases, forward, ms, w_true=w_true, callback=callback)
    angle = None
    if w_true is not None:
        angle = float(np.mean(weight_error(m.weights, w_true)[0]))
    return LearnedWeights("mwal", np.asarray(m.weights), angle, time.perf_counter() - t0, mwal=m)
