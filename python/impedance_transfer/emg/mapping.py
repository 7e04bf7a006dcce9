"""Activations -> human impedance (eqs. 31-32) -> robot targets (Fig. 7 caption).

The activations drive the wrist model through :class:`ActivationToImpedance`, which also maps
the human's q0 and k onto a robot's admissible ranges.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _checks, plants
from .filters import as_signal

__all__ = ["ActivationToImpedance"]


class ActivationToImpedance:
    """Human impedance phi_h = (q0, k) from activations u = (u1 flexor, u2 extensor) through
    the wrist model (eqs. 31-32, via ``HumanWrist.features``), and its image on a robot:
    ``robot_ranges.map_from(human_ranges, phi_h)`` so that the human's extreme q0 and k land on
    the robot's (Fig. 7 caption).

    Parameters
    ----------
    robot : impedance_transfer.plants.Plant, optional
        The robot whose ranges the targets are mapped onto; None: human features only.
    human : impedance_transfer.plants.Plant, optional
        The wrist model (a ``HumanWrist``); default ``HumanWrist()``.

    Raises
    ------
    ValueError
        If the robot has another number of features than the human model.

    Attributes
    ----------
    human, robot : impedance_transfer.plants.Plant
        The two plants (``robot`` may be None).
    human_ranges, robot_ranges : impedance_transfer.plants.FeatureRanges
        Their admissible feature ranges (``robot_ranges`` None without a robot).
    """

    def __init__(
        self, robot: plants.Plant | None = None, human: plants.Plant | None = None
    ) -> None:
        self.human = plants.HumanWrist() if human is None else human
        self.robot = robot
        self.human_ranges = self.human.ranges()
        self.robot_ranges = None if robot is None else robot.ranges()
        if self.robot_ranges is not None and (
            self.robot_ranges.lower.shape != self.human_ranges.lower.shape
        ):
            raise ValueError(
                f"robot {type(robot).__name__} has {self.robot_ranges.lower.shape[0]} features, "
                f"the human model {self.human_ranges.lower.shape[0]}"
            )

    def human_features(self, activation: ArrayLike) -> NDArray[np.float64]:
        """The human's features phi_h of activations.

        Parameters
        ----------
        activation : array_like
            Activations (flexor, extensor) in [0, 1]: shape ``(N, 2)``, or ``(2,)`` for one
            sample.

        Returns
        -------
        numpy.ndarray
            phi_h, shape ``(N, NF)`` (``(NF,)`` for one sample).

        Raises
        ------
        TypeError
            If the activations are not real numbers.
        ValueError
            If the activations are misshapen, not finite or outside the wrist's command box.
        """
        S = self.human.S
        raw = _checks.real_array("activation", activation, finite=False)
        if raw.shape == (S,):  # one sample (flexor, extensor), not S samples of one channel
            return np.asarray(self.human_features(raw[None, :]))[0]
        a = as_signal(raw, "activation", S)
        if a.shape[0] == 0:
            return np.zeros((0, self.human_ranges.lower.shape[0]))
        self.human.check_commands(a, "activation")
        return np.atleast_2d(self.human.features(a))

    def robot_targets(self, activation: ArrayLike) -> NDArray[np.float64]:
        """phi_h carried onto the robot's admissible ranges.

        Parameters
        ----------
        activation : array_like
            As for :meth:`human_features`.

        Returns
        -------
        numpy.ndarray
            The robot's target features, shape ``(N, NF)`` (``(NF,)`` for one sample).

        Raises
        ------
        ValueError
            Without a robot, or as for :meth:`human_features`.
        """
        if self.robot_ranges is None:
            raise ValueError("robot_targets needs a robot plant")
        return self.robot_ranges.map_from(self.human_ranges, self.human_features(activation))
