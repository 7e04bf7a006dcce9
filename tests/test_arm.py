"""Two-link arms (docs/arm.md): the human arm against its closed forms and published values,
rigid-body dynamics, endpoint stiffness and ellipse metrics, task-space ILQG certified by an
independent optimiser, the tracker on five features, and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from impedance_transfer import arm, endpoint, ilqg
from impedance_transfer.plants import REGISTRY, HumanArm
from impedance_transfer.tracker import Tracker, TrackerSettings
from scipy.optimize import minimize

ARMS = {n: c for n, c in REGISTRY.items() if c.has_hand}
DEG = math.pi / 180


def test_registry_has_the_arms() -> None:
    assert set(ARMS) == {"human_arm", "maccepa_arm", "qbmove_arm", "coupled_vsa_arm"}
    for cls in ARMS.values():
        assert cls.P == 2 and len(cls.feature_names) == 5


def test_human_arm_published_stiffness_and_rest_posture() -> None:
    h = HumanArm()
    imp0 = h.impedance(np.zeros(6))
    np.testing.assert_allclose(imp0.q0, [45 * DEG, 70 * DEG], atol=1e-12)
    np.testing.assert_allclose(imp0.K, [[3.866, 1.589], [1.589, 3.000]], atol=6e-4)
    np.testing.assert_allclose(h.impedance(np.ones(6)).K, [[11.60, 4.77], [4.77, 9.00]], atol=6e-3)
    rng = np.random.default_rng(0)
    U = rng.uniform(0, 1, (20, 6))
    imp = h.impedance(U)
    np.testing.assert_allclose(imp.q0, h.closed_form_equilibrium(U), atol=1e-12)
    np.testing.assert_allclose(imp.K, h.closed_form_stiffness(U), atol=1e-10)


def test_endpoint_ellipse_matches_published_values() -> None:
    h = HumanArm()
    x0, K_x, q0 = h.endpoint_impedance(np.zeros(6))
    np.testing.assert_allclose(x0, h.hand(q0))
    e = endpoint.ellipse(K_x)
    assert e.major == pytest.approx(80.5, abs=0.5)
    assert e.minor == pytest.approx(15.7, abs=0.2)
    assert e.orientation_deg == pytest.approx(84.0, abs=1.5)
    assert e.area == pytest.approx(math.pi * e.major * e.minor)


def test_affine_invariant_distance_properties() -> None:
    A = np.array([[300.0, 40.0], [40.0, 120.0]])
    B = np.array([[200.0, -10.0], [-10.0, 250.0]])
    assert endpoint.affine_invariant_distance(A, A) == pytest.approx(0.0, abs=1e-12)
    d = endpoint.affine_invariant_distance(A, B)
    assert d == pytest.approx(endpoint.affine_invariant_distance(B, A))
    R = np.array([[0.6, -0.8], [0.8, 0.6]]) * 3.0  # invariance under K -> G K G'
    assert endpoint.affine_invariant_distance(R @ A @ R.T, R @ B @ R.T) == pytest.approx(d)
    with pytest.raises(ValueError, match="positive definite"):
        endpoint.ellipse([[1.0, 0.0], [0.0, -1.0]])


def test_mass_matrix_and_kinematics() -> None:
    h = HumanArm()
    rng = np.random.default_rng(1)
    Q = rng.uniform(-3, 3, (50, 2))
    M = h.mass_matrix(Q)
    assert M.shape == (50, 2, 2)
    np.testing.assert_array_equal(M, np.swapaxes(M, 1, 2))
    assert np.all(np.linalg.eigvalsh(M) > 0)
    eps = 1e-6
    J = h.hand_jacobian(Q[0])
    for j in range(2):
        dq = np.eye(2)[j] * eps
        np.testing.assert_allclose(
            (h.hand(Q[0] + dq) - h.hand(Q[0] - dq)) / (2 * eps), J[:, j], atol=1e-8
        )
    q = arm.inverse_kinematics(h, [0.1, 0.45])
    np.testing.assert_allclose(h.hand(q), [0.1, 0.45], atol=1e-12)


def test_endpoint_stiffness_bad_input() -> None:
    h = HumanArm()
    with pytest.raises(ValueError, match="singular"):
        h.endpoint_stiffness([0.3, 0.0], np.eye(2))
    with pytest.raises(ValueError, match="K_q"):
        h.endpoint_stiffness([0.3, 1.0], np.eye(3))
    with pytest.raises(ValueError, match="u"):
        h.impedance(np.zeros(5))
    with pytest.raises(ValueError, match="non-finite"):
        h.impedance([0.1, 0.2, np.nan, 0.1, 0.1, 0.1])
    with pytest.raises(NotImplementedError, match="mass_matrix"):
        _ = h.inertia
    with pytest.raises(ValueError, match="out of reach"):
        arm.inverse_kinematics(h, [1.0, 0.0])


def test_ilqg_with_servo_lag_on_an_arm_is_a_clear_error() -> None:
    h, x0, cost = _reach_problem()
    robot = ARMS["maccepa_arm"]()
    with pytest.raises(ValueError, match="servo"):
        ilqg.solve(robot, np.zeros(12), cost, horizon=0.1, servo=True)


def test_divergent_field_pushes_away_from_the_line() -> None:
    f = arm.divergent_field(300.0, [0.0, 0.3], [0.0, 0.5])
    np.testing.assert_allclose(f.force([0.01, 0.4], [0.0, 0.0]), [3.0, 0.0])
    np.testing.assert_allclose(f.force([0.0, 0.45], [0.0, 0.0]), [0.0, 0.0])
    h = HumanArm()
    dyn = h.dynamics(force_field=f)
    q = arm.inverse_kinematics(h, [0.01, 0.4])
    u = np.zeros(6)
    free = h.dynamics().f(np.r_[q, 0, 0], u)
    pushed = dyn.f(np.r_[q, 0, 0], u)
    # The field's joint acceleration is M^-1 J' F.
    expected = np.linalg.solve(h.mass_matrix(q), h.hand_jacobian(q).T @ f.force(h.hand(q), [0, 0]))
    np.testing.assert_allclose(pushed[2:] - free[2:], expected, rtol=1e-10)
    with pytest.raises(ValueError, match="has no hand"):
        REGISTRY["maccepa"]().dynamics(force_field=f)


def _reach_problem() -> tuple[HumanArm, np.ndarray, ilqg.Cost]:
    h = HumanArm()
    q_start = arm.inverse_kinematics(h, [0.0, 0.30])
    cost = arm.field_reaching_cost([0.0, 0.30], [0.0, 0.45], weights=(1000.0, 1.0, 50.0, 1e-3))
    return h, np.r_[q_start, 0.0, 0.0], cost


def test_ilqg_reaches_in_task_space_and_matches_an_independent_optimiser() -> None:
    h, x0, cost = _reach_problem()
    T, dt = 0.3, 0.01
    res = ilqg.solve(h, x0, cost, horizon=T, dt=dt, settings=ilqg.IlqgSettings(max_iterations=300))
    assert res.converged, res.status
    dyn = h.dynamics()
    hand_T = dyn.hand_position(res.states[-1])
    np.testing.assert_allclose(hand_T, [0.0, 0.45], atol=5e-3)

    # Independent optimiser: L-BFGS-B on the same discrete cost over the open-loop commands.
    N = res.controls.shape[0]
    lo, hi = h.command_bounds

    def total(flat: np.ndarray) -> float:
        U = flat.reshape(N, 6)
        X = dyn.rollout(x0, U, dt)
        xh = dyn.hand_position(X)
        tau = dyn.actuator_torque(X[:-1], U)
        c = 1000.0 * float(np.sum((xh[-1] - [0.0, 0.45]) ** 2))
        c += 1.0 * float(np.sum(X[-1, 2:] ** 2))
        c += 50.0 * dt * float(np.sum(xh[:-1, 0] ** 2))
        c += 1e-3 * dt * float(np.sum(tau**2))
        return c

    assert total(res.controls.ravel()) == pytest.approx(res.cost, rel=1e-9)
    u0 = np.full(N * 6, 0.5)
    opt = minimize(
        total,
        u0,
        method="L-BFGS-B",
        bounds=[(lo[0], hi[0])] * (N * 6),
        options={"maxiter": 3000, "maxfun": 200000},
    )
    assert res.cost <= opt.fun * (1 + 1e-6) + 1e-9


@pytest.mark.parametrize("name", ["coupled_vsa_arm", "maccepa_arm", "qbmove_arm"])
def test_tracker_on_five_features(name: str) -> None:
    robot = ARMS[name]()
    lo, hi = robot.command_bounds
    u_true = lo + 0.4 * (hi - lo)
    phi = robot.features(u_true)
    tr = Tracker(robot, TrackerSettings())
    u = lo + 0.5 * (hi - lo)
    for _ in range(1000):  # error decays as exp(-kappa_p dt) per step
        u, _info = tr.step(u, phi)
    np.testing.assert_allclose(robot.features(u), phi, atol=1e-6)


def test_diagonal_arm_reports_the_off_diagonal_residual() -> None:
    human = HumanArm()
    phi = human.features(np.full(6, 0.5))  # K_01 > 0 from the bi-articular pair
    assert phi[3] > 1.0
    robot = ARMS["maccepa_arm"]()
    # Track q0 first, then the diagonal stiffness; the off-diagonal cannot be realised.
    settings = TrackerSettings(low_priority=["K_01"])
    tr = Tracker(robot, settings)
    lo, hi = robot.command_bounds
    u = lo + 0.5 * (hi - lo)
    for _ in range(1000):
        u, _info = tr.step(u, phi)
    got = robot.features(u)
    np.testing.assert_allclose(got[[0, 1, 2, 4]], phi[[0, 1, 2, 4]], atol=1e-4)
    assert got[3] == pytest.approx(0.0, abs=1e-9)
    assert abs(got[3] - phi[3]) > 1.0
