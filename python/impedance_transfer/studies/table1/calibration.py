"""The "similar capabilities" calibration of the robots to the expert (Sec. IV-A).

The paper: "the actuator parameters (e.g., spring constants, geometric parameters) are optimized
so that the human and robots have similar capabilities in terms of the approximate torque,
equilibrium position, and stiffness ranges". ``docs/models.md`` fixes what that means here:

- MACCEPA: u1 spans the expert's equilibrium range (``|u1| <= max q0`` of the wrist) and the spring
  constant kappa either makes the stiffness at full pretension, k(u2 = u2_max), equal the
  expert's maximum stiffness ("stiffness": kappa = k_max / k(kappa = 1), with k(kappa = 1)
  computed on the plant itself, Newton equilibrium and exact K, not from a closed form), or
  matches the expert's torques under the feature correspondence in least squares ("torque").
- Edinburgh SEA: the geometry (L, h, d, a) and spring (kappa, s0) are fitted by Nelder-Mead (in
  log-parameters, from Howard's hardware device) so that the stiffness range over the command box
  equals the expert's and the equilibrium range is +-q0_target (the expert's own, capped at
  1 rad, by default).

The SEA fit has six parameters for three targets: it is underdetermined, and different starts or
objective scalings land on different solutions. The shipped EdinburghSEA defaults
(L = 0.0515, h = 0.0513, d = 0.0749, a = 0.0208, kappa = 672, s0 = 0.0404) are one solution; the
fit started there stays within 5 % of them and meets the targets to 1e-4 (tests). Started from
the hardware device, Nelder-Mead instead finds geometries that meet the targets on the coarse
command grids it evaluates (7 x 7 plus a fine scan of the box edges, refined by projected gradient)
while the full-resolution ranges show a narrow stiffness dip below k_min (e.g. 0.114 vs 0.152):
``SEAFit.relative_error`` is always computed at full resolution, so such a result is visible,
never silent. The study (``calibrated_robots``) uses the fit from the shipped geometry.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize

from ... import _checks
from ...plants import ConvergenceWarning, EdinburghSEA, FeatureRanges, HumanWrist, Maccepa, Plant
from ..bounds import size

__all__ = [
    "CapabilityTargets",
    "MaccepaCalibration",
    "SEAFit",
    "SEAFitSettings",
    "calibrate_maccepa",
    "calibrated_robots",
    "capability_targets",
    "fit_edinburgh_sea",
]

SEA_FIT_PARAMETERS = ("L", "h", "d", "a", "kappa", "s0")


@dataclass(frozen=True)
class CapabilityTargets:
    """The expert's capability ranges the robots are calibrated to.

    Parameters
    ----------
    q0_max : float
        The largest equilibrium magnitude [rad].
    k_min, k_max : float
        The stiffness range [N m/rad].
    """

    q0_max: float
    k_min: float
    k_max: float

    def as_dict(self) -> dict[str, float]:
        """The three targets as a JSON-ready dict."""
        return {"q0_max": self.q0_max, "k_min": self.k_min, "k_max": self.k_max}


def capability_targets(expert: Plant | None = None) -> CapabilityTargets:
    """Equilibrium and stiffness ranges of the expert over its command box.

    Parameters
    ----------
    expert : impedance_transfer.plants.Plant, optional
        A one-joint plant; default ``HumanWrist()``.

    Returns
    -------
    CapabilityTargets

    Raises
    ------
    TypeError
        If ``expert`` is not a plant.
    ValueError
        If the expert has more than one joint.
    """
    e = HumanWrist() if expert is None else expert
    if not isinstance(e, Plant):
        raise TypeError(f"expert must be a plants.Plant (e.g. HumanWrist()), got {expert!r}")
    if e.P != 1:
        raise ValueError(f"capability calibration is defined for one joint, got P = {e.P}")
    r = e.ranges()
    return CapabilityTargets(
        q0_max=float(max(abs(r.q0_min[0]), abs(r.q0_max[0]))),
        k_min=float(r.k_min[0]),
        k_max=float(r.k_max[0]),
    )


# -- MACCEPA ----------------------------------------------------------------------------------


#: What the MACCEPA's spring constant kappa is chosen to match (``calibrate_maccepa``).
MACCEPA_CRITERIA = ("stiffness", "torque")


@dataclass(frozen=True)
class MaccepaCalibration:
    """kappa and u1_max of the calibrated MACCEPA, and its achieved ranges.

    Parameters
    ----------
    kappa : float
        The spring constant [N/m].
    u1_max : float
        The equilibrium command range +-u1_max [rad].
    targets : CapabilityTargets
        What it was calibrated to.
    ranges : impedance_transfer.plants.FeatureRanges
        The calibrated MACCEPA's ranges.
    criterion : {'stiffness', 'torque'}, optional
        What kappa matches (:func:`calibrate_maccepa`).
    torque_rms_error : float, optional
        The relative RMS mismatch of the torque field under the feature correspondence (both
        criteria report it when an expert is given, NaN otherwise).
    """

    kappa: float
    u1_max: float
    targets: CapabilityTargets
    ranges: FeatureRanges
    criterion: str = "stiffness"
    torque_rms_error: float = float("nan")

    def params(self) -> dict[str, float]:
        """The calibrated parameters, ``kappa`` and ``u1_max``."""
        return {"kappa": self.kappa, "u1_max": self.u1_max}

    def plant(self, **overrides: Any) -> Plant:
        """The calibrated MACCEPA.

        Parameters
        ----------
        **overrides
            Further MACCEPA parameters by name.

        Returns
        -------
        impedance_transfer.plants.Plant
            A ``Maccepa``.
        """
        kw: dict[str, Any] = dict(self.params())
        kw.update(overrides)
        return Maccepa(**kw)


def _maccepa_commands(robot: Plant, target: NDArray[np.float64]) -> NDArray[np.float64]:
    """The MACCEPA commands (N, 2) realising features target (N, 2) = (q0, k) within its
    ranges, in closed form: u1 = q0, and u2 scales like the normalised stiffness (k is linear
    in u2 at equilibrium, eq. 7), independent of kappa."""
    lo, hi = robot.command_bounds
    r = robot.ranges()
    n_k = (target[:, 1] - r.k_min[0]) / (r.k_max[0] - r.k_min[0])
    return np.stack([target[:, 0], lo[1] + n_k * (hi[1] - lo[1])], axis=1)


def _maccepa_torque_field(
    expert: Plant, unit: Plant, q0_max: float, grid: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Expert torques and unit-kappa MACCEPA torques on a grid of expert commands u_e and joint
    angles q in [-q0_max, q0_max] (qdot = 0). The MACCEPA is commanded to the expert's
    normalised features (the feature route's correspondence); that command does not depend on
    kappa, so the robot torque is kappa times the unit one."""
    lo_e, hi_e = expert.command_bounds
    g = np.linspace(0.0, 1.0, grid)
    Ue = np.array([lo_e + np.array([a, b]) * (hi_e - lo_e) for a in g for b in g])
    target = unit.ranges().map_from(expert.ranges(), np.atleast_2d(expert.features(Ue)))
    Um = _maccepa_commands(unit, target)
    te, tm = [], []
    zero = np.zeros((len(Ue), 1))
    for q in np.linspace(-q0_max, q0_max, grid):
        Q = np.full((len(Ue), 1), q)
        te.append(np.asarray(expert.torque(Q, zero, Ue)).ravel())
        tm.append(np.asarray(unit.torque(Q, zero, Um)).ravel())
    return np.concatenate(te), np.concatenate(tm)


