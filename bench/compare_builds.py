"""The extension's speed from Python, compared between builds of it (build options, flags).

    python bench/compare_builds.py DIR [DIR ...] [--rounds R] [--json]

Each DIR holds an ``impedance_transfer`` package with its compiled ``_core`` (for example a
copy of ``python/`` with the extension of one build). The builds run alternately, R rounds, each
round one fresh process per build, so that a drift of the machine's speed reaches every build
alike. Per call: the median over repeats within a process, then the median over rounds, and the
ratio to the first DIR (the baseline). The calls are batches that loop in C++ (ILQG solves,
the eq. (18) tracker over 5000 steps, impedance and features of 5000 commands, an RK4 rollout),
where the code the compiler generated, not the binding's overhead, sets the time.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

import numpy as np

# Runs inside each build's process; prints {call: median seconds}.
_WORKER = r"""
import json, time
import numpy as np
from impedance_transfer import HumanWrist, Maccepa, Tracker, TrackerSettings, ilqg

def median_time(f, repeats):
    f()
    ts = []
    for _ in range(repeats):
        a = time.perf_counter()
        f()
        ts.append(time.perf_counter() - a)
    return float(np.median(ts))

wrist, robot = HumanWrist(), Maccepa()
n = 5000
u_wrist = np.c_[np.linspace(0.05, 0.95, n), np.full(n, 0.3)]
u_robot = np.c_[np.linspace(-0.5, 0.5, n), np.full(n, 1.0)]
target = robot.ranges().map_from(wrist.ranges(), wrist.features(u_wrist))
tracker = Tracker(robot, TrackerSettings(kappa_p=50.0, dt=1e-3, rate_limit=6.0))
u0 = tracker.command_for(target[0])
x0 = [np.deg2rad(-10.0), 0.0]
calls = {
    "ilqg hitting (wrist, DDP)": (lambda: ilqg.solve(wrist, x0=x0, cost=ilqg.hitting_cost()), 200),
    "ilqg pendulum (T = 50)": (
        lambda: ilqg.solve(ilqg.VsaPendulum(), [0.0, 0.0], ilqg.pendulum_cost(), horizon=0.5,
                           u_init=np.zeros(2)), 300),
    "tracker.track 5000 steps": (lambda: tracker.track(target, u_init=u0), 100),
    "tracker.track 5000 steps, simulated with servo": (
        lambda: tracker.track(target, u_init=u0, simulate=True, servo=True), 100),
    "HumanWrist.impedance 5000 commands": (lambda: wrist.impedance(u_wrist), 50),
    "Maccepa.features 5000 commands": (lambda: robot.features(u_robot), 50),
    "Maccepa.simulate 5000 steps": (lambda: robot.simulate(x0=[0, 0], U=u_robot, dt=1e-3), 100),
}
print(json.dumps({k: median_time(f, r) for k, (f, r) in calls.items()}))
"""


def run_build(directory: str) -> dict[str, float]:
    env = dict(os.environ, PYTHONPATH=directory)
    out = subprocess.run(
        [sys.executable, "-c", _WORKER], env=env, check=True, capture_output=True, text=True
    )
    return json.loads(out.stdout)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", help="directories holding an impedance_transfer package")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds (default 3)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = ap.parse_args()
    for d in args.dirs:
        if not os.path.isdir(os.path.join(d, "impedance_transfer")):
            ap.error(f"{d}: no impedance_transfer package in this directory")
    if args.rounds < 1:
        ap.error(f"--rounds must be >= 1, got {args.rounds}")
    runs: dict[str, list[dict[str, float]]] = {d: [] for d in args.dirs}
    for _ in range(args.rounds):
        for d in args.dirs:
            runs[d].append(run_build(d))
    calls = list(runs[args.dirs[0]][0])
    result = {d: {c: float(np.median([r[c] for r in runs[d]])) for c in calls} for d in args.dirs}
    if args.json:
        print(json.dumps(result, indent=2))
        return
    base = result[args.dirs[0]]
    print(
        f"{'call':48s}"
        + "".join(f"  {os.path.basename(d.rstrip('/'))[:18]:>18s}" for d in args.dirs)
    )
    for c in calls:
        cells = [f"{result[d][c] * 1e3:9.3f} ms ({result[d][c] / base[c]:.2f})" for d in args.dirs]
        print(f"{c:48s}" + "".join(f"  {x:>18s}" for x in cells))
    print(f"medians over {args.rounds} alternating rounds; (ratio) to {args.dirs[0]}")


if __name__ == "__main__":
    main()
