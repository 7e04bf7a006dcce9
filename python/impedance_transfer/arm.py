"""Task-space helpers for the two-link arms (docs/arm.md): inverse kinematics, the divergent
force field of Burdet et al. (2001), and the costs of the two arm tasks.

The arms are the registry's plants with ``has_hand`` (``HumanArm``, ``MaccepaArm``,
``QbMoveArm``, ``CoupledVsaArm``); their hand is ``x = (L1 c1 + L2 c12, L1 s1 + L2 s12)``
with the shoulder at the origin.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, _core
from .ilqg import (
    Basis,
    Cost,
    hand_running_error,
    hand_terminal_error,
    hand_terminal_speed,
    terminal_velocity_squared,
    torque_squared,
)
from .plants import Plant

__all__ = [
    "HandForceField",
    "divergent_field",
    "field_reaching_cost",
    "inverse_kinematics",
    "joint_features_from_endpoint",
    "planar_hitting_cost",
]

#: A hand force field F = K_f (x - origin) + B_f xdot [N] (``Plant.dynamics(force_field=...)``).
HandForceField = _core.HandForceField


def _arm(plant: Plant) -> Plant:
    if not isinstance(plant, Plant) or not plant.has_hand:
        raise TypeError(f"plant must be an arm (a Plant with has_hand), got {plant!r}")
    return plant


def _point(x: ArrayLike, name: str) -> NDArray[np.float64]:
    a = np.asarray(x, dtype=np.float64)
    if a.shape != (2,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be a finite hand position (2,) [m], got {x!r}")
    return a


def inverse_kinematics(plant: Plant, x: ArrayLike, elbow_up: bool = False) -> NDArray[np.float64]:
    """Joint angles (q1, q2) whose hand is at ``x``.

    Parameters
    ----------
    plant : Plant
        An arm (``has_hand``); its link lengths are ``L1`` and ``L2``.
    x : array_like, shape (2,)
        Hand position [m], shoulder at the origin.
    elbow_up : bool, optional
        The solution with q2 < 0; default the human-like q2 > 0 (elbow flexed).

    Returns
    -------
    ndarray, shape (2,)
        (shoulder, elbow) angles [rad].

    Raises
    ------
    ValueError
        If ``x`` is out of reach (farther than L1 + L2 from the shoulder, or nearer than
        abs(L1 - L2)) or malformed.
    TypeError
        If ``plant`` is not an arm.
    """
    arm = _arm(plant)
    p = _point(x, "x")
    L1, L2 = float(arm.params["L1"]), float(arm.params["L2"])
    r2 = float(p @ p)
    c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if not -1.0 <= c2 <= 1.0:
        raise ValueError(
            f"x = {p.tolist()} m is out of reach of links L1 = {L1}, L2 = {L2} m "
            f"(|x| = {math.sqrt(r2):.4g} m)"
        )
    q2 = math.acos(c2) * (-1.0 if elbow_up else 1.0)
    q1 = math.atan2(p[1], p[0]) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
    return np.array([q1, q2])


def divergent_field(beta: float, start: ArrayLike, target: ArrayLike) -> Any:
    """The divergent force field of Burdet et al. (2001) along a straight reach.

    ``F = beta n n' (x - start)`` with n the unit normal of the line start -> target: a
    negative stiffness across the line that pushes the hand away from it, zero along it.

    Parameters
    ----------
    beta : float
        Field strength [N/m], >= 0 (a few hundred in the experiments).
    start, target : array_like, shape (2,)
        Endpoints of the reach [m].

    Returns
    -------
    HandForceField

    Raises
    ------
    TypeError
        If ``beta`` is not a real number.
    ValueError
        If ``beta`` is negative or not finite, or start and target coincide.
    """
    b = _checks.real("beta [N/m]", beta, lo=0.0)
    a, c = _point(start, "start"), _point(target, "target")
    d = c - a
    length = float(np.linalg.norm(d))
    if length == 0:
        raise ValueError("start and target coincide: the reach has no direction")
    n = np.array([-d[1], d[0]]) / length
    return HandForceField(stiffness=(b * np.outer(n, n)).ravel(), origin=a)


def planar_hitting_cost(
    target: ArrayLike,
    direction: float,
    weights: ArrayLike = (100.0, 1.0, 1e-3),
) -> Cost:
    """The hitting task in the plane (docs/arm.md): reach ``target`` at T with the largest
    hand speed along ``direction``, with effort.

    Bases, in order: ``(x_h(T) - x*)^2`` (one basis per axis, sharing the first weight),
    ``-v_h(T) . n``, and the integral of ``||tau||^2``.

    Parameters
    ----------
    target : array_like, shape (2,)
        Target point x* [m].
    direction : float
        Hit direction [rad] from the x axis.
    weights : array_like, shape (3,)
        (position, speed, effort) weights.

    Returns
    -------
    Cost
    """
    x = _point(target, "target")
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != (3,) or not np.all(np.isfinite(w)):
        raise ValueError(f"weights must be 3 finite values, got {weights!r}")
    bases: tuple[Basis, ...] = (
        hand_terminal_error(0, float(x[0]), float(w[0])),
        hand_terminal_error(1, float(x[1]), float(w[0])),
        hand_terminal_speed(float(direction), float(w[1])),
        torque_squared(-1, float(w[2])),
    )
    return Cost(bases)


def field_reaching_cost(
    start: ArrayLike,
    target: ArrayLike,
    weights: ArrayLike = (1000.0, 1.0, 200.0, 1e-3),
) -> Cost:
    """Reaching through a divergent field (docs/arm.md): arrive at ``target`` at rest, stay
    near the straight line, with effort.

    Bases, in order: ``(x_h(T) - x*)^2`` per axis (first weight), ``qdot(T)^2`` per joint
    (second), the integral of the squared lateral deviation from the line (third; the line
    must be parallel to an axis), and the integral of ``||tau||^2`` (fourth).

    Parameters
    ----------
    start, target : array_like, shape (2,)
        Reach endpoints [m]; the reach must run along x or along y.
    weights : array_like, shape (4,)
        (terminal position, terminal velocity, lateral deviation, effort) weights.

    Returns
    -------
    Cost

    Raises
    ------
    ValueError
        If the reach is not parallel to an axis, or an input is malformed.
    """
    a, x = _point(start, "start"), _point(target, "target")
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != (4,) or not np.all(np.isfinite(w)):
        raise ValueError(f"weights must be 4 finite values, got {weights!r}")
    d = x - a
    if abs(d[0]) < 1e-12 * max(1.0, abs(d[1])) and d[1] != 0:
        lateral_axis, line = 0, float(a[0])
    elif abs(d[1]) < 1e-12 * max(1.0, abs(d[0])) and d[0] != 0:
        lateral_axis, line = 1, float(a[1])
    else:
        raise ValueError(f"the reach {a.tolist()} -> {x.tolist()} must run along x or y")
    bases = (
        hand_terminal_error(0, float(x[0]), float(w[0])),
        hand_terminal_error(1, float(x[1]), float(w[0])),
        terminal_velocity_squared(0, 2, float(w[1])),
        terminal_velocity_squared(1, 2, float(w[1])),
        hand_running_error(lateral_axis, line, float(w[2])),
        torque_squared(-1, float(w[3])),
    )
    return Cost(bases)


def joint_features_from_endpoint(
    plant: Plant, x0: ArrayLike, K_x: ArrayLike
) -> NDArray[np.float64]:
    """Joint features phi = (q0, vech K_q) of a task-space target (x0, K_x).

    ``q0 = inverse_kinematics(x0)`` (elbow flexed) and ``K_q = J(q0)' K_x J(q0)``: the exact
    inverse of ``Plant.endpoint_stiffness`` for an unloaded hand at its equilibrium (there
    the geometric stiffness K_g vanishes, docs/arm.md), so a robot tracking these features
    has the hand equilibrium x0 and the endpoint stiffness K_x.

    Parameters
    ----------
    plant : Plant
        The arm whose link lengths and Jacobian are used.
    x0 : array_like, shape (2,) or (N, 2)
        Hand equilibrium [m].
    K_x : array_like, shape (2, 2) or (N, 2, 2)
        Endpoint stiffness [N/m] (symmetric).

    Returns
    -------
    ndarray, shape (5,) or (N, 5)
        (q0_0, q0_1, K_00, K_01, K_11) [rad, N m/rad].

    Raises
    ------
    ValueError
        If a point is out of reach, or the shapes do not match.
    TypeError
        If ``plant`` is not an arm.
    """
    a = _arm(plant)
    X = np.asarray(x0, dtype=np.float64)
    K = np.asarray(K_x, dtype=np.float64)
    one = X.ndim == 1
    X, K = np.atleast_2d(X), K.reshape((-1, 2, 2)) if K.size else K
    if X.shape[1:] != (2,) or K.shape != (X.shape[0], 2, 2):
        raise ValueError(f"x0 (N, 2) and K_x (N, 2, 2) must match, got {X.shape} and {K.shape}")
    if not np.all(np.isfinite(K)):
        raise ValueError("K_x contains non-finite values")
    out = np.empty((X.shape[0], 5))
    for i in range(X.shape[0]):
        q = inverse_kinematics(a, X[i])
        J = np.asarray(a.hand_jacobian(q))
        Kq = J.T @ (0.5 * (K[i] + K[i].T)) @ J
        out[i] = (q[0], q[1], Kq[0, 0], Kq[0, 1], Kq[1, 1])
    return out[0] if one else out
