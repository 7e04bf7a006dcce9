"""Multiplicative weights apprenticeship learning, MWAL (Algorithm 1, Sec. III-B).

Learns the weights w of a cost J = w' psi(x, u) (eq. 21) from demonstrations D that are
assumed optimal for it, by alternating a forward optimal-control solve under the current
weights (step 6) with a multiplicative update of each weight (step 8) driven by the
difference of the expert's and the policy's per-basis values (eqs. 22-23).

Sign convention (``docs/models.md``, "MWAL's sign of alpha"). The update is
``w_i <- w_i beta^(-alpha (e_i - p_i))`` with ``beta = 1 / (1 + sqrt(2 ln I / P)) < 1``.
With ``convention="cost"`` the bases are costs (lower is better, as eq. 33) and alpha must be
negative (Sec. IV-A uses -300): a basis on which the expert scores lower than the policy gains
weight. With ``convention="reward"`` the bases are rewards (Syed and Schapire 2007; Sec. IV-C's
+300) and alpha must be positive. A mismatch raises ValueError; no sign is flipped silently.

The algorithm is written against an abstract forward solver (any callable, see
:class:`ForwardSolver`), so it runs over ILQG on a plant, or over an exact solver of a small
test problem. Two modes: ``"pooled"`` (one weight vector from all demonstrations, eqs. 22-23
average over them) and ``"per_demonstration"`` (one independent MWAL chain per demonstration,
the reading of Sec. IV-A "using the j-th trajectory as training data"); both share one batched
forward solve per iteration.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Callable, Literal, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks

__all__ = [
    "Demonstrations",
    "ForwardResult",
    "ForwardSolver",
    "MWALHistory",
    "MWALResult",
    "MWALSettings",
    "MWALStatus",
    "mwal",
    "mwal_beta",
    "weight_error",
]


# ---------------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------------


def _finite_array(a: ArrayLike, name: str, ndim: int) -> NDArray[np.float64]:
    arr = _checks.real_array(name, a, finite=False)
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-d array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        idx = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        raise ValueError(f"{name} contains a non-finite value {arr[idx]!r} at index {idx}")
    return arr


@dataclass(frozen=True)
class Demonstrations:
    """Demonstration data D (Algorithm 1, step 1): J trajectories of T steps.

    Parameters
    ----------
    states : array_like
        States, shape ``(J, T + 1, NX)``; ``states[j, 0]`` is the start state of
        demonstration j. Stored as a float array.
    controls : array_like
        Commands held over each step, shape ``(J, T, S)``. Stored as a float array.

    Raises
    ------
    ValueError
        If the arrays are not 3-d, hold non-finite values, hold no demonstration (J = 0), a
        zero-length horizon (T = 0), or disagree in J or T.
    """

    states: NDArray[np.float64]
    controls: NDArray[np.float64]

    def __post_init__(self) -> None:
        X = _finite_array(self.states, "states", 3)
        U = _finite_array(self.controls, "controls", 3)
        if X.shape[0] == 0:
            raise ValueError("states holds no demonstrations (J = 0)")
        if U.shape[0] != X.shape[0]:
            raise ValueError(
                f"states and controls hold different numbers of demonstrations: "
                f"{X.shape[0]} vs {U.shape[0]}"
            )
        if U.shape[1] == 0 or X.shape[1] < 2:
            raise ValueError(
                f"horizon has zero length: states {X.shape}, controls {U.shape} (need T >= 1)"
            )
        if X.shape[1] != U.shape[1] + 1:
            raise ValueError(
                f"states must hold T+1 = {U.shape[1] + 1} samples per demonstration for "
                f"T = {U.shape[1]} controls, got {X.shape[1]}"
            )
        object.__setattr__(self, "states", X)
        object.__setattr__(self, "controls", U)

    @classmethod
    def from_lists(
        cls, states: Sequence[ArrayLike], controls: Sequence[ArrayLike]
    ) -> Demonstrations:
        """Stack per-demonstration arrays.

        Parameters
        ----------
        states : sequence of array_like
            One ``(T + 1, NX)`` array per demonstration.
        controls : sequence of array_like
            One ``(T, S)`` array per demonstration.

        Returns
        -------
        Demonstrations

        Raises
        ------
        ValueError
            If the two sequences differ in length, the arrays have ragged shapes, or the
            stacked arrays fail the checks of :class:`Demonstrations`.
        """
        if len(states) != len(controls):
            raise ValueError(
                f"states and controls hold different numbers of demonstrations: "
                f"{len(states)} vs {len(controls)}"
            )
        xs = [np.asarray(s, dtype=float) for s in states]
        us = [np.asarray(u, dtype=float) for u in controls]
        for name, arrs in (("states", xs), ("controls", us)):
            shapes = {a.shape for a in arrs}
            if len(shapes) > 1:
                raise ValueError(f"{name} have inconsistent shapes across demonstrations: {shapes}")
        return cls(states=np.stack(xs), controls=np.stack(us))

    @property
    def J(self) -> int:
        """Number of demonstrations."""
        return int(self.states.shape[0])

    @property
    def T(self) -> int:
        """Number of steps of each demonstration."""
        return int(self.controls.shape[1])

    @property
    def x0(self) -> NDArray[np.float64]:
        """The start states, shape ``(J, NX)`` (a copy)."""
        return self.states[:, 0, :].copy()


@dataclass
class ForwardResult:
    """What a forward solve (Algorithm 1, step 6) returns for a batch of start states.

    Parameters
    ----------
    psi : numpy.ndarray
        Each trajectory's per-basis values, shape ``(J, I)`` (eqs. 22-23 before averaging).
    warm_start : object, optional
        Anything the solver wants back on its next call (e.g. the controls, to warm start
        ILQG from the previous iteration).
    states, controls : numpy.ndarray, optional
        The trajectories, shapes ``(J, T + 1, NX)`` and ``(J, T, S)``.
    ok : numpy.ndarray, optional
        Per-start success flags, shape ``(J,)``; False rows are counted in
        ``MWALHistory.forward_failures``.
    """

    psi: NDArray[np.float64]
    warm_start: Any = None
    states: NDArray[np.float64] | None = None
    controls: NDArray[np.float64] | None = None
    ok: NDArray[np.bool_] | None = None


class ForwardSolver(Protocol):
    """The forward solver of Algorithm 1, step 6: any callable
    ``solver(weights, x0, warm_start)`` that returns a :class:`ForwardResult`.

    ``weights`` has shape ``(J, I)``: row j is the cost weight vector for the start state
    ``x0[j]`` (``x0`` of shape ``(J, NX)``). ``warm_start`` is None on the first call and the
    previous result's ``warm_start`` afterwards.
    """

    def __call__(
        self, weights: NDArray[np.float64], x0: NDArray[np.float64], warm_start: Any, /
    ) -> ForwardResult:
        """Solve the forward problem from each start state under its weights.

        Parameters
        ----------
        weights : numpy.ndarray
            Cost weights, shape ``(J, I)``, one row per start state.
        x0 : numpy.ndarray
            Start states, shape ``(J, NX)``.
        warm_start : object
            None on the first call, then the previous result's ``warm_start``.

        Returns
        -------
        ForwardResult
        """
        ...


# ---------------------------------------------------------------------------------------------
# Settings and results
# ---------------------------------------------------------------------------------------------


#: Most MWAL iterations P of one run (each runs the forward solver once).
MAX_ITERATIONS = 100_000


@dataclass(frozen=True)
class MWALSettings:
    """Parameters of Algorithm 1.

    Parameters
    ----------
    alpha : float, optional
        Learning rate (footnote 11); negative with ``convention="cost"`` (Sec. IV-A: -300),
        positive with ``convention="reward"`` (Sec. IV-C: +300).
    iterations : int, optional
        P, the number of MWAL iterations (Sec. IV-A: 150); also sets beta (step 3); at most
        ``MAX_ITERATIONS`` (10^5).
    convention : {'cost', 'reward'}, optional
        Whether the bases are costs (lower is better) or rewards (higher is better).
    normalise_values : bool, optional
        Divide the expert and policy value vectors by their norms (footnote 11).
    mode : {'pooled', 'per_demonstration'}, optional
        One weight vector from all demonstrations, or one MWAL chain per demonstration.
    w_init : tuple of float, optional
        Initial weights, shape ``(I,)``, positive; None gives uniform 1/I.
    tol : float, optional
        Stop early once every chain's change of weights, the norm of w_{p+1} - w_p, is below
        ``tol`` (0 runs all P iterations).
    select : {'last', 'min_gap'}, optional
        Which weights to return: ``"last"`` (Algorithm 1, step 11) or ``"min_gap"`` (the
        iterate whose policy's normalised values are closest to the expert's; needs no true
        weights).
    """

    alpha: float = -300.0
    iterations: int = 150
    convention: Literal["cost", "reward"] = "cost"
    normalise_values: bool = True
    mode: Literal["pooled", "per_demonstration"] = "pooled"
    w_init: tuple[float, ...] | None = None
    tol: float = 0.0
    select: Literal["last", "min_gap"] = "last"

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number has the wrong type.
        ValueError
            If a setting is out of range or alpha's sign does not fit ``convention``.
        """
        _checks.field_types(self)
        if self.convention not in ("cost", "reward"):
            raise ValueError(f"convention must be 'cost' or 'reward', got {self.convention!r}")
        a = _checks.real("alpha", self.alpha)
        if a == 0.0:
            raise ValueError(f"alpha must be finite and non-zero, got {self.alpha!r}")
        if self.convention == "cost" and a > 0:
            raise ValueError(
                f"alpha = {a!r} > 0 with convention='cost': for cost bases (lower is better) "
                "alpha must be negative (Sec. IV-A uses -300); use convention='reward' for reward "
                "bases"
            )
        if self.convention == "reward" and a < 0:
            raise ValueError(
                f"alpha = {a!r} < 0 with convention='reward': for reward bases alpha must be "
                "positive (Sec. IV-C uses +300)"
            )
        _checks.integer("iterations (P)", self.iterations, lo=1, hi=MAX_ITERATIONS)
        if self.w_init is not None:
            _checks.real_array("w_init", self.w_init, ndim=(1,))
        if self.mode not in ("pooled", "per_demonstration"):
            raise ValueError(f"mode must be 'pooled' or 'per_demonstration', got {self.mode!r}")
        if self.select not in ("last", "min_gap"):
            raise ValueError(f"select must be 'last' or 'min_gap', got {self.select!r}")
        _checks.real("tol", self.tol, lo=0.0)


