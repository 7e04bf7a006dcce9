"""Plants: every variable impedance actuator and muscle model of the C++ registry.

The classes here are generated from the registry (``cpp/include/impedance_transfer/plants.hpp``,
exposed as ``_core.PLANTS``): one Python class per plant, whose keyword parameters take their
names, units, docs and defaults from the plant's C++ header. All computation (torque, exact AD
derivatives, Newton equilibrium, Jacobians, ranges, integration) and every input check runs in
C++. The models and their sign convention are described in ``docs/models.md``.

Shapes: a single point takes ``q`` of shape ``(P,)`` (or a float when P = 1) and ``u`` of shape
``(S,)``; a batch stacks rows, ``q`` ``(N, P)`` and ``u`` ``(N, S)``. A single row broadcasts
against a batch. Outputs drop the batch axis for single inputs, and per-joint outputs are floats
for a single point of a one-joint plant.

For example:

>>> from impedance_transfer.plants import REGISTRY, HumanWrist
>>> wrist = HumanWrist()
>>> round(wrist.equilibrium([1.0, 0.0]), 3)  # flexor alone: eq. (31)
1.857
>>> sorted(REGISTRY)[:2]
['edinburgh_sea', 'human_wrist']
"""

from __future__ import annotations

import inspect
import warnings
from dataclasses import dataclass
from functools import cached_property
from typing import Any, ClassVar, Literal, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, _core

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
    """An iterative solve stopped before reaching its tolerance.

    Raised as a warning (not an exception) by :meth:`Plant.equilibrium` and
    :meth:`Plant.impedance`; the result's ``status`` says which rows did not converge.
    """


@dataclass(frozen=True)
class FeatureRanges:
    """Admissible ranges of phi = (q0, vech(K)) over the command box, and normalisation maps.

    ``normalise`` maps each feature to [0, 1] over its range (0 at the lower bound), as the
    feature-based route of Sec. IV-A and the Fig. 7 caption use; ``map_from`` carries a feature
    of another plant onto this plant's ranges. Obtained from :meth:`Plant.ranges`.

    Parameters
    ----------
    lower, upper : numpy.ndarray
        Lower and upper bound of each feature, shape ``(NF,)`` with NF = P + P (P + 1) / 2:
        first the P equilibrium positions [rad], then vech(K) [N m/rad].
    P : int
        Number of joints.
    """

    lower: NDArray[np.float64]
    upper: NDArray[np.float64]
    P: int

    @property
    def q0_min(self) -> NDArray[np.float64]:
        """Lower bounds of the equilibrium positions q0, shape (P,) [rad]."""
        return self.lower[: self.P]

    @property
    def q0_max(self) -> NDArray[np.float64]:
        """Upper bounds of the equilibrium positions q0, shape (P,) [rad]."""
        return self.upper[: self.P]

    @property
    def k_min(self) -> NDArray[np.float64]:
        """Lower bounds of vech(K), shape (P (P + 1) / 2,) [N m/rad]."""
        return self.lower[self.P :]

    @property
    def k_max(self) -> NDArray[np.float64]:
        """Upper bounds of vech(K), shape (P (P + 1) / 2,) [N m/rad]."""
        return self.upper[self.P :]

    @property
    def span(self) -> NDArray[np.float64]:
        """upper - lower, shape (NF,)."""
        return self.upper - self.lower

    def normalise(self, phi: ArrayLike) -> NDArray[np.float64]:
        """Map features to [0, 1] over their ranges.

        Parameters
        ----------
        phi : array_like
            Features, shape ``(NF,)`` or ``(N, NF)``, in plant units.

        Returns
        -------
        numpy.ndarray
            The normalised features, same shape; 0 at the lower bound, 1 at the upper. A
            degenerate feature (zero span, e.g. an off-diagonal stiffness that no command can
            change) maps to 0.
        """
        span = self.span
        d = np.asarray(phi, dtype=float) - self.lower
        return np.divide(d, span, out=np.zeros(np.broadcast(d, span).shape), where=span > 0)

    def denormalise(self, phi_hat: ArrayLike) -> NDArray[np.float64]:
        """Inverse of :meth:`normalise`: ``lower + phi_hat (upper - lower)``.

        Parameters
        ----------
        phi_hat : array_like
            Normalised features, shape ``(NF,)`` or ``(N, NF)``.

        Returns
        -------
        numpy.ndarray
            Features in plant units, same shape.
        """
        return self.lower + np.asarray(phi_hat, dtype=float) * (self.upper - self.lower)

    def map_from(self, other: FeatureRanges, phi: ArrayLike) -> NDArray[np.float64]:
        """Carry features of another plant onto these ranges (the Fig. 7 correspondence).

        Each feature is normalised by ``other``'s range and de-normalised by this one's.

        Parameters
        ----------
        other : FeatureRanges
            The ranges of the plant that produced ``phi`` (e.g. the human wrist's).
        phi : array_like
            That plant's features, shape ``(NF,)`` or ``(N, NF)``.

        Returns
        -------
        numpy.ndarray
            Target features for this plant, same shape.

        Raises
        ------
        TypeError
            If ``other`` is not a FeatureRanges or ``phi`` does not hold real numbers.
        ValueError
            If the two plants have different feature dimensions, ``phi`` is not finite or
            misshapen, or a feature maps beyond the float range (ranges whose width
            overflows).
        """
        if not isinstance(other, FeatureRanges):
            raise TypeError(f"other must be a FeatureRanges, got {other!r}")
        if other.lower.shape != self.lower.shape:
            raise ValueError(
                f"feature dimensions differ: other has {other.lower.shape}, these ranges "
                f"{self.lower.shape}"
            )
        nf = self.lower.shape[0]
        p = _checks.real_array("phi", phi, ndim=(1, 2))
        if p.shape[-1] != nf:
            raise ValueError(f"phi must have shape ({nf},) or (N, {nf}), got {p.shape}")
        with np.errstate(over="ignore", invalid="ignore"):
            out = self.denormalise(other.normalise(p))
            widths = (other.span.tolist(), self.span.tolist())
        if not np.all(np.isfinite(out)):
            raise ValueError(
                f"phi = {p.tolist()} maps to non-finite features: the ranges' widths "
                f"({widths[0]} -> {widths[1]}) overflow the float range"
            )
        return out

    def as_dict(self) -> dict[str, list[float]]:
        """The four bounds as lists: ``q0_min``, ``q0_max``, ``k_min``, ``k_max`` (JSON-ready)."""
        return {
            "q0_min": self.q0_min.tolist(),
            "q0_max": self.q0_max.tolist(),
            "k_min": self.k_min.tolist(),
            "k_max": self.k_max.tolist(),
        }


