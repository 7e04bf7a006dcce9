"""Plants: every variable impedance actuator and muscle model of the C++ registry.

The classes here are generated from the registry (``cpp/include/impedance_transfer/plants.hpp``,
exposed as ``_core.PLANTS``): one Python class per plant, with keyword parameters named, united
and defaulted by the plant's C++ header. All computation (torque, exact AD derivatives, Newton
equilibrium, Jacobians, ranges, integration) and every input check runs in C++.

Shapes: a single point takes ``q`` of shape ``(P,)`` (or a float when P = 1) and ``u`` of shape
``(S,)``; a batch stacks rows, ``q`` ``(N, P)`` and ``u`` ``(N, S)``. A single row broadcasts
against a batch. Outputs drop the batch axis for single inputs, and per-joint outputs are floats
for a single point of a one-joint plant.
"""

from __future__ import annotations

import inspect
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
    "EquilibriumResult",
    "FeatureRanges",
    "ImpedanceResult",
    "Integrator",
    "NewtonSettings",
    "Plant",
    "PlantRole",
    "SolveStatus",
    "StateImpedanceResult",
    "TorqueDerivatives",
    "vech_indices",
]

Integrator = _core.Integrator
SolveStatus = _core.SolveStatus
PlantRole = _core.PlantRole
NewtonSettings = _core.NewtonSettings
EquilibriumResult = _core.EquilibriumResult
ImpedanceResult = _core.ImpedanceResult
StateImpedanceResult = _core.StateImpedanceResult
TorqueDerivatives = _core.TorqueDerivatives
_DEFAULT_NEWTON = NewtonSettings()


class ConvergenceWarning(RuntimeWarning):
    """An iterative solve stopped before reaching its tolerance (see the result's status)."""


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


def _warn_unconverged(what: str, status: Any, residual: Any) -> None:
    status = [status] if isinstance(status, SolveStatus) else list(status)
    residual = np.atleast_1d(residual)
    bad = [i for i, s in enumerate(status) if s not in (SolveStatus.converged, SolveStatus.singular)]
    if bad:
        i = bad[0]
        warnings.warn(
            f"{what} did not converge for {len(bad)} command(s), first row {i}: "
            f"{status[i].name}, residual {residual[i]:.3g}",
            ConvergenceWarning,
            stacklevel=3,
        )


def check_dt(dt: float) -> float:
    """A positive finite time step [s] (the C++ side checks it again at every use)."""
    dt = float(dt)
    if not np.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt must be a positive finite time step [s], got {dt!r}")
    return dt


def integrator(method: str | Integrator) -> Integrator:
    """'euler' or 'rk4' (or an Integrator) as an Integrator."""
    if isinstance(method, Integrator):
        return method
    try:
        return {"euler": Integrator.euler, "rk4": Integrator.rk4}[str(method).lower()]
    except KeyError:
        raise ValueError(f"method must be 'euler' or 'rk4', got {method!r}") from None