@dataclass
class MWALHistory:
    """Per-iteration record of :func:`mwal`: C chains (1 pooled, J per demonstration), I bases,
    P iterations.

    Parameters
    ----------
    weights : numpy.ndarray
        w_1 .. w_{P+1}, shape ``(P + 1, C, I)``.
    delta_w : numpy.ndarray
        The norm of w_{p+1} - w_p, shape ``(P, C)``.
    expert_values, expert_values_hat : numpy.ndarray
        The expert's value vectors (step 4), raw and normalised, shape ``(C, I)``.
    policy_values, policy_values_hat : numpy.ndarray
        The policies' value vectors (step 7), raw and normalised, shape ``(P, C, I)``.
    value_gap : numpy.ndarray
        The norm of e_hat - p_hat, shape ``(P, C)``.
    forward_failures : numpy.ndarray
        Rows the forward solver flagged (``ForwardResult.ok`` False), shape ``(P,)``.
    angle_deg, norm_error : numpy.ndarray, optional
        Angle [deg] and norm of the error of each iterate to the true weights, shape
        ``(P + 1, C)``, when the true weights are known.
    """

    weights: NDArray[np.float64]
    delta_w: NDArray[np.float64]
    expert_values: NDArray[np.float64]
    expert_values_hat: NDArray[np.float64]
    policy_values: NDArray[np.float64]
    policy_values_hat: NDArray[np.float64]
    value_gap: NDArray[np.float64]
    forward_failures: NDArray[np.int_]
    angle_deg: NDArray[np.float64] | None = None
    norm_error: NDArray[np.float64] | None = None


