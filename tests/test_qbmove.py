"""The qbmove-style joint (docs/models.md): tau = 2 k cosh(a d) sinh(a (r - q)), u = (r, d).

Its closed forms, q0 = r and K = 2 a k cosh(a d), against the Newton solve and the stiffness from
the exact AD derivatives, over random admissible commands; its stiffness range
[2 a k, 2 a k cosh(a d_max)] against ``ranges()``.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import random_commands
from impedance_transfer.plants import Plant, QbMove

N = 200  # random commands per check
PARAMS = [{}, {"a": 6.0, "k": 0.01, "r_max": 1.2, "d_max": 0.8}]  # the defaults, and others


@pytest.fixture(params=PARAMS, ids=["defaults", "other"])
def qbmove(request: pytest.FixtureRequest) -> Plant:
    return QbMove(**request.param)


def coefficients(plant: Plant) -> tuple[float, float, float, float]:
    p = plant.params
    return p["a"], p["k"], p["r_max"], p["d_max"]


def test_torque_is_the_qbmove_law(qbmove: Plant) -> None:
    a, k, _, _ = coefficients(qbmove)
    u = random_commands(qbmove, N, seed=30, margin=0.0)
    rng = np.random.default_rng(31)
    q = u[:, :1] + rng.uniform(-0.3, 0.3, (N, 1))
    qdot = np.zeros((N, 1))
    r, d = u[:, 0], u[:, 1]
    expect = 2 * k * np.cosh(a * d) * np.sinh(a * (r - q[:, 0]))
    tau = np.reshape(qbmove.torque(q, qdot, u), N)
    np.testing.assert_allclose(tau, expect, rtol=1e-12, atol=1e-15)


def test_closed_form_equilibrium_is_r_and_the_newton_solution(qbmove: Plant) -> None:
    u = random_commands(qbmove, N, seed=32, margin=0.0)
    q0_cf = np.asarray(qbmove.closed_form_equilibrium(u))
    np.testing.assert_array_equal(q0_cf, u[:, 0])
    q0_newton = np.asarray(qbmove.equilibrium(u)).reshape(N)
    np.testing.assert_allclose(q0_newton, q0_cf, rtol=0, atol=1e-12)
    tau = np.reshape(qbmove.torque(q0_cf[:, None], np.zeros((N, 1)), u), N)
    assert np.max(np.abs(tau)) < 1e-15  # sinh(0) = 0: r is the equilibrium exactly


def test_closed_form_stiffness_is_the_ad_stiffness(qbmove: Plant) -> None:
    a, k, _, _ = coefficients(qbmove)
    u = random_commands(qbmove, N, seed=33, margin=0.0)
    K_cf = np.asarray(qbmove.closed_form_stiffness(u))
    np.testing.assert_allclose(K_cf, 2 * a * k * np.cosh(a * u[:, 1]), rtol=1e-13)
    q0 = np.asarray(qbmove.equilibrium(u)).reshape(N, 1)
    K_ad = -qbmove.torque_derivatives(q0, np.zeros((N, 1)), u).dtau_dq[:, 0, 0]
    np.testing.assert_allclose(K_ad, K_cf, rtol=1e-12)
    np.testing.assert_allclose(qbmove.impedance(u).K[:, 0, 0], K_cf, rtol=1e-12)


def test_single_command_gives_floats(qbmove: Plant) -> None:
    a, k, _, _ = coefficients(qbmove)
    u = np.array([0.25, 0.4])
    assert qbmove.closed_form_equilibrium(u) == pytest.approx(0.25, abs=1e-15)
    assert qbmove.closed_form_stiffness(u) == pytest.approx(2 * a * k * np.cosh(a * 0.4), rel=1e-13)


def test_stiffness_range_is_set_by_the_pretension(qbmove: Plant) -> None:
    """K is monotonic in d alone: [2 a k, 2 a k cosh(a d_max)] over the box d in [0, d_max]."""
    a, k, r_max, d_max = coefficients(qbmove)
    lo, hi = qbmove.command_bounds
    np.testing.assert_allclose([lo[1], hi[1]], [0.0, d_max])
    r = qbmove.ranges()
    np.testing.assert_allclose(
        [r.k_min[0], r.k_max[0]], [2 * a * k, 2 * a * k * np.cosh(a * d_max)], rtol=1e-9
    )
    np.testing.assert_allclose([r.q0_min[0], r.q0_max[0]], [-r_max, r_max], rtol=1e-9)
    K = np.asarray(qbmove.closed_form_stiffness(random_commands(qbmove, N, seed=34, margin=0.0)))
    assert np.all(K >= r.k_min[0] * (1 - 1e-12)) and np.all(K <= r.k_max[0] * (1 + 1e-12))
