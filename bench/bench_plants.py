"""Python-side plant benchmark: the bindings against plain NumPy/SciPy in the same process.

    python bench/bench_plants.py [--json] [--n 2000]

For each 1-DOF plant, times (median of repeats, microseconds per call or per batch row):
  derivatives  bindings torque_derivatives (exact AD)  vs NumPy central differences of the
               vectorised reference torque (tests/reference_models.py)
  equilibrium  bindings batch Newton                    vs scipy.optimize.newton (vectorised,
               finite-difference slope)
  stiffness    bindings batch K at q                    vs NumPy central difference
and the Python per-call overhead of a single-point call. Prints a table, or JSON with --json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import newton

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from impedance_transfer.plants import REGISTRY
from reference_models import TORQUE


def timeit(f, repeats: int = 15) -> float:
    f()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def bench(name: str, n: int) -> list[dict]:
    plant = REGISTRY[name]()
    ref = TORQUE[name]
    p = plant.params
    rng = np.random.default_rng(0)
    lo, hi = plant.command_bounds
    u = lo + (0.05 + 0.9 * rng.random((n, 2))) * (hi - lo)
    q0 = plant.equilibrium(u)
    q = q0 + rng.uniform(-0.3, 0.3, n)
    qd = np.zeros(n)
    h = 6e-6
    rows = []

    def fd_derivs() -> np.ndarray:
        out = [(ref(q + h, qd, u, p) - ref(q - h, qd, u, p)) / (2 * h)]
        out.append((ref(q, qd + h, u, p) - ref(q, qd - h, u, p)) / (2 * h))
        for k in range(2):
            e = np.zeros(2)
            e[k] = h
            out.append((ref(q, qd, u + e, p) - ref(q, qd, u - e, p)) / (2 * h))
            e2 = e * (1e-4 / h)
            dqa = (ref(q + 1e-4, qd, u + e2, p) - ref(q - 1e-4, qd, u + e2, p)) / 2e-4
            dqb = (ref(q + 1e-4, qd, u - e2, p) - ref(q - 1e-4, qd, u - e2, p)) / 2e-4
            out.append((dqa - dqb) / 2e-4)
        return np.stack(out)

    qc, qdc = q[:, None].copy(), qd[:, None].copy()
    ours = timeit(lambda: plant.core.torque_derivatives(qc, qdc, u))
    base = timeit(fd_derivs)
    rows.append(
        {
            "plant": name,
            "what": "torque + derivatives",
            "ours_us": ours / n * 1e6,
            "baseline": "NumPy central differences",
            "base_us": base / n * 1e6,
        }
    )

    def scipy_eq() -> np.ndarray:
        return newton(lambda x: ref(x, qd, u, p), np.zeros(n), tol=1e-13, maxiter=50)

    ours = timeit(lambda: plant.core.equilibrium(u))
    base = timeit(scipy_eq)
    rows.append(
        {
            "plant": name,
            "what": "equilibrium (Newton)",
            "ours_us": ours / n * 1e6,
            "baseline": "scipy.optimize.newton",
            "base_us": base / n * 1e6,
        }
    )

    ours = timeit(lambda: plant.stiffness(q, u))
    base = timeit(lambda: -(ref(q + h, qd, u, p) - ref(q - h, qd, u, p)) / (2 * h))
    rows.append(
        {
            "plant": name,
            "what": "stiffness K at q",
            "ours_us": ours / n * 1e6,
            "baseline": "NumPy central difference",
            "base_us": base / n * 1e6,
        }
    )

    u1 = u[0].copy()
    single = timeit(lambda: plant.equilibrium(u1), repeats=2000 // 10)
    raw = timeit(lambda: plant.core.equilibrium(u1[None]), repeats=200)
    rows.append(
        {
            "plant": name,
            "what": "single-point call overhead",
            "ours_us": raw * 1e6,
            "baseline": "Python wrapper plants.equilibrium",
            "base_us": single * 1e6,
        }
    )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--n", type=int, default=2000, help="batch rows")
    args = ap.parse_args()
    rows = []
    for name in ("ideal_vsa", "maccepa", "edinburgh_sea", "human_wrist"):
        rows += bench(name, args.n)
    for r in rows:
        r["speedup"] = r["base_us"] / r["ours_us"]
    if args.json:
        print(json.dumps({"benchmark": "plants-python", "n": args.n, "results": rows}, indent=1))
        return
    print(
        f"{'plant':<15}{'computation':<28}{'ours [us]':>11}{'base [us]':>11}  {'baseline':<34}{'ratio':>8}"
    )
    for r in rows:
        print(
            f"{r['plant']:<15}{r['what']:<28}{r['ours_us']:>11.3f}{r['base_us']:>11.3f}  "
            f"{r['baseline']:<34}{r['speedup']:>7.1f}x"
        )


if __name__ == "__main__":
    main()
