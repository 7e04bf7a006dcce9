"""The convergence table of docs/noisy-ilqg.md: noisy ILQG on the wrist hitting task and the
VSA pendulum for multiplicative noise m, with a Monte Carlo estimate of each solution's
closed-loop policy under the same noise (10^4 rollouts, seeded), and of the same policy with
its command and the executed command clamped to the box.

Usage: PYTHONPATH=python python tools/noisy_ilqg_table.py  (prints Markdown to stdout)
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from test_ilqg_noise import closed_loop_costs, solve  # noqa: E402

LEVELS = {"wrist": (0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 1.0), "pendulum": (0.0, 0.2, 0.5, 1.0)}


def main() -> None:
    warnings.simplefilter("ignore", RuntimeWarning)  # diverging rollouts at large m
    print(
        "| task | m | status | iterations | outer updates | cost J | expected cost | "
        "Monte Carlo ± SE | (MC - expected) / SE | MC clamped to the box ± SE |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    strategy = []
    for name, levels in LEVELS.items():
        for m in levels:
            r = solve(name, m)
            eps = np.random.default_rng(7).standard_normal((10_000, len(r.controls), 2))
            mc = closed_loop_costs(name, r, m, eps=eps)
            se = mc.std(ddof=1) / np.sqrt(len(mc))
            z = f"{(mc.mean() - r.expected_cost) / se:+.1f}" if m > 0 and np.isfinite(se) else "n/a"
            mcc = closed_loop_costs(name, r, m, eps=eps, clamp=True)
            sec = mcc.std(ddof=1) / np.sqrt(len(mcc))
            print(
                f"| {name} | {m:g} | {r.status.name} | {r.iterations} | {r.noise_updates} | "
                f"{r.cost:.5f} | {r.expected_cost:.5f} | {mc.mean():.5g} ± {se:.3g} | {z} | "
                f"{mcc.mean():.5g} ± {sec:.3g} |"
            )
            if name == "wrist":
                U = r.controls
                onset = int(np.argmax(U[:, 0] > 0.5)) if np.any(U[:, 0] > 0.5) else -1
                strategy.append(
                    (
                        m,
                        r.status.name,
                        U[:, 0].sum() * r.dt,
                        U[:, 1].sum() * r.dt,
                        float(np.minimum(U[:, 0], U[:, 1]).sum() * r.dt),
                        onset * r.dt,
                        float(np.rad2deg(r.states[-1, 0])),
                        float(r.states[-1, 1]),
                    )
                )
    print()
    print(
        "| m | status | integral u1 [s] | integral u2 [s] | co-contraction integral "
        "min(u1, u2) [s] | u1 > 0.5 from [s] | q(T) [deg] | qdot(T) [rad/s] |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for row in strategy:
        m, st, a1, a2, cc, on, qT, vT = row
        print(f"| {m:g} | {st} | {a1:.4f} | {a2:.4f} | {cc:.4f} | {on:.2f} | {qT:.2f} | {vT:.2f} |")


if __name__ == "__main__":
    main()