def vech_indices(P: int) -> list[int]:
    """Indices into column-major vec(K) of the independent elements of K.

    Parameters
    ----------
    P : int
        Number of joints (K is P x P).

    Returns
    -------
    list of int
        The P (P + 1) / 2 indices of the upper triangle, row by row: vech(K) = vec(K)[indices].
    """
    return [i + P * j for i in range(P) for j in range(i, P)]


def _warn_unconverged(what: str, status: Any, residual: Any) -> None:
    status = [status] if isinstance(status, SolveStatus) else list(status)
    residual = np.atleast_1d(residual)
    bad = [
        i for i, s in enumerate(status) if s not in (SolveStatus.converged, SolveStatus.singular)
    ]
    if bad:
        i = bad[0]
        warnings.warn(
            f"{what} did not converge for {len(bad)} command(s), first row {i}: "
            f"{status[i].name}, residual {residual[i]:.3g}",
            ConvergenceWarning,
            stacklevel=3,
        )


#: Largest time step of a simulation or an integrator step [s] (the C++ bound).
MAX_DT = 10.0
#: Largest servo bandwidth alpha [1/s] of the servo-lag model (the C++ bound).
MAX_SERVO_ALPHA = float(_core.MAX_SERVO_ALPHA)
#: Most grid samples in all (grid_points ** S) of :meth:`Plant.ranges`.
MAX_RANGE_SAMPLES = 1_000_000


def _finite_result(what: str, out: Any, **args: Any) -> Any:
    """``out`` if every value is finite, else a ValueError naming the inputs (the model's
    values overflow: the inputs are beyond the range where the model is meaningful)."""
    a = np.asarray(out, dtype=float)
    if np.all(np.isfinite(a)):
        return out
    bad = np.argwhere(~np.isfinite(a))[0]
    shown = ", ".join(f"{k} = {np.asarray(v).tolist()!r}"[:200] for k, v in args.items())
    raise ValueError(
        f"{what} is not finite (at index {bad.tolist()}) for the finite inputs {shown}: "
        "the inputs are beyond the range where the model's values are representable"
    )


def check_dt(dt: float) -> float:
    """Check a time step.

    Parameters
    ----------
    dt : float
        Time step [s].

    Returns
    -------
    float
        ``dt`` as a float (the C++ side checks it again at every use).

    Raises
    ------
    TypeError
        If ``dt`` is not a real number.
    ValueError
        If ``dt`` is not in (0, MAX_DT] (MAX_DT = 10 s).
    """
    return _checks.real("dt (time step [s])", dt, lo=0.0, lo_open=True, hi=MAX_DT)


def integrator(method: str | Integrator) -> Integrator:
    """The integrator named by ``method``.

    Parameters
    ----------
    method : {'euler', 'rk4'} or Integrator
        Explicit Euler or classical fourth-order Runge-Kutta (case-insensitive).

    Returns
    -------
    Integrator

    Raises
    ------
    ValueError
        If ``method`` names another integrator.
    """
    if isinstance(method, Integrator):
        return method
    try:
        return {"euler": Integrator.euler, "rk4": Integrator.rk4}[str(method).lower()]
    except KeyError:
        raise ValueError(f"method must be 'euler' or 'rk4', got {method!r}") from None


