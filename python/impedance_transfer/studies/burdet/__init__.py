"""The Burdet study (docs/studies/burdet.md): selective co-contraction of the human arm in a
divergent field from the robust open-loop plan (:mod:`impedance_transfer.open_loop`), its
scores with delayed feedback (:mod:`impedance_transfer.delay`), and its transfer to the robot
arms (:mod:`.study`); the task (:mod:`.task`), the measures (:mod:`.analysis`), the figures
(:mod:`.figures`)."""

from .study import ROBOTS, BurdetSettings, markdown, run, write
from .task import BURDET_BETA, BurdetTask, effort_bases, lateral_stiffness_range

__all__ = [
    "BURDET_BETA",
    "ROBOTS",
    "BurdetSettings",
    "BurdetTask",
    "effort_bases",
    "lateral_stiffness_range",
    "markdown",
    "run",
    "write",
]