def calibrate_maccepa(
    targets: CapabilityTargets | None = None,
    expert: Plant | None = None,
    criterion: str = "stiffness",
    grid: int = 21,
    **maccepa_params: Any,
) -> MaccepaCalibration:
    """The MACCEPA with u1_max = targets.q0_max and the spring constant kappa by ``criterion``.

    The criteria:

    - "stiffness": k(u1 = 0, u2 = u2_max) = targets.k_max (the stiffness ranges match);
    - "torque": kappa minimises the squared mismatch between the expert's torque and the
      MACCEPA's over a grid of expert commands (grid x grid) and joint angles in the expert's
      equilibrium range, the MACCEPA commanded to the expert's normalised features. Eq. (7)
      is linear in kappa, so this is a closed-form least-squares fit. The MACCEPA sets
      equilibrium and stiffness independently where the antagonistic wrist couples them, so
      at equal stiffness range it is the stronger actuator (about 2x the wrist's torque at
      q = 0); this criterion trades stiffness range for similar torques, the paper's
      "similar capabilities in terms of the approximate torque, equilibrium position, and
      stiffness ranges".

    Parameters
    ----------
    targets : CapabilityTargets, optional
        Default: :func:`capability_targets` of the expert.
    expert : impedance_transfer.plants.Plant, optional
        The expert; needed by "torque" (default ``HumanWrist()`` there) and, when given, used
        to report the torque mismatch.
    criterion : {'stiffness', 'torque'}, optional
        What kappa matches.
    grid : int, optional
        Grid points per axis of the torque field (>= 3).
    **maccepa_params
        Other MACCEPA parameters (B, C, r, u2 range, inertia, damping); default: the
        defaults.

    Returns
    -------
    MaccepaCalibration

    Raises
    ------
    ValueError
        If ``criterion`` is unknown, ``grid`` is below 3, a target is not positive, or the
        MACCEPA has no stiffness at full pretension.
    """
    if criterion not in MACCEPA_CRITERIA:
        raise ValueError(f"criterion must be one of {MACCEPA_CRITERIA}, got {criterion!r}")
    size("grid", grid, bound="calibration_grid")  # studies.bounds.SIZE_BOUNDS
    e = HumanWrist() if expert is None and criterion == "torque" else expert
    t = capability_targets(e) if targets is None else targets
    if not (np.isfinite(t.k_max) and t.k_max > 0):
        raise ValueError(f"targets.k_max must be positive, got {t.k_max!r}")
    if not (np.isfinite(t.q0_max) and t.q0_max > 0):
        raise ValueError(f"targets.q0_max must be positive, got {t.q0_max!r}")
    unit = Maccepa(**{**maccepa_params, "kappa": 1.0, "u1_max": t.q0_max})
    _, hi = unit.command_bounds
    k_unit = unit.stiffness(u=np.array([0.0, hi[1]]))  # K is linear in kappa (eq. 7)
    if not k_unit > 0:
        raise ValueError(f"MACCEPA stiffness at full pretension is {k_unit!r}; check u2_max")
    kappa, err = t.k_max / k_unit, float("nan")
    if e is not None:
        te, tm = _maccepa_torque_field(e, unit, t.q0_max, int(grid))
        if criterion == "torque":
            kappa = float(te @ tm / (tm @ tm))
        err = float(np.sqrt(np.mean((kappa * tm - te) ** 2) / np.mean(te**2)))
    robot = Maccepa(**{**maccepa_params, "kappa": kappa, "u1_max": t.q0_max})
    return MaccepaCalibration(
        kappa=float(kappa),
        u1_max=t.q0_max,
        targets=t,
        ranges=robot.ranges(),
        criterion=criterion,
        torque_rms_error=err,
    )


