"""The robots' "similar capabilities" calibration (studies/table1/calibration.py) against the
shipped defaults."""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import EdinburghSEA, HumanWrist, Maccepa
from impedance_transfer.studies.table1.calibration import (
    SEA_Q0_LIMIT,
    CapabilityTargets,
    SEAFitSettings,
    _maccepa_commands,
    _maccepa_torque_field,
    calibrate_maccepa,
    calibrated_robots,
    capability_targets,
    fit_edinburgh_sea,
    shipped_sea_geometry,
)


def test_targets_are_the_wrist_ranges():
    t = capability_targets()
    a = 0.025  # closed forms of docs/models.md: k = a^2 (2 k0 + g_k (u1 + u2)), q0 up to g_r/a k/(k0+k)
    assert t.k_min == pytest.approx(a**2 * 2 * 121.62, rel=1e-9)
    assert t.k_max == pytest.approx(a**2 * (2 * 121.62 + 2 * 1459.44), rel=1e-9)
    assert t.q0_max == pytest.approx(HumanWrist().closed_form_equilibrium([1.0, 0.0]), rel=1e-9)


def test_maccepa_kappa_reproduces_the_default():
    """3186.8 N/m in the defaults was computed for k_max = 1.976 (rounded): within 2e-4."""
    c = calibrate_maccepa()
    assert c.kappa == pytest.approx(Maccepa().params["kappa"], rel=2e-4)
    assert c.u1_max == pytest.approx(Maccepa().params["u1_max"], rel=2e-4)
    # and the calibrated robot reaches the target exactly, on its own (numerical) stiffness
    robot = c.plant()
    assert robot.stiffness(u=[0.3, np.pi / 2]) == pytest.approx(c.targets.k_max, rel=1e-9)
    assert robot.ranges().k_max[0] == pytest.approx(c.targets.k_max, rel=1e-6)
    assert robot.ranges().q0_max[0] == pytest.approx(c.targets.q0_max, rel=1e-9)


def test_maccepa_calibration_follows_the_geometry():
    c = calibrate_maccepa(CapabilityTargets(q0_max=1.0, k_min=0.1, k_max=2.0), r=0.02)
    m = c.plant(r=0.02)
    assert m.stiffness(u=[0.0, np.pi / 2]) == pytest.approx(2.0, rel=1e-9)
    with pytest.raises(ValueError, match="k_max"):
        calibrate_maccepa(CapabilityTargets(q0_max=1.0, k_min=0.1, k_max=-1.0))


@pytest.fixture(scope="module")
def sea_fit():
    return fit_edinburgh_sea(start=shipped_sea_geometry())


def test_sea_fit_meets_its_targets(sea_fit):
    assert sea_fit.status == "converged"
    for name, err in sea_fit.relative_error.items():
        assert abs(err) < 1e-4, (name, err)  # checked on the full-resolution ranges
    r = sea_fit.plant().ranges()
    assert r.q0_min[0] == pytest.approx(-1.0, abs=1e-4)


def test_sea_fit_reproduces_the_shipped_capabilities(sea_fit):
    """The shipped EdinburghSEA defaults are another exact solution of the same
    (underdetermined: 6 parameters, 3 targets) fit: capabilities agree within 1 %."""
    shipped = EdinburghSEA().ranges()
    fitted = sea_fit.ranges
    np.testing.assert_allclose(fitted.lower, shipped.lower, rtol=1e-2)
    np.testing.assert_allclose(fitted.upper, shipped.upper, rtol=1e-2)
    # and the shipped defaults themselves meet the fit's targets within 1 %
    t = sea_fit.targets
    assert shipped.k_min[0] == pytest.approx(t.k_min, rel=1e-2)
    assert shipped.k_max[0] == pytest.approx(t.k_max, rel=1e-2)
    assert shipped.q0_max[0] == pytest.approx(1.0, rel=1e-2)


def test_sea_fit_from_the_shipped_defaults_stays_there(sea_fit):
    for k, v in shipped_sea_geometry().items():
        assert sea_fit.params[k] == pytest.approx(v, rel=0.05), k