class MWALStatus(enum.Enum):
    """Why MWAL stopped."""

    converged = "converged"  # every chain's change of weights fell below settings.tol
    max_iterations = "max_iterations"  # all P iterations ran


@dataclass
class MWALResult:
    """What :func:`mwal` returns.

    Parameters
    ----------
    weights : numpy.ndarray
        The learnt weights, shape ``(I,)`` pooled or ``(J, I)`` per demonstration.
    history : MWALHistory
        The per-iteration record.
    status : MWALStatus
        ``converged`` when the ``tol`` criterion stopped it early, ``max_iterations`` when all
        P iterations ran.
    beta : float
        Step 3's beta.
    iterations : int
        The number of iterations run.
    settings : MWALSettings
        The settings used.
    selected_iteration : numpy.ndarray, optional
        Per chain, the iterate whose weights are returned (``settings.select``).
    final_forward : ForwardResult, optional
        The last forward solve (under the last evaluated weights).
    """

    weights: NDArray[np.float64]
    history: MWALHistory
    status: MWALStatus
    beta: float
    iterations: int
    settings: MWALSettings
    selected_iteration: NDArray[np.int_] = field(default_factory=lambda: np.zeros(0, dtype=int))
    final_forward: ForwardResult | None = None

    @property
    def converged(self) -> bool:
        """Whether the ``tol`` criterion stopped the iterations."""
        return self.status is MWALStatus.converged