class Plant:
    """A variable impedance actuator with P joints and S commands (the plant contract).

    Subclasses are generated from the C++ registry; ``info`` is the registry entry (name,
    role, commands with units, parameter fields with units, docs and defaults).
    """

    name: ClassVar[str]
    P: ClassVar[int]
    S: ClassVar[int]
    info: ClassVar[Any]
    role: ClassVar[Any]
    has_servo: ClassVar[bool]
    command_names: ClassVar[tuple[str, ...]]
    command_units: ClassVar[tuple[str, ...]]
    feature_names: ClassVar[tuple[str, ...]]
    _core_cls: ClassVar[type]
    _params_cls: ClassVar[type]

    def __init__(self, *, params: Any = None, **overrides: Any) -> None:
        p = self._params_cls() if params is None else params
        if not isinstance(p, self._params_cls):
            raise TypeError(
                f"{type(self).__name__}: params must be a {self._params_cls.__name__}, "
                f"got {type(p).__name__}"
            )
        valid = [f.name for f in self.info.params]
        for key, value in overrides.items():
            if key not in valid:
                raise TypeError(f"{type(self).__name__}: unknown parameter {key!r}; valid: {valid}")
            setattr(p, key, value)  # the C++ setter checks the type and shape
        self._impl = self._core_cls(p)  # validates the values; ValueError names the parameter

    @property
    def core(self) -> Any:
        """The C++ plant object (for the tracker, ILQG and other C++ algorithms)."""
        return self._impl

    @property
    def params(self) -> dict[str, Any]:
        """All parameters as a dict of plain values."""
        p = self._impl.params
        out = {}
        for f in self.info.params:
            v = getattr(p, f.name)
            out[f.name] = v.tolist() if isinstance(v, np.ndarray) else v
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

    def check_commands(self, u: Any, name: str = "u", tol: float = 1e-9) -> None:
        """Raise ValueError naming ``name`` and the row if a command leaves the admissible box."""
        ur = np.atleast_2d(np.asarray(u, dtype=float))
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
        return self._impl.torque(q, qdot, u)

    def torque_derivatives(self, q: Any, qdot: Any, u: Any) -> Any:
        """Exact d tau/dq, d tau/dqdot, d tau/du and the mixed second derivatives."""
        return self._impl.torque_derivatives(q, qdot, u)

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

        Returns q0 (a float for P = 1 and one command), or the EquilibriumResult with
        ``full_output=True``. Rows that did not converge raise a ConvergenceWarning.
        """
        r = self._impl.equilibrium(u, q_init, None, tau_ext, settings or _DEFAULT_NEWTON)
        _warn_unconverged("equilibrium", r.status, r.residual)
        return r if full_output else r.q0

    def impedance(self, u: Any, q_init: Any = None, tau_ext: Any = None) -> Any:
        """q0, K and their command Jacobians at the equilibrium of each command (eqs. 14-17):
        an ImpedanceResult."""
        r = self._impl.impedance(u, q_init, tau_ext, _DEFAULT_NEWTON)
        _warn_unconverged("impedance", r.status, r.residual)
        return r

    def stiffness(self, q: Any = None, u: Any = None, qdot: Any = None) -> Any:
        """Stiffness K = -d tau/dq (eq. 15) at q, or at the equilibrium q0(u) when q is None.

        Returns a float for P = 1 and one point, else K of shape (P, P) or (N, P, P).
        """
        if u is None:
            raise TypeError("stiffness() needs the command u")
        if q is None:
            K = np.asarray(self.impedance(u).K)
        else:
            K = np.asarray(self._impl.stiffness_at(q, np.zeros(self.P) if qdot is None else qdot, u))
        if self.P == 1:
            return float(K.reshape(-1)[0]) if K.ndim == 2 else K.reshape(-1)
        return K

    def impedance_at_state(self, x: Any, u: Any, tau_ext: Any = None) -> Any:
        """q0(x, u), K(x, u), J_q0, J_k, P_q0 = dq0/dx, P_k = d vec(K)/dx (eqs. 14-17): a
        StateImpedanceResult."""
        return self._impl.impedance_at_state(x, u, tau_ext, _DEFAULT_NEWTON)

    def features(self, u: Any) -> np.ndarray:
        """phi = (q0, vech(K)) at the equilibrium of each command: (NF,) or (N, NF)."""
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
        cls = self._core_cls.ServoDynamics if servo else self._core_cls.Dynamics
        if cls is None:
            raise ValueError(f"{type(self).__name__} has no servo-lag model")
        dyn = cls(self._impl, float(servo_alpha))
        if tau_ext is not None:
            dyn.tau_ext = tau_ext
        return dyn

    @cached_property
    def _plain_dynamics(self) -> Any:
        return self.dynamics()

    def state_derivative(self, x: Any, u: Any) -> np.ndarray:
        """xdot = f(x, u) for x = (q, qdot)."""
        return self._plain_dynamics.f(x, u)

    def step(self, x: Any, u: Any, dt: float, method: str | Integrator = "rk4") -> np.ndarray:
        """One integrator step x_{t+1} of x = (q, qdot) under command u held over dt [s]."""
        return self._plain_dynamics.step(x, u, check_dt(dt), integrator(method))

    def simulate(
        self, x0: Any, U: Any, dt: float, method: str | Integrator = "rk4", **dyn_kw: Any
    ) -> np.ndarray:
        """Open-loop rollout: states (T+1, NX) under commands U (T, S)."""
        dyn = self.dynamics(**dyn_kw) if dyn_kw else self._plain_dynamics
        return dyn.rollout(x0, U, check_dt(dt), integrator(method))


def _plant_class(info: Any) -> type[Plant]:
    """The Python class of one registry entry: keyword parameters with the C++ defaults in its
    signature, presets as class methods, closed forms where the plant has them."""
    core_cls = getattr(_core, info.class_name)
    params_doc = "\n".join(
        f"    {f.name} : default {f.default!r}" + (f" [{f.unit}]" if f.unit else "") + f"\n"
        f"        {f.doc}"
        for f in info.params
    )
    commands = ", ".join(f"{c.name} [{c.unit or '-'}] ({c.doc})" for c in info.commands)
    ns: dict[str, Any] = {
        "__doc__": f"{info.summary}.\n\nP = {info.P} joints, S = {info.S} commands: {commands}.\n\n"
        f"Parameters\n----------\n{params_doc}\n",
        "__module__": __name__,
        "__qualname__": info.class_name,
        "name": info.name,
        "P": info.P,
        "S": info.S,
        "info": info,
        "role": info.role,
        "has_servo": info.has_servo,
        "command_names": tuple(c.name for c in info.commands),
        "command_units": tuple(c.unit for c in info.commands),
        "feature_names": tuple(info.feature_names),
        "_core_cls": core_cls,
        "_params_cls": getattr(_core, info.class_name + "Params"),
    }

    def __init__(self: Plant, *, params: Any = None, **overrides: Any) -> None:
        Plant.__init__(self, params=params, **overrides)

    __init__.__signature__ = inspect.Signature(  # type: ignore[attr-defined]
        [inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD)]
        + [inspect.Parameter("params", inspect.Parameter.KEYWORD_ONLY, default=None)]
        + [
            inspect.Parameter(f.name, inspect.Parameter.KEYWORD_ONLY, default=f.default)
            for f in info.params
        ]
    )
    ns["__init__"] = __init__

    for preset in info.presets:
        factory = getattr(ns["_params_cls"], preset)

        def make(cls: type[Plant], _factory: Any = factory, **overrides: Any) -> Plant:
            return cls(params=_factory(), **overrides)

        make.__doc__ = f"{factory.__doc__.strip()}; keyword overrides as the constructor's."
        make.__name__ = preset
        ns[preset] = classmethod(make)

    if hasattr(core_cls, "closed_form_equilibrium"):

        def closed_form_equilibrium(self: Plant, u: Any) -> Any:
            """Equilibrium q0(u) in closed form (MODELS.md)."""
            return self._impl.closed_form_equilibrium(u)

        def closed_form_stiffness(self: Plant, u: Any) -> Any:
            """Equilibrium stiffness K(u) in closed form (MODELS.md)."""
            return self._impl.closed_form_stiffness(u)

        ns["closed_form_equilibrium"] = closed_form_equilibrium
        ns["closed_form_stiffness"] = closed_form_stiffness
    return type(info.class_name, (Plant,), ns)


#: Every plant of the C++ registry, by name; the contract tests run on each entry.
REGISTRY: dict[str, type[Plant]] = {info.name: _plant_class(info) for info in _core.PLANTS}
#: The robot plants (driven by motors), by name.
ROBOTS: dict[str, type[Plant]] = {
    n: c for n, c in REGISTRY.items() if c.role == PlantRole.robot
}
globals().update({cls.__name__: cls for cls in REGISTRY.values()})
__all__ += sorted(cls.__name__ for cls in REGISTRY.values())
