"""The arm study's noise-free field reach against general box-constrained optimisers
(docs/ilqg-modes.md, "The arm study's field reach").

    PYTHONPATH=python python tools/field_reach_solvers.py [--newton-iterations K] [--trace]

The six-muscle arm, ``FieldReachingTask()`` at its defaults without noise, the first start of
``start_states(..., default_rng(0), 1)``, every solver from the box midpoint. The problem is
the single-shooting objective J(U) over the N x S commands with the library's adjoint gradient
(``open_loop.cost_and_gradient``), solved by

- ``ilqg.solve`` at its defaults (DDP by the rule), at most 3000 iterations;
- scipy's L-BFGS-B (Byrd, Lu, Nocedal & Zhu 1995) with 10 and 50 correction pairs;
- projected Newton on the whole trajectory (Bertsekas 1982): the exact Hessian of J by central
  differences of the adjoint gradient, the epsilon-active set held, Levenberg-Marquardt damping
  on the free block and a projected Armijo search.

Prints a Markdown table: iterations, gradient evaluations, J relative to DDP's and seconds.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable

import numpy as np
from impedance_transfer import HumanArm, ilqg, open_loop
from impedance_transfer.studies.arm.tasks import FieldReachingTask
from scipy.optimize import minimize


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--newton-iterations", type=int, default=300)
    ap.add_argument("--trace", action="store_true", help="print each Newton iteration to stderr")
    args = ap.parse_args()
    task, plant = FieldReachingTask(), HumanArm()
    X0 = task.start_states(plant, np.random.default_rng(0), 1)
    cost, field = task.cost(), task.force_field()
    N, S = task.steps, plant.S
    lo, hi = (np.tile(np.asarray(b, dtype=float), N) for b in plant.command_bounds)
    calls = [0]

    def objective(u: np.ndarray) -> tuple[float, np.ndarray]:
        calls[0] += 1
        phi, g, _ = open_loop.cost_and_gradient(
            plant,
            X0[0],
            u.reshape(N, S),
            cost,
            task.horizon,
            task.dt,
            force_field=field,
            method=task.method,
        )
        return phi, g.ravel()

    rows = []
    t0 = time.perf_counter()
    ddp = task.solve(
        plant,
        X0,
        np.asarray(cost.weights),
        settings=ilqg.IlqgSettings(max_iterations=3000),
        noise=0.0,
        threads=1,
    )[0]
    j_ddp = ddp.cost
    rows.append(("ilqg.solve, default (DDP)", ddp.iterations, "-", j_ddp, time.perf_counter() - t0))

    mid = 0.5 * (lo + hi)
    for m in (10, 50):
        calls[0] = 0
        t0 = time.perf_counter()
        res = minimize(
            objective,
            mid,
            jac=True,
            method="L-BFGS-B",
            bounds=list(zip(lo, hi)),
            options={"maxiter": 5000, "maxfun": 20000, "ftol": 1e-15, "gtol": 1e-10, "maxcor": m},
        )
        rows.append((f"L-BFGS-B, m = {m}", res.nit, calls[0], res.fun, time.perf_counter() - t0))

    calls[0] = 0
    t0 = time.perf_counter()
    it, J = projected_newton(objective, mid, lo, hi, args.newton_iterations, args.trace)
    rows.append(("projected Newton, exact Hessian", it, calls[0], J, time.perf_counter() - t0))

    print("| solver | iterations | gradients | J / J_DDP - 1 | time [s] |")
    print("|---|---|---|---|---|")
    for name, its, grads, J, sec in rows:
        print(f"| {name} | {its} | {grads} | {J / j_ddp - 1:.1e} | {sec:.1f} |")


def projected_newton(
    objective: Callable[[np.ndarray], tuple[float, np.ndarray]],
    u: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    iterations: int,
    trace: bool = False,
    h: float = 1e-6,
) -> tuple[int, float]:
    """Bertsekas' projected Newton with Levenberg-Marquardt damping lam on the free block;
    returns (iterations, J). Converged: projected gradient below 1e-9. ``trace`` prints J,
    the number of free commands and the free block's extreme eigenvalues per iteration."""
    lam = 1e-6
    J, g = objective(u)
    for it in range(iterations):
        pg = float(np.max(np.abs(u - np.clip(u - g, lo, hi))))
        if pg < 1e-9:
            return it, J
        H = np.empty((u.size, u.size))
        for i in range(u.size):  # central differences, one-sided at a bound
            a, b = u.copy(), u.copy()
            a[i] = min(u[i] + h, hi[i])
            b[i] = max(u[i] - h, lo[i])
            H[:, i] = (objective(a)[1] - objective(b)[1]) / (a[i] - b[i])
        H = 0.5 * (H + H.T)
        eps = min(1e-3, pg)  # the epsilon-active set: at a bound, pushed outward
        free = ~(((u <= lo + eps) & (g > 0)) | ((u >= hi - eps) & (g < 0)))
        Hf = H[np.ix_(free, free)]
        if trace:
            ev = np.linalg.eigvalsh(Hf)
            print(
                f"{it} J {J:.10g} free {free.sum()} eig [{ev[0]:.2e}, {ev[-1]:.2e}]",
                file=sys.stderr,
            )
        while np.linalg.eigvalsh(Hf + lam * np.eye(Hf.shape[0]))[0] <= 0:
            lam = max(10 * lam, 1e-8)
        d = np.zeros_like(u)
        d[free] = -np.linalg.solve(Hf + lam * np.eye(Hf.shape[0]), g[free])
        step = 1.0
        for _ in range(30):
            un = np.clip(u + step * d, lo, hi)
            Jn, gn = objective(un)
            if Jn <= J + 1e-4 * g @ (un - u):
                break
            step *= 0.5
        else:
            lam *= 10
            continue
        u, J, g = un, Jn, gn
        lam = max(lam / 3, 1e-12) if step == 1.0 else 3 * lam
    return iterations, J


if __name__ == "__main__":
    main()
