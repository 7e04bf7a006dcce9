"""The second-order expected cost minimised directly, against the fixed point.

ILQG with signal-dependent noise returns by default a fixed point: U optimal for Phi(.; W) with
the noise weights frozen at W = W(U) (docs/noisy-ilqg.md). With
``IlqgSettings(minimise_expected_cost=True)`` it goes on to minimise the expected cost with the
weights' own dependence on U, Phi(U) = J(U) + sum_t W_t(U) . (a + m u_t)^2. For each noise level
this tool solves both ways, minimises Phi(U) independently with scipy's L-BFGS-B over the
open-loop commands from the fixed point (central differences of Phi, each value from the solver
with ``max_iterations=0``, which evaluates Phi and the policy at the given commands), and rolls
out the fixed point's and the solver's direct policy under the same 10^4 noise draws, so that the
difference of their Monte Carlo costs is paired.

Then, for the converged wrist solves, what each solution does: the activation integrals, the
co-contraction, the strike's onset and the terminal state.

Usage: PYTHONPATH=python python tools/noisy_ilqg_direct.py  (prints Markdown to stdout)
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np
from impedance_transfer import ilqg
from scipy.optimize import minimize

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from test_ilqg_noise import closed_loop_costs, evaluate, solve  # noqa: E402

LEVELS = {"wrist": (0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 1.0), "pendulum": (0.2, 0.5, 1.0)}
H = 1e-6  # central-difference step in the commands


def minimise_phi(name: str, m: float, start: ilqg.IlqgResult):
    """scipy's L-BFGS-B on Phi(U) from ``start``; central differences, one-sided at a bound."""
    N = len(start.controls)
    lo, hi = np.tile(start.lower, N), np.tile(start.upper, N)

    def phi(z: np.ndarray) -> float:
        return evaluate(name, m, z.reshape(N, 2)).expected_cost

    def f(z: np.ndarray):
        f0 = phi(z)
        g = np.empty_like(z)
        for i in range(z.size):
            e = np.zeros_like(z)
            e[i] = H
            up = phi(z + e) if z[i] + H <= hi[i] else None
            down = phi(z - e) if z[i] - H >= lo[i] else None
            if up is not None and down is not None:
                g[i] = (up - down) / (2 * H)
            else:
                g[i] = (up - f0) / H if up is not None else (f0 - down) / H
        return f0, g

    res = minimize(
        f, start.controls.reshape(-1), jac=True, method="L-BFGS-B", bounds=list(zip(lo, hi)),
        options={"maxiter": 3000, "maxfun": 6000, "ftol": 1e-15, "gtol": 1e-10},
    )  # fmt: skip
    _, g = f(res.x)
    pg = float(np.max(np.abs(res.x - np.clip(res.x - g, lo, hi))))
    return evaluate(name, m, res.x.reshape(N, 2)), res, pg


def main() -> None:
    warnings.simplefilter("ignore", RuntimeWarning)  # diverging rollouts at large m
    direct_settings = ilqg.IlqgSettings(minimise_expected_cost=True)
    print(
        "| task | m | fixed point: Phi | minimise_expected_cost: status | iterations | "
        "gradients | Phi | J | projected gradient | time [ms] | scipy L-BFGS-B: Phi | "
        "its projected gradient | MC fixed point | MC direct | paired difference ± SE |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    strategy: list[tuple[float, ilqg.IlqgResult, ilqg.IlqgResult]] = []
    for name, levels in LEVELS.items():
        for m in levels:
            fixed = solve(name, m)
            direct = solve(name, m, settings=direct_settings)
            scipy_min, res, pg = minimise_phi(name, m, fixed)
            eps = np.random.default_rng(7).standard_normal((10_000, len(fixed.controls), 2))
            a = closed_loop_costs(name, fixed, m, eps=eps)
            b = closed_loop_costs(name, direct, m, eps=eps)
            d = b - a
            diverged = not np.all(np.isfinite(d)) or max(np.abs(a).max(), np.abs(b).max()) > 1e6
            diff = (
                "n/a (rollouts diverge)"
                if diverged
                else f"{d.mean():.3g} ± {d.std(ddof=1) / np.sqrt(d.size):.2g}"
            )
            print(
                f"| {name} | {m:g} | {fixed.expected_cost:.6f} | {direct.status.name} | "
                f"{direct.iterations} | {direct.noise_updates} | {direct.expected_cost:.6f} | "
                f"{direct.cost:.5f} | {direct.projected_gradient:.1e} | "
                f"{direct.solve_time_s * 1e3:.0f} | {scipy_min.expected_cost:.6f} | {pg:.1e} | "
                f"{a.mean():.5g} | {b.mean():.5g} | {diff} |"
            )
            if name == "wrist" and direct.status == ilqg.IlqgStatus.converged:
                strategy.append((m, fixed, direct))
    print()
    print(
        "| m | solution | J | integral u1 [s] | integral u2 [s] | co-contraction integral "
        "min(u1, u2) [s] | u1 > 0.5 from [s] | q(T) [deg] | qdot(T) [rad/s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for m, *solutions in strategy:
        for label, r in zip(("fixed point", "direct"), solutions):
            U, dt = r.controls, r.dt
            onset = int(np.argmax(U[:, 0] > 0.5)) * dt
            print(
                f"| {m:g} | {label} | {r.cost:.5f} | {U[:, 0].sum() * dt:.4f} | "
                f"{U[:, 1].sum() * dt:.4f} | {np.minimum(U[:, 0], U[:, 1]).sum() * dt:.4f} | "
                f"{onset:.2f} | {np.rad2deg(r.states[-1, 0]):.2f} | {r.states[-1, 1]:.2f} |"
            )


if __name__ == "__main__":
    main()
