"""The teleoperation study of Sec. IV-B (Fig. 7): :mod:`.study`."""

from .study import (
    EmgInput,
    RobotTracking,
    TeleopResult,
    TeleopSettings,
    aligned_rmse,
    command_grid,
    load_emg_input,
    main,
    reachable_distance,
    run,
    spike_match,
    synthetic_input,
    tracking_lag,
    tracking_rmse,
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
    "tracking_lag",
    "tracking_rmse",
]
