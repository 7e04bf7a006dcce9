"""Certificates for ILQG with signal-dependent (control-multiplicative) noise.

The solver's expected cost is Phi(U; W) = J(U) + sum_t W_t . (a + m u_t)^2 with the noise
weights W = W(U) of the nominal, and a solution is a fixed point: U optimal for Phi(.; W(U))
(Todorov & Li 2005). Checked here, each against a computation of its own:

- convergence: status converged with the projected gradient below tolerance, on the wrist
  hitting task and on the VSA pendulum, over a range of noise levels;
- the weights W: 0.5 x the second difference of the closed-loop cost-to-go (the policy the
  solver returns, with the later steps' noise terms) in the command of step t;
- the expected cost vs a Monte Carlo estimate of the closed-loop policy under the noise
  (10^4 rollouts, numpy, within three standard errors);
- optimality: scipy's L-BFGS-B on Phi(.; W) over the open-loop commands, from the
  deterministic optimum, reaches the ILQG value (no lower value within the box).
"""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import HumanWrist, ilqg
from impedance_transfer.plants import Integrator
from scipy.optimize import minimize

DT = 0.01
Q0 = float(np.deg2rad(-10.0))
W_HIT = (0.9970, 0.0025, 0.0005)


# -- the two problems, evaluated in numpy (batch B of command sequences or states) -----------
def pendulum_step(X: np.ndarray, U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(running cost, next state) of the VSA pendulum benchmark, explicit Euler."""
    q, v = X[:, 0], X[:, 1]
    c = (q - 1) ** 2 + 0.1 * v**2 + 0.01 * np.sum(U**2, axis=1)
    a = -4.905 * np.sin(q) - 0.1 * v + (1 + U[:, 1]) * (U[:, 0] - q)
    return c, np.c_[q + DT * v, v + DT * a]


def pendulum_terminal(X: np.ndarray) -> np.ndarray:
    return 100 * (X[:, 0] - 1) ** 2 + 10 * X[:, 1] ** 2


class WristTask:
    """Eq. (33) for the wrist through the dynamics bindings (RK4), not through ILQG."""

    def __init__(self) -> None:
        self.dyn = HumanWrist().dynamics()

    def step(self, X: np.ndarray, U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        U = np.ascontiguousarray(U)
        tau = self.dyn.actuator_torque(np.ascontiguousarray(X), U)[:, 0]
        return W_HIT[2] * DT * tau**2, self.dyn.step(X, U, DT, Integrator.rk4)

    @staticmethod
    def terminal(X: np.ndarray) -> np.ndarray:
        return W_HIT[0] * (X[:, 0] - np.deg2rad(30.0)) ** 2 - W_HIT[1] * X[:, 1]


PENDULUM = (pendulum_step, pendulum_terminal)


def problem(name: str):
    if name == "pendulum":
        return PENDULUM
    task = WristTask()
    return task.step, task.terminal


def solve(name: str, m: float, **kw) -> ilqg.IlqgResult:
    noise = ilqg.Noise(multiplicative=m) if m > 0 else None
    if name == "pendulum":
        kw.setdefault("u_init", np.zeros(2))
        return ilqg.solve(
            ilqg.VsaPendulum(), [0.0, 0.0], ilqg.pendulum_cost(), horizon=0.5, noise=noise, **kw
        )
    return ilqg.solve(HumanWrist(), [Q0, 0.0], ilqg.hitting_cost(), noise=noise, **kw)


def open_loop_costs(name: str, U: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """Deterministic cost J of command sequences U (B, N, 2)."""
    step, terminal = problem(name)
    X = np.tile(x0, (U.shape[0], 1))
    J = np.zeros(U.shape[0])
    for t in range(U.shape[1]):
        c, X = step(X, U[:, t])
        J += c
    return J + terminal(X)


def closed_loop_costs(
    name: str,
    r,
    m: float,
    eps: np.ndarray | None = None,
    t0: int = 0,
    du: np.ndarray | None = None,
    clamp: bool = False,
) -> np.ndarray:
    """Costs of the policy u = controls[t] + gains[t] (x - states[t]) from step t0.

    With ``eps`` (B, N, 2): Monte Carlo under u + m u eps; with ``clamp`` both the policy's
    command and the executed one are clamped to the box. With ``du`` (B, 2): deterministic,
    u_t0 shifted by du, plus the noise terms W_s (m u_s)^2 of the steps s > t0.
    """
    step, terminal = problem(name)
    S, U, L = r.states, r.controls, r.gains
    B = eps.shape[0] if eps is not None else du.shape[0]
    X = np.tile(S[t0], (B, 1))
    J = np.zeros(B)
    for t in range(t0, len(U)):
        u = U[t] + (X - S[t]) @ L[t].T
        if eps is not None:
            if clamp:
                u = np.clip(u, r.lower, r.upper)
            u = u + m * u * eps[:, t]
            if clamp:
                u = np.clip(u, r.lower, r.upper)
        elif t == t0:
            u = u + du
        else:
            J += np.sum(r.noise_weights[t] * (m * u) ** 2, axis=1)
        c, X = step(X, u)
        J += c
    return J + terminal(X)


CASES = [("wrist", m) for m in (0.05, 0.1, 0.2, 0.5, 0.7)] + [
    ("pendulum", m) for m in (0.2, 0.5, 1.0)
]


@pytest.fixture(scope="module")
def solutions():
    return {case: solve(*case) for case in CASES}


@pytest.mark.parametrize("case", CASES, ids=[f"{n}-m{m}" for n, m in CASES])
def test_noisy_ilqg_converges(solutions, case):
    r = solutions[case]
    name, m = case
    assert r.status == ilqg.IlqgStatus.converged, (r.status, r.iterations)
    assert r.projected_gradient <= ilqg.IlqgSettings().gradient_tolerance
    assert r.iterations < 200 and r.noise_updates >= 1
    # The reported expected cost is Phi(U; W) with the reported weights.
    noise_term = float(np.sum(r.noise_weights * (m * r.controls) ** 2))
    assert r.expected_cost == pytest.approx(r.cost + noise_term, rel=1e-12, abs=1e-14)
    assert noise_term > 0


def test_deterministic_solution_unchanged():
    """Without noise the weights stay zero and the expected cost is the cost."""
    for name in ("wrist", "pendulum"):
        r = solve(name, 0.0)
        assert r.converged and r.noise_updates == 0
        assert r.expected_cost == r.cost
        assert not np.any(r.noise_weights)


@pytest.mark.parametrize("case", [("pendulum", 0.5), ("wrist", 0.2)], ids=["pendulum", "wrist"])
def test_noise_weights_are_the_closed_loop_curvature(solutions, case):
    """W_t,k = 0.5 d^2/du_tk^2 of the closed-loop cost-to-go (second differences)."""
    name, m = case
    r = solutions[case]
    h = 1e-4
    for t in range(0, len(r.controls), 5):
        du = np.array([[0, 0], [h, 0], [-h, 0], [0, h], [0, -h]], dtype=float)
        c = closed_loop_costs(name, r, m, t0=t, du=du)
        W_fd = 0.5 * np.array([c[1] + c[2] - 2 * c[0], c[3] + c[4] - 2 * c[0]]) / h**2
        np.testing.assert_allclose(r.noise_weights[t], W_fd, rtol=5e-4, atol=1e-7)


@pytest.mark.parametrize("case", [("pendulum", 0.2), ("wrist", 0.1), ("wrist", 0.2)], ids=str)
def test_expected_cost_matches_monte_carlo(solutions, case):
    """10^4 closed-loop rollouts under u + m u eps: within three standard errors.

    The second-order model holds to Monte Carlo accuracy where the noise is moderate; at
    larger m higher-order terms of the dynamics add cost (docs/noisy-ilqg.md).
    """
    name, m = case
    r = solutions[case]
    eps = np.random.default_rng(7).standard_normal((10_000, len(r.controls), 2))
    mc = closed_loop_costs(name, r, m, eps=eps)
    se = mc.std(ddof=1) / np.sqrt(len(mc))
    assert r.expected_cost - r.cost > 5 * se  # the noise term is resolved
    assert abs(mc.mean() - r.expected_cost) < 3 * se, (mc.mean(), r.expected_cost, se)


def lbfgsb(fun, u0: np.ndarray, lo: np.ndarray, hi: np.ndarray, h: float = 1e-6):
    """L-BFGS-B on fun(U (B, N, 2)) -> (B,) with batched central differences."""
    N = u0.shape[0]
    n = 2 * N
    E = np.eye(n) * h
    scale = 100.0 / max(1e-6, abs(fun(u0[None])[0]))

    def f(z):
        c = fun(np.vstack([z, z + E, z - E]).reshape(-1, N, 2))
        return scale * c[0], scale * (c[1 : n + 1] - c[n + 1 :]) / (2 * h)

    res = minimize(
        f,
        u0.reshape(-1),
        jac=True,
        method="L-BFGS-B",
        bounds=list(zip(np.tile(lo, N), np.tile(hi, N))),
        options={"maxiter": 5000, "maxfun": 20000, "ftol": 1e-15, "gtol": 1e-11},
    )
    return res.fun / scale, res.x.reshape(N, 2)


@pytest.mark.parametrize("case", [("pendulum", 0.5), ("wrist", 0.2)], ids=["pendulum", "wrist"])
def test_independent_optimiser_reaches_the_expected_cost(solutions, case):
    """Phi(.; W) minimised by L-BFGS-B from the deterministic optimum: the ILQG value."""
    name, m = case
    r = solutions[case]
    x0 = r.states[0]
    W = r.noise_weights

    def phi(U):
        return open_loop_costs(name, U, x0) + np.sum(W * (m * U) ** 2, axis=(1, 2))

    assert phi(r.controls[None])[0] == pytest.approx(r.expected_cost, rel=1e-9)
    start = solve(name, 0.0).controls
    lo, hi = r.lower, r.upper
    best, U = lbfgsb(phi, start, lo, hi)
    assert best == pytest.approx(r.expected_cost, rel=1e-6, abs=1e-8)
    np.testing.assert_allclose(U, r.controls, atol=2e-3)


# -- minimise_expected_cost: Phi(U) itself, W's dependence on U included ----------------------
DIRECT_CASES = [("wrist", m) for m in (0.1, 0.2, 0.3)] + [("pendulum", m) for m in (0.2, 1.0)]


def evaluate(name: str, m: float, U: np.ndarray) -> ilqg.IlqgResult:
    """Phi(U), W(U) and the policy at the commands U: the solver's evaluation, no iteration."""
    return solve(name, m, u_init=U, settings=ilqg.IlqgSettings(max_iterations=0))


def phi_of(name: str, m: float, U: np.ndarray) -> float:
    """Phi(U) = J(U) + sum W(U) (m u)^2."""
    return evaluate(name, m, U).expected_cost


@pytest.fixture(scope="module")
def direct_solutions():
    s = ilqg.IlqgSettings(minimise_expected_cost=True)
    return {case: solve(*case, settings=s) for case in DIRECT_CASES}


@pytest.mark.parametrize("case", DIRECT_CASES, ids=[f"{n}-m{m}" for n, m in DIRECT_CASES])
def test_minimised_expected_cost_converges_below_the_fixed_point(solutions, direct_solutions, case):
    r = direct_solutions[case]
    name, m = case
    assert r.status == ilqg.IlqgStatus.converged, (r.status, r.iterations)
    assert r.iterations <= ilqg.IlqgSettings().max_iterations
    # Stationary for Phi: its projected gradient, the differenced term through W included.
    assert r.projected_gradient <= ilqg.IlqgSettings().gradient_tolerance
    # The reported expected cost is Phi at the solution, with that solution's weights.
    assert r.expected_cost == pytest.approx(phi_of(name, m, r.controls), rel=1e-12)
    fixed = solutions[case] if case in solutions else solve(*case)
    assert r.expected_cost < fixed.expected_cost


@pytest.mark.parametrize("case", [("wrist", 0.2), ("pendulum", 1.0)], ids=["wrist", "pendulum"])
def test_minimised_expected_cost_does_not_depend_on_threads(direct_solutions, case):
    """The gradient's perturbations shared out among threads: the same solve, bit for bit."""
    r = direct_solutions[case]
    for threads in (2, 3):
        again = solve(
            *case, settings=ilqg.IlqgSettings(minimise_expected_cost=True), threads=threads
        )
        np.testing.assert_array_equal(again.controls, r.controls)
        np.testing.assert_array_equal(again.gains, r.gains)
        assert again.expected_cost == r.expected_cost
        assert (again.iterations, again.noise_updates) == (r.iterations, r.noise_updates)


def test_minimised_expected_cost_is_off_by_default():
    assert ilqg.IlqgSettings().minimise_expected_cost is False
    r = solve("wrist", 0.2)
    again = solve("wrist", 0.2, settings=ilqg.IlqgSettings(minimise_expected_cost=False))
    np.testing.assert_array_equal(r.controls, again.controls)
    assert r.iterations == again.iterations


@pytest.mark.parametrize("case", [("wrist", 0.2), ("pendulum", 1.0)], ids=["wrist", "pendulum"])
def test_independent_optimiser_reaches_the_minimised_expected_cost(direct_solutions, case):
    """L-BFGS-B on Phi(U), each value the solver's evaluation at U, from the fixed point."""
    name, m = case
    r = direct_solutions[case]
    N = len(r.controls)
    start = solve(name, m).controls

    def phi(U):
        return np.array([phi_of(name, m, u) for u in U])

    best, U = lbfgsb(phi, start, r.lower, r.upper)
    assert best == pytest.approx(r.expected_cost, rel=1e-7, abs=1e-10)
    np.testing.assert_allclose(U, r.controls, atol=2e-3)
    assert U.shape == (N, 2)


@pytest.mark.parametrize("case", [("wrist", 0.2), ("pendulum", 1.0)], ids=["wrist", "pendulum"])
def test_minimised_expected_cost_policy_is_better_under_the_noise(
    solutions, direct_solutions, case
):
    """Both policies under the same 10^4 noise draws: the direct one costs less (paired)."""
    name, m = case
    fixed = solutions[case]
    r = direct_solutions[case]
    eps = np.random.default_rng(11).standard_normal((10_000, len(r.controls), 2))
    d = closed_loop_costs(name, r, m, eps=eps) - closed_loop_costs(name, fixed, m, eps=eps)
    assert d.mean() < -3 * d.std(ddof=1) / np.sqrt(d.size), (d.mean(), d.std())


@pytest.mark.parametrize("case", [("wrist", 0.1), ("pendulum", 0.2)], ids=["wrist", "pendulum"])
def test_minimised_expected_cost_matches_monte_carlo(direct_solutions, case):
    name, m = case
    r = direct_solutions[case]
    eps = np.random.default_rng(7).standard_normal((10_000, len(r.controls), 2))
    mc = closed_loop_costs(name, r, m, eps=eps)
    se = mc.std(ddof=1) / np.sqrt(len(mc))
    assert abs(mc.mean() - r.expected_cost) < 3 * se, (mc.mean(), r.expected_cost, se)


def test_minimised_expected_cost_bounds_its_work():
    """The differenced gradient is quadratic in the horizon: N x NU is bounded."""
    s = ilqg.IlqgSettings(minimise_expected_cost=True)
    with pytest.raises(ValueError, match=r"minimise_expected_cost.*1000.*501 x 2"):
        ilqg.solve(
            ilqg.VsaPendulum(), [0.0, 0.0], ilqg.pendulum_cost(), horizon=5.01,
            noise=ilqg.Noise(multiplicative=0.2), settings=s,
        )  # fmt: skip
    # Without noise the setting does nothing, and long horizons stay allowed.
    r = ilqg.solve(ilqg.VsaPendulum(), [0.0, 0.0], ilqg.pendulum_cost(), horizon=5.01, settings=s)
    assert r.converged
