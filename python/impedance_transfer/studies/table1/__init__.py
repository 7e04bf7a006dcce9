"""The simulation study of Sec. IV-A (Table I, Figs. 5-6): :mod:`.study`, with its expert
(:mod:`.expert`) and the robots' calibration to it (:mod:`.calibration`)."""

from .study import (
    PAPER,
    REGIME_DEFAULTS,
    ROUTES,
    Table1Result,
    Table1Settings,
    ilqg_forward,
    main,
    markdown,
    run,
    start_states,
    stats,
    summarise,
    write,
)

__all__ = [
    "PAPER",
    "REGIME_DEFAULTS",
    "ROUTES",
    "Table1Result",
    "Table1Settings",
    "ilqg_forward",
    "main",
    "markdown",
    "run",
    "start_states",
    "stats",
    "summarise",
    "write",
]
