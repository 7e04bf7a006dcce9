"""Activations -> human impedance (eqs. 31-32) -> robot targets (Fig. 7 caption).

The activations drive the wrist model through :class:`ActivationToImpedance`, which also maps
the human's q0 and k onto a robot's admissible ranges.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import plants
from .filters import as_signal

__all__ = ["ActivationToImpedance"]


class ActivationToImpedance:
    """Human impedance phi_h = (q0, k) from activations u = (u1 flexor, u2 extensor) through
    the wrist model (eqs. 31-32, via ``HumanWrist.features``), and its image on a robot:
    ``robot_ranges.map_from(human_ranges, phi_h)`` so that the human's extreme q0 and k land on
    the robot's (Fig. 7 caption).
    """

    def __init__(
        self, robot: plants.Plant | None = None, human: plants.HumanWrist | None = None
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

    def human_features(self, activation: Any) -> np.ndarray:
        """phi_h (N, NF) of activations (N, 2); activations must lie in [0, 1]."""
        a = as_signal(activation, "activation", self.human.S)
        if a.shape[0] == 0:
            return np.zeros((0, self.human_ranges.lower.shape[0]))
        return np.atleast_2d(self.human.features(a))

    def robot_targets(self, activation: Any) -> np.ndarray:
        """phi_h carried onto the robot's admissible ranges (N, NF)."""
        if self.robot_ranges is None:
            raise ValueError("robot_targets needs a robot plant")
        return self.robot_ranges.map_from(self.human_ranges, self.human_features(activation))
