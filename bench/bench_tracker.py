"""Python-side benchmark of the eq. (18) tracker, against the same equation in NumPy.

    python bench/bench_tracker.py [--json] [--steps N] [--plants maccepa,edinburgh_sea]

For each robot, in one process: the bound single-step call (``Tracker.step`` with Python
input checks, the raw ``core.step`` returning an info object, and ``core.step_status``), the
batch call ``core.track`` (whole trajectory in C++, GIL released), and a NumPy baseline of the
same eq. (18): features from the bound impedance, J by central finite differences of those
features, ``numpy.linalg.pinv``, box clamp. Figures are medians over repeats, with ratios to
the NumPy baseline; the Python per-step call overhead is the bound step minus the batch time
per step.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from impedance_transfer import plants
from impedance_transfer.tracker import Tracker

ROBOTS = {
    "maccepa": plants.Maccepa,
    "edinburgh_sea": plants.EdinburghSEA,
    "ideal_vsa": plants.IdealVSA,
}


def reference(ranges, T, dt):
    t = np.arange(T) * dt
    lo, hi = ranges.lower, ranges.upper
    f = np.arange(lo.size)
    return 0.5 * (lo + hi) + 0.4 * (hi - lo) * np.sin(2 * np.pi * (0.5 + 0.37 * f) * t[:, None] + f)


def numpy_step(robot, lo_r, w_r, lo, hi, u, target, kappa, dt, h=1e-6):
    """Eq. (18) in NumPy: finite-difference J of the bound features, np.linalg.pinv."""
    S = u.size
    U = np.vstack([u, u + h * np.eye(S), u - h * np.eye(S)])
    U = np.clip(U, lo, hi)
    imp = robot.core.impedance(U, None, None, plants._core.NewtonSettings())
    phi = np.concatenate([imp.q0, imp.K.reshape(U.shape[0], -1)[:, :1]], axis=1)
    phi_n = (phi - lo_r) / w_r
    J = (phi_n[1 : S + 1] - phi_n[S + 1 :]).T / (U[1 : S + 1] - U[S + 1 :]).diagonal()
    e = (target - phi[0]) / w_r
    return np.clip(u + dt * kappa * (np.linalg.pinv(J) @ e), lo, hi)


def timed(fn, repeats):
    best = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best.append(time.perf_counter() - t0)
    return float(np.median(best)), float(np.min(best)), float(np.max(best))


def bench_robot(name, steps, repeats):
    robot = ROBOTS[name]()
    tr = Tracker(robot)
    ranges = robot.ranges()
    lo, hi = robot.command_bounds
    u0 = 0.5 * (lo + hi)
    dt, kappa = tr.settings.dt, tr.settings.kappa_p
    targets = reference(ranges, steps, dt)
    n_single = min(steps, 20000)
    n_numpy = min(steps, 3000)
    out = {"plant": name, "steps": steps}

    def run_batch():
        tr.core.track(targets, u0, False, False, None, 25.0, plants.Integrator.rk4)

    med, mn, mx = timed(run_batch, repeats)
    out["batch_ns_per_step"] = {
        "median": 1e9 * med / steps,
        "min": 1e9 * mn / steps,
        "max": 1e9 * mx / steps,
    }
    out["batch_steps_per_s"] = steps / med

    def loop(call, n):
        def f():
            u = u0
            for i in range(n):
                u = call(u, targets[i])[0]

        return f

    for key, call in [
        ("Tracker.step", tr.step),
        ("core.step", tr.core.step),
        ("core.step_status", tr.core.step_status),
    ]:
        tr.reset(u0)
        med, mn, mx = timed(loop(call, n_single), repeats)
        out[key + "_ns"] = {
            "median": 1e9 * med / n_single,
            "min": 1e9 * mn / n_single,
            "max": 1e9 * mx / n_single,
        }

    lo_r, w_r = (
        ranges.lower,
        np.where(ranges.upper - ranges.lower > 1e-12, ranges.upper - ranges.lower, 1.0),
    )

    def run_numpy():
        u = u0
        for i in range(n_numpy):
            u = numpy_step(robot, lo_r, w_r, lo, hi, u, targets[i], kappa, dt)

    med, mn, mx = timed(run_numpy, repeats)
    out["numpy_ns_per_step"] = {
        "median": 1e9 * med / n_numpy,
        "min": 1e9 * mn / n_numpy,
        "max": 1e9 * mx / n_numpy,
    }
    base = out["numpy_ns_per_step"]["median"]
    out["ratio_numpy_over_batch"] = base / out["batch_ns_per_step"]["median"]
    for key in ("Tracker.step", "core.step", "core.step_status"):
        out[f"ratio_numpy_over_{key}"] = base / out[key + "_ns"]["median"]
        out[f"overhead_{key}_ns"] = out[key + "_ns"]["median"] - out["batch_ns_per_step"]["median"]
    # Agreement of the two implementations over a short horizon (same equation).
    res = tr.track(targets[:n_numpy], u0)
    u = u0
    for i in range(n_numpy):
        u = numpy_step(robot, lo_r, w_r, lo, hi, u, targets[i], kappa, dt)
    out["numpy_vs_cpp_final_command_diff"] = float(np.max(np.abs(u - res.u_next)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--steps", type=int, default=200000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--plants", default="maccepa,edinburgh_sea,ideal_vsa")
    a = ap.parse_args()
    if a.steps < 1000:
        ap.error(f"--steps must be >= 1000, got {a.steps}")
    rows = [bench_robot(n, a.steps, a.repeats) for n in a.plants.split(",")]
    if a.json:
        print(json.dumps({"bench": "bench_tracker.py", "rows": rows}, indent=1))
        return
    print(
        "eq. (18) tracker from Python [ns per step, median of repeats]; baseline NumPy "
        "(FD Jacobian + pinv) in the same process"
    )
    hdr = (
        "plant",
        "batch",
        "steps/s",
        "step_status",
        "core.step",
        "Tracker.step",
        "numpy",
        "numpy/batch",
        "numpy/step",
        "overhead",
    )
    print("{:<14} {:>8} {:>10} {:>11} {:>10} {:>12} {:>9} {:>11} {:>10} {:>9}".format(*hdr))
    for r in rows:
        print(
            f"{r['plant']:<14} {r['batch_ns_per_step']['median']:8.0f} "
            f"{r['batch_steps_per_s']:10.3g} {r['core.step_status_ns']['median']:11.0f} "
            f"{r['core.step_ns']['median']:10.0f} {r['Tracker.step_ns']['median']:12.0f} "
            f"{r['numpy_ns_per_step']['median']:9.0f} {r['ratio_numpy_over_batch']:10.0f}x "
            f"{r['ratio_numpy_over_core.step']:9.1f}x {r['overhead_core.step_ns']:9.0f}"
        )
    print(
        "overhead = core.step - batch per step; numpy vs C++ final command differs by "
        + ", ".join(f"{r['numpy_vs_cpp_final_command_diff']:.1e}" for r in rows)
    )


if __name__ == "__main__":
    main()