# -- Edinburgh SEA ------------------------------------------------------------------------------


@dataclass(frozen=True)
class SEAFitSettings:
    """Nelder-Mead fit of the SEA geometry.

    Parameters
    ----------
    q0_target : float, optional
        The equilibrium range +-q0_target [rad] (``docs/models.md``: 1 rad).
    grids : tuple of int, optional
        Command grids per axis of the range computations inside the fit (each one's extremes
        are refined by projected gradient in C++; the union of a few interleaved coarse grids
        is cheap and much harder to fool than one). The result is checked on the
        full-resolution ranges afterwards (``SEAFit.relative_error``).
    xatol, fatol : float, optional
        Nelder-Mead tolerances on the log-parameters and on the objective.
    max_evaluations : int, optional
        Nelder-Mead's budget of objective evaluations (and iterations).
    """

    q0_target: float = 1.0
    grids: tuple[int, ...] = (7,)
    xatol: float = 1e-6
    fatol: float = 1e-14
    max_evaluations: int = 4000

    def __post_init__(self) -> None:
        _checks.field_types(self)
        size("max_evaluations", self.max_evaluations)  # studies.bounds.SIZE_BOUNDS
        if not isinstance(self.grids, (tuple, list)) or not self.grids:
            raise ValueError(f"grids must be a non-empty tuple of integers, got {self.grids!r}")
        for g in self.grids:
            size("grids", g, bound="fit_grid")


@dataclass(frozen=True)
class SEAFit:
    """Fitted SEA parameters, the relative errors of the achieved ranges, and solver info.

    Parameters
    ----------
    params : dict
        The fitted L, h, d, a, kappa, s0.
    targets : CapabilityTargets
        The stiffness targets.
    q0_target : float
        The equilibrium target [rad].
    ranges : impedance_transfer.plants.FeatureRanges
        The fitted SEA's full-resolution ranges.
    relative_error : dict
        "k_min", "k_max", "q0_max": achieved / target - 1, at full resolution.
    evaluations : int
        Objective evaluations.
    status : str
        "converged", or why Nelder-Mead stopped.
    start : dict, optional
        The parameters the fit started from.
    """

    params: dict[str, float]
    targets: CapabilityTargets
    q0_target: float
    ranges: FeatureRanges
    relative_error: dict[str, float]
    evaluations: int
    status: str
    start: dict[str, float] = field(default_factory=dict)

    def plant(self, **overrides: Any) -> Plant:
        """The fitted Edinburgh SEA.

        Parameters
        ----------
        **overrides
            Further parameters by name.

        Returns
        -------
        impedance_transfer.plants.Plant
            An ``EdinburghSEA``.
        """
        kw: dict[str, Any] = dict(self.params)
        kw.update(overrides)
        return EdinburghSEA(**kw)


