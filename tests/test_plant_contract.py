"""Contract tests run on every plant of plants.REGISTRY (adding a plant adds it here)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from conftest import random_commands, random_points
from impedance_transfer import _core
from impedance_transfer.plants import ConvergenceWarning, Plant, SolveStatus

N = 200  # random points per plant


def central_diff(f, x: np.ndarray, h: float) -> np.ndarray:
    """d f / d x by central differences; f maps (n,) -> (m,), result (m, n)."""
    cols = []
    for j in range(x.size):
        e = np.zeros_like(x)
        e[j] = h
        cols.append((np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2 * h))
    return np.stack(cols, axis=-1)


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b))))


H = np.finfo(float).eps ** (1 / 3)  # optimal central-difference step ~6e-6


def test_first_derivatives_match_finite_differences(plant: Plant) -> None:
    q, qd, u = random_points(plant, N, seed=1)
    d = plant.torque_derivatives(q, qd, u)
    P, S = plant.P, plant.S
    for n in range(0, N, 7):
        z = np.concatenate([q[n], qd[n], u[n]])

        def tau(z: np.ndarray) -> np.ndarray:
            return np.atleast_1d(plant.torque(z[:P], z[P : 2 * P], z[2 * P :]))

        J = central_diff(tau, z, H)
        assert rel_err(d.dtau_dq[n], J[:, :P]) < 1e-7
        assert rel_err(d.dtau_dqdot[n], J[:, P : 2 * P]) < 1e-7
        assert rel_err(d.dtau_du[n], J[:, 2 * P :]) < 1e-7
        assert d.dtau_du[n].shape == (P, S)


def test_second_derivatives_match_finite_differences(plant: Plant) -> None:
    q, qd, u = random_points(plant, N, seed=2)
    d = plant.torque_derivatives(q, qd, u)
    P = plant.P
    for n in range(0, N, 11):
        z = np.concatenate([q[n], qd[n], u[n]])

        def vec_dtau_dq(z: np.ndarray) -> np.ndarray:
            dd = plant.torque_derivatives(z[None, :P], z[None, P : 2 * P], z[None, 2 * P :])
            return dd.dtau_dq[0].reshape(-1, order="F")

        J = central_diff(vec_dtau_dq, z, H)
        assert rel_err(d.d2tau_dq2[n], J[:, :P]) < 1e-6
        assert rel_err(d.d2tau_dqdqdot[n], J[:, P : 2 * P]) < 1e-6
        assert rel_err(d.d2tau_dqdu[n], J[:, 2 * P :]) < 1e-6


def test_equilibrium_residual_and_status(plant: Plant) -> None:
    u = random_commands(plant, N, seed=3, margin=0.0)
    res = plant.equilibrium(u, full_output=True)
    assert all(s == SolveStatus.converged for s in res.status)
    q0 = np.asarray(res.q0).reshape(N, plant.P)
    tau = np.reshape(plant.torque(q0, np.zeros_like(q0), u), (-1, plant.P))
    assert np.max(np.abs(tau)) < 1e-12
    assert np.all(res.iterations <= 50)


def test_equilibrium_converges_from_poor_starts(plant: Plant) -> None:
    """Safeguarded Newton: far-off initial guesses still reach the same equilibrium."""
    u = random_commands(plant, 40, seed=4)
    q_ref = np.asarray(plant.equilibrium(u)).reshape(40, plant.P)
    rng = np.random.default_rng(5)
    q_init = q_ref + rng.choice([-1, 1], size=q_ref.shape) * rng.uniform(0.3, 0.9, q_ref.shape)
    res = plant.equilibrium(u, q_init=q_init, full_output=True)
    assert all(s == SolveStatus.converged for s in res.status)
    np.testing.assert_allclose(np.asarray(res.q0).reshape(40, plant.P), q_ref, atol=1e-10)


def test_stiffness_positive_over_box(plant: Plant) -> None:
    u = random_commands(plant, N, seed=6, margin=0.0)
    K = np.asarray(plant.impedance(u).K)
    eig = np.linalg.eigvalsh(0.5 * (K + K.transpose(0, 2, 1)))
    assert np.all(eig > 0)


def test_raising_u1_raises_q0(plant: Plant) -> None:
    u = random_commands(plant, N, seed=7)
    J = np.asarray(plant.impedance(u).J_q0)  # (N, P, S)
    assert np.all(J[:, 0, 0] > 0)
    du = np.zeros(plant.S)
    du[0] = 1e-3
    q_a = np.asarray(plant.equilibrium(u)).reshape(N, plant.P)[:, 0]
    q_b = np.asarray(plant.equilibrium(np.minimum(u + du, plant.command_bounds[1]))).reshape(
        N, plant.P
    )[:, 0]
    assert np.all(q_b > q_a)


def test_impedance_jacobians_match_finite_differences(plant: Plant) -> None:
    u = random_commands(plant, 30, seed=8, margin=0.05)
    imp = plant.impedance(u)
    P = plant.P
    for n in range(30):

        def q0_of(v: np.ndarray) -> np.ndarray:
            return np.asarray(plant.impedance(v).q0).reshape(P)

        def veck_of(v: np.ndarray) -> np.ndarray:
            return np.asarray(plant.impedance(v).K).reshape(-1, order="F")

        h = 1e-6
        assert rel_err(imp.J_q0[n], central_diff(q0_of, u[n], h)) < 1e-6
        assert rel_err(imp.J_k[n], central_diff(veck_of, u[n], h)) < 1e-6


def test_state_jacobians_match_finite_differences(plant: Plant) -> None:
    q, qd, u = random_points(plant, 20, seed=9)
    x = np.concatenate([q, qd], axis=1)
    d = plant.impedance_at_state(x, u)
    P = plant.P
    for n in range(20):

        def q0_of(xx: np.ndarray) -> np.ndarray:
            return plant.impedance_at_state(xx, u[n]).q0

        def veck_of(xx: np.ndarray) -> np.ndarray:
            return plant.impedance_at_state(xx, u[n]).K.reshape(-1, order="F")

        def q0_u(v: np.ndarray) -> np.ndarray:
            return plant.impedance_at_state(x[n], v).q0

        assert rel_err(d.P_q0[n], central_diff(q0_of, x[n], 1e-6)) < 1e-6
        assert rel_err(d.P_k[n], central_diff(veck_of, x[n], 1e-6)) < 1e-6
        assert rel_err(d.J_q0[n], central_diff(q0_u, u[n], 1e-6)) < 1e-6
        # K(x, u) is -dtau/dq at the current state.
        K_ref = -plant.torque_derivatives(q[n], qd[n], u[n]).dtau_dq
        np.testing.assert_allclose(d.K[n], K_ref, rtol=1e-14)
        assert d.P_q0[n].shape == (P, 2 * P)


def test_batch_equals_scalar(plant: Plant) -> None:
    q, qd, u = random_points(plant, 12, seed=10)
    tau_b = np.reshape(plant.torque(q, qd, u), (-1, plant.P))
    q0_b = np.asarray(plant.equilibrium(u)).reshape(12, plant.P)
    K_b = np.asarray(plant.impedance(u).K)
    for n in range(12):
        qs = q[n, 0] if plant.P == 1 else q[n]
        qds = qd[n, 0] if plant.P == 1 else qd[n]
        np.testing.assert_array_equal(np.atleast_1d(plant.torque(qs, qds, u[n])), tau_b[n])
        np.testing.assert_array_equal(np.atleast_1d(plant.equilibrium(u[n])), q0_b[n])
        np.testing.assert_array_equal(plant.impedance(u[n]).K, K_b[n])


def test_dynamics_jacobians_match_finite_differences(plant: Plant) -> None:
    q, qd, u = random_points(plant, 10, seed=11)
    servo_options = [False, True] if plant.has_servo else [False]
    for servo in servo_options:
        dyn = plant.dynamics(servo=servo)
        nx = dyn.NX
        rng = np.random.default_rng(12)
        x = np.concatenate([q, qd], axis=1)
        if servo:
            x = np.concatenate(
                [x, u + 0.01 * rng.standard_normal(u.shape), rng.standard_normal(u.shape)], axis=1
            )
        xd, fx, fu = dyn.f_jacobians(x, u)
        np.testing.assert_allclose(xd, dyn.f(x, u), rtol=1e-12, atol=1e-12)
        for n in range(10):
            J = central_diff(
                lambda z, n=n: dyn.f(z[None, :nx], z[None, nx:])[0],
                np.concatenate([x[n], u[n]]),
                1e-6,
            )
            assert rel_err(fx[n], J[:, :nx]) < 1e-6 and rel_err(fu[n], J[:, nx:]) < 1e-6
        for method in (_core.Integrator.euler, _core.Integrator.rk4):
            xn, A, B = dyn.step_jacobians(x, u, 0.01, method)
            np.testing.assert_allclose(xn, dyn.step(x, u, 0.01, method), rtol=1e-12, atol=1e-12)
            for n in range(10):

                def fx_of(xx: np.ndarray, n: int = n) -> np.ndarray:
                    return dyn.step(xx[None], u[n : n + 1], 0.01, method)[0]

                def fu_of(uu: np.ndarray, n: int = n) -> np.ndarray:
                    return dyn.step(x[n : n + 1], uu[None], 0.01, method)[0]

                assert rel_err(A[n], central_diff(fx_of, x[n], 1e-6)) < 1e-6
                assert rel_err(B[n], central_diff(fu_of, u[n], 1e-6)) < 1e-6
        assert fx.shape == (10, nx, nx)


def _coriolis(plant: Plant, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """C(q, qdot) qdot of a two-link arm from its parameters (docs/arm.md), written anew."""
    p = plant.params
    h = p["m2"] * p["L1"] * p["Lg2"] * np.sin(q[:, 1])
    return np.stack([-h * qd[:, 1] * (2 * qd[:, 0] + qd[:, 1]), h * qd[:, 0] ** 2], axis=1)


def test_euler_step_is_eq30(plant: Plant) -> None:
    """x_{t+1} = x_t + dt (qdot, I^-1 (tau - b qdot)) for the plain joint dynamics; for an arm
    M(q)^-1 (tau - B qdot - C(q, qdot) qdot)."""
    q, qd, u = random_points(plant, 5, seed=13)
    x = np.concatenate([q, qd], axis=1)
    tau = np.reshape(plant.torque(q, qd, u), (-1, plant.P))
    rhs = tau - qd @ plant.damping.T
    if plant.has_hand:
        rhs = rhs - _coriolis(plant, q, qd)
        qdd = np.linalg.solve(plant.mass_matrix(q), rhs[..., None])[..., 0]
    else:
        qdd = rhs @ np.linalg.inv(plant.inertia).T
    expect = x + 0.01 * np.concatenate([qd, qdd], axis=1)
    np.testing.assert_allclose(plant.step(x, u, 0.01, "euler"), expect, rtol=1e-13, atol=1e-15)


def test_rk4_converges_at_fourth_order(plant: Plant) -> None:
    x0 = np.zeros(2 * plant.P)
    lo, hi = plant.command_bounds
    u = lo + np.linspace(0.8, 0.3, plant.S) * (hi - lo)  # asymmetric: the joint moves
    # Steps small against the fastest natural period at the start (stiff plants need more).
    K = np.atleast_2d(plant.stiffness(q=x0[: plant.P], u=u))
    M = plant.mass_matrix(x0[: plant.P]) if plant.has_hand else plant.inertia
    omega = np.sqrt(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(M, K)))))
    n0 = max(20, int(np.ceil(0.2 * omega / 0.25)))
    finals = []
    for n in (n0, 2 * n0, 4 * n0):
        finals.append(plant.simulate(x0, np.tile(u, (n, 1)), 0.2 / n)[-1])
    e1 = np.max(np.abs(finals[0] - finals[2]))
    e2 = np.max(np.abs(finals[1] - finals[2]))
    assert e1 / e2 > 10  # fourth order: ratio ~ (2^4 - 1) / (1 - 2^-4) ~ 17


def test_ranges_bracket_dense_samples(plant: Plant) -> None:
    r = plant.ranges()
    # Uniform samples and the box's vertices (in six dimensions uniform samples alone stay far
    # from the corners, where muscle-like plants have their extremes).
    lo, hi = plant.command_bounds
    corners = lo + (hi - lo) * np.array(list(itertools.product((0.0, 1.0), repeat=plant.S)))
    u = np.vstack([random_commands(plant, 500, seed=14, margin=0.0), corners])
    phi = plant.features(u)
    assert np.all(phi >= r.lower - 1e-9) and np.all(phi <= r.upper + 1e-9)
    # the computed extremes are attained (not loose): dense samples come close
    span = r.upper - r.lower
    assert np.all(phi.min(axis=0) - r.lower <= 0.1 * span)
    assert np.all(r.upper - phi.max(axis=0) <= 0.1 * span)
    assert np.all(np.isfinite(r.normalise(phi)))  # degenerate features (span 0) map to 0
    np.testing.assert_allclose(r.normalise(r.lower), 0.0)
    np.testing.assert_allclose(r.denormalise(r.normalise(phi[0])), phi[0])


def test_invalid_inputs_raise(plant: Plant) -> None:
    lo, hi = plant.command_bounds
    with pytest.raises(ValueError, match="u"):
        plant.equilibrium(np.full(plant.S, np.nan))
    with pytest.raises(ValueError, match="outside the admissible"):
        plant.equilibrium(hi + 1.0)
    with pytest.raises(ValueError, match="shape"):
        plant.torque(np.zeros(plant.P), np.zeros(plant.P), np.zeros(plant.S + 1))
    with pytest.raises(ValueError, match="dt"):
        plant.step(np.zeros(2 * plant.P), lo, dt=0.0)
    with pytest.raises(TypeError, match="unknown parameter"):
        type(plant)(not_a_parameter=1.0)
    if plant.has_hand:
        with pytest.raises(ValueError, match="m1"):
            type(plant)(m1=-1.0)
    else:
        with pytest.raises(ValueError, match="inertia"):
            type(plant)(inertia=-1.0)


def test_newton_reports_non_convergence(plant: Plant) -> None:
    s = _core.NewtonSettings()
    s.max_iterations = 0  # no budget: the start is returned with its residual and status
    s.residual_tol = 1e-13
    u = random_commands(plant, 3, seed=15)
    with pytest.warns(ConvergenceWarning):
        res = plant.equilibrium(u, q_init=np.full((3, plant.P), 0.7), settings=s, full_output=True)
    assert all(st != SolveStatus.converged for st in res.status)
    assert np.all(res.iterations == 0)
    assert np.all(res.residual > 0)


def test_tau_ext_is_validated_everywhere(plant: Plant) -> None:
    u = random_commands(plant, 2, seed=16)
    x = np.zeros((2, 2 * plant.P))
    bad = np.full(plant.P, np.nan)
    with pytest.raises(ValueError, match="tau_ext contains a non-finite"):
        plant.equilibrium(u, tau_ext=bad)
    with pytest.raises(ValueError, match="tau_ext contains a non-finite"):
        plant.impedance(u, tau_ext=bad)
    with pytest.raises(ValueError, match="tau_ext contains a non-finite"):
        plant.impedance_at_state(x, u, tau_ext=bad)
    # a load shifts the equilibrium: tau(q0) = -tau_ext
    q0 = np.asarray(plant.equilibrium(u, tau_ext=np.full(plant.P, 0.05))).reshape(2, plant.P)
    tau = np.reshape(plant.torque(q0, np.zeros_like(q0), u), (-1, plant.P))
    np.testing.assert_allclose(tau, -0.05, atol=1e-12)
