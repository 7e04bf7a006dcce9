"""Certificates for the ILQG solver.

- optimum = an independent optimiser (scipy L-BFGS-B, single shooting on the same discretised
  problem, with its own cost evaluation and finite-difference gradients) to 1e-6 relative cost,
  on the hitting task of eq. (33) for the wrist and on the VSA pendulum;
- projected gradient small, box never violated;
- gains L = first-order sensitivity of the optimal controls to the start state (finite
  differences of re-solved problems);
- signal-dependent noise: expected cost vs Monte Carlo of the closed-loop policy, and the
  policy shifts away from noisy commands as theory predicts;
- batch == serial, per-basis values psi, bad inputs.
"""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import HumanWrist, ilqg
from impedance_transfer.plants import Integrator
from scipy.optimize import minimize

DT = 0.01
Q0 = np.deg2rad(-10.0)


# -- independent problem evaluations (numpy / the dynamics bindings, not the solver) --------
def wrist_costs(plant, U: np.ndarray, x0: np.ndarray, w=(0.9970, 0.0025, 0.0005)) -> np.ndarray:
    """Eq. (33) for a batch of command sequences U (B, N, 2) by RK4 rollouts."""
    dyn = plant.dynamics()
    B, N, _ = U.shape
    X = np.tile(x0, (B, 1))
    effort = np.zeros(B)
    for t in range(N):
        tau = dyn.actuator_torque(X, np.ascontiguousarray(U[:, t]))[:, 0]
        effort += DT * tau**2
        X = dyn.step(X, np.ascontiguousarray(U[:, t]), DT, Integrator.rk4)
    q_star = np.deg2rad(30.0)
    return w[0] * (X[:, 0] - q_star) ** 2 - w[1] * X[:, 1] + w[2] * effort


def pendulum_costs(U: np.ndarray, x0=(0.0, 0.0), noise_u=None) -> np.ndarray:
    """The VSA pendulum benchmark cost for U (B, N, 2), written out in numpy (Euler)."""
    B, N, _ = U.shape
    q = np.full(B, float(x0[0]))
    v = np.full(B, float(x0[1]))
    J = np.zeros(B)
    for t in range(N):
        u1, u2 = U[:, t, 0], U[:, t, 1]
        J += (q - 1) ** 2 + 0.1 * v**2 + 0.01 * (u1**2 + u2**2)
        a = -4.905 * np.sin(q) - 0.1 * v + (1 + u2) * (u1 - q)
        q, v = q + DT * v, v + DT * a
    return J + 100 * (q - 1) ** 2 + 10 * v**2


def lbfgsb(costs, N: int, lo: np.ndarray, hi: np.ndarray, u0: np.ndarray, h: float = 1e-6):
    """Single-shooting L-BFGS-B with central finite-difference gradients (batched)."""
    n = N * 2
    E = np.eye(n) * h
    # L-BFGS-B's stopping test is relative to max(|f|, 1): scale the objective to O(100).
    scale = 100.0 / max(1e-6, abs(costs(u0[None])[0]))

    def fun(z):
        Z = np.vstack([z, z + E, z - E]).reshape(-1, N, 2)
        c = costs(Z)
        return c[0], (c[1 : n + 1] - c[n + 1 :]) / (2 * h)

    def scaled(z):
        f, g = fun(z)
        return scale * f, scale * g

    bounds = list(zip(np.tile(lo, N), np.tile(hi, N)))
    r = minimize(
        scaled,
        u0.reshape(-1),
        jac=True,
        method="L-BFGS-B",
        bounds=bounds,
        options={"maxiter": 5000, "maxfun": 20000, "ftol": 1e-15, "gtol": 1e-11},
    )
    return r.fun / scale, r.x.reshape(N, 2), fun