def test_sea_fit_from_hardware_reaches_the_coarse_targets_and_reports_full_resolution():
    """From the hardware start the fit meets k_max and q0 exactly; its full-resolution k_min
    check is what reveals the stiffness dip between the coarse grid points (module docs)."""
    fit = fit_edinburgh_sea(settings=SEAFitSettings(max_evaluations=1500))
    assert abs(fit.relative_error["k_max"]) < 1e-4
    assert abs(fit.relative_error["q0_max"]) < 1e-4
    assert fit.relative_error["k_min"] == pytest.approx(
        fit.ranges.k_min[0] / fit.targets.k_min - 1.0, rel=1e-12
    )


def test_sea_fit_bad_input():
    with pytest.raises(ValueError, match="q0_target"):
        fit_edinburgh_sea(settings=SEAFitSettings(q0_target=0.0))
    with pytest.raises(ValueError, match="unknown parameters"):
        fit_edinburgh_sea(start={"length": 0.1})
    with pytest.raises(ValueError, match="positive"):
        fit_edinburgh_sea(start={"L": -0.1})


def test_calibrated_robots_record():
    robots, rec = calibrated_robots()
    assert set(robots) == {"edinburgh_sea", "maccepa"}
    assert rec["maccepa"]["kappa"] == pytest.approx(robots["maccepa"].params["kappa"])
    assert rec["edinburgh_sea"]["L"] == pytest.approx(robots["edinburgh_sea"].params["L"])


def test_maccepa_torque_criterion_is_the_least_squares_kappa():
    """criterion="torque": kappa minimises the torque mismatch to the expert under the feature
    correspondence (closed form; perturbing it either way increases the error), and trades
    stiffness range for it: the MACCEPA ends weaker in stiffness than the wrist."""
    wrist = HumanWrist()
    t = capability_targets(wrist)
    by_k = calibrate_maccepa(t, expert=wrist, criterion="stiffness")
    by_tau = calibrate_maccepa(t, expert=wrist, criterion="torque")
    assert by_tau.criterion == "torque" and by_tau.kappa < by_k.kappa
    assert by_tau.torque_rms_error < by_k.torque_rms_error
    unit = Maccepa(kappa=1.0, u1_max=t.q0_max)
    te, tm = _maccepa_torque_field(wrist, unit, t.q0_max, 21)

    def err(kappa):
        return np.sqrt(np.mean((kappa * tm - te) ** 2) / np.mean(te**2))

    assert err(by_tau.kappa) == pytest.approx(by_tau.torque_rms_error, rel=1e-12)
    assert err(by_tau.kappa) < err(1.01 * by_tau.kappa)
    assert err(by_tau.kappa) < err(0.99 * by_tau.kappa)
    # The commands of the torque field realise the mapped features on the robot.
    g = np.linspace(0, 1, 5)
    Ue = np.array([[a, b] for a in g for b in g])
    target = unit.ranges().map_from(wrist.ranges(), np.atleast_2d(wrist.features(Ue)))
    Um = _maccepa_commands(unit, target)
    np.testing.assert_allclose(np.atleast_2d(unit.features(Um)), target, atol=1e-9)
    robot = by_tau.plant()
    assert robot.ranges().k_max[0] < t.k_max
    np.testing.assert_allclose(robot.ranges().q0_max[0], t.q0_max, rtol=1e-9)


def test_maccepa_calibration_bad_input():
    with pytest.raises(ValueError, match="criterion"):
        calibrate_maccepa(criterion="length")
    with pytest.raises(ValueError, match="grid"):
        calibrate_maccepa(criterion="torque", grid=2)


def test_calibrated_robots_follow_the_expert():
    """The robots are calibrated to whichever expert is given: its equilibrium range (the SEA
    capped at SEA_Q0_LIMIT) and stiffness range."""
    wrist = HumanWrist(g_r=[0.012, 0.012])
    t = capability_targets(wrist)
    robots, rec = calibrated_robots(None, wrist, "torque")
    assert t.q0_max < SEA_Q0_LIMIT
    assert rec["edinburgh_sea"]["q0_target"] == pytest.approx(t.q0_max)
    sea = robots["edinburgh_sea"].ranges()
    np.testing.assert_allclose(
        [sea.k_min[0], sea.k_max[0], sea.q0_max[0]], [t.k_min, t.k_max, t.q0_max], rtol=1e-3
    )
    assert rec["maccepa"]["criterion"] == "torque"
    assert robots["maccepa"].ranges().q0_max[0] == pytest.approx(t.q0_max, rel=1e-9)
    with pytest.raises(ValueError, match="q0_target"):
        calibrated_robots(-1.0)
