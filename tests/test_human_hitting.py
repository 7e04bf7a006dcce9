"""Sec. IV-C pipeline: ILQG forward solves certified by single shooting, synthetic
demonstrations, MWAL + transfer to the SEA.

The ILQG-vs-shooting tests solve exactly the problems the study solves (the wrist over 0.2 s;
the Edinburgh SEA with servo lag over 0.5 s) with the test-side shooting solver
(tests/hitting_shooting.py: adjoint gradient, L-BFGS-B, its own cost evaluation).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hitting_shooting import ShootingSettings, hitting_objective, solve_hitting
from hitting_shooting import hitting_psi as shooting_psi
from impedance_transfer.forward import solve_hitting_batch
from impedance_transfer.hitting import hitting_psi
from impedance_transfer.plants import EdinburghSEA, HumanWrist, integrator

Q_T = math.radians(34.0)
W = np.array([0.997, 0.0025, 0.0005])


@pytest.mark.parametrize("servo", [False, True])
def test_shooting_gradient_matches_finite_differences(servo):
    plant = HumanWrist.full_muscle_model() if not servo else EdinburghSEA.hardware()
    dyn = plant.dynamics(servo=servo)
    x0 = np.zeros(dyn.NX)
    N = 10
    f = hitting_objective(plant, dyn, x0, W, Q_T, 0.02, N, servo, integrator("rk4"))
    lo, hi = plant.command_bounds
    z = (lo + np.random.default_rng(0).uniform(0.2, 0.8, (N, 2)) * (hi - lo)).ravel()
    _, g = f(z)
    h = 1e-6 * float(np.max(hi))
    fd = np.array([(f(z + h * e)[0] - f(z - h * e)[0]) / (2 * h) for e in np.eye(z.size)])
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-7 * np.abs(fd).max())


def test_shooting_solution_is_a_box_kkt_point():
    r = solve_hitting(HumanWrist.full_muscle_model(), [0.0, 0.0], W, Q_T, 0.2, 0.01)
    assert r.projected_gradient < 1e-4
    assert abs(math.degrees(r.states[-1, 0]) - 34.0) < 1.0  # hits the ball
    assert r.states[-1, 1] > 5.0  # fast


@pytest.mark.parametrize("robot", [False, True])
def test_ilqg_agrees_with_shooting(robot):
    """ILQG (library) vs single shooting (test side) on the study's two problems."""
    if robot:
        plant, servo, T, dt = EdinburghSEA.hardware(), True, 0.5, 0.025
        X0 = np.array([[0.0, 0, 0, 0, 0, 0], [np.radians(-20), 0, 0, np.radians(40), 0, 0]])
    else:
        plant, servo, T, dt = HumanWrist.full_muscle_model(), False, 0.2, 0.01
        X0 = np.array([[0.0, 0.0], [np.radians(-20), 0.0]])
    a = solve_hitting_batch(plant, X0, W, Q_T, T, dt, servo=servo)
    assert np.all(a.ok), a.status
    for j, x0 in enumerate(X0):
        b = solve_hitting(plant, x0, W, Q_T, T, dt, servo=servo,
                          settings=ShootingSettings(starts=2))
        # ILQG's own psi equals the test-side evaluation of its trajectory
        psi_own = shooting_psi(plant, a.states[j], a.controls[j], dt, Q_T, servo)
        np.testing.assert_allclose(a.psi[j], psi_own, rtol=1e-9, atol=1e-12)
        # independent optimisers on the same discrete problem: ILQG no worse than shooting
        # from its own starts (up to 1e-4 relative) ...
        assert a.cost[j] <= b.cost + 1e-4 * abs(b.cost), (j, a.cost[j], b.cost)
        # ... and a local optimum: shooting started at ILQG's commands cannot improve on it
        c = solve_hitting(plant, x0, W, Q_T, T, dt, servo=servo, u_init=a.controls[j],
                          settings=ShootingSettings(starts=0))
        assert c.cost >= a.cost[j] - 1e-6 * abs(a.cost[j]), (j, a.cost[j], c.cost)


def test_forward_psi_matches_library_hitting_psi():
    plant = HumanWrist.full_muscle_model()
    a = solve_hitting_batch(plant, [[0.0, 0.0], [-0.3, 0.0]], W, Q_T, 0.2, 0.01)
    for x, u, p in zip(a.states, a.controls, a.psi):
        np.testing.assert_allclose(hitting_psi(plant, x, u, 0.01, Q_T), p, rtol=1e-9, atol=1e-12)
    # per-row weights are solved per distinct weight vector, in input order
    W2 = np.array([W, [0.99, 0.008, 0.002]])
    b = solve_hitting_batch(plant, [[0.0, 0.0], [0.0, 0.0]], W2, Q_T, 0.2, 0.01)
    np.testing.assert_allclose(b.psi[0], a.psi[0], rtol=1e-9)
    assert b.psi[1, 1] < b.psi[0, 1]  # more speed weight: faster (psi_2 = -qdot(T))
    with pytest.raises(ValueError, match="weights must be"):
        solve_hitting_batch(plant, [[0.0, 0.0]], [1.0, 0.0], Q_T, 0.2, 0.01)
    with pytest.raises(ValueError, match="u_init must have shape"):
        solve_hitting_batch(plant, [[0.0, 0.0]], W, Q_T, 0.2, 0.01, u_init=np.zeros((20, 2)))




