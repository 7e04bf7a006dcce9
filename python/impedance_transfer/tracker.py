"""Resolved equilibrium & stiffness tracking, eq. (18) (Sec. III-A), over the C++ tracker.

``u_dot = J^+ r_dot + (I - J^+ J) u0_dot`` with ``r_dot = kappa_p (phi_target - phi(u))`` on the
features ``phi = (q0, vech K)`` of the robot at the equilibrium of its current command, normalised
by the robot's admissible feature ranges; damped least squares near singular ``J``, feature
selection and two priority levels, a nullspace pull toward a preferred command, command box and
rate limits, Euler integration at the control period. All of it runs in C++
(``cpp/include/impedance_transfer/tracker.hpp``, allocation free); this module validates inputs
and packs results.

Units: features in robot units (q0 [rad], stiffness [N m/rad]); commands in the robot's command
units; rates per second. Map human features onto the robot first with
``robot.ranges().map_from(expert_ranges, phi_expert)`` (``plants.FeatureRanges.map_from``).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core
from .plants import FeatureRanges, Plant, integrator

__all__ = [
    "TrackResult",
    "Tracker",
    "TrackerSettings",
    "TrackerStatus",
    "feature_names",
]

_FLAGS = dict(_core.TRACKER_FLAGS)


class TrackerStatus(enum.IntFlag):
    """Status bits of a tracker step (0 = tracking normally); values from the C++ TrackerFlag."""

    ok = 0
    box_active = _FLAGS["box_active"]  # a command is held on the command box
    rate_limited = _FLAGS["rate_limited"]  # rate scaled down to the rate limit
    damped = _FLAGS["damped"]  # damped least squares active (near-singular J)
    not_converged = _FLAGS["not_converged"]  # Newton budget spent this period
    non_finite_target = _FLAGS["non_finite_target"]  # NaN target: command held
    non_finite_command = _FLAGS["non_finite_command"]  # NaN command: last good one returned
    non_finite_impedance = _FLAGS["non_finite_impedance"]  # impedance NaN: command held


def feature_names(P: int) -> tuple[str, ...]:
    """Names of phi = (q0, vech K): ("q0", "k") for one joint, else q0_i and K_ij (i <= j)."""
    if P == 1:
        return ("q0", "k")
    return tuple(f"q0_{i}" for i in range(P)) + tuple(
        f"K_{i}{j}" for i in range(P) for j in range(i, P)
    )


def _feature_index(spec: Any, P: int, name: str) -> np.ndarray:
    """Boolean (NF,) mask from a bool mask, feature indices or feature names."""
    names = feature_names(P)
    nf = len(names)
    mask = np.zeros(nf, dtype=bool)
    items = list(spec)
    if len(items) == nf and all(isinstance(v, (bool, np.bool_)) for v in items):
        return np.asarray(items, dtype=bool)
    for v in items:
        if isinstance(v, str):
            if v not in names:
                raise ValueError(f"{name}: unknown feature {v!r}; valid: {names}")
            mask[names.index(v)] = True
        elif isinstance(v, (int, np.integer)) and not isinstance(v, bool):
            if not 0 <= int(v) < nf:
                raise ValueError(f"{name}: feature index {v!r} outside [0, {nf})")
            mask[int(v)] = True
        else:
            raise TypeError(f"{name} must hold feature names, indices or {nf} booleans, got {v!r}")
    return mask


@dataclass
class TrackerSettings:
    """Settings of the eq. (18) tracker (all validated when the Tracker is built).

    ``features`` selects the tracked features (a mask of NF booleans, indices, or names from
    ``feature_names(P)``; None = all), ``low_priority`` the tracked features resolved only in
    the nullspace of the others (strict priority). ``rate_limit`` caps |u_dot| per command
    [command unit/s] (servo speed; scalar or (S,); None = unlimited). ``nullspace_gain`` [1/s]
    pulls the free commands toward ``preferred_command`` (None = box centre) in the nullspace.
    Damping (normalised units): lambda^2 = dls_lambda_max^2 (1 - (sigma_min/dls_epsilon)^2)
    when the smallest relevant singular value sigma_min < dls_epsilon, else 0, plus
    dls_error_gain |e|^2 (Levenberg-Marquardt, Sugihara 2011: bounded convergent steps for
    unreachable targets, no effect once a reachable target is reached). The equilibrium
    takes at most ``newton_iterations`` warm-started Newton steps per period.
    """

    kappa_p: float = 50.0
    dt: float = 1e-3
    rate_limit: Any = None
    features: tuple | None = None
    low_priority: tuple | None = None
    nullspace_gain: float = 0.0
    preferred_command: Any = None
    dls_epsilon: float = 1e-2
    dls_lambda_max: float = 5e-2
    dls_error_gain: float = 0.5
    newton_iterations: int = 3
    newton_backtracks: int = 4
    newton_tol: float = 1e-13


@dataclass(frozen=True)
class TrackResult:
    """A tracked trajectory: u[t] is the command held over period t, phi[t] its features.

    u[0] = u_init; u[t + 1] = step(u[t], phi_target[t]) (the response to target t, see
    ``u_after``); x[t + 1] is the state after period t under u[t].

    Shapes: u (T, S), phi (T, NF) = (q0, vech K) at u[t] (robot units), error (T, NF) the
    normalised target - phi, status (T,) TrackerStatus bits, x (T+1, NX) simulated states
    (simulate=True) else None; u_next (S,) is the command after the last period.
    """

    u: np.ndarray
    phi: np.ndarray
    error: np.ndarray
    status: np.ndarray
    newton_iterations: np.ndarray
    sigma_min: np.ndarray
    u_next: np.ndarray
    x: np.ndarray | None
    dt: float
    P: int
    servo: bool = False
    extra: dict = field(default_factory=dict)

    @property
    def u_after(self) -> np.ndarray:
        """(T, S): the command once target t is processed, u[1:] then u_next (what a
        step-by-step loop outputs per sample: u_after[t] = step(u[t], phi_target[t]))."""
        return np.vstack([self.u[1:], self.u_next[None, :]])

    @property
    def t(self) -> np.ndarray:
        """Time of each period [s]."""
        return np.arange(self.u.shape[0]) * self.dt

    @property
    def q0(self) -> np.ndarray:
        """Equilibrium at each command: (T,) for one joint, else (T, P) [rad]."""
        return self.phi[:, 0] if self.P == 1 else self.phi[:, : self.P]

    @property
    def k(self) -> np.ndarray:
        """Stiffness vech(K) at each command: (T,) for one joint, else (T, P(P+1)/2)."""
        return self.phi[:, self.P] if self.P == 1 else self.phi[:, self.P :]

    @property
    def q(self) -> np.ndarray | None:
        """Simulated joint position (T+1,) or (T+1, P) [rad], or None."""
        if self.x is None:
            return None
        return self.x[:, 0] if self.P == 1 else self.x[:, : self.P]

    def flagged(self, flag: TrackerStatus) -> np.ndarray:
        """Boolean (T,) mask of the periods whose status has ``flag`` set."""
        return (self.status & int(flag)) != 0


class Tracker:
    """Eq. (18) tracker for one robot plant (any plant of the contract).

    ``step`` runs one control period and keeps the equilibrium warm start between calls;
    ``track`` runs a whole reference in C++ (GIL released) on a fresh copy, optionally
    co-simulating the joint dynamics (with servo lag).
    """

    def __init__(
        self,
        robot: Plant,
        settings: TrackerSettings | None = None,
        ranges: FeatureRanges | None = None,
    ) -> None:
        if not isinstance(robot, Plant):
            raise TypeError(f"robot must be an impedance_transfer.plants.Plant, got {robot!r}")
        s = TrackerSettings() if settings is None else settings
        if not isinstance(s, TrackerSettings):
            raise TypeError(f"settings must be a TrackerSettings, got {type(s).__name__}")
        r = robot.ranges() if ranges is None else ranges
        if not isinstance(r, FeatureRanges):
            raise TypeError(f"ranges must be a plants.FeatureRanges, got {type(r).__name__}")
        self.robot = robot
        self.settings = s
        self.ranges = r
        self._grid_cache: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.P, self.S = robot.P, robot.S
        self.NF = len(feature_names(self.P))
        cls_name = type(robot.core).__name__ + "Tracker"
        core_cls = getattr(_core, cls_name, None)
        if core_cls is None:
            raise TypeError(f"no C++ tracker is bound for {type(robot).__name__} ({cls_name})")

        tracked = (
            np.ones(self.NF, dtype=bool)
            if s.features is None
            else _feature_index(s.features, self.P, "features")
        )
        low = (
            np.zeros(self.NF, dtype=bool)
            if s.low_priority is None
            else _feature_index(s.low_priority, self.P, "low_priority")
        )
        if np.any(low & ~tracked):
            raise ValueError("low_priority features must also be tracked (in features)")
        if not tracked.any():
            raise ValueError("features: at least one feature must be tracked")
        priority = np.where(tracked, np.where(low, 2, 1), 0).astype(np.int32)
        if s.rate_limit is None:
            rate = np.full(self.S, np.inf)
        else:
            rate = np.broadcast_to(np.asarray(s.rate_limit, dtype=float), (self.S,)).copy()
        if s.preferred_command is None:
            pref = np.full(self.S, np.nan)
        else:
            pref = np.asarray(s.preferred_command, dtype=float).reshape(-1)
            if pref.shape != (self.S,) or not np.all(np.isfinite(pref)):
                raise ValueError(f"preferred_command must be {self.S} finite values, got {pref}")
        self.priority = priority
        lo, hi = robot.command_bounds
        self._lo_tol, self._hi_tol = lo - 1e-9, hi + 1e-9  # check_commands' tolerance
        self._core = core_cls(
            robot.core,
            np.asarray(r.lower, dtype=float),
            np.asarray(r.upper, dtype=float),
            float(s.kappa_p),
            float(s.dt),
            rate,
            priority,
            float(s.nullspace_gain),
            pref,
            float(s.dls_epsilon),
            float(s.dls_lambda_max),
            float(s.dls_error_gain),
            int(s.newton_iterations),
            int(s.newton_backtracks),
            float(s.newton_tol),
        )

    @property
    def core(self) -> Any:
        """The bound C++ tracker (``step``/``step_status``/``track`` without Python checks)."""
        return self._core

    @property
    def feature_names(self) -> tuple[str, ...]:
        return feature_names(self.P)

    @property
    def preferred_command(self) -> np.ndarray:
        return np.asarray(self._core.preferred_command)

    def _command(self, u: Any, name: str) -> np.ndarray:
        arr = np.asarray(u, dtype=float)
        if arr.shape != (self.S,):
            arr = arr.reshape(-1) if arr.size == self.S and self.S == 1 else arr
            if arr.shape != (self.S,):
                raise ValueError(f"{name} must have shape ({self.S},), got {np.shape(u)}")
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} contains a non-finite value: {arr.tolist()}")
        if (arr < self._lo_tol).any() or (arr > self._hi_tol).any():
            self.robot.check_commands(arr.reshape(1, -1), name)  # raises, naming the box
        return arr

    def _target(self, phi: Any, name: str = "phi_target") -> np.ndarray:
        arr = np.asarray(phi, dtype=float)
        if arr.shape != (self.NF,):
            raise ValueError(f"{name} must have shape ({self.NF},), got {arr.shape}")
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} contains a non-finite value: {arr.tolist()}")
        return arr

    def reset(self, u: Any) -> None:
        """Solve the equilibrium at u fully; the next ``step`` warm-starts from it."""
        self._core.reset(self._command(u, "u"))

    def step(self, u: Any, phi_target: Any) -> tuple[np.ndarray, Any]:
        """One control period: command u (S,), target features (NF,) -> (u_next, info).

        ``info`` (TrackerStepInfo) holds status (TrackerStatus bits), phi at u, the normalised
        error, u_dot, sigma_min, damping, newton_iterations, residual. A NaN or misshapen
        target or command raises ValueError (the C++ step itself never raises: it holds the
        command and sets a status bit).
        """
        try:  # the checks (shape, NaN, box) run in C++: a few microseconds per call
            return self._core.step_checked(
                np.asarray(u, dtype=float).reshape(-1), np.asarray(phi_target, dtype=float)
            )
        except TypeError as exc:  # not convertible to a float vector
            raise ValueError(f"u and phi_target must be float vectors: {exc}") from None

    def track(
        self,
        phi_target: Any,
        u_init: Any,
        simulate: bool = False,
        servo: bool = False,
        x0: Any = None,
        servo_alpha: float = 25.0,
        method: str = "rk4",
    ) -> TrackResult:
        """Track a reference (T, NF) from u_init (S,), entirely in C++.

        With ``simulate`` the joint dynamics (eq. 30; with the second-order servo lag when
        ``servo``) are driven by the commands and the states x (T+1, NX) returned; x0 defaults
        to rest at the equilibrium of u_init (servos settled at u_init). The tracker itself
        uses the model features of its commands (the paper's feedback on q0 and k).
        """
        tgt = np.ascontiguousarray(np.asarray(phi_target, dtype=float))
        if tgt.ndim != 2 or tgt.shape[1] != self.NF:
            raise ValueError(f"phi_target must have shape (T, {self.NF}), got {tgt.shape}")
        if not np.all(np.isfinite(tgt)):
            i = int(np.argmax(~np.all(np.isfinite(tgt), axis=1)))
            raise ValueError(f"phi_target contains a non-finite value in row {i}: {tgt[i]}")
        u0 = self._command(u_init, "u_init")
        x0a = None if x0 is None else np.asarray(x0, dtype=float).reshape(-1)
        d = self._core.track(
            tgt, u0, bool(simulate), bool(servo), x0a, float(servo_alpha), integrator(method)
        )
        return TrackResult(
            u=d["u"],
            phi=d["phi"],
            error=d["error"],
            status=np.asarray(d["status"]),
            newton_iterations=np.asarray(d["newton_iterations"]),
            sigma_min=np.asarray(d["sigma_min"]),
            u_next=np.asarray(d["u_next"]),
            x=None if d["x"] is None else np.asarray(d["x"]),
            dt=float(self.settings.dt),
            P=self.P,
            servo=bool(servo and simulate),
        )

    def _grid_features(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The n-per-command grid over the box and its features, computed once per tracker
        (the plant is fixed), so repeated ``command_for`` calls cost a lookup."""
        cache = self._grid_cache
        if n not in cache:
            lo, hi = self.robot.command_bounds
            axes = [np.linspace(lo[i], hi[i], n) for i in range(self.S)]
            U = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, self.S)
            cache[n] = (U, np.atleast_2d(self.robot.features(U)))
        return cache[n]

    def command_for(self, phi_target: Any, grid: int = 0, refine_steps: int = 3000) -> np.ndarray:
        """A command (S,) whose features best match phi_target: a start for ``track``.

        Eq. (18) is local: where the feature map folds (the Edinburgh SEA's det J changes sign
        inside its box, near the box centre) the sheet it starts on decides where it ends. This
        searches a grid over the box (``grid`` points per command; 0 = about 4000 in all) for
        the least normalised feature error, preferring well-conditioned commands on ties
        (within 1e-3), then refines with the tracker on the constant target.
        """
        target = self._target(phi_target)
        lo, hi = self.robot.command_bounds
        n = grid if grid > 0 else max(3, round(4000 ** (1.0 / self.S)))
        U, phi = self._grid_features(int(n))
        w = self.ranges.upper - self.ranges.lower
        w = np.where(w > 1e-12, w, 1.0)
        tracked = self.priority > 0
        err = np.sum((((phi - target) / w)[:, tracked]) ** 2, axis=1)
        near = np.flatnonzero(err <= err.min() + 1e-3)
        if near.size > 1:
            imp = self.robot.impedance(U[near])
            J = np.concatenate(
                [
                    imp.J_q0.reshape(near.size, self.P, self.S),
                    imp.J_k.reshape(near.size, -1, self.S),
                ],
                axis=1,
            )
            sv = np.linalg.svd(J * (hi - lo), compute_uv=False)[:, -1]
            best = near[int(np.argmax(sv - 1e3 * (err[near] - err.min())))]
        else:
            best = int(near[0])
        u = U[best]
        if refine_steps > 0:
            u = self.track(np.tile(target, (int(refine_steps), 1)), u).u_next
        return np.asarray(u, dtype=float)

    def target_from(self, phi_expert: Any, expert_ranges: FeatureRanges) -> np.ndarray:
        """Map expert features onto this robot's ranges (FeatureRanges.map_from, Fig. 7)."""
        return self.ranges.map_from(expert_ranges, phi_expert)

    def __repr__(self) -> str:
        return f"Tracker({type(self.robot).__name__}, {self.settings})"
