"""Plants: the ideal VSA, the MACCEPA, the Edinburgh SEA and the two-muscle human wrist.

Thin Python conveniences over the C++ plants in ``impedance_transfer._core``: keyword
construction with named, documented defaults, scalar-or-array inputs, dataclass results. All
computation (torque, exact AD derivatives, Newton equilibrium, Jacobians, ranges, integration)
loops in C++.

Shapes: a single point takes ``q`` of shape ``(P,)`` (or a float when P = 1) and ``u`` of shape
``(S,)``; a batch stacks rows, ``q`` ``(N, P)`` and ``u`` ``(N, S)``. Single inputs broadcast
against batches. Outputs drop the batch axis for single inputs, and per-joint outputs are
floats when P = 1.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property
from typing import Any, ClassVar

import numpy as np

from . import _core

__all__ = [
    "REGISTRY",
    "ROBOTS",
    "ConvergenceWarning",
    "EdinburghSEA",
    "EquilibriumResult",
    "FeatureRanges",
    "HumanWrist",
    "IdealVSA",
    "IdealVSA2",
    "Impedance",
    "Integrator",
    "Maccepa",
    "Plant",
    "SolveStatus",
]

Integrator = _core.Integrator
SolveStatus = _core.SolveStatus
_DEFAULT_NEWTON = _core.NewtonSettings()


class ConvergenceWarning(RuntimeWarning):
    """An iterative solve stopped before reaching its tolerance (see the result's status)."""


def as_batch(a: Any, d: int, name: str) -> tuple[np.ndarray, bool]:
    """Return (rows of shape (N, d), whether the input was a single point).

    Raises ValueError naming ``name`` on a wrong shape. Non-finite values are rejected, with
    the argument named, by the C++ side of every call.
    """
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 0:
        if d != 1:
            raise ValueError(f"{name} must have {d} elements, got the scalar {arr.item()!r}")
        out, single = arr.reshape(1, 1), True
    elif arr.ndim == 1:
        if arr.shape[0] == d:
            out, single = arr.reshape(1, d), True
        elif d == 1:
            out, single = arr.reshape(-1, 1), False
        else:
            raise ValueError(f"{name} must have shape ({d},) or (N, {d}), got {arr.shape}")
    elif arr.ndim == 2 and arr.shape[1] == d:
        out, single = arr, False
    else:
        raise ValueError(f"{name} must have shape ({d},) or (N, {d}), got {arr.shape}")
    return np.ascontiguousarray(out), single


def broadcast_rows(*arrays: np.ndarray) -> list[np.ndarray]:
    """Broadcast (1, d) rows against (N, d) batches; all N must agree."""
    n = max(a.shape[0] for a in arrays)
    out = []
    for a in arrays:
        if a.shape[0] not in (1, n):
            raise ValueError(f"batch sizes disagree: {[b.shape[0] for b in arrays]}")
        out.append(np.ascontiguousarray(np.broadcast_to(a, (n, a.shape[1]))))
    return out


@dataclass(frozen=True)
class EquilibriumResult:
    """Newton equilibrium solve (eq. 14): q0, per-row status, iterations and residual [N m]."""

    q0: np.ndarray
    status: list[SolveStatus]
    iterations: np.ndarray
    residual: np.ndarray

    @property
    def converged(self) -> np.ndarray:
        return np.array([s in (SolveStatus.converged, SolveStatus.singular) for s in self.status])


@dataclass(frozen=True)
class Impedance:
    """Equilibrium impedance (eqs. 14-17): q0, K, J_q0 = dq0/du, J_k = d vec(K)/du.

    Batch shapes: q0 (N, P), K (N, P, P), J_q0 (N, P, S), J_k (N, P*P, S) (column-major vec);
    single inputs drop N. ``status`` holds one SolveStatus per row.
    """

    q0: np.ndarray
    K: np.ndarray
    J_q0: np.ndarray
    J_k: np.ndarray
    status: list[SolveStatus]
    iterations: np.ndarray
    residual: np.ndarray


@dataclass(frozen=True)
class FeatureRanges:
    """Admissible ranges of phi = (q0, vech(K)) over the command box, and normalisation maps.

    ``normalise`` maps each feature to [0, 1] over its range (0 at the lower bound), as the
    feature-based route of Sec. IV-A and the Fig. 7 caption use; ``map_from`` carries a feature
    of another plant onto this plant's ranges.
    """

    lower: np.ndarray
    upper: np.ndarray
    P: int

    @property
    def q0_min(self) -> np.ndarray:
        return self.lower[: self.P]

    @property
    def q0_max(self) -> np.ndarray:
        return self.upper[: self.P]

    @property
    def k_min(self) -> np.ndarray:
        return self.lower[self.P :]

    @property
    def k_max(self) -> np.ndarray:
        return self.upper[self.P :]

    @property
    def span(self) -> np.ndarray:
        return self.upper - self.lower

    def normalise(self, phi: np.ndarray) -> np.ndarray:
        """Map to [0, 1]; a degenerate feature (zero span, e.g. an off-diagonal stiffness that no
        command can change) maps to 0."""
        span = self.span
        d = np.asarray(phi, dtype=float) - self.lower
        return np.divide(d, span, out=np.zeros(np.broadcast(d, span).shape), where=span > 0)

    def denormalise(self, phi_hat: np.ndarray) -> np.ndarray:
        return self.lower + np.asarray(phi_hat, dtype=float) * (self.upper - self.lower)

    def map_from(self, other: FeatureRanges, phi: np.ndarray) -> np.ndarray:
        if other.lower.shape != self.lower.shape:
            raise ValueError(
                f"feature dimensions differ: {other.lower.shape} vs {self.lower.shape}"
            )
        return self.denormalise(other.normalise(phi))

    def as_dict(self) -> dict[str, list[float]]:
        return {
            "q0_min": self.q0_min.tolist(),
            "q0_max": self.q0_max.tolist(),
            "k_min": self.k_min.tolist(),
            "k_max": self.k_max.tolist(),
        }


def vech_indices(P: int) -> list[int]:
    """Indices into column-major vec(K) of the independent elements (upper triangle, by rows)."""
    return [i + P * j for i in range(P) for j in range(i, P)]


_OK = (int(SolveStatus.converged), int(SolveStatus.singular))


def _warn_unconverged(what: str, status: np.ndarray, residual: np.ndarray) -> None:
    bad = np.flatnonzero((status != _OK[0]) & (status != _OK[1]))
    if bad.size:
        i = int(bad[0])
        warnings.warn(
            f"{what} did not converge for {bad.size} command(s), first row {i}: "
            f"{SolveStatus(int(status[i])).name}, residual {residual[i]:.3g}",
            ConvergenceWarning,
            stacklevel=3,
        )


class Plant:
    """A variable impedance actuator with P joints and S commands (the plant contract)."""

    name: ClassVar[str]
    _core_cls: ClassVar[type]
    _params_cls: ClassVar[type]
    _dyn_cls: ClassVar[type | None] = None
    _servo_dyn_cls: ClassVar[type | None] = None

    def __init__(self, *, params: Any = None, **overrides: Any) -> None:
        p = self._params_cls() if params is None else params
        valid = {n for n in dir(p) if not n.startswith("_") and n != "hardware"}
        for key, value in overrides.items():
            if key not in valid:
                raise TypeError(
                    f"{type(self).__name__}: unknown parameter {key!r}; valid: {sorted(valid)}"
                )
            if key in ("inertia", "damping"):
                value = np.atleast_2d(np.asarray(value, dtype=float))
                if value.size == 1 and self.P > 1:
                    value = value.item() * np.eye(self.P)
            setattr(p, key, value)
        self._impl = self._core_cls(p)  # validates; raises ValueError naming the parameter

    # -- description -----------------------------------------------------------------------
    P: ClassVar[int]
    S: ClassVar[int]

    @property
    def core(self) -> Any:
        """The C++ plant object (for the tracker, ILQG and other C++ algorithms)."""
        return self._impl

    @property
    def params(self) -> dict[str, Any]:
        """All parameters as a dict of plain values."""
        p = self._impl.params
        out = {}
        for n in dir(p):
            if n.startswith("_") or n == "hardware":
                continue
            v = getattr(p, n)
            if isinstance(v, np.ndarray):
                v = v.tolist()
            out[n] = v
        return out

    @property
    def command_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The admissible command box (lower, upper), each of shape (S,)."""
        return self._impl.command_lower.copy(), self._impl.command_upper.copy()

    @property
    def inertia(self) -> np.ndarray:
        return self._impl.inertia

    @property
    def damping(self) -> np.ndarray:
        return self._impl.damping

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.params})"

    # -- helpers -----------------------------------------------------------------------------
    def _out_joint(self, rows: np.ndarray, single: bool) -> Any:
        if single:
            return float(rows[0, 0]) if self.P == 1 else rows[0].copy()
        return rows[:, 0].copy() if self.P == 1 else rows


    def check_commands(self, u: Any, name: str = "u", tol: float = 1e-9) -> None:
        """Raise ValueError naming ``name`` and the row if a command leaves the admissible box."""
        ur, _ = as_batch(u, self.S, name)
        lo, hi = self._impl.command_lower, self._impl.command_upper
        bad = np.flatnonzero(np.any((ur < lo - tol) | (ur > hi + tol) | ~np.isfinite(ur), axis=1))
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"{name}[{i}] = {ur[i].tolist()} is outside the admissible command box "
                f"[{lo.tolist()}, {hi.tolist()}] of {type(self).__name__}"
            )

    # -- torque and derivatives --------------------------------------------------------------
    def torque(self, q: Any, qdot: Any, u: Any) -> Any:
        """Joint torque tau(q, qdot, u) [N m] (positive drives q up)."""
        qr, s1 = as_batch(q, self.P, "q")
        qdr, s2 = as_batch(qdot, self.P, "qdot")
        ur, s3 = as_batch(u, self.S, "u")
        qr, qdr, ur = broadcast_rows(qr, qdr, ur)
        return self._out_joint(self._impl.torque(qr, qdr, ur), s1 and s2 and s3)

    def torque_derivatives(self, q: Any, qdot: Any, u: Any) -> dict[str, np.ndarray]:
        """Exact d tau/dq, d tau/dqdot, d tau/du and the second derivatives (see _core docs)."""
        qr, s1 = as_batch(q, self.P, "q")
        qdr, s2 = as_batch(qdot, self.P, "qdot")
        ur, s3 = as_batch(u, self.S, "u")
        qr, qdr, ur = broadcast_rows(qr, qdr, ur)
        d = self._impl.torque_derivatives(qr, qdr, ur)
        if s1 and s2 and s3:
            d = {k: v[0] for k, v in d.items()}
        return d

    # -- impedance (eqs. 14-17) -----------------------------------------------------------------
    def equilibrium(
        self,
        u: Any,
        q_init: Any = None,
        tau_ext: Any = None,
        *,
        settings: Any = None,
        full_output: bool = False,
    ) -> Any:
        """Equilibrium q0(u): tau(q0, 0, u) + tau_ext = 0 by safeguarded Newton (eq. 14).

        Returns q0 (float for P = 1 and one command), or an EquilibriumResult with
        ``full_output=True``. Rows that did not converge raise a ConvergenceWarning.
        """
        ur, single = as_batch(u, self.S, "u")
        qi = None
        if q_init is not None:
            qi, _ = as_batch(q_init, self.P, "q_init")
            qi, ur = broadcast_rows(qi, ur)
        te = None if tau_ext is None else np.asarray(tau_ext, dtype=float).reshape(self.P)
        d = self._impl.equilibrium(ur, qi, None, te, settings or _DEFAULT_NEWTON)
        _warn_unconverged("equilibrium", d["status"], d["residual"])
        q0 = self._out_joint(d["q0"], single)
        if not full_output:
            return q0
        status = [SolveStatus(int(s)) for s in d["status"]]
        return EquilibriumResult(
            q0=q0,
            status=status[:1] if single else status,
            iterations=d["iterations"][0] if single else d["iterations"],
            residual=d["residual"][0] if single else d["residual"],
        )

    def impedance(self, u: Any, q_init: Any = None, tau_ext: Any = None) -> Impedance:
        """q0, K and their command Jacobians at the equilibrium of each command (eqs. 14-17)."""
        ur, single = as_batch(u, self.S, "u")
        qi = None
        if q_init is not None:
            qi, _ = as_batch(q_init, self.P, "q_init")
            qi, ur = broadcast_rows(qi, ur)
        te = None if tau_ext is None else np.asarray(tau_ext, dtype=float).reshape(self.P)
        d = self._impl.impedance(ur, qi, te, _DEFAULT_NEWTON)
        _warn_unconverged("impedance", d["status"], d["residual"])
        status = [SolveStatus(int(s)) for s in d["status"]]
        pick = (lambda a: a[0]) if single else (lambda a: a)
        return Impedance(
            q0=pick(d["q0"]),
            K=pick(d["K"]),
            J_q0=pick(d["J_q0"]),
            J_k=pick(d["J_k"]),
            status=status[:1] if single else status,
            iterations=pick(d["iterations"]),
            residual=pick(d["residual"]),
        )

    def stiffness(self, q: Any = None, u: Any = None, qdot: Any = None) -> Any:
        """Stiffness K = -d tau/dq (eq. 15) at q, or at the equilibrium q0(u) when q is None.

        Returns a float for P = 1 and one point, else K of shape (P, P) or (N, P, P).
        """
        if u is None:
            raise TypeError("stiffness() needs the command u")
        if q is None:
            K = self.impedance(u).K
        else:
            qr, s1 = as_batch(q, self.P, "q")
            qdr, _ = as_batch(np.zeros(self.P) if qdot is None else qdot, self.P, "qdot")
            ur, s2 = as_batch(u, self.S, "u")
            qr, qdr, ur = broadcast_rows(qr, qdr, ur)
            K = self._impl.stiffness(qr, qdr, ur)
            if s1 and s2:
                K = K[0]
        if self.P == 1:
            return float(K.reshape(-1)[0]) if K.ndim == 2 else K.reshape(-1)
        return K

    def impedance_at_state(self, x: Any, u: Any, tau_ext: Any = None) -> dict[str, Any]:
        """q0(x, u), K(x, u), J_q0, J_k, P_q0 = dq0/dx, P_k = d vec(K)/dx (eqs. 14-17)."""
        xr, s1 = as_batch(x, 2 * self.P, "x")
        ur, s2 = as_batch(u, self.S, "u")
        xr, ur = broadcast_rows(xr, ur)
        te = None if tau_ext is None else np.asarray(tau_ext, dtype=float).reshape(self.P)
        d = self._impl.impedance_at_state(xr, ur, te, _core.NewtonSettings())
        if s1 and s2:
            d = {k: v[0] for k, v in d.items()}
        return d

    def features(self, u: Any) -> np.ndarray:
        """phi = (q0, vech(K)) at the equilibrium of each command: (P + P(P+1)/2,) or (N, .)."""
        imp = self.impedance(u)
        K = np.asarray(imp.K)
        q0 = np.asarray(imp.q0)
        idx = vech_indices(self.P)
        if K.ndim == 2:
            return np.concatenate([q0, K.reshape(-1, order="F")[idx]])
        kv = K.transpose(0, 2, 1).reshape(K.shape[0], -1)[:, idx]
        return np.concatenate([q0, kv], axis=1)

    def ranges(self, grid_points: int = 0) -> FeatureRanges:
        """Admissible q0 and stiffness ranges over the command box (computed, cached)."""
        if grid_points == 0:
            return self._default_ranges
        lo, hi = self._impl.ranges(grid_points)
        return FeatureRanges(lower=lo, upper=hi, P=self.P)

    @cached_property
    def _default_ranges(self) -> FeatureRanges:
        lo, hi = self._impl.ranges(0)
        return FeatureRanges(lower=lo, upper=hi, P=self.P)

    # -- dynamics --------------------------------------------------------------------------------
    def dynamics(self, servo: bool = False, servo_alpha: float = 25.0, tau_ext: Any = None) -> Any:
        """C++ state-space dynamics xdot = f(x, u) (eq. 30), optionally with servo lag.

        Without servo x = (q, qdot); with servo x = (q, qdot, theta, thetadot) and
        thetaddot = alpha^2 (u - theta) - 2 alpha thetadot.
        """
        cls = self._servo_dyn_cls if servo else self._dyn_cls
        if cls is None:
            raise ValueError(f"{type(self).__name__} has no servo-lag model")
        dyn = cls(self._impl, float(servo_alpha))
        if tau_ext is not None:
            dyn.tau_ext = np.asarray(tau_ext, dtype=float).reshape(self.P)
        return dyn

    @cached_property
    def _plain_dynamics(self) -> Any:
        return self.dynamics()

    def state_derivative(self, x: Any, u: Any) -> np.ndarray:
        """xdot = f(x, u) for x = (q, qdot)."""
        xr, s1 = as_batch(x, 2 * self.P, "x")
        ur, s2 = as_batch(u, self.S, "u")
        xr, ur = broadcast_rows(xr, ur)
        out = self._plain_dynamics.f(xr, ur)
        return out[0] if (s1 and s2) else out

    def step(self, x: Any, u: Any, dt: float, method: str | Integrator = "rk4") -> np.ndarray:
        """One integrator step x_{t+1} of x = (q, qdot) under command u held over dt [s]."""
        xr, s1 = as_batch(x, 2 * self.P, "x")
        ur, s2 = as_batch(u, self.S, "u")
        xr, ur = broadcast_rows(xr, ur)
        out = self._plain_dynamics.step(xr, ur, check_dt(dt), integrator(method))
        return out[0] if (s1 and s2) else out

    def simulate(
        self, x0: Any, U: Any, dt: float, method: str | Integrator = "rk4", **dyn_kw: Any
    ) -> np.ndarray:
        """Open-loop rollout: states (T+1, NX) under commands U (T, S)."""
        dyn = self.dynamics(**dyn_kw) if dyn_kw else self._plain_dynamics
        Ur, _ = as_batch(U, self.S, "U")
        x0 = np.asarray(x0, dtype=float).reshape(-1)
        return dyn.rollout(x0, Ur, check_dt(dt), integrator(method))


def check_dt(dt: float) -> float:
    dt = float(dt)
    if not np.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt must be a positive finite time step [s], got {dt!r}")
    return dt


def integrator(method: str | Integrator) -> Integrator:
    if isinstance(method, Integrator):
        return method
    try:
        return {"euler": Integrator.euler, "rk4": Integrator.rk4}[str(method).lower()]
    except KeyError:
        raise ValueError(f"method must be 'euler' or 'rk4', got {method!r}") from None


class IdealVSA(Plant):
    """Ideal VSA (eq. 6): tau = k (q0 - q), commands u = (q0, k) set both directly."""

    name = "ideal_vsa"
    P, S = 1, 2
    _core_cls = _core.IdealVSA
    _params_cls = _core.IdealVSAParams
    _dyn_cls = _core.IdealVSADynamics
    _servo_dyn_cls = _core.IdealVSAServoDynamics


class IdealVSA2(Plant):
    """Two independent ideal VSA joints (P = 2, S = 4): exercises the p-joint code paths."""

    name = "ideal_vsa_2dof"
    P, S = 2, 4
    _core_cls = _core.IdealVSA2
    _params_cls = _core.IdealVSA2Params
    _dyn_cls = _core.IdealVSA2Dynamics


class Maccepa(Plant):
    """MACCEPA (eq. 7): u1 sets the equilibrium lever, u2 the spring pretension."""

    name = "maccepa"
    P, S = 1, 2
    _core_cls = _core.Maccepa
    _params_cls = _core.MaccepaParams
    _dyn_cls = _core.MaccepaDynamics
    _servo_dyn_cls = _core.MaccepaServoDynamics


class EdinburghSEA(Plant):
    """Edinburgh SEA (eq. 8): two antagonistic servo levers with linear springs.

    Defaults are the geometry rescaled toward the wrist's ranges (MODELS.md);
    ``EdinburghSEA.hardware()`` gives Howard's lab device.
    """

    name = "edinburgh_sea"
    P, S = 1, 2
    _core_cls = _core.EdinburghSEA
    _params_cls = _core.EdinburghSEAParams
    _dyn_cls = _core.EdinburghSEADynamics
    _servo_dyn_cls = _core.EdinburghSEAServoDynamics

    @classmethod
    def hardware(cls, **overrides: Any) -> EdinburghSEA:
        return cls(params=_core.EdinburghSEAParams.hardware(), **overrides)


class HumanWrist(Plant):
    """Two-muscle human wrist (eqs. 25-29), command-dependent damping b0, g_b (off by default)."""

    name = "human_wrist"
    P, S = 1, 2
    _core_cls = _core.HumanWrist
    _params_cls = _core.HumanWristParams
    _dyn_cls = _core.HumanWristDynamics

    @classmethod
    def full_muscle_model(cls, **overrides: Any) -> HumanWrist:
        """Sec. IV-C: with command-dependent muscle damping b0 = 54.1, g_b = 108.1 N s/m."""
        kw: dict[str, Any] = {"b0": 54.1, "g_b": 108.1}
        kw.update(overrides)
        return cls(**kw)

    def closed_form_equilibrium(self, u: Any) -> Any:
        """Eq. (31)."""
        ur, single = as_batch(u, self.S, "u")
        rows = np.array([self._impl.closed_form_equilibrium(r) for r in ur])
        return self._out_joint(rows, single)

    def closed_form_stiffness(self, u: Any) -> Any:
        """Eq. (32)."""
        ur, single = as_batch(u, self.S, "u")
        rows = np.array([self._impl.closed_form_stiffness(r).reshape(-1)[0] for r in ur])
        return float(rows[0]) if single else rows


#: Every plant of the contract; the contract tests run on each entry automatically.
REGISTRY: dict[str, type[Plant]] = {
    cls.name: cls for cls in (IdealVSA, IdealVSA2, Maccepa, EdinburghSEA, HumanWrist)
}
#: The robot plants (those driven by servo motors).
ROBOTS: dict[str, type[Plant]] = {
    n: c for n, c in REGISTRY.items() if n in ("ideal_vsa", "maccepa", "edinburgh_sea")
}
