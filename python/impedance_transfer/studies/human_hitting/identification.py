"""Identification of the wrist model from recorded trials (Sec. IV-C).

Fits the free parameters theta of the two-muscle wrist (eqs. 25-29) by minimising the
normalised error between the recorded trajectories D and those predicted by integrating the
model under the same (recorded) command sequences D~::

    r(theta) = [ (q~_t - q_t) / sigma_q , (qdot~_t - qdot_t) / sigma_qdot ]_{trials, t} / sqrt(M)

with sigma the spread of the recorded signal over all trials and M the number of samples, so
that 2 * cost is the mean normalised squared error (NMSE). Each evaluation integrates every
trial in C++ (``plant.simulate``, RK4 at the recording's rate); scipy.optimize.least_squares
(trust-region reflective, bounds) drives it in coordinates scaled by the initial guess.

Identifiability. With the symmetric moment arms A = (a, -a) the joint sees the damping
b + a^2 (2 b0 + g_b (u1 + u2)): b and b0 enter only as b + 2 a^2 b0 and cannot both be
fitted. The default free set is therefore (inertia, g_r1, g_r2, b0, g_b) with b fixed; freeing
both shows up as a near-singular Jacobian (``Identification.condition_number``) and huge
standard errors, which is reported rather than hidden.

Uncertainty: the covariance s^2 (J'J)^-1 at the solution (J the residual Jacobian, s^2 the
residual variance per degree of freedom). It assumes independent residuals; smoothing makes
neighbouring samples correlated, so the standard errors are optimistic by about
sqrt(correlation length in samples).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import optimize

from ... import _checks
from ...plants import HumanWrist, Integrator, Plant
from ..bounds import size

__all__ = [
    "DEFAULT_BOUNDS",
    "DEFAULT_FREE",
    "PARAMETERS",
    "Identification",
    "IdentificationSettings",
    "Segment",
    "identify_wrist",
    "simulate_segments",
    "wrist_from",
]

#: Parameters that can be freed, with their meaning and units.
PARAMETERS: dict[str, str] = {
    "inertia": "link inertia I [kg m^2]",
    "g_r1": "flexor rest-length gain [m]",
    "g_r2": "extensor rest-length gain [m]",
    "b0": "muscle base damping [N s/m]",
    "g_b": "muscle damping gain [N s/m]",
    "damping": "joint viscous damping b [N m s/rad]",
    "k0": "muscle base stiffness [N/m]",
    "g_k": "muscle stiffness gain [N/m]",
}
DEFAULT_FREE: tuple[str, ...] = ("inertia", "g_r1", "g_r2", "b0", "g_b")
DEFAULT_BOUNDS: dict[str, tuple[float, float]] = {
    "inertia": (5e-4, 5e-2),
    "g_r1": (5e-3, 0.2),
    "g_r2": (5e-3, 0.2),
    "b0": (0.0, 500.0),
    "g_b": (0.0, 1000.0),
    "damping": (0.0, 0.5),
    "k0": (1.0, 5000.0),
    "g_k": (0.0, 2e4),
}


@dataclass(frozen=True)
class Segment:
    """One recorded trial as a rollout problem.

    Parameters
    ----------
    x0 : numpy.ndarray
        Start state, shape ``(2,)``.
    U : numpy.ndarray
        Commands held over each interval, shape ``(n, S)``.
    X : numpy.ndarray
        Recorded states (q, qdot), shape ``(n + 1, 2)``.
    dt : float
        The interval [s].
    source : str, optional
        The file (for messages).

    Raises
    ------
    ValueError
        If the shapes disagree or a value is not finite.
    """

    x0: NDArray[np.float64]
    U: NDArray[np.float64]
    X: NDArray[np.float64]
    dt: float
    source: str = "<memory>"

    def __post_init__(self) -> None:
        U = np.asarray(self.U, dtype=float)
        X = np.asarray(self.X, dtype=float)
        if U.ndim != 2 or X.ndim != 2 or X.shape[0] != U.shape[0] + 1 or X.shape[1] != 2:
            raise ValueError(
                f"{self.source}: X must be (n+1, 2) and U (n, S), got {X.shape} and {U.shape}"
            )
        if not (np.all(np.isfinite(U)) and np.all(np.isfinite(X))):
            raise ValueError(f"{self.source}: segment contains non-finite values")


def wrist_from(base: dict[str, Any], values: dict[str, float]) -> Plant:
    """A HumanWrist with the base keyword parameters updated by ``values``.

    Parameters
    ----------
    base : dict
        HumanWrist keyword parameters.
    values : dict
        Parameters by the names of :data:`PARAMETERS` (``g_r1`` and ``g_r2`` set the two
        entries of ``g_r``).

    Returns
    -------
    impedance_transfer.plants.Plant
        A ``HumanWrist``.

    Raises
    ------
    ValueError
        If a value is invalid for the wrist.
    """
    kw = dict(base)
    g_r = np.array(kw.pop("g_r", (0.05, 0.05)), dtype=float).reshape(2)
    for k, v in values.items():
        if k == "g_r1":
            g_r[0] = v
        elif k == "g_r2":
            g_r[1] = v
        else:
            kw[k] = v
    return HumanWrist(g_r=g_r, **kw)


def _base_kwargs(plant: Plant) -> dict[str, Any]:
    p = plant.params
    return {
        "inertia": float(np.asarray(p["inertia"]).reshape(-1)[0]),
        "damping": float(np.asarray(p["damping"]).reshape(-1)[0]),
        "g_r": np.asarray(p["g_r"], dtype=float),
        "b0": float(p["b0"]),
        "g_b": float(p["g_b"]),
        "k0": float(p["k0"]),
        "g_k": float(p["g_k"]),
    }


def _value(base: dict[str, Any], name: str) -> float:
    if name == "g_r1":
        return float(base["g_r"][0])
    if name == "g_r2":
        return float(base["g_r"][1])
    return float(base[name])


def simulate_segments(plant: Plant, segments: Sequence[Segment]) -> list[NDArray[np.float64]]:
    """Model states of each segment under its recorded commands (C++ RK4).

    The recorded commands are noisy measurements of activations, a little outside the wrist's
    command box [0, 1] at times; they are used as measured, through the dynamics object (the
    model's smooth extension, which ``Plant.simulate`` does not evaluate outside the box):
    clipping the noise at 0 would bias the fit.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The wrist model.
    segments : sequence of Segment
        The recorded trials.

    Returns
    -------
    list of numpy.ndarray
        The simulated states of each segment, shape ``(n + 1, 2)``.
    """
    dyn = plant.dynamics()
    return [np.asarray(dyn.rollout(s.x0, s.U, s.dt, Integrator.rk4)) for s in segments]


@dataclass(frozen=True)
class IdentificationSettings:
    """Settings of :func:`identify_wrist`.

    Parameters
    ----------
    free : tuple of str, optional
        Parameters to fit (keys of :data:`PARAMETERS`).
    bounds : dict, optional
        Per-parameter (lower, upper), defaulting to :data:`DEFAULT_BOUNDS`.
    weight_qdot : float, optional
        Relative weight of the velocity residuals.
    max_nfev : int, optional
        ``least_squares``' budget of residual evaluations.
    xtol, ftol, gtol : float, optional
        ``least_squares``' tolerances.
    jac : str, optional
        Its finite-difference scheme.
    """

    free: tuple[str, ...] = DEFAULT_FREE
    bounds: dict[str, tuple[float, float]] = field(default_factory=dict)
    weight_qdot: float = 1.0
    max_nfev: int = 200
    xtol: float = 1e-10
    ftol: float = 1e-12
    gtol: float = 1e-10
    jac: str = "3-point"

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number or bool setting has the wrong type.
        ValueError
            If ``free`` is empty, names an unknown parameter or one twice, a bound is not
            lower < upper, or ``weight_qdot`` is negative.
        """
        _checks.field_types(self)
        size("max_nfev", self.max_nfev)  # studies.bounds.SIZE_BOUNDS
        if not self.free:
            raise ValueError("free is empty: nothing to identify")
        for n in self.free:
            if n not in PARAMETERS:
                raise ValueError(f"free parameter {n!r} is unknown; valid: {sorted(PARAMETERS)}")
        if len(set(self.free)) != len(self.free):
            raise ValueError(f"free lists a parameter twice: {self.free}")
        for n, (lo, hi) in self.bounds.items():
            if n not in PARAMETERS or not (lo < hi):
                raise ValueError(f"bounds[{n!r}] = {(lo, hi)!r} is not a valid (lower < upper)")
        if not (self.weight_qdot >= 0 and math.isfinite(self.weight_qdot)):
            raise ValueError(f"weight_qdot must be >= 0, got {self.weight_qdot!r}")


@dataclass
class Identification:
    """Result of :func:`identify_wrist`.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The fitted ``HumanWrist``.
    params : dict
        Fitted values of the free parameters.
    initial : dict
        Their starting values.
    stderr : dict
        Their standard errors.
    correlation : numpy.ndarray
        Their correlation matrix, shape ``(n, n)``.
    condition_number : float
        Of the scaled residual Jacobian.
    nmse_initial, nmse : float
        Mean normalised squared error before and after the fit.
    rms_q_deg, rms_qdot : float
        Residual RMS of the angle [deg] and of the velocity [rad/s].
    at_bound : list of str
        Free parameters that ended on a bound.
    status : int
        ``least_squares``' status.
    message : str
        Its message.
    nfev : int
        Its residual evaluations.
    success : bool
        Its success flag.
    free : tuple of str
        The free parameters, in order.
    damping_sum, damping_sum_stderr : float, optional
        2 b0 + g_b and its standard error, when both are free.
    """

    plant: Plant
    params: dict[str, float]
    initial: dict[str, float]
    stderr: dict[str, float]
    correlation: NDArray[np.float64]
    condition_number: float
    nmse_initial: float
    nmse: float
    rms_q_deg: float
    rms_qdot: float
    at_bound: list[str]
    status: int
    message: str
    nfev: int
    success: bool
    free: tuple[str, ...]
    damping_sum: float | None = None
    damping_sum_stderr: float | None = None

    def as_dict(self) -> dict[str, Any]:
        """The result as a JSON-ready dict (without the plant)."""
        return {
            "params": self.params,
            "initial": self.initial,
            "stderr": self.stderr,
            "units": {k: PARAMETERS[k] for k in self.free},
            "correlation": self.correlation.tolist(),
            "condition_number": self.condition_number,
            "nmse_initial": self.nmse_initial,
            "nmse": self.nmse,
            "rms_q_deg": self.rms_q_deg,
            "rms_qdot": self.rms_qdot,
            "at_bound": self.at_bound,
            "status": self.status,
            "message": self.message,
            "nfev": self.nfev,
            "success": self.success,
            "damping_sum_2b0_plus_gb": self.damping_sum,
            "damping_sum_stderr": self.damping_sum_stderr,
        }


def identify_wrist(
    segments: Sequence[Segment],
    initial: Plant | None = None,
    settings: IdentificationSettings | None = None,
) -> Identification:
    """Fit the wrist's free parameters to the recorded segments (see the module docstring).

    Parameters
    ----------
    segments : sequence of Segment
        The recorded trials.
    initial : impedance_transfer.plants.Plant, optional
        The ``HumanWrist`` to start from (its non-free parameters stay fixed); default the
        full muscle model of Sec. IV-C with the textbook values of ``docs/models.md``
        (``HumanWrist.preset("full_muscle_model")``).
    settings : IdentificationSettings, optional
        Default ``IdentificationSettings()``.

    Returns
    -------
    Identification

    Raises
    ------
    ValueError
        If ``segments`` is empty, the settings are invalid, or an initial value lies outside
        its bounds.
    """
    s = settings or IdentificationSettings()
    s.validate()
    if not segments:
        raise ValueError("segments is empty: no recorded trials to fit")
    base = _base_kwargs(initial or HumanWrist.preset("full_muscle_model"))
    names = s.free
    theta0 = np.array([_value(base, n) for n in names])
    bounds = {**DEFAULT_BOUNDS, **s.bounds}
    lo = np.array([bounds[n][0] for n in names])
    hi = np.array([bounds[n][1] for n in names])
    if np.any(theta0 < lo) or np.any(theta0 > hi):
        bad = [n for n, v, a, b in zip(names, theta0, lo, hi) if not a <= v <= b]
        raise ValueError(f"initial values of {bad} lie outside their bounds")
    scale = np.where(theta0 != 0, np.abs(theta0), np.maximum(hi - lo, 1e-12) * 0.1)
    z0 = np.clip(theta0 / scale, lo / scale, hi / scale)
    # a strictly feasible start for the trust-region reflective method
    span = (hi - lo) / scale
    z0 = np.clip(z0, lo / scale + 1e-6 * span, hi / scale - 1e-6 * span)

    Xrec = np.concatenate([sg.X[1:] for sg in segments])
    sig_q = float(Xrec[:, 0].std()) or 1.0
    sig_qd = float(Xrec[:, 1].std()) or 1.0
    M = Xrec.shape[0]
    wq = 1.0 / (sig_q * math.sqrt(M))
    wqd = s.weight_qdot / (sig_qd * math.sqrt(M))

    def model(z: NDArray[np.float64]) -> Plant:
        return wrist_from(base, dict(zip(names, z * scale)))

    def residuals(z: NDArray[np.float64]) -> NDArray[np.float64]:
        sims = simulate_segments(model(z), segments)
        out = []
        for sg, Xs in zip(segments, sims):
            d = Xs[1:] - sg.X[1:]
            out.append(d[:, 0] * wq)
            out.append(d[:, 1] * wqd)
        return np.concatenate(out)

    r0 = residuals(z0)
    res = optimize.least_squares(
        residuals,
        z0,
        bounds=(lo / scale, hi / scale),
        method="trf",
        jac=s.jac,
        xtol=s.xtol,
        ftol=s.ftol,
        gtol=s.gtol,
        max_nfev=s.max_nfev,
    )
    z = res.x
    theta = z * scale
    Jm = res.jac
    n = len(names)
    dof = max(len(res.fun) - n, 1)
    s2 = float(res.fun @ res.fun) / dof
    sv = np.linalg.svd(Jm, compute_uv=False)
    cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else math.inf
    cov_z = None
    try:
        cov_z = s2 * np.linalg.inv(Jm.T @ Jm)
        std = np.sqrt(np.maximum(np.diag(cov_z), 0.0)) * scale
        dstd = np.sqrt(np.maximum(np.diag(cov_z), 1e-300))
        corr = cov_z / np.outer(dstd, dstd)
    except np.linalg.LinAlgError:
        std = np.full(n, math.inf)
        corr = np.full((n, n), np.nan)
    fitted = model(z)
    sims = simulate_segments(fitted, segments)
    dq = np.concatenate([Xs[1:, 0] - sg.X[1:, 0] for sg, Xs in zip(segments, sims)])
    dqd = np.concatenate([Xs[1:, 1] - sg.X[1:, 1] for sg, Xs in zip(segments, sims)])
    tol = 1e-6 * (hi - lo)
    # 2 b0 + g_b: the muscle damping summed over both muscles at u1 + u2 = 1, the
    # combination hitting data pin down (one muscle on, the other off, most of the time)
    dsum = dsum_se = None
    if "b0" in names and "g_b" in names:
        i, j = names.index("b0"), names.index("g_b")
        dsum = float(2 * theta[i] + theta[j])
        gvec = np.zeros(n)
        gvec[i], gvec[j] = 2 * scale[i], scale[j]
        dsum_se = (
            math.inf if cov_z is None else float(np.sqrt(max(float(gvec @ cov_z @ gvec), 0.0)))
        )
    at_bound = [nm for nm, v, a, b, t in zip(names, theta, lo, hi, tol) if v - a < t or b - v < t]
    return Identification(
        plant=fitted,
        params={nm: float(v) for nm, v in zip(names, theta)},
        initial={nm: float(v) for nm, v in zip(names, theta0)},
        stderr={nm: float(v) for nm, v in zip(names, std)},
        correlation=corr,
        condition_number=cond,
        nmse_initial=float(r0 @ r0),
        nmse=float(res.fun @ res.fun),
        rms_q_deg=float(math.degrees(np.sqrt(np.mean(dq**2)))),
        rms_qdot=float(np.sqrt(np.mean(dqd**2))),
        at_bound=at_bound,
        status=int(res.status),
        message=str(res.message),
        nfev=int(res.nfev),
        success=bool(res.success),
        free=tuple(names),
        damping_sum=dsum,
        damping_sum_stderr=dsum_se,
    )
