"""Study functions for the sweep tests, importable by worker processes and Ray workers (the
tests put this folder on their PYTHONPATH). Each is a pure function of its arguments, except
for the side files the fault-injection tasks write on purpose."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any


def square(x: float, fail: bool = False, sleep: float = 0.0) -> dict[str, Any]:
    """x squared; raises ValueError when ``fail``."""
    if sleep:
        time.sleep(sleep)
    if fail:
        raise ValueError(f"asked to fail at x = {x}")
    return {"y": x * x, "nested": {"x": x, "list": [x, 2 * x]}}


def logged(x: int, log: str, sleep: float = 0.0) -> dict[str, Any]:
    """x + 1, appending "x pid" to ``log`` when it starts (which configurations ran)."""
    with open(log, "a") as f:
        f.write(f"{x} {os.getpid()}\n")
    time.sleep(sleep)
    return {"y": x + 1}


def die_once(x: int, marker_dir: str) -> dict[str, Any]:
    """Kills its own process on the first call for ``x`` (a marker file remembers it)."""
    marker = Path(marker_dir) / f"died-{x}"
    if not marker.exists():
        marker.write_text(str(os.getpid()))
        os._exit(3)
    return {"y": x}


def always_die(x: int) -> dict[str, Any]:
    """Kills its own process, every time."""
    os._exit(3)


def pid_file(x: int, folder: str, sleep: float = 0.0) -> dict[str, Any]:
    """Writes FOLDER/x.PID when it starts, then sleeps (for a test to kill it mid-task)."""
    (Path(folder) / f"{x}.{os.getpid()}").write_text("")
    time.sleep(sleep)
    return {"y": 10 * x}


def not_a_dict(x: int) -> Any:
    """Returns a list, which a study function must not."""
    return [x]
