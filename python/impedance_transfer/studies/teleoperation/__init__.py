"""The teleoperation study of Sec. IV-B (Fig. 7): :mod:`.study`, with its metrics
(:mod:`.metrics`)."""

from .metrics import (
    aligned_rmse,
    command_grid,
    reachable_distance,
    spike_match,
    tracking_lag,
    tracking_rmse,
)
from .study import (
    EmgInput,
    RobotTracking,
    TeleopResult,
    TeleopSettings,
    load_emg_input,
    main,
    run,
    synthetic_input,
    table,
    write,
)

__all__ = [
    "EmgInput",
    "RobotTracking",
    "TeleopResult",
    "TeleopSettings",
    "aligned_rmse",
    "command_grid",
    "load_emg_input",
    "main",
    "reachable_distance",
    "run",
    "spike_match",
    "synthetic_input",
    "table",
    "tracking_lag",
    "tracking_rmse",
    "write",
]
