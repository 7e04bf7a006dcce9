"""The "similar capabilities" calibration of the robot arms to the human arm (docs/arm.md).

As the paper calibrates its one-joint robots for Table I ("the actuator parameters ... are
optimized so that the human and robots have similar capabilities in terms of the approximate
torque, equilibrium position, and stiffness ranges", Sec. IV-A), each robot arm is given:

- the human arm's **largest joint stiffness** per joint, K_jj at full activation (u = 1 for
  all six muscles): the MACCEPA arm's spring constants kappa_j so that K_jj(u2_max) equals it,
  the qbmove arm's pretension bounds d_max_j so that 2 a k cosh(a d_max_j) equals it;
- the human arm's **equilibrium ranges**: the smallest and largest q0_j over the vertices of
  the activation box [0, 1]^6 become the lever (MACCEPA) and equilibrium (qbmove) command
  ranges (their equilibrium is their command, q0 = u1 or r);
- for the coupled arm, whose units lie on the human's muscle lines: the unit stiffness
  kappa = k0 of the muscles (equal joint stiffness matrices when relaxed) and
  a rho theta_max = ln((k0 + g_k) / k0), so that full co-contraction multiplies each unit's
  stiffness as full activation multiplies a muscle's.

The stiffnesses are computed on the plants (Newton equilibrium and exact K), not from closed
forms; the plants' defaults in the C++ headers are these numbers rounded as printed there
(tests/test_arm_study.py).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...plants import CoupledVsaArm, HumanArm, MaccepaArm, Plant, QbMoveArm

__all__ = [
    "ArmCapabilities",
    "arm_capabilities",
    "calibrate_coupled_vsa_arm",
    "calibrate_maccepa_arm",
    "calibrate_qbmove_arm",
    "calibrated_arms",
]


@dataclass(frozen=True)
class ArmCapabilities:
    """The human arm's capabilities the robots are calibrated to.

    Parameters
    ----------
    q0_lower, q0_upper : numpy.ndarray
        Per joint, the smallest and largest equilibrium over the activation box's vertices
        [rad], shape (2,).
    k_max : numpy.ndarray
        Per joint, the diagonal joint stiffness K_jj at full activation [N m/rad], shape (2,).
    k0, g_k : float
        The muscles' intrinsic stiffness and its activation gain [N/m].
    """

    q0_lower: NDArray[np.float64]
    q0_upper: NDArray[np.float64]
    k_max: NDArray[np.float64]
    k0: float
    g_k: float

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready values."""
        return {
            "q0_lower": self.q0_lower.tolist(),
            "q0_upper": self.q0_upper.tolist(),
            "k_max": self.k_max.tolist(),
            "k0": self.k0,
            "g_k": self.g_k,
        }


def arm_capabilities(human: Plant | None = None) -> ArmCapabilities:
    """Equilibrium ranges and largest joint stiffness of the human arm.

    Parameters
    ----------
    human : Plant, optional
        A ``HumanArm`` (default: its defaults).

    Returns
    -------
    ArmCapabilities

    Raises
    ------
    TypeError
        If ``human`` is not a ``HumanArm``.
    """
    h = HumanArm() if human is None else human
    if not isinstance(h, HumanArm):
        raise TypeError(f"human must be a HumanArm, got {type(h).__name__}")
    lo, hi = h.command_bounds
    V = np.array(list(itertools.product(*zip(lo, hi))), dtype=np.float64)  # 2^6 vertices
    q0 = np.asarray(h.impedance(V).q0)
    K_full = np.asarray(h.impedance(hi).K)
    p = h.params
    return ArmCapabilities(
        q0_lower=q0.min(axis=0),
        q0_upper=q0.max(axis=0),
        k_max=np.diag(K_full).copy(),
        k0=float(p["k0"]),
        g_k=float(p["g_k"]),
    )


def calibrate_maccepa_arm(caps: ArmCapabilities | None = None) -> dict[str, Any]:
    """MaccepaArm parameters: kappa_j with K_jj(u2_max) = the human's k_max_j, and the lever
    ranges = the human's equilibrium ranges.

    K_jj is linear in kappa_j at the equilibrium (eq. 7), so kappa_j = k_max_j / K_jj(kappa = 1),
    with K_jj(kappa = 1) computed on the plant at full pretension.

    Parameters
    ----------
    caps : ArmCapabilities, optional
        Default ``arm_capabilities()``.

    Returns
    -------
    dict
        ``kappa`` (2,) [N/m], ``u1_lower`` and ``u1_upper`` (2,) [rad].
    """
    c = arm_capabilities() if caps is None else caps
    unit = MaccepaArm(kappa=[1.0, 1.0], u1_lower=c.q0_lower.tolist(), u1_upper=c.q0_upper.tolist())
    _, hi = unit.command_bounds
    u = np.r_[0.5 * (c.q0_lower + c.q0_upper), hi[2:]]
    K_unit = np.diag(np.asarray(unit.impedance(u).K))
    return {
        "kappa": (c.k_max / K_unit).tolist(),
        "u1_lower": c.q0_lower.tolist(),
        "u1_upper": c.q0_upper.tolist(),
    }