class Plant:
    """A variable impedance actuator with P joints and S commands (the plant contract).

    Subclasses are generated from the C++ registry, one per entry of :data:`REGISTRY`
    (``HumanWrist``, ``Maccepa``, ...); ``info`` is the registry entry (name, role, commands
    with units, parameter fields with units, docs and defaults, presets). Construct a subclass,
    not this class. A plant's named parameter sets are :meth:`preset` (also one class method
    per preset, e.g. ``EdinburghSEA.hardware()``); plants with ``has_closed_form`` also give
    :meth:`closed_form_equilibrium` and :meth:`closed_form_stiffness`. A plant pickles and
    copies (``copy.deepcopy``, process pools) as its :attr:`params`.

    Parameters
    ----------
    params : <ClassName>Params, optional
        A complete parameter struct of the plant (``type(plant).info`` lists its fields), e.g.
        from a preset; default: the C++ defaults.
    **overrides
        Individual parameters by name (``Maccepa(kappa=3000.0)``), applied on top of
        ``params``. Vector and matrix parameters take arrays of their shape.

    Raises
    ------
    TypeError
        If ``params`` has the wrong type, a keyword names no parameter of the plant, or a
        value has the wrong type (a string, or a bool for a number).
    ValueError
        If a value is invalid (non-finite, out of range, an empty command box); the message
        names the parameter and the value.

    Notes
    -----
    Commands outside the admissible command box (``command_bounds``, tolerance 1e-9) are
    rejected by every method of this class with a ValueError naming the argument (``u`` or
    ``U``), the row and the box: torque, torque_derivatives, stiffness, equilibrium,
    impedance, impedance_at_state, features, state_derivative, step, simulate and the closed
    forms. The box is the actuator's physical range; nothing is clamped silently. The bound
    dynamics objects of :meth:`dynamics` evaluate the model at any finite command (the
    model's analytic extension, for noisy rollouts). A result that is not finite for finite
    inputs (states so large that the model's values overflow) raises a ValueError naming the
    inputs.

    Attributes
    ----------
    name : str
        The registry name (``"maccepa"``).
    P, S : int
        Number of joints and of commands.
    role : PlantRole
        ``PlantRole.human`` (a demonstrator) or ``PlantRole.robot``.
    has_servo : bool
        Whether the servo-lag dynamics apply to the commands (``dynamics(servo=True)``).
    has_hand : bool
        Whether the plant is a two-link arm (configuration-dependent inertia
        :meth:`mass_matrix`, hand kinematics :meth:`hand`, :meth:`endpoint_stiffness`).
    has_closed_form : bool
        Whether the equilibrium and stiffness have closed forms (:meth:`closed_form_equilibrium`,
        :meth:`closed_form_stiffness`).
    command_names, command_units : tuple of str
        Name and unit of each command.
    feature_names : tuple of str
        Names of the features phi = (q0, vech K).

    Examples
    --------
    >>> from impedance_transfer.plants import Maccepa
    >>> robot = Maccepa(kappa=3000.0)
    >>> robot.command_names
    ('u1', 'u2')
    >>> round(robot.equilibrium([0.3, 1.0]), 6)  # q0 = u1 (eq. 7)
    0.3
    """

    name: ClassVar[str]
    P: ClassVar[int]
    S: ClassVar[int]
    info: ClassVar[Any]
    role: ClassVar[Any]
    has_servo: ClassVar[bool]
    has_hand: ClassVar[bool]
    has_closed_form: ClassVar[bool]
    command_names: ClassVar[tuple[str, ...]]
    command_units: ClassVar[tuple[str, ...]]
    feature_names: ClassVar[tuple[str, ...]]
    _core_cls: ClassVar[Any]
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
        try:
            self._impl = self._core_cls(p)  # validates the values
        except ValueError as e:  # a derived check (e.g. the command box) names the parameters
            if not overrides:
                raise
            given = ", ".join(f"{k}={v!r}" for k, v in overrides.items())
            raise ValueError(f"{type(self).__name__}({given}): {e}") from None

    def __reduce__(self) -> tuple[Any, ...]:
        # A plant is its parameters: pickle, copy.deepcopy and process pools rebuild it from
        # them (its C++ model is not picklable itself).
        return (_from_params, (type(self), self.params))

    @classmethod
    def preset(cls, name: str, **overrides: Any) -> Plant:
        """The plant with one of its named parameter sets (``type(plant).info.presets``).

        ``EdinburghSEA.preset("hardware")`` equals ``EdinburghSEA.hardware()``: each preset is
        also a class method of its plant.

        Parameters
        ----------
        name : str
            The preset's name, e.g. ``"hardware"`` (Edinburgh SEA) or ``"full_muscle_model"``
            (human wrist).
        **overrides
            Individual parameters by name, applied on top of the preset (as for the
            constructor).

        Returns
        -------
        Plant
            An instance of this plant class.

        Raises
        ------
        ValueError
            If the plant has no preset ``name``, or a value is invalid.
        TypeError
            If a keyword names no parameter of the plant, or this is the base class.

        Examples
        --------
        >>> from impedance_transfer.plants import EdinburghSEA
        >>> EdinburghSEA.preset("hardware").params == EdinburghSEA.hardware().params
        True
        """
        info = getattr(cls, "info", None)
        if info is None:
            raise TypeError("Plant.preset: call it on a plant class, e.g. EdinburghSEA.preset")
        presets = list(info.presets)
        if name not in presets:
            raise ValueError(f"{cls.__name__} has no preset {name!r}; presets: {presets}")
        return cls(params=getattr(cls._params_cls, name)(), **overrides)

    @property
    def core(self) -> Any:
        """The bound C++ plant object (what the tracker, ILQG and other C++ algorithms take)."""
        return self._impl

    @property
    def params(self) -> dict[str, Any]:
        """All parameters as a dict of plain values (arrays as nested lists)."""
        p = self._impl.params
        out = {}
        for f in self.info.params:
            v = getattr(p, f.name)
            out[f.name] = v.tolist() if isinstance(v, np.ndarray) else v
        return out

    @property
    def command_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The admissible command box (lower, upper), each of shape (S,)."""
        return self._impl.command_lower.copy(), self._impl.command_upper.copy()

    @property
    def inertia(self) -> NDArray[np.float64]:
        """Link inertia I of eq. (25), shape (P, P) [kg m^2].

        Raises
        ------
        NotImplementedError
            For an arm (``has_hand``), whose inertia depends on the configuration: use
            :meth:`mass_matrix`.
        """
        if self.has_hand:
            raise NotImplementedError(
                f"{type(self).__name__} is an arm: its inertia M(q) depends on q, use mass_matrix(q)"
            )
        return self._impl.inertia

    def _arm(self, what: str) -> Any:
        if not self.has_hand:
            raise NotImplementedError(f"{type(self).__name__} has no hand: {what} needs an arm")
        return getattr(self._impl, what)

    def mass_matrix(self, q: ArrayLike) -> NDArray[np.float64]:
        """Inertia matrix M(q) of the two-link arm (docs/arm.md).

        Parameters
        ----------
        q : array_like, shape (2,) or (N, 2)
            Joint angles [rad] (shoulder, elbow).

        Returns
        -------
        ndarray, shape (2, 2) or (N, 2, 2)
            M(q) [kg m^2], symmetric positive definite.

        Raises
        ------
        NotImplementedError
            If the plant is not an arm (``has_hand`` false).
        ValueError
            If ``q`` has the wrong shape or is not finite.
        """
        return self._arm("mass_matrix")(q)

    def hand(self, q: ArrayLike) -> NDArray[np.float64]:
        """Hand position x(q) = (L1 c1 + L2 c12, L1 s1 + L2 s12) [m], shape (2,) or (N, 2).

        Raises
        ------
        NotImplementedError
            If the plant is not an arm.
        ValueError
            If ``q`` has the wrong shape or is not finite.
        """
        return self._arm("hand")(q)

    def hand_jacobian(self, q: ArrayLike) -> NDArray[np.float64]:
        """Hand Jacobian J(q) = dx/dq [m/rad], shape (2, 2) or (N, 2, 2).

        Raises
        ------
        NotImplementedError
            If the plant is not an arm.
        ValueError
            If ``q`` has the wrong shape or is not finite.
        """
        return self._arm("hand_jacobian")(q)

    def endpoint_stiffness(
        self, q: ArrayLike, K_q: ArrayLike, force: ArrayLike | None = None
    ) -> NDArray[np.float64]:
        """Endpoint stiffness ``K_x = J^-T (K_q - K_g) J^-1`` (docs/arm.md).

        Parameters
        ----------
        q : array_like, shape (2,)
            Joint angles [rad].
        K_q : array_like, shape (2, 2)
            Joint stiffness [N m/rad].
        force : array_like, shape (2,), optional
            Hand force F [N]; its geometric stiffness ``K_g = d(J' F)/dq`` is subtracted.
            Default zero (an unloaded hand).

        Returns
        -------
        ndarray, shape (2, 2)
            K_x [N/m].

        Raises
        ------
        NotImplementedError
            If the plant is not an arm.
        ValueError
            If the arm is singular at ``q`` (elbow at 0 or pi), or an input is malformed.
        """
        fn = self._arm("endpoint_stiffness")
        try:
            K = np.asarray(K_q, dtype=np.float64)
        except (TypeError, ValueError):
            raise TypeError(f"K_q must be a real (2, 2) array, got {K_q!r}") from None
        if K.shape != (2, 2):
            raise ValueError(f"K_q must have shape (2, 2), got {K.shape}")
        return fn(q, K.ravel(), force)

    def endpoint_impedance(
        self, u: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Hand equilibrium and endpoint stiffness at the equilibrium of commands ``u``.

        Parameters
        ----------
        u : array_like, shape (S,)
            Commands inside the command box.

        Returns
        -------
        x0 : ndarray, shape (2,)
            Hand equilibrium x(q0) [m].
        K_x : ndarray, shape (2, 2)
            Endpoint stiffness at q0 [N/m] (unloaded hand).
        q0 : ndarray, shape (2,)
            Joint equilibrium [rad].

        Raises
        ------
        NotImplementedError
            If the plant is not an arm.
        ValueError
            If ``u`` is malformed or outside the box, or the equilibrium is singular.
        """
        self._arm("hand")
        imp = self.impedance(u)
        q0 = np.asarray(imp.q0, dtype=np.float64)
        K = np.asarray(imp.K, dtype=np.float64)
        return self.hand(q0), self.endpoint_stiffness(q0, K), q0

    @property
    def damping(self) -> NDArray[np.float64]:
        """Joint viscous damping b of eq. (25), shape (P, P) [N m s/rad]."""
        return self._impl.damping

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.params})"

    def check_commands(self, u: ArrayLike, name: str = "u", tol: float = 1e-9) -> None:
        """Check that commands lie in the admissible command box.

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.
        name : str, optional
            The argument's name in the error message.
        tol : float, optional
            Tolerance on the box bounds.

        Raises
        ------
        TypeError
            If ``u`` does not hold real numbers.
        ValueError
            If ``u`` is not of shape (S,) or (N, S), or a command is outside the box or not
            finite; the message names ``name``, the row and the box.
        """
        ur = np.atleast_2d(_checks.real_array(name, u, finite=False, ndim=(1, 2)))
        if ur.shape[1] != self.S:
            raise ValueError(
                f"{name} must have shape ({self.S},) or (N, {self.S}) for "
                f"{type(self).__name__}, got {np.shape(u)}"
            )
        lo, hi = self._impl.command_lower, self._impl.command_upper
        bad = np.flatnonzero(np.any((ur < lo - tol) | (ur > hi + tol) | ~np.isfinite(ur), axis=1))
        if bad.size:
            i = int(bad[0])
            if not np.all(np.isfinite(ur[i])):
                raise ValueError(f"{name}[{i}] = {ur[i].tolist()} is not finite")
            raise ValueError(
                f"{name}[{i}] = {ur[i].tolist()} is outside the admissible command box "
                f"[{lo.tolist()}, {hi.tolist()}] of {type(self).__name__}"
            )

    def _check_box(self, u: Any, name: str = "u") -> None:
        """check_commands for real arrays (others are rejected by the C++ shape checks)."""
        try:
            a = np.asarray(u) if not isinstance(u, np.ndarray) else u
        except ValueError:  # ragged: the C++ conversion names it
            return
        if a.dtype.kind in "fiub" and a.size and a.ndim in (1, 2) and a.shape[-1] == self.S:
            self.check_commands(a, name)

    # -- torque and derivatives --------------------------------------------------------------
    def torque(self, q: ArrayLike, qdot: ArrayLike, u: ArrayLike) -> float | NDArray[np.float64]:
        """Joint torque tau(q, qdot, u), the torque the actuator applies to the joint.

        Parameters
        ----------
        q, qdot : array_like
            Joint positions [rad] and velocities [rad/s], shape ``(P,)`` or ``(N, P)``.
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.

        Returns
        -------
        float or numpy.ndarray
            tau [N m], shape ``(P,)`` or ``(N, P)`` (a float for one point of a one-joint
            plant). Positive torque drives q up.

        Raises
        ------
        ValueError
            On a wrong shape, a non-finite input, a command outside the box, or a torque that
            is not finite (the inputs beyond the model's range).
        """
        self._check_box(u)
        return _finite_result("torque", self._impl.torque(q, qdot, u), q=q, qdot=qdot, u=u)

    def torque_derivatives(self, q: ArrayLike, qdot: ArrayLike, u: ArrayLike) -> TorqueDerivatives:
        """Torque and its exact derivatives by forward-mode automatic differentiation.

        Parameters
        ----------
        q, qdot, u : array_like
            As for :meth:`torque`.

        Returns
        -------
        TorqueDerivatives
            ``tau``, ``dtau_dq``, ``dtau_dqdot``, ``dtau_du`` and the mixed second derivatives
            ``d2tau_dq2``, ``d2tau_dqdqdot``, ``d2tau_dqdu`` (each column one differentiation
            variable of vec(d tau / d q), the layout of J_k).

        Raises
        ------
        ValueError
            As for :meth:`torque`.
        """
        self._check_box(u)
        d = self._impl.torque_derivatives(q, qdot, u)
        for field in ("tau", "dtau_dq", "dtau_dqdot", "dtau_du"):
            _finite_result(f"torque_derivatives ({field})", getattr(d, field), q=q, qdot=qdot, u=u)
        return d

    # -- impedance (eqs. 14-17) -----------------------------------------------------------------
    @overload
    def equilibrium(
        self,
        u: ArrayLike,
        q_init: ArrayLike | None = None,
        tau_ext: ArrayLike | None = None,
        *,
        settings: NewtonSettings | None = None,
        full_output: Literal[False] = False,
    ) -> float | NDArray[np.float64]: ...

    @overload
    def equilibrium(
        self,
        u: ArrayLike,
        q_init: ArrayLike | None = None,
        tau_ext: ArrayLike | None = None,
        *,
        settings: NewtonSettings | None = None,
        full_output: Literal[True],
    ) -> EquilibriumResult: ...

    @overload
    def equilibrium(
        self,
        u: ArrayLike,
        q_init: ArrayLike | None = None,
        tau_ext: ArrayLike | None = None,
        *,
        settings: NewtonSettings | None = None,
        full_output: bool,
    ) -> float | NDArray[np.float64] | EquilibriumResult: ...

    def equilibrium(
        self,
        u: ArrayLike,
        q_init: ArrayLike | None = None,
        tau_ext: ArrayLike | None = None,
        *,
        settings: NewtonSettings | None = None,
        full_output: bool = False,
    ) -> float | NDArray[np.float64] | EquilibriumResult:
        """Equilibrium position q0(u): tau(q0, 0, u) + tau_ext = 0 (eq. 14).

        Solved by Newton's method with exact slope, a trust region and backtracking.

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.
        q_init : array_like, optional
            Newton start, shape ``(P,)`` or ``(N, P)``; default: the plant's own guess.
        tau_ext : array_like, optional
            External torque on the joint [N m], shape ``(P,)`` (footnote 7); default 0.
        settings : NewtonSettings, optional
            Tolerances and iteration limits; default ``NewtonSettings()``.
        full_output : bool, optional
            Return the whole :class:`EquilibriumResult` instead of q0.

        Returns
        -------
        float, numpy.ndarray or EquilibriumResult
            q0 [rad]: a float for one command of a one-joint plant, else shape ``(P,)`` or
            ``(N, P)``; with ``full_output`` the result with ``q0``, ``status``, ``residual``,
            ``iterations`` and ``converged``.

        Raises
        ------
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.

        Warns
        -----
        ConvergenceWarning
            If a row did not converge (its status says why).
        """
        if settings is not None and not isinstance(settings, NewtonSettings):
            raise TypeError(f"settings must be a NewtonSettings, got {type(settings).__name__}")
        r = self._impl.equilibrium(u, q_init, None, tau_ext, settings or _DEFAULT_NEWTON)
        _warn_unconverged("equilibrium", r.status, r.residual)
        return r if full_output else r.q0

    def impedance(
        self, u: ArrayLike, q_init: ArrayLike | None = None, tau_ext: ArrayLike | None = None
    ) -> ImpedanceResult:
        """Equilibrium, stiffness and their command Jacobians (eqs. 14-17).

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.
        q_init, tau_ext : array_like, optional
            As for :meth:`equilibrium`.

        Returns
        -------
        ImpedanceResult
            ``q0`` (P,), ``K`` = -d tau/dq at q0 (P, P), ``J_q0`` = d q0/du (P, S) and
            ``J_k`` = d vec(K)/du (P P, S), each with a leading batch axis for a batch, plus
            the Newton ``status``, ``residual`` and ``iterations``.

        Raises
        ------
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.

        Warns
        -----
        ConvergenceWarning
            If an equilibrium solve did not converge.
        """
        r = self._impl.impedance(u, q_init, tau_ext, _DEFAULT_NEWTON)
        _warn_unconverged("impedance", r.status, r.residual)
        return r

    def stiffness(
        self, q: ArrayLike | None = None, u: ArrayLike | None = None, qdot: ArrayLike | None = None
    ) -> float | NDArray[np.float64]:
        """Joint stiffness K = -d tau/dq (eq. 15).

        Parameters
        ----------
        q : array_like, optional
            Joint positions, shape ``(P,)`` or ``(N, P)``; default: the equilibrium q0(u).
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)`` (required).
        qdot : array_like, optional
            Joint velocities at which K is taken when ``q`` is given; default 0.

        Returns
        -------
        float or numpy.ndarray
            K [N m/rad]: a float for one point of a one-joint plant, shape ``(N,)`` for a
            batch of a one-joint plant, else ``(P, P)`` or ``(N, P, P)``.

        Raises
        ------
        TypeError
            If ``u`` is missing.
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.
        """
        if u is None:
            raise TypeError("stiffness() needs the command u")
        if q is None:
            K = np.asarray(self.impedance(u).K)
        else:
            self._check_box(u)
            qd = np.zeros(self.P) if qdot is None else qdot
            K = np.asarray(
                _finite_result("stiffness", self._impl.stiffness_at(q, qd, u), q=q, qdot=qd, u=u)
            )
        if self.P == 1:
            return float(K.reshape(-1)[0]) if K.ndim == 2 else K.reshape(-1)
        return K

    def impedance_at_state(
        self, x: ArrayLike, u: ArrayLike, tau_ext: ArrayLike | None = None
    ) -> StateImpedanceResult:
        """Impedance along a state x = (q, qdot), as eqs. (14)-(17) define it.

        q0(x, u) solves tau(q0, qdot, u) + tau_ext = 0 at the state's velocity (Newton from the
        current q); K(x, u) is taken at the current q; P_q0 = d q0/dx and P_k = d vec(K)/dx
        are the state Jacobians that enter eq. (18).

        Parameters
        ----------
        x : array_like
            State (q, qdot), shape ``(2 P,)`` or ``(N, 2 P)``.
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.
        tau_ext : array_like, optional
            External torque [N m]; default 0.

        Returns
        -------
        StateImpedanceResult
            ``q0`` (P,), ``K`` (P, P), ``J_q0`` (P, S), ``J_k`` (P P, S), ``P_q0`` (P, 2 P) and
            ``P_k`` (P P, 2 P), with the Newton ``status``, ``residual`` and ``iterations``.

        Raises
        ------
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.
        """
        self._check_box(u)
        return self._impl.impedance_at_state(x, u, tau_ext, _DEFAULT_NEWTON)

    def features(self, u: ArrayLike) -> NDArray[np.float64]:
        """Impedance features phi = (q0, vech(K)) at the equilibrium of each command.

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.

        Returns
        -------
        numpy.ndarray
            phi, shape ``(NF,)`` or ``(N, NF)`` with NF = P + P (P + 1) / 2; names in
            ``feature_names``.
        """
        imp = self.impedance(u)
        K = np.asarray(imp.K)
        q0 = np.asarray(imp.q0)
        idx = vech_indices(self.P)
        if K.ndim == 2:
            return np.concatenate([q0, K.reshape(-1, order="F")[idx]])
        kv = K.transpose(0, 2, 1).reshape(K.shape[0], -1)[:, idx]
        return np.concatenate([q0, kv], axis=1)

    def ranges(self, grid_points: int = 0) -> FeatureRanges:
        """Admissible ranges of q0 and of the stiffness over the command box.

        Computed in C++: a grid search over the box (corners included), each extreme refined
        by projected gradient. The default resolution is computed once per plant object and
        cached.

        Parameters
        ----------
        grid_points : int, optional
            Grid points per command axis: 0 (default) picks about 20000 samples in all, else
            at least 2 (the box corners) and at most ``MAX_RANGE_SAMPLES`` (10^6) samples in
            all (``grid_points ** S``).

        Returns
        -------
        FeatureRanges

        Raises
        ------
        TypeError
            If ``grid_points`` is not an integer.
        ValueError
            If it is negative, 1, or gives more than 10^6 grid samples.
        """
        grid_points = _checks.integer("grid_points", grid_points, lo=0, hi=MAX_RANGE_SAMPLES)
        if grid_points == 1:
            raise ValueError("grid_points must be 0 (the default resolution) or >= 2, got 1")
        if grid_points**self.S > MAX_RANGE_SAMPLES:
            raise ValueError(
                f"grid_points = {grid_points} gives {grid_points}**{self.S} grid samples; at most "
                f"{MAX_RANGE_SAMPLES} are allowed"
            )
        if grid_points == 0:
            return self._default_ranges
        lo, hi = self._impl.ranges(grid_points)
        return FeatureRanges(lower=lo, upper=hi, P=self.P)

    @cached_property
    def _default_ranges(self) -> FeatureRanges:
        lo, hi = self._impl.ranges(0)
        return FeatureRanges(lower=lo, upper=hi, P=self.P)

    # -- dynamics --------------------------------------------------------------------------------
    def dynamics(
        self,
        servo: bool = False,
        servo_alpha: float = 25.0,
        tau_ext: ArrayLike | None = None,
        force_field: Any = None,
    ) -> Any:
        """State-space joint dynamics xdot = f(x, u) of eq. (30), optionally with servo lag.

        Parameters
        ----------
        servo : bool, optional
            Add the second-order critically damped servo model: x = (q, qdot, theta, thetadot)
            with thetaddot = alpha^2 (u - theta) - 2 alpha thetadot. Without it x = (q, qdot).
        servo_alpha : float, optional
            Servo bandwidth alpha [1/s], in (0, MAX_SERVO_ALPHA] (10^4).
        tau_ext : array_like, optional
            Constant external torque [N m], shape ``(P,)``.
        force_field : HandForceField, optional
            A hand force field F_ext(x, xdot) acting through J(q)' F_ext (arms only; see
            :func:`impedance_transfer.arm.divergent_field`).

        Returns
        -------
        object
            The bound C++ dynamics: ``f``, ``f_jacobians``, ``step``, ``step_jacobians``,
            ``rollout``, ``actuator_torque``, ``NX``, ``NU``; for an arm also
            ``hand_position``, ``hand_velocity`` and ``force_field``. They evaluate the model
            at any finite command (no box check).

        Raises
        ------
        ValueError
            If ``servo`` is requested for a plant without a servo-lag model (``has_servo``),
            ``servo_alpha`` is out of its bounds, or a force field is given for a plant
            without a hand.
        TypeError
            If ``force_field`` is not a ``HandForceField``.
        """
        cls = self._core_cls.ServoDynamics if servo else self._core_cls.Dynamics
        if cls is None:
            raise ValueError(f"{type(self).__name__} has no servo-lag model")
        alpha = _checks.real("servo_alpha", servo_alpha, lo=0.0, lo_open=True, hi=MAX_SERVO_ALPHA)
        dyn = cls(self._impl, alpha)
        if tau_ext is not None:
            dyn.tau_ext = tau_ext
        if force_field is not None:
            if not self.has_hand:
                raise ValueError(f"{type(self).__name__} has no hand: force_field needs an arm")
            if not isinstance(force_field, _core.HandForceField):
                raise TypeError(
                    f"force_field must be a HandForceField, got {type(force_field).__name__}"
                )
            dyn.force_field = force_field
        return dyn

    @cached_property
    def _plain_dynamics(self) -> Any:
        return self.dynamics()

    def state_derivative(self, x: ArrayLike, u: ArrayLike) -> NDArray[np.float64]:
        """State derivative xdot = f(x, u) of eq. (30) for x = (q, qdot), without servo lag.

        Parameters
        ----------
        x : array_like
            State, shape ``(2 P,)`` or ``(N, 2 P)``.
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.

        Returns
        -------
        numpy.ndarray
            xdot, the shape of ``x``.

        Raises
        ------
        ValueError
            On a wrong shape, a non-finite input, a command outside the box, or an xdot that
            is not finite (a state beyond the model's range).
        """
        self._check_box(u)
        return _finite_result("state_derivative", self._plain_dynamics.f(x, u), x=x, u=u)

    def step(
        self, x: ArrayLike, u: ArrayLike, dt: float, method: str | Integrator = "rk4"
    ) -> NDArray[np.float64]:
        """One integrator step of x = (q, qdot) under a command held over the step.

        Parameters
        ----------
        x : array_like
            State, shape ``(2 P,)`` or ``(N, 2 P)``.
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.
        dt : float
            Time step [s].
        method : {'rk4', 'euler'} or Integrator, optional
            The integrator.

        Returns
        -------
        numpy.ndarray
            x_{t+1}, the shape of ``x``.

        Raises
        ------
        ValueError
            If ``dt`` is not in (0, 10] s, ``method`` is unknown, a command is outside the box,
            or the step's state is not finite (the step too long for the dynamics, or a
            state beyond the model's range).
        """
        h = check_dt(dt)
        self._check_box(u)
        out = self._plain_dynamics.step(x, u, h, integrator(method))
        return _finite_result("step", out, x=x, u=u, dt=h)

    def simulate(
        self,
        x0: ArrayLike,
        U: ArrayLike,
        dt: float,
        method: str | Integrator = "rk4",
        **dyn_kw: Any,
    ) -> NDArray[np.float64]:
        """Open-loop rollout under a command sequence (each command held for one step).

        Parameters
        ----------
        x0 : array_like
            Initial state, shape ``(NX,)``.
        U : array_like
            Commands, shape ``(T, S)``.
        dt : float
            Time step [s].
        method : {'rk4', 'euler'} or Integrator, optional
            The integrator.
        **dyn_kw
            Passed to :meth:`dynamics` (``servo``, ``servo_alpha``, ``tau_ext``).

        Returns
        -------
        numpy.ndarray
            States, shape ``(T + 1, NX)``, starting with ``x0``.

        Raises
        ------
        ValueError
            If ``dt`` is not in (0, 10] s, a command is outside the box, an input is misshapen
            or not finite, or the simulated state is not finite (the step too long for the
            dynamics).

        Examples
        --------
        >>> import numpy as np
        >>> from impedance_transfer.plants import Maccepa
        >>> X = Maccepa().simulate([0.0, 0.0], np.tile([0.5, 1.0], (100, 1)), dt=1e-3)
        >>> X.shape
        (101, 2)
        """
        h = check_dt(dt)
        dyn = self.dynamics(**dyn_kw) if dyn_kw else self._plain_dynamics
        self._check_box(U, "U")
        X = dyn.rollout(x0, U, h, integrator(method))
        if not np.all(np.isfinite(X)):
            t = int(np.argwhere(~np.all(np.isfinite(X), axis=1))[0, 0])
            raise ValueError(
                f"simulate: the state is not finite after step {t} of {X.shape[0] - 1} "
                f"(dt = {h!r} s, x0 = {np.asarray(x0).tolist()!r}): the time step is too long "
                "for the plant's dynamics or the state left the model's range"
            )
        return X

    # -- closed forms (plants with has_closed_form) -----------------------------------------------
    def _closed_form(self, what: str) -> Any:
        if not self.has_closed_form:
            raise NotImplementedError(
                f"{type(self).__name__} has no closed-form {what}; {what}() solves for it"
            )
        return getattr(self._impl, f"closed_form_{what}")

    def closed_form_equilibrium(self, u: ArrayLike) -> float | NDArray[np.float64]:
        """Equilibrium q0(u) in closed form (docs/models.md), for plants with ``has_closed_form``.

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.

        Returns
        -------
        float or numpy.ndarray
            q0 [rad], shaped as :meth:`equilibrium` returns it.

        Raises
        ------
        NotImplementedError
            If the plant has no closed form (``has_closed_form`` is False).
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.
        """
        f = self._closed_form("equilibrium")
        self._check_box(u)
        return _finite_result("closed_form_equilibrium", f(u), u=u)

    def closed_form_stiffness(self, u: ArrayLike) -> float | NDArray[np.float64]:
        """Equilibrium stiffness K(u) in closed form (docs/models.md), for plants with
        ``has_closed_form``.

        Parameters
        ----------
        u : array_like
            Commands, shape ``(S,)`` or ``(N, S)``.

        Returns
        -------
        float or numpy.ndarray
            K [N m/rad] at the equilibrium of each command.

        Raises
        ------
        NotImplementedError
            If the plant has no closed form (``has_closed_form`` is False).
        ValueError
            On a wrong shape, a non-finite input or a command outside the box.
        """
        f = self._closed_form("stiffness")
        self._check_box(u)
        return _finite_result("closed_form_stiffness", f(u), u=u)