def projected_gradient(fun, U, lo, hi):
    _, g = fun(U.reshape(-1))
    u = U.reshape(-1)
    return np.max(np.abs(u - np.clip(u - g, np.tile(lo, len(u) // 2), np.tile(hi, len(u) // 2))))


@pytest.fixture(scope="module")
def wrist():
    return HumanWrist()


@pytest.fixture(scope="module")
def hitting(wrist):
    return ilqg.solve(wrist, [Q0, 0.0], ilqg.hitting_cost())


# -- optimality certificates --------------------------------------------------------------------
def test_hitting_matches_lbfgsb(wrist, hitting):
    lo, hi = wrist.command_bounds
    x0 = np.array([Q0, 0.0])
    J_ref, _U_ref, fun = lbfgsb(
        lambda U: wrist_costs(wrist, U, x0), 18, lo, hi, np.full((18, 2), 0.5)
    )
    assert hitting.converged
    # Our cost, re-evaluated independently, equals the solver's report and the reference.
    J_ours = wrist_costs(wrist, hitting.controls[None], x0)[0]
    assert J_ours == pytest.approx(hitting.cost, rel=1e-12)
    assert abs(J_ours - J_ref) <= 1e-6 * abs(J_ref)
    assert J_ours <= J_ref + 1e-9 * abs(J_ref)  # never worse than the reference
    assert hitting.projected_gradient < 1e-8
    assert projected_gradient(fun, hitting.controls, lo, hi) < 1e-6


@pytest.mark.parametrize("second_order", [True, False])
def test_pendulum_matches_lbfgsb(second_order):
    N = 40
    model = ilqg.VsaPendulum()
    lo, hi = np.array(model.lower), np.array(model.upper)
    s = ilqg.IlqgSettings(second_order=second_order, max_iterations=500)
    r = ilqg.solve(
        model, [0.0, 0.0], ilqg.pendulum_cost(), horizon=N * DT, u_init=np.zeros(2), settings=s
    )
    assert r.converged
    J_ref, _, fun = lbfgsb(pendulum_costs, N, lo, hi, np.zeros((N, 2)))
    J_ours = pendulum_costs(r.controls[None])[0]
    assert J_ours == pytest.approx(r.cost, rel=1e-12)
    assert abs(J_ours - J_ref) <= 1e-6 * abs(J_ref)
    assert J_ours <= J_ref + 1e-9 * abs(J_ref)
    assert r.projected_gradient < (1e-8 if second_order else 1e-5)
    assert projected_gradient(fun, r.controls, lo, hi) < (1e-6 if second_order else 1e-5)
    # Some bound is active (u2 at its upper limit early on): the box QP is exercised.
    assert np.any(np.isclose(r.controls, hi)) or np.any(np.isclose(r.controls, lo))


def test_pendulum_benchmark_optimum_and_ddp_fewer_iterations():
    model = ilqg.VsaPendulum()
    runs = {
        so: ilqg.solve(
            model,
            [0, 0],
            ilqg.pendulum_cost(),
            horizon=1.0,
            u_init=np.zeros(2),
            settings=ilqg.IlqgSettings(second_order=so, max_iterations=500),
        )
        for so in (True, False)
    }
    assert all(r.converged for r in runs.values())
    assert runs[True].cost == pytest.approx(runs[False].cost, rel=1e-9)
    # The bilinear stiffness term makes the second-order terms matter.
    assert runs[True].iterations * 3 < runs[False].iterations


# -- box, gains ---------------------------------------------------------------------------------
def test_box_never_violated(wrist):
    lo, hi = wrist.command_bounds
    X0 = np.c_[np.deg2rad(np.linspace(-20, 0, 6)), np.zeros(6)]
    for s in (ilqg.IlqgSettings(), ilqg.IlqgSettings(second_order=False, max_iterations=30)):
        for r in ilqg.solve_batch(wrist, X0, ilqg.hitting_cost(), settings=s, threads=2):
            assert np.all(r.controls >= lo) and np.all(r.controls <= hi)
    model = ilqg.VsaPendulum()
    r = ilqg.solve(model, [0, 0], ilqg.pendulum_cost(), horizon=1.0, u_init=np.full(2, 10.0))
    assert np.all(r.controls >= model.lower) and np.all(r.controls <= model.upper)


def _sensitivity(A, B, L, e):
    """Predicted du_t / dx0 . e of the policy u = u_t + L_t dx along the linearisation."""
    dx, out = e.copy(), []
    for t in range(len(L)):
        du = L[t] @ dx
        out.append(du)
        dx = A[t] @ dx + B[t] @ du
    return np.array(out)


@pytest.mark.parametrize("problem", ["pendulum", "wrist"])
def test_gains_are_optimal_control_sensitivities(problem, wrist):
    # Central differences: the truncation error grows as h^2, the error of the
    # re-solves (converged to a 1e-12 projected gradient) as 1/h; 3e-4 balances them.
    h = 3e-4
    if problem == "pendulum":
        model, x0, kw = ilqg.VsaPendulum(), np.array([0.3, 0.0]), {"horizon": 0.5}
        cost = ilqg.pendulum_cost()
        method = "euler"
    else:
        model, x0, kw = wrist, np.array([Q0, 0.0]), {}
        cost = ilqg.hitting_cost()
        method = "rk4"
    s = ilqg.IlqgSettings(gradient_tolerance=1e-12, cost_tolerance=0.0, max_iterations=400)
    r = ilqg.solve(model, x0, cost, settings=s, **kw)
    assert r.status in (ilqg.IlqgStatus.converged, ilqg.IlqgStatus.stalled)
    if problem == "pendulum":
        jac = [_pendulum_jac(x, u) for x, u in zip(r.states[:-1], r.controls)]
        A, B = np.array([j[0] for j in jac]), np.array([j[1] for j in jac])
    else:
        _, A, B = wrist.dynamics().step_jacobians(r.states[:-1], r.controls, DT, Integrator.rk4)
    for i in range(2):
        e = np.eye(2)[i]
        up = ilqg.solve(model, x0 + h * e, cost, settings=s, u_init=r.controls, method=method, **kw)
        um = ilqg.solve(model, x0 - h * e, cost, settings=s, u_init=r.controls, method=method, **kw)
        assert up.status == um.status == ilqg.IlqgStatus.converged, (up.status, um.status)
        fd = (up.controls - um.controls) / (2 * h)
        pred = _sensitivity(A, B, r.gains, e)
        scale = np.max(np.abs(fd)) + 1e-12
        assert np.max(np.abs(fd - pred)) < 1e-4 * scale + 1e-6, (
            i,
            np.max(np.abs(fd - pred)),
            scale,
        )
    # Clamped rows carry no feedback.
    lo, hi = (
        (np.array(model.lower), np.array(model.upper))
        if problem == "pendulum"
        else wrist.command_bounds
    )
    at_bound = np.isclose(r.controls, lo, atol=1e-12) | np.isclose(r.controls, hi, atol=1e-12)
    assert np.all(r.gains[at_bound] == 0.0) or not at_bound.any()


def _pendulum_jac(x, u):
    q, _v = x
    A = np.array([[1, DT], [DT * (-4.905 * np.cos(q) - (1 + u[1])), 1 - DT * 0.1]])
    B = np.array([[0, 0], [DT * (1 + u[1]), DT * (u[0] - q)]])
    return A, B


# -- signal-dependent noise -----------------------------------------------------------------------
def _pendulum_mc(r, noise: ilqg.Noise, n: int, seed: int) -> np.ndarray:
    """Monte Carlo costs of the closed-loop policy with u_noisy = u + (a + m u) eps.

    The policy is u = controls[t] + gains[t] (x - states[t]) with its feedback unclamped,
    the policy whose second-order expected cost the solver reports (docs/noisy-ilqg.md).
    """
    rng = np.random.default_rng(seed)
    add = np.broadcast_to(np.asarray(noise.additive, dtype=float), (2,))
    mul = np.broadcast_to(np.asarray(noise.multiplicative, dtype=float), (2,))
    N = len(r.controls)
    X = np.tile(r.states[0], (n, 1))
    J = np.zeros(n)
    for t in range(N):
        u = r.controls[t] + (X - r.states[t]) @ r.gains[t].T
        u = u + (add + mul * u) * rng.standard_normal((n, 2))
        q, v = X[:, 0], X[:, 1]
        J += (q - 1) ** 2 + 0.1 * v**2 + 0.01 * np.sum(u**2, axis=1)
        a = -4.905 * np.sin(q) - 0.1 * v + (1 + u[:, 1]) * (u[:, 0] - q)
        X = np.c_[q + DT * v, v + DT * a]
    return J + 100 * (X[:, 0] - 1) ** 2 + 10 * X[:, 1] ** 2


@pytest.fixture(scope="module")
def noisy_pendulum():
    model = ilqg.VsaPendulum()
    noise = ilqg.Noise(additive=[0.3, 0.0], multiplicative=[0.0, 0.4])
    kw = {"horizon": 0.5, "u_init": np.zeros(2)}
    clean = ilqg.solve(model, [0, 0], ilqg.pendulum_cost(), **kw)
    noisy = ilqg.solve(model, [0, 0], ilqg.pendulum_cost(), noise=noise, **kw)
    return clean, noisy, noise


def test_noise_expected_cost_matches_monte_carlo(noisy_pendulum):
    clean, noisy, noise = noisy_pendulum
    assert clean.converged and noisy.converged
    assert clean.expected_cost == clean.cost  # zero noise: iLQR
    mc = _pendulum_mc(noisy, noise, 20000, seed=1)
    se = mc.std() / np.sqrt(len(mc))
    noise_term = noisy.expected_cost - noisy.cost
    assert noise_term > 20 * se  # the noise term is resolved by the Monte Carlo
    # Second-order prediction: agreement to a few standard errors plus a small fraction of
    # the noise term (higher-order effects of the nonlinear dynamics).
    assert abs(mc.mean() - noisy.expected_cost) < 4 * se + 0.05 * noise_term


def test_noise_changes_policy_as_theory_predicts(noisy_pendulum):
    clean, noisy, noise = noisy_pendulum
    # Noise with std proportional to u2 penalises stiffness commands (signal-dependent noise,
    # Harris & Wolpert): the noise-aware plan uses less u2 and pays more nominal cost ...
    assert noisy.controls[:, 1].mean() < clean.controls[:, 1].mean() - 0.05
    assert noisy.cost > clean.cost
    # ... and is better under the noise (common random numbers).
    mc_noisy = _pendulum_mc(noisy, noise, 20000, seed=2)
    mc_clean = _pendulum_mc(clean, noise, 20000, seed=2)
    diff = mc_clean - mc_noisy
    assert diff.mean() > 4 * diff.std() / np.sqrt(len(diff))
    # Gains differ: the noise enters Q_uu.
    assert np.max(np.abs(noisy.gains - clean.gains)) > 1e-3


# -- batch, psi, rate ------------------------------------------------------------------------------
def test_batch_identical_to_serial(wrist):
    X0 = np.c_[np.deg2rad(np.linspace(-20, 0, 20)), np.zeros(20)]
    batch = ilqg.solve_batch(wrist, X0, ilqg.hitting_cost(), threads=2)
    for x0, rb in zip(X0[::6], batch[::6]):
        rs = ilqg.solve(wrist, x0, ilqg.hitting_cost())
        np.testing.assert_array_equal(rb.controls, rs.controls)
        np.testing.assert_array_equal(rb.gains, rs.gains)
        assert rb.cost == rs.cost and rb.iterations == rs.iterations


def test_batch_per_row_warm_starts(wrist):
    X0 = np.c_[np.deg2rad([-20.0, -5.0, 0.0]), np.zeros(3)]
    U0 = np.stack([np.full((18, 2), v) for v in (0.2, 0.5, 0.8)])
    batch = ilqg.solve_batch(wrist, X0, ilqg.hitting_cost(), u_init=U0, threads=2)
    for x0, u0, rb in zip(X0, U0, batch):
        rs = ilqg.solve(wrist, x0, ilqg.hitting_cost(), u_init=u0)
        np.testing.assert_array_equal(rb.controls, rs.controls)
    with pytest.raises(ValueError, match="u_init"):
        ilqg.solve_batch(wrist, X0, ilqg.hitting_cost(), u_init=U0[:2])


def test_psi_per_basis(wrist, hitting):
    dyn = wrist.dynamics()
    X, U = hitting.states, hitting.controls
    tau = dyn.actuator_torque(X[:-1], U)[:, 0]
    expect = [(X[-1, 0] - np.deg2rad(30)) ** 2, -X[-1, 1], DT * np.sum(tau**2)]
    np.testing.assert_allclose(hitting.psi, expect, rtol=1e-12)
    assert hitting.cost == pytest.approx(ilqg.hitting_cost().weights @ hitting.psi, rel=1e-12)


def test_command_rate_and_effort_bases(wrist):
    cost = ilqg.Cost(
        (
            ilqg.terminal_position_error(np.deg2rad(20), weight=1.0),
            ilqg.terminal_velocity_squared(weight=1e-3),
            ilqg.command_squared(weight=1e-3),
            ilqg.command_rate_squared(weight=1e-5),
        )
    )
    r = ilqg.solve(wrist, [Q0, 0.0], cost, horizon=0.3)
    assert r.converged
    U, X = r.controls, r.states
    expect = [
        (X[-1, 0] - np.deg2rad(20)) ** 2,
        X[-1, 1] ** 2,
        DT * np.sum(U**2),
        DT * np.sum(((U[1:] - U[:-1]) / DT) ** 2),
    ]
    np.testing.assert_allclose(r.psi, expect, rtol=1e-10)
    # A heavier rate weight gives a smoother command.
    r2 = ilqg.solve(wrist, [Q0, 0.0], cost.with_weights([1.0, 1e-3, 1e-3, 1e-3]), horizon=0.3)
    assert r2.psi[3] < r.psi[3]


def test_every_plant_solves():
    from impedance_transfer.plants import REGISTRY

    for cls in REGISTRY.values() if isinstance(REGISTRY, dict) else REGISTRY:
        plant = cls()
        for servo in (False, True):
            if servo and (not plant.has_servo or plant.has_hand):
                continue  # ILQG with servo lag: the one-joint robots
            NX = 2 * plant.P + (2 * plant.S if servo else 0)
            # Start at rest at the equilibrium of the box centre (motors there too), and move
            # joint 0 by 0.1 rad: a task every plant can do within its model's validity.
            lo, hi = plant.command_bounds
            u_mid = 0.5 * (lo + hi)
            q_mid = np.atleast_1d(plant.equilibrium(u_mid))
            x0 = np.hstack(
                [q_mid, np.zeros(plant.P)] + ([u_mid, np.zeros(plant.S)] if servo else [])
            )
            cost = ilqg.Cost(
                (
                    ilqg.state_error(0, float(q_mid[0]) + 0.1, 1.0, terminal=True),
                    ilqg.command_squared(weight=1e-4),
                )
            )
            r = ilqg.solve(plant, x0, cost, horizon=0.1, servo=servo)
            lo, hi = plant.command_bounds
            assert r.states.shape == (11, NX) and r.gains.shape == (10, plant.S, NX)
            assert np.all(r.controls >= lo) and np.all(r.controls <= hi)
            assert r.status in (ilqg.IlqgStatus.converged, ilqg.IlqgStatus.max_iterations)
            assert (
                r.cost
                < ilqg.solve(
                    plant,
                    x0,
                    cost,
                    horizon=0.1,
                    servo=servo,
                    settings=ilqg.IlqgSettings(max_iterations=0),
                ).cost
            )


# -- bad inputs ---------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "kw, match",
    [
        ({"x0": [np.nan, 0.0]}, "x0"),
        ({"x0": [0.0, 0.0, 0.0]}, "x0"),
        ({"horizon": 0.185}, "horizon"),
        ({"dt": -0.01}, "dt"),
        ({"u_init": np.zeros((5, 2))}, "u_init"),
        ({"cost": ilqg.Cost((ilqg.Basis("no_such_basis"),))}, "basis kind"),
        ({"cost": ilqg.Cost((ilqg.Basis("terminal_squared_error", 7),))}, "index"),
        ({"cost": ilqg.Cost((ilqg.Basis("torque_squared", 0, 0.0, np.inf),))}, "weight"),
        ({"settings": ilqg.IlqgSettings(max_iterations=-1)}, "max_iterations"),
        ({"settings": ilqg.IlqgSettings(mu_factor=0.5)}, "mu_factor"),
        ({"settings": ilqg.IlqgSettings(gauss_newton_mu=-1.0)}, "gauss_newton_mu"),
        ({"settings": ilqg.IlqgSettings(max_extension=0.9)}, "max_extension"),
        ({"noise": ilqg.Noise(additive=np.nan)}, "noise"),
        ({"method": "midpoint"}, "method"),
    ],
)
def test_bad_inputs_raise_value_error(wrist, kw, match):
    args = {"x0": [Q0, 0.0], "cost": ilqg.hitting_cost()}
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        ilqg.solve(wrist, **args)


def test_bad_plant_type_raises_type_error():
    with pytest.raises(TypeError, match="plant"):
        ilqg.solve("wrist", [0, 0], ilqg.hitting_cost())
    with pytest.raises(TypeError, match="cost"):
        ilqg.solve(HumanWrist(), [0, 0], [("torque_squared", 0)])


# -- results as data: pickle, copy, process pools -------------------------------------------
RESULT_FIELDS = (
    "states", "controls", "gains", "feedforward", "noise_weights", "gains_previous_command",
    "psi", "lower", "upper", "status", "converged", "iterations", "cost", "expected_cost", "mu",
    "projected_gradient", "solve_time_s", "dt", "backward_failures", "noise_updates",
    "second_order",
)  # fmt: skip


def _assert_same_result(a, b, same_solve: bool = True) -> None:
    for name in RESULT_FIELDS:
        if name == "solve_time_s" and not same_solve:
            continue
        x, y = getattr(a, name), getattr(b, name)
        if x is None or y is None:
            assert x is None and y is None, name
        else:
            np.testing.assert_array_equal(np.asarray(x), np.asarray(y), err_msg=name)
    for name in ("cost", "mu", "alpha", "expected_reduction", "gradient", "accepted"):
        np.testing.assert_array_equal(getattr(a.history, name), getattr(b.history, name))


def _noisy_hitting(x0):
    return ilqg.solve(HumanWrist(), x0, ilqg.hitting_cost(), noise=ilqg.Noise(multiplicative=0.2))


def test_a_result_pickles_and_copies(wrist):
    import copy
    import pickle

    noisy = _noisy_hitting([Q0, 0.0])
    assert noisy.noise_updates > 0
    rate = ilqg.solve(
        wrist,
        [Q0, 0.0],
        ilqg.Cost((ilqg.terminal_position_error(0.3), ilqg.command_rate_squared(weight=1e-5))),
        horizon=0.1,
        u_previous=[0.5, 0.5],
    )
    assert rate.gains_previous_command is not None
    for r in (noisy, rate):
        for q in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r), copy.copy(r)):
            _assert_same_result(q, r)
            np.testing.assert_array_equal(
                q.policy(2, r.states[2] + 0.01), r.policy(2, r.states[2] + 0.01)
            )


def test_a_result_comes_back_from_a_process_pool():
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=1) as pool:
        (r,) = pool.map(_noisy_hitting, [[Q0, 0.0]])
    _assert_same_result(r, _noisy_hitting([Q0, 0.0]), same_solve=False)  # but its time


def test_a_corrupt_pickled_result_is_refused():
    r = ilqg.solve(HumanWrist(), [Q0, 0.0], ilqg.hitting_cost())
    state = r.__getstate__()
    bad = (state[0][:-1], *state[1:])  # one state row short
    q = ilqg.IlqgResult.__new__(ilqg.IlqgResult)
    with pytest.raises(ValueError, match="shapes do not fit"):
        q.__setstate__(bad)