def mwal_beta(num_bases: int, iterations: int) -> float:
    """beta = 1 / (1 + sqrt(2 ln I / P)) (Algorithm 1, step 3).

    Parameters
    ----------
    num_bases : int
        I, the number of cost bases.
    iterations : int
        P, the number of iterations.

    Returns
    -------
    float
        beta, in (0, 1].

    Raises
    ------
    ValueError
        If I or P is below 1.
    """
    if num_bases < 1:
        raise ValueError(f"num_bases (I) must be >= 1, got {num_bases!r}")
    if iterations < 1:
        raise ValueError(f"iterations (P) must be >= 1, got {iterations!r}")
    return 1.0 / (1.0 + math.sqrt(2.0 * math.log(num_bases) / iterations))


def weight_error(
    w: ArrayLike, w_true: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Angle [deg] and Euclidean norm of w - w_true, row-wise over the last axis.

    Parameters
    ----------
    w : array_like
        Weights, shape ``(..., I)``.
    w_true : array_like
        The reference weights, broadcast against ``w``.

    Returns
    -------
    angle_deg : numpy.ndarray
        The angle between each row and ``w_true`` [deg], shape ``(...)``.
    norm_error : numpy.ndarray
        The norm of each row minus ``w_true``, shape ``(...)``.
    """
    w = np.asarray(w, dtype=float)
    wt = np.asarray(w_true, dtype=float)
    cos = np.sum(w * wt, axis=-1) / (np.linalg.norm(w, axis=-1) * np.linalg.norm(wt, axis=-1))
    angle = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return angle, np.linalg.norm(w - wt, axis=-1)


def _normalise_rows(v: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n == 0.0):
        raise ValueError(f"{name} has a zero value vector; it cannot be normalised (footnote 11)")
    return v / n


def _check_weights(w: ArrayLike, I: int, name: str) -> NDArray[np.float64]:
    arr = np.asarray(w, dtype=float).reshape(-1)
    if arr.shape[0] != I:
        raise ValueError(f"{name} has {arr.shape[0]} elements but there are {I} cost bases")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains a non-finite value: {arr.tolist()}")
    return arr


# ---------------------------------------------------------------------------------------------
# Algorithm 1
# ---------------------------------------------------------------------------------------------


def mwal(
    demonstrations: Demonstrations,
    bases: Callable[[NDArray[np.float64], NDArray[np.float64]], ArrayLike],
    forward: ForwardSolver,
    settings: MWALSettings | None = None,
    w_true: ArrayLike | None = None,
    callback: Callable[[int], None] | None = None,
) -> MWALResult:
    """Run Algorithm 1.

    Parameters
    ----------
    demonstrations : Demonstrations
        D (states, controls).
    bases : callable
        ``bases(states, controls) -> psi``: for states ``(J, T + 1, NX)`` and controls
        ``(J, T, S)``, each trajectory's per-basis values, shape ``(J, I)``; the same
        discretisation as the forward solver's cost, so the expert's and the policy's values
        are comparable.
    forward : ForwardSolver
        The forward solver (step 6).
    settings : MWALSettings, optional
        Default ``MWALSettings()``.
    w_true : array_like, optional
        The true weights, shape ``(I,)``, when known (simulation), to record the error of
        each iterate.
    callback : callable, optional
        Called with the iteration number after each iteration (e.g. a progress bar).

    Returns
    -------
    MWALResult

    Raises
    ------
    TypeError
        If ``settings`` or ``demonstrations`` has the wrong type, or ``forward`` does not
        return a :class:`ForwardResult`.
    ValueError
        If a setting is invalid, ``bases`` or ``forward`` returns values of the wrong shape or
        non-finite values, there are fewer than 2 bases, ``w_init`` or ``w_true`` does not fit
        the bases, or a value vector is zero and cannot be normalised.
    """
    s = MWALSettings() if settings is None else settings
    if not isinstance(s, MWALSettings):
        raise TypeError(f"settings must be MWALSettings, got {type(s).__name__}")
    s.validate()
    if not isinstance(demonstrations, Demonstrations):
        raise TypeError(
            f"demonstrations must be Demonstrations, got {type(demonstrations).__name__}"
        )
    D = demonstrations
    psi_D = _finite_array(bases(D.states, D.controls), "bases(states, controls)", 2)
    if psi_D.shape[0] != D.J:
        raise ValueError(f"bases returned {psi_D.shape[0]} rows for {D.J} demonstrations")
    I = psi_D.shape[1]
    if I < 2:
        raise ValueError(f"MWAL needs at least 2 cost bases, got I = {I}")
    wt = None if w_true is None else _check_weights(w_true, I, "w_true")
    if s.w_init is None:
        w0 = np.full(I, 1.0 / I)
    else:
        w0 = _check_weights(s.w_init, I, "w_init")
        if np.any(w0 <= 0):
            raise ValueError(f"w_init must be positive (Sec. III-B: w_i > 0), got {w0.tolist()}")
        w0 = w0 / w0.sum()

    # Chains: pooled = one chain over all demonstrations, else one chain per demonstration.
    J, P = D.J, int(s.iterations)
    chain = np.zeros(J, dtype=int) if s.mode == "pooled" else np.arange(J)
    C = int(chain.max()) + 1
    counts = np.bincount(chain, minlength=C).astype(float)

    def chain_mean(psi: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.zeros((C, I))
        np.add.at(out, chain, psi)
        return out / counts[:, None]

    beta = mwal_beta(I, P)
    log_beta = math.log(beta)
    e_v = chain_mean(psi_D)  # step 4, eqs. (22)-(23)
    e_hat = _normalise_rows(e_v, "expert value vector") if s.normalise_values else e_v

    W = np.empty((P + 1, C, I))
    W[0] = w0
    log_w = np.log(np.broadcast_to(w0, (C, I))).copy()
    p_v = np.empty((P, C, I))
    p_hat = np.empty((P, C, I))
    failures: NDArray[np.int_] = np.zeros(P, dtype=int)
    x0 = D.x0
    warm = None
    fwd: ForwardResult | None = None
    status = MWALStatus.max_iterations
    n_run = P
    for p in range(P):
        fwd = forward(W[p][chain], x0, warm)  # step 6
        if not isinstance(fwd, ForwardResult):
            raise TypeError(f"forward must return ForwardResult, got {type(fwd).__name__}")
        psi = _finite_array(fwd.psi, "forward(...).psi", 2)
        if psi.shape != (J, I):
            raise ValueError(f"forward returned psi of shape {psi.shape}, expected {(J, I)}")
        if fwd.ok is not None:
            failures[p] = int(np.sum(~np.asarray(fwd.ok, dtype=bool)))
        warm = fwd.warm_start
        p_v[p] = chain_mean(psi)  # step 7
        p_hat[p] = _normalise_rows(p_v[p], "policy value vector") if s.normalise_values else p_v[p]
        # Step 8: w_i <- w_i beta^(-alpha (e_i - p_i)), in logs; step 9: re-normalise.
        # The log-weights are kept (shifted by their max, i.e. re-normalised in log space):
        # taking log(W) back would turn a weight that underflowed to 0 into -inf for good.
        log_w = log_w - s.alpha * (e_hat - p_hat[p]) * log_beta
        log_w -= log_w.max(axis=1, keepdims=True)
        w = np.exp(log_w)
        W[p + 1] = w / w.sum(axis=1, keepdims=True)
        if callback is not None:
            callback(p + 1)
        if s.tol > 0 and np.all(np.linalg.norm(W[p + 1] - W[p], axis=1) < s.tol):
            status, n_run = MWALStatus.converged, p + 1
            break

    W = W[: n_run + 1]
    p_v, p_hat, failures = p_v[:n_run], p_hat[:n_run], failures[:n_run]
    gap = np.linalg.norm(e_hat[None] - p_hat, axis=2)
    hist = MWALHistory(
        weights=W,
        delta_w=np.linalg.norm(np.diff(W, axis=0), axis=2),
        expert_values=e_v,
        expert_values_hat=e_hat,
        policy_values=p_v,
        policy_values_hat=p_hat,
        value_gap=gap,
        forward_failures=failures,
    )
    if wt is not None:
        hist.angle_deg, hist.norm_error = weight_error(W, wt)
    if s.select == "last":
        sel = np.full(C, n_run)
    else:
        sel = np.argmin(gap, axis=0)  # iterate p's weights W[p] produced policy p
    w_out = W[sel, np.arange(C)]
    return MWALResult(
        weights=w_out[0] if s.mode == "pooled" else w_out,
        history=hist,
        status=status,
        beta=beta,
        iterations=n_run,
        settings=s,
        selected_iteration=sel,
        final_forward=fwd,
    )
