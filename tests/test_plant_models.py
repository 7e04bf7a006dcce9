"""Plant-specific closed forms and construction errors (docs/models.md)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import random_commands
from impedance_transfer.plants import EdinburghSEA, HumanWrist, IdealVSA, IdealVSA2, Maccepa


def test_wrist_newton_matches_closed_form_eq31() -> None:
    w = HumanWrist()
    u = random_commands(w, 300, seed=20, margin=0.0)
    np.testing.assert_allclose(w.equilibrium(u), w.closed_form_equilibrium(u), rtol=0, atol=1e-12)
    K = w.impedance(u).K[:, 0, 0]
    np.testing.assert_allclose(K, w.closed_form_stiffness(u), rtol=1e-13)


def test_wrist_closed_forms_models_md() -> None:
    """k = a^2 (2 k0 + g_k (u1 + u2)), q0 = g_r (K1 u1 - K2 u2) / (a (K1 + K2))."""
    w = HumanWrist()
    a, k0, gk, gr = 0.025, 121.62, 1459.44, 0.05
    u = random_commands(w, 50, seed=21, margin=0.0)
    K1, K2 = k0 + gk * u[:, 0], k0 + gk * u[:, 1]
    np.testing.assert_allclose(w.stiffness(u=u), a**2 * (2 * k0 + gk * u.sum(1)), rtol=1e-13)
    np.testing.assert_allclose(
        w.equilibrium(u), gr * (K1 * u[:, 0] - K2 * u[:, 1]) / (a * (K1 + K2)), atol=1e-12
    )
    r = w.ranges()
    np.testing.assert_allclose([r.k_min[0], r.k_max[0]], [0.152025, 1.976325], rtol=1e-9)
    np.testing.assert_allclose([r.q0_min[0], r.q0_max[0]], [-1.857142857, 1.857142857], rtol=1e-9)


def test_wrist_muscle_damping_enters_torque() -> None:
    w = HumanWrist.full_muscle_model()
    u = np.array([0.4, 0.6])
    # B_m = diag(b0 + g_b u), tension damping -B_m A qdot, tau = A' T -> -(A' B_m A) qdot
    b_eff = 0.025**2 * (2 * 54.1 + 108.1 * u.sum())
    tau0 = w.torque(0.1, 0.0, u)
    np.testing.assert_allclose(w.torque(0.1, 2.0, u) - tau0, -2.0 * b_eff, rtol=1e-12)
    assert HumanWrist().torque(0.1, 2.0, u) == HumanWrist().torque(0.1, 0.0, u)


def test_maccepa_closed_forms() -> None:
    m = Maccepa()
    u = random_commands(m, 100, seed=22)
    np.testing.assert_allclose(m.equilibrium(u), u[:, 0], atol=1e-14)
    k_cf = 3186.8 * 0.03 * 0.125 * 0.01 * u[:, 1] / (0.125 - 0.03)
    np.testing.assert_allclose(m.stiffness(u=u), k_cf, rtol=1e-12)
    # stiffness is linear in u2 at equilibrium (Sec. IV-B)
    J = m.impedance(u).J_k[:, 0, :]
    np.testing.assert_allclose(J[:, 1], k_cf / u[:, 1], rtol=1e-10)
    np.testing.assert_allclose(J[:, 0], 0.0, atol=1e-10)
    assert abs(m.ranges().k_max[0] - 1.976) < 1e-3


def test_ideal_vsa_is_eq6() -> None:
    v = IdealVSA()
    assert v.torque(0.2, 0.0, [0.5, 1.5]) == pytest.approx(1.5 * (0.5 - 0.2))
    assert v.stiffness(0.3, [0.5, 1.5]) == pytest.approx(1.5)
    v2 = IdealVSA2()
    imp = v2.impedance([0.1, -0.2, 0.5, 0.9])
    np.testing.assert_allclose(imp.q0, [0.1, -0.2])
    np.testing.assert_allclose(imp.K, np.diag([0.5, 0.9]))


def test_edinburgh_sea_symmetry_and_ranges() -> None:
    e = EdinburghSEA()
    # mirror symmetry: swapping the motors mirrors the equilibrium
    u = random_commands(e, 50, seed=23)
    np.testing.assert_allclose(e.equilibrium(u), -e.equilibrium(u[:, ::-1]), atol=1e-12)
    np.testing.assert_allclose(e.stiffness(u=u), e.stiffness(u=u[:, ::-1]), rtol=1e-12)
    r = e.ranges()
    assert r.q0_max[0] == pytest.approx(
        1.0, abs=0.02
    )  # the docs/models.md fit targets q0 = +-1 rad
    hw = EdinburghSEA.hardware()
    rh = hw.ranges()
    # docs/models.md hardware: q0 about +-47.5 deg; k within about [0.58, 0.97] N m/rad
    assert np.rad2deg(rh.q0_max[0]) == pytest.approx(47.5, abs=5.0)
    assert 0.4 < rh.k_min[0] < rh.k_max[0] < 1.2


@pytest.mark.parametrize(
    "cls, kwargs, match",
    [
        (Maccepa, {"C": 0.02}, "C > B"),
        (Maccepa, {"kappa": 0.0}, "kappa"),
        (Maccepa, {"u2_max": -1.0}, "empty command box"),
        (Maccepa, {"B": float("nan")}, "B must be finite"),
        (EdinburghSEA, {"kappa": -3.0}, "kappa"),
        (EdinburghSEA, {"L": 0.0}, "L"),
        (EdinburghSEA, {"u_min": 1.0, "u_max": 1.0}, "empty command box"),
        (HumanWrist, {"k0": -1.0}, "k0"),
        (HumanWrist, {"u_max": 0.0}, "empty command box"),
        (HumanWrist, {"inertia": 0.0}, "inertia"),
        (IdealVSA, {"k_min": 2.0, "k_max": 1.0}, "k_max"),
        (IdealVSA, {"damping": -1.0}, "damping"),
    ],
)
def test_construction_errors(cls, kwargs, match) -> None:
    with pytest.raises(ValueError, match=match):
        cls(**kwargs)


def test_keyword_overrides_are_used() -> None:
    m = Maccepa(kappa=1000.0, inertia=0.01)
    assert m.params["kappa"] == 1000.0
    assert m.inertia[0, 0] == 0.01
    assert m.stiffness(u=[0.0, 1.0]) == pytest.approx(1000 * 0.03 * 0.125 * 0.01 / 0.095)
