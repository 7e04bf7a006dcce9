"""Transfer routes (transfer.py) and the eq. (33) scoring."""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import EdinburghSEA, HumanWrist, Maccepa
from impedance_transfer.calibration import calibrated_robots
from impedance_transfer.transfer import (
    HittingTask,
    direct_transfer,
    hitting_cost,
    hitting_values,
    map_commands,
    trajectory_from_commands,
)

TASK = HittingTask()


def test_task_validation():
    assert TASK.steps == 18
    with pytest.raises(ValueError, match="horizon"):
        HittingTask(horizon=0.0)
    with pytest.raises(ValueError, match="whole number of steps"):
        HittingTask(horizon=0.185)
    with pytest.raises(ValueError, match="dt"):
        HittingTask(dt=-0.01)
    with pytest.raises(ValueError, match="weights"):
        HittingTask(weights=(1.0, 0.0))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="method"):
        HittingTask(method="rk45")


def test_hitting_values_match_an_independent_loop():
    """psi = ((q_N - q*)^2, -qdot_N, dt sum_{t<N} tau(x_t, u_t)^2) on an RK4 rollout."""
    w = HumanWrist()
    rng = np.random.default_rng(3)
    U = rng.uniform(0, 1, (TASK.steps, 2))
    x0 = np.array([-0.2, 0.0])
    X = w.simulate(x0, U, TASK.dt, "rk4")
    # independent RK4 of eq. (30) with the plant's torque
    x = x0.copy()
    I, b = 4.5e-3, 5e-3
    effort = 0.0
    for t in range(TASK.steps):
        def f(s, u=U[t]):
            return np.array([s[1], (w.torque(s[0], s[1], u) - b * s[1]) / I])
        effort += TASK.dt * w.torque(x[0], x[1], U[t]) ** 2
        k1 = f(x)
        k2 = f(x + 0.5 * TASK.dt * k1)
        k3 = f(x + 0.5 * TASK.dt * k2)
        k4 = f(x + TASK.dt * k3)
        x = x + TASK.dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(X[-1], x, rtol=1e-10)
    psi = hitting_values(w, X, U, TASK)
    np.testing.assert_allclose(psi, [(x[0] - np.deg2rad(30)) ** 2, -x[1], effort], rtol=1e-10)
    assert hitting_cost(psi, TASK.weights) == pytest.approx(np.dot(psi, TASK.weights))
    with pytest.raises(ValueError, match="disagree"):
        hitting_values(w, X[:-1], U, TASK)
    with pytest.raises(ValueError, match="steps"):
        hitting_values(w, X[:10], U[:9], TASK)


def test_map_commands_box_to_box():
    w, sea = HumanWrist(), EdinburghSEA()
    np.testing.assert_allclose(map_commands(w, sea, [[0, 0], [1, 1], [0.25, 0.5]]),
                               [[0, 0], [np.pi, np.pi], [np.pi / 4, np.pi / 2]])


def test_direct_route_trajectory_is_consistent():
    w = HumanWrist()
    robots, _ = calibrated_robots()
    sea = robots["edinburgh_sea"]
    U_e = np.tile([0.8, 0.1], (TASK.steps, 1))
    x0 = np.array([-0.1, 0.0])
    tr = direct_transfer(w, sea, U_e, x0, TASK, "edinburgh_sea")
    np.testing.assert_allclose(tr.controls, map_commands(w, sea, U_e))
    np.testing.assert_allclose(tr.states, sea.simulate(x0, tr.controls, TASK.dt))
    assert tr.psi == pytest.approx(hitting_values(sea, tr.states, tr.controls, TASK))
    assert tr.cost == pytest.approx(float(np.dot(tr.psi, TASK.weights)))
    np.testing.assert_allclose(tr.k, sea.stiffness(u=tr.controls))
    assert tr.q0.shape == tr.k.shape == tr.torque.shape == (TASK.steps,)
    with pytest.raises(ValueError, match="controls must have shape"):
        trajectory_from_commands(sea, x0, tr.controls[:5], TASK, "direct", "sea")
    with pytest.raises(ValueError, match="outside the admissible command box"):
        trajectory_from_commands(Maccepa(), x0, tr.controls + 10, TASK, "direct", "m")


# -- routes that need ILQG and the tracker ----------------------------------------------------


@pytest.fixture(scope="module")
def expert_solution():
    pytest.importorskip("impedance_transfer.ilqg", reason="needs the ILQG module (issue: ILQG)")
    from impedance_transfer.transfer import solve_hitting

    X0 = np.array([[np.deg2rad(-10.0), 0.0], [np.deg2rad(-20.0), 0.0]])
    return X0, solve_hitting(HumanWrist(), X0, TASK.weights, TASK)


def _reached(tr, tol_deg=3.0):
    return abs(np.rad2deg(tr.states[-1, 0] - TASK.q_target)) < tol_deg


def test_expert_reaches_target(expert_solution):
    _, sol = expert_solution
    assert sol["ok"].all()
    assert np.all(np.abs(np.rad2deg(sol["states"][:, -1, 0] - TASK.q_target)) < 1.0)
    assert np.all(sol["states"][:, -1, 1] > 5.0)  # it hits: positive impact velocity


def test_direct_route_reaches_target_on_the_sea(expert_solution):
    X0, sol = expert_solution
    sea = calibrated_robots()[0]["edinburgh_sea"]
    trs = [direct_transfer(HumanWrist(), sea, sol["controls"][i], X0[i], TASK, "sea")
           for i in range(len(X0))]
    assert any(_reached(t) for t in trs)


@pytest.mark.parametrize("robot", ["edinburgh_sea", "maccepa"])
def test_feature_route_reaches_target(expert_solution, robot):
    pytest.importorskip("impedance_transfer.tracker", reason="needs the tracker module")
    from impedance_transfer.transfer import feature_transfer

    X0, sol = expert_solution
    r = calibrated_robots()[0][robot]
    trs = [feature_transfer(HumanWrist(), r, sol["controls"][i], X0[i], TASK, robot)
           for i in range(len(X0))]
    assert any(_reached(t) for t in trs)
    # the tracked features follow the mapped expert features
    assert all(t.info["tracking_error_rms"] < 0.1 for t in trs)  # normalised units; box limits


@pytest.mark.parametrize("robot", ["edinburgh_sea", "maccepa"])
def test_inverse_optimal_route_reaches_target_and_beats_expert_commands(expert_solution, robot):
    from impedance_transfer.transfer import inverse_optimal_transfer

    X0, sol = expert_solution
    r = calibrated_robots()[0][robot]
    trs = inverse_optimal_transfer(r, X0, TASK.weights, TASK, robot)
    assert all(t.ok for t in trs)
    assert all(_reached(t, 1.0) for t in trs)
    # ILQG optimum on the robot is no worse than the direct-mapped expert commands
    if robot == "edinburgh_sea":
        for i, t in enumerate(trs):
            d = direct_transfer(HumanWrist(), r, sol["controls"][i], X0[i], TASK, robot)
            assert t.cost <= d.cost + 1e-9