def _preset_method(preset: str, doc: str) -> Any:
    """The class method ``<Plant>.<preset>(**overrides)``, i.e. ``Plant.preset(preset, ...)``."""

    def make(cls: type[Plant], /, **overrides: Any) -> Plant:
        return cls.preset(preset, **overrides)

    make.__doc__ = doc
    make.__name__ = preset
    return classmethod(make)


def _plant_class(info: Any) -> type[Plant]:
    """The Python class of one registry entry: keyword parameters with the C++ defaults in its
    signature, presets as class methods."""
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
        "has_hand": info.has_hand,
        "has_closed_form": hasattr(core_cls, "closed_form_equilibrium"),
        "command_names": tuple(c.name for c in info.commands),
        "command_units": tuple(c.unit for c in info.commands),
        "feature_names": tuple(info.feature_names),
        "_core_cls": core_cls,
        "_params_cls": getattr(_core, info.class_name + "Params"),
    }

    def __init__(self: Plant, *, params: Any = None, **overrides: Any) -> None:
        Plant.__init__(self, params=params, **overrides)

    # inspect.signature honours __signature__, which typeshed's FunctionType does not declare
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
        doc = f"{factory.__doc__.strip()}; keyword overrides as the constructor's."
        ns[preset] = _preset_method(preset, doc)
    return type(info.class_name, (Plant,), ns)


def _from_params(cls: type[Plant], params: dict[str, Any]) -> Plant:
    """The plant of class ``cls`` with ``params`` (``Plant.params``): what unpickles one."""
    return cls(**params)


#: Every plant of the C++ registry, by name; the contract tests run on each entry.
REGISTRY: dict[str, type[Plant]] = {info.name: _plant_class(info) for info in _core.PLANTS}
#: The robot plants (driven by motors), by name.
ROBOTS: dict[str, type[Plant]] = {n: c for n, c in REGISTRY.items() if c.role == PlantRole.robot}
_CLASSES: dict[str, type[Plant]] = {cls.__name__: cls for cls in REGISTRY.values()}
__all__ += sorted(_CLASSES)


def __getattr__(name: str) -> type[Plant]:
    """The plant classes of the registry as module attributes, ``plants.<ClassName>`` (PEP 562).

    Type checkers read every such attribute as a ``type[Plant]``: the classes are generated
    from the C++ registry, so no Python file lists them.
    """
    try:
        return _CLASSES[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None


def __dir__() -> list[str]:
    return sorted({*globals(), *_CLASSES})
