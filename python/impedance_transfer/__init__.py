"""impedance-transfer: transfer human impedance behaviour to variable impedance actuators.

Reference implementation of Howard et al., "Transferring Human Impedance Behavior to
Heterogeneous Variable Impedance Actuators", IEEE T-RO 2013. This module only re-exports.
"""

from . import emg, online, plants
from . import ilqg
from .plants import REGISTRY, EdinburghSEA, HumanWrist, IdealVSA, IdealVSA2, Maccepa

__version__ = "0.1.0"

__all__ = [
    "plants",
    "emg",
    "online",
    "ilqg",
    "REGISTRY",
    "IdealVSA",
    "IdealVSA2",
    "Maccepa",
    "EdinburghSEA",
    "HumanWrist",
    "__version__",
]
