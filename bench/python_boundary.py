"""Time of one call through the Python boundary: the checked and the raw tracker step, a torque
and an equilibrium of the MACCEPA (best of 5 x 20,000 calls, ns per call; --json for JSON).

    python bench/python_boundary.py [--json]

Run it with the interpreter of each install to compare two builds on one machine.
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any, Callable

import numpy as np
from impedance_transfer import plants
from impedance_transfer.tracker import Tracker


def best_ns(call: Callable[[], Any], calls: int = 20000, repeats: int = 5) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            call()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best * 1e9


def main() -> None:
    robot = plants.Maccepa()
    tracker = Tracker(robot)
    u, phi = np.array([0.1, 0.5]), np.array([0.2, 1.0])
    rows = {
        "Tracker.step": best_ns(lambda: tracker.step(u, phi)),
        "Tracker.core.step": best_ns(lambda: tracker.core.step(u, phi)),
        "Maccepa.torque": best_ns(lambda: robot.torque(0.1, 0.0, u)),
        "Maccepa.equilibrium": best_ns(lambda: robot.equilibrium(u)),
    }
    if "--json" in sys.argv:
        print(json.dumps({"bench": "python_boundary", "unit": "ns per call", "calls": rows}))
        return
    for name, ns in rows.items():
        print(f"{name:22s} {ns:8.0f} ns")


if __name__ == "__main__":
    main()
