"""Resolved equilibrium & stiffness tracking, eq. (18) (Sec. III-A), over the C++ tracker.

``u_dot = J^+ r_dot + (I - J^+ J) u0_dot`` with ``r_dot = kappa_p (phi_target - phi(u))`` on the
features ``phi = (q0, vech K)`` of the robot at the equilibrium of its current command, normalised
by the robot's admissible feature ranges; damped least squares near singular ``J``, feature
selection and two priority levels, a nullspace pull toward a preferred command, command box and
rate limits, Euler integration at the control period. All of it runs in C++
(``cpp/include/impedance_transfer/tracker.hpp``, allocation free; the tracking loop in
``track.hpp``), and so do the input checks; settings and results are the bound C++ structs.

Units: features in robot units (q0 [rad], stiffness [N m/rad]); commands in the robot's command
units; rates per second. Map human features onto the robot first with
``robot.ranges().map_from(expert_ranges, phi_expert)`` (``plants.FeatureRanges.map_from``).
"""

from __future__ import annotations

import enum
from typing import Any

import numpy as np

from . import _core
from .plants import FeatureRanges, Plant, integrator

__all__ = [
    "Tracker",
    "TrackerResult",
    "TrackerSettings",
    "TrackerStatus",
    "TrackerStepInfo",
    "feature_names",
]

#: Settings of the eq. (18) tracker (every default lives in the C++ struct): kappa_p [1/s],
#: dt [s], rate_limit (empty = unlimited, one value or S values [command unit/s]), features and
#: low_priority (feature names, see ``feature_names(P)``; empty = all tracked; low-priority
#: features are resolved only in the nullspace of the others), nullspace_gain [1/s] toward
#: preferred_command (empty = box centre), the damped-least-squares rule (dls_epsilon,
#: dls_lambda_max, dls_error_gain) and the per-period Newton budget.
TrackerSettings = _core.TrackerSettings
#: A tracked trajectory (Tracker.track): u, phi, error, status, newton_iterations, sigma_min,
#: u_next, x, dt, and the views u_after, t, q0, k, q, flagged(flag).
TrackerResult = _core.TrackerResult
#: Diagnostics of one Tracker.step.
TrackerStepInfo = _core.TrackerStepInfo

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


class Tracker:
    """Eq. (18) tracker for one robot plant (any plant of the contract).

    ``step`` runs one control period and keeps the equilibrium warm start between calls;
    ``track`` runs a whole reference in C++ (GIL released) on a fresh copy, optionally
    co-simulating the joint dynamics (with servo lag).
    """

    def __init__(
        self,
        robot: Plant,
        settings: Any = None,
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
        self.NF = len(robot.feature_names)
        # checks the settings against the robot; ValueError names the setting
        self._core = type(robot.core).Tracker(robot.core, r.lower, r.upper, s)
        self.priority = np.asarray(self._core.priority)

    @property
    def core(self) -> Any:
        """The bound C++ tracker (``step``/``step_status``/``track`` without the checks)."""
        return self._core

    @property
    def feature_names(self) -> tuple[str, ...]:
        return self.robot.feature_names

    @property
    def preferred_command(self) -> np.ndarray:
        return np.asarray(self._core.preferred_command)

    def reset(self, u: Any) -> None:
        """Solve the equilibrium at u fully; the next ``step`` warm-starts from it."""
        self._core.reset(u)

    def step(self, u: Any, phi_target: Any) -> tuple[np.ndarray, Any]:
        """One control period: command u (S,), target features (NF,) -> (u_next, info).

        ``info`` (TrackerStepInfo) holds status (TrackerStatus bits), phi at u, the normalised
        error, u_dot, sigma_min, damping, newton_iterations, residual. A NaN or misshapen
        target or command, or a command outside the box, raises ValueError (the C++ step itself
        never raises: it holds the command and sets a status bit).
        """
        return self._core.step_checked(u, phi_target)

    def track(
        self,
        phi_target: Any,
        u_init: Any,
        simulate: bool = False,
        servo: bool = False,
        x0: Any = None,
        servo_alpha: float = 25.0,
        method: str = "rk4",
    ) -> Any:
        """Track a reference (T, NF) from u_init (S,), entirely in C++: a TrackerResult.

        With ``simulate`` the joint dynamics (eq. 30; with the second-order servo lag when
        ``servo``) are driven by the commands and the states x (T+1, NX) returned; x0 defaults
        to rest at the equilibrium of u_init (servos settled at u_init). The tracker itself
        uses the model features of its commands (the paper's feedback on q0 and k).
        """
        return self._core.track(
            phi_target, u_init, bool(simulate), bool(servo), x0, float(servo_alpha),
            integrator(method),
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
        target = np.asarray(phi_target, dtype=float)
        if target.shape != (self.NF,) or not np.all(np.isfinite(target)):
            raise ValueError(f"phi_target must be {self.NF} finite values, got {phi_target!r}")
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
