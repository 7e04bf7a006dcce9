"""impedance-transfer: transfer human impedance behaviour to variable impedance actuators.

Reference implementation of Howard et al., "Transferring Human Impedance Behavior to
Heterogeneous Variable Impedance Actuators", IEEE T-RO 2013. This module only re-exports the
core wrappers (plants, tracker, ILQG); the EMG stack (:mod:`.emg`), live streaming
(:mod:`.streaming`) and the studies (:mod:`.studies`) are imported by name, so that importing
the core does not load scipy.signal or matplotlib.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from . import ilqg, plants, tracker
from .plants import REGISTRY
from .tracker import Tracker, TrackerResult, TrackerSettings

_CLASSES: dict[str, type[plants.Plant]] = {cls.__name__: cls for cls in REGISTRY.values()}

try:  # one source: the installed distribution's metadata (pyproject.toml)
    __version__ = version("impedance-transfer")
except PackageNotFoundError:  # a source tree on PYTHONPATH, not installed
    __version__ = "0+unknown"

__all__ = [
    "REGISTRY",
    "Tracker",
    "TrackerResult",
    "TrackerSettings",
    "__version__",
    "ilqg",
    "plants",
    "tracker",
]
__all__ += sorted(_CLASSES)


def __getattr__(name: str) -> type[plants.Plant]:
    """Every plant class of the registry as ``impedance_transfer.<ClassName>`` (PEP 562)."""
    try:
        return _CLASSES[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None


def __dir__() -> list[str]:
    return sorted({*globals(), *_CLASSES})