def _edge_commands(n: int = 41, lo: float = 0.0, hi: float = np.pi) -> NDArray[np.float64]:
    g = np.linspace(lo, hi, n)
    c, z = np.full(n, lo), np.full(n, hi)
    return np.concatenate([np.stack(e, axis=1) for e in ((g, c), (g, z), (c, g), (z, g))])


_EDGE_COMMANDS = _edge_commands()


def _sea_ranges(params: dict[str, float], grids: tuple[int, ...]) -> NDArray[np.float64] | None:
    """(k_min, k_max, q0_max) over the union of a few coarse, interleaved command grids (each
    refined by projected gradient in C++): a single coarse grid lets the fit hide a narrow
    stiffness dip between its points."""
    try:
        robot = EdinburghSEA(**params)
        rs = [robot.ranges(g) for g in grids]
        # Some candidate geometries of the search stall the Newton solve at a few box-edge
        # commands; those rows then give K at the solver's best iterate, not at an
        # equilibrium. That only steers the search; the fitted geometry is checked at full
        # resolution afterwards (fit_edinburgh_sea), so the warning is silenced here.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            k_edges = robot.impedance(_EDGE_COMMANDS).K.reshape(-1)
    except ValueError:
        return None
    v = np.array(
        [
            min(min(r.k_min[0] for r in rs), k_edges.min()),
            max(max(r.k_max[0] for r in rs), k_edges.max()),
            max(r.q0_max[0] for r in rs),
        ]
    )
    return v if np.all(np.isfinite(v)) else None


def fit_edinburgh_sea(
    targets: CapabilityTargets | None = None,
    settings: SEAFitSettings | None = None,
    start: dict[str, float] | None = None,
) -> SEAFit:
    """Fit L, h, d, a, kappa, s0 so that k spans [targets.k_min, targets.k_max] and q0 spans
    +-q0_target over the box (Nelder-Mead on squared relative errors, log-parameters).

    Parameters
    ----------
    targets : CapabilityTargets, optional
        Default: :func:`capability_targets` of the default wrist.
    settings : SEAFitSettings, optional
        Default ``SEAFitSettings()``.
    start : dict, optional
        Initial values of some or all of the fit parameters; the others (by default all)
        from the hardware device, ``EdinburghSEA.preset("hardware")``.

    Returns
    -------
    SEAFit

    Raises
    ------
    ValueError
        If ``q0_target`` is not positive, a grid is below 3, or ``start`` names another
        parameter or a value that is not positive and finite.
    """
    t = capability_targets() if targets is None else targets
    s = SEAFitSettings() if settings is None else settings
    if not (np.isfinite(s.q0_target) and s.q0_target > 0):
        raise ValueError(f"q0_target must be positive [rad], got {s.q0_target!r}")
    if not s.grids or min(s.grids) < 3:
        raise ValueError(f"grids must hold grid sizes >= 3, got {s.grids!r}")
    hw = EdinburghSEA.preset("hardware").params
    p0 = {n: float(hw[n]) for n in SEA_FIT_PARAMETERS}
    if start is not None:
        unknown = set(start) - set(SEA_FIT_PARAMETERS)
        if unknown:
            raise ValueError(
                f"start has unknown parameters {sorted(unknown)}; "
                f"fit parameters are {SEA_FIT_PARAMETERS}"
            )
        p0.update({k: float(v) for k, v in start.items()})
        bad = {k: v for k, v in p0.items() if not (np.isfinite(v) and v > 0)}
        if bad:
            raise ValueError(f"start parameters must be positive and finite, got {bad}")
    goal = np.array([t.k_min, t.k_max, s.q0_target])

    def objective(x: NDArray[np.float64]) -> float:
        v = _sea_ranges(dict(zip(SEA_FIT_PARAMETERS, np.exp(x))), tuple(s.grids))
        if v is None:
            return 1e3  # invalid geometry: outside the feasible set
        return float(np.sum((v / goal - 1.0) ** 2))

    x0 = np.log([p0[n] for n in SEA_FIT_PARAMETERS])
    res = minimize(
        objective,
        x0,
        method="Nelder-Mead",
        options={
            "xatol": s.xatol,
            "fatol": s.fatol,
            "maxfev": s.max_evaluations,
            "maxiter": s.max_evaluations,
        },
    )
    params = {n: float(v) for n, v in zip(SEA_FIT_PARAMETERS, np.exp(res.x))}
    robot = EdinburghSEA(**params)
    r = robot.ranges()
    achieved = np.array([r.k_min[0], r.k_max[0], r.q0_max[0]])
    rel = achieved / goal - 1.0
    return SEAFit(
        params=params,
        targets=t,
        q0_target=s.q0_target,
        ranges=r,
        relative_error={"k_min": float(rel[0]), "k_max": float(rel[1]), "q0_max": float(rel[2])},
        evaluations=int(res.nfev),
        status="converged" if res.success else f"stopped: {res.message}",
        start=p0,
    )