def calibrate_qbmove_arm(caps: ArmCapabilities | None = None) -> dict[str, Any]:
    """QbMoveArm parameters: d_max_j with 2 a k cosh(a d_max_j) = the human's k_max_j, and
    the equilibrium ranges = the human's.

    The joint stiffness at the equilibrium, 2 a k cosh(a d), is checked on the plant.

    Parameters
    ----------
    caps : ArmCapabilities, optional
        Default ``arm_capabilities()``.

    Returns
    -------
    dict
        ``d_max`` (2,), ``r_lower`` and ``r_upper`` (2,) [rad].

    Raises
    ------
    ValueError
        If the human's stiffness is below the qbmove's smallest, 2 a k.
    """
    c = arm_capabilities() if caps is None else caps
    p = QbMoveArm().params
    a, k = float(p["a"]), float(p["k"])
    ratio = c.k_max / (2.0 * a * k)
    if np.any(ratio < 1.0):
        raise ValueError(f"k_max = {c.k_max.tolist()} is below the qbmove's 2 a k = {2 * a * k}")
    d_max = np.arccosh(ratio) / a
    robot = QbMoveArm(
        d_max=d_max.tolist(), r_lower=c.q0_lower.tolist(), r_upper=c.q0_upper.tolist()
    )
    _, hi = robot.command_bounds
    K = np.diag(np.asarray(robot.impedance(np.r_[0.5 * (c.q0_lower + c.q0_upper), hi[2:]]).K))
    if not np.allclose(K, c.k_max, rtol=1e-6):
        raise RuntimeError(f"qbmove arm stiffness {K.tolist()} != target {c.k_max.tolist()}")
    return {"d_max": d_max.tolist(), "r_lower": c.q0_lower.tolist(), "r_upper": c.q0_upper.tolist()}


def calibrate_coupled_vsa_arm(caps: ArmCapabilities | None = None) -> dict[str, Any]:
    """CoupledVsaArm parameters: kappa = k0 and a = ln((k0 + g_k) / k0) / (rho theta_max).

    A unit's stiffness is kappa exp(a s): relaxed (s = 0) it is the muscle's k0, at full
    co-contraction (s = rho theta_max, no motion) kappa (k0 + g_k) / k0, the muscle's at full
    activation.

    Parameters
    ----------
    caps : ArmCapabilities, optional
        Default ``arm_capabilities()``.

    Returns
    -------
    dict
        ``kappa`` [N/m] and ``a`` [1/m].
    """
    c = arm_capabilities() if caps is None else caps
    p = CoupledVsaArm().params
    rho, theta_max = float(p["rho"]), float(p["theta_max"])
    return {"kappa": c.k0, "a": math.log((c.k0 + c.g_k) / c.k0) / (rho * theta_max)}


def calibrated_arms(human: Plant | None = None) -> tuple[dict[str, Plant], dict[str, Any]]:
    """The three robot arms with the computed calibration, and its record.

    Parameters
    ----------
    human : Plant, optional
        A ``HumanArm`` (default: its defaults).

    Returns
    -------
    robots : dict
        "maccepa_arm", "qbmove_arm", "coupled_vsa_arm" -> the calibrated plants.
    record : dict
        The capabilities and each robot's calibrated parameters (JSON-ready).
    """
    caps = arm_capabilities(human)
    params = {
        "maccepa_arm": calibrate_maccepa_arm(caps),
        "qbmove_arm": calibrate_qbmove_arm(caps),
        "coupled_vsa_arm": calibrate_coupled_vsa_arm(caps),
    }
    classes = {"maccepa_arm": MaccepaArm, "qbmove_arm": QbMoveArm, "coupled_vsa_arm": CoupledVsaArm}
    robots = {n: classes[n](**kw) for n, kw in params.items()}
    return robots, {"targets": caps.as_dict(), **params}
