"""Noisy ILQG on the human arm of the arm study: the fixed point against the expected cost
minimised directly (``IlqgSettings(minimise_expected_cost=True)``), the latter on one thread and
on all cores (its gradient's perturbations shared out among them; the result is the same).

The six-muscle arm at noise level m = 0.2 (``command_noise``), one start of
``start_states(..., default_rng(0), 1)``, on the planar hitting task and on reaching through the
divergent field, the tasks' default settings.

Usage: PYTHONPATH=python python tools/noisy_ilqg_arm.py  (prints Markdown to stdout)
"""

from __future__ import annotations

import os
import time

import numpy as np
from impedance_transfer import HumanArm, ilqg
from impedance_transfer.studies.arm.tasks import (
    FieldReachingTask,
    HittingTask2D,
    command_noise,
    start_states,
)

M = 0.2


def run(task, threads: int, direct: bool) -> tuple[ilqg.IlqgResult, float]:
    plant = HumanArm()
    X0, _ = start_states(plant, task, np.random.default_rng(0), 1)
    t0 = time.perf_counter()
    r = ilqg.solve(
        plant,
        X0[0],
        task.cost(),
        horizon=task.horizon,
        dt=task.dt,
        noise=command_noise(plant, M),
        settings=ilqg.IlqgSettings(minimise_expected_cost=direct),
        force_field=task.force_field(),
        threads=threads,
    )
    return r, time.perf_counter() - t0


def main() -> None:
    cores = os.cpu_count() or 1
    print(
        "| task | solve | threads | status | iterations | gradients | Phi | "
        "projected gradient | time [s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for name, task in (
        ("planar hitting", HittingTask2D()),
        ("field reaching", FieldReachingTask()),
    ):
        rows = [("fixed point", 1, False), ("direct", 1, True), ("direct", cores, True)]
        direct_controls = None
        for solve, threads, direct in rows:
            r, seconds = run(task, threads, direct)
            if direct:
                if direct_controls is None:
                    direct_controls = r.controls
                elif not np.array_equal(direct_controls, r.controls):
                    raise SystemExit("the threaded solve differs from the serial one")
            print(
                f"| {name} | {solve} | {threads} | {r.status.name} | {r.iterations} | "
                f"{r.noise_updates if direct else '-'} | {r.expected_cost:.6g} | "
                f"{r.projected_gradient:.2g} | {seconds:.2f} |"
            )


if __name__ == "__main__":
    main()