def shipped_sea_geometry() -> dict[str, float]:
    """The EdinburghSEA default geometry (``docs/models.md``), as a start for the fit.

    Returns
    -------
    dict
        L, h, d, a, kappa, s0 of ``EdinburghSEA()``.
    """
    p = EdinburghSEA().params
    return {n: float(p[n]) for n in SEA_FIT_PARAMETERS}


#: Equilibrium range [rad] the SEA is fitted to when the expert's is wider: the printed wrist's
#: +-1.857 rad is beyond what the SEA geometry reaches (about +-1.48 rad), and the fit of
#: ``docs/models.md`` uses +-1 rad.
SEA_Q0_LIMIT = 1.0


@lru_cache(maxsize=8)
def _sea_fit(targets: CapabilityTargets, q0_target: float) -> SEAFit:
    return fit_edinburgh_sea(
        targets, SEAFitSettings(q0_target=q0_target), start=shipped_sea_geometry()
    )


def calibrated_robots(
    q0_target: float | None = None,
    expert: Plant | None = None,
    maccepa_criterion: str = "stiffness",
) -> tuple[dict[str, Plant], dict[str, Any]]:
    """The two robots of the simulation study, calibrated to ``expert`` (default: the wrist).

    The MACCEPA's kappa and u1 range are computed from the expert's ranges; both robots take
    the expert's link inertia and damping (Sec. IV-A). The SEA is the fit
    started from the shipped geometry (the solution of ``docs/models.md``; the fit polishes it
    onto the exact targets): from the hardware start Nelder-Mead reaches other exact solutions
    of the coarse objective whose stiffness dips below the target between grid points (see the
    module docstring), so the study does not take that path. The SEA fit (about a second) is
    cached per (expert ranges, q0_target).

    Parameters
    ----------
    q0_target : float, optional
        The SEA's equilibrium range [rad]; None: the expert's own, capped at
        ``SEA_Q0_LIMIT``.
    expert : impedance_transfer.plants.Plant, optional
        Default ``HumanWrist()``.
    maccepa_criterion : {'stiffness', 'torque'}, optional
        What the MACCEPA's kappa matches (:func:`calibrate_maccepa`).

    Returns
    -------
    robots : dict
        "edinburgh_sea" and "maccepa" -> the calibrated plants.
    record : dict
        A JSON-ready record of the calibration.

    Raises
    ------
    ValueError
        If ``q0_target`` is not positive, or as for :func:`calibrate_maccepa`.
    """
    e = HumanWrist() if expert is None else expert
    t = capability_targets(e)
    if q0_target is None:
        q0_target = min(t.q0_max, SEA_Q0_LIMIT)
    if not (np.isfinite(q0_target) and q0_target > 0):
        raise ValueError(f"q0_target must be positive [rad], got {q0_target!r}")
    sea = _sea_fit(t, float(q0_target))
    mc = calibrate_maccepa(t, expert=e, criterion=maccepa_criterion)
    # Sec. IV-A: "the dynamics parameters (e.g., inertia, damping ...) of the robots are made
    # identical to those of the human".
    link = {k: e.params[k] for k in ("inertia", "damping")}
    robots: dict[str, Plant] = {"edinburgh_sea": sea.plant(**link), "maccepa": mc.plant(**link)}
    record = {
        "targets": mc.targets.as_dict(),
        "maccepa": {
            **mc.params(),
            "criterion": mc.criterion,
            "torque_rms_error": mc.torque_rms_error,
            "ranges": mc.ranges.as_dict(),
        },
        "edinburgh_sea": {
            **sea.params,
            "q0_target": sea.q0_target,
            "relative_error": sea.relative_error,
            "evaluations": sea.evaluations,
            "status": sea.status,
            "ranges": sea.ranges.as_dict(),
        },
    }
    return robots, record
