"""impedance-transfer: transfer human impedance behaviour to variable impedance actuators.

Reference implementation of Howard et al., "Transferring Human Impedance Behavior to
Heterogeneous Variable Impedance Actuators", IEEE T-RO 2013. This module only re-exports.
"""

from . import emg, ilqg, online, plants, tracker
from .plants import REGISTRY, EdinburghSEA, HumanWrist, IdealVSA, IdealVSA2, Maccepa
from .tracker import Tracker, TrackerResult, TrackerSettings

__version__ = "0.1.0"

__all__ = [
    "REGISTRY",
    "EdinburghSEA",
    "HumanWrist",
    "IdealVSA",
    "IdealVSA2",
    "Maccepa",
    "TrackerResult",
    "Tracker",
    "TrackerSettings",
    "__version__",
    "emg",
    "ilqg",
    "online",
    "plants",
    "tracker",
]
