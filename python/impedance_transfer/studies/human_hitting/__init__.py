"""Sec. IV-C: learning hitting from recorded human trials (:mod:`.study`), with the trials'
preprocessing (:mod:`.preprocessing`), the wrist identification (:mod:`.identification`) and
the synthetic subject that stands in for the rig (:mod:`.subject`)."""

from .study import (
    HumanHittingResult,
    HumanHittingSettings,
    main,
    run,
    scaled_angle,
    summarise,
    table,
    write,
)

__all__ = [
    "HumanHittingResult",
    "HumanHittingSettings",
    "main",
    "run",
    "scaled_angle",
    "summarise",
    "table",
    "write",
]
