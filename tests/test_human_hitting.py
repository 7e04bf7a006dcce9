"""Sec. IV-C pipeline: forward solvers, synthetic demonstrations, MWAL + transfer to the SEA."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from impedance_transfer.plants import EdinburghSEA, HumanWrist, integrator
from impedance_transfer.shooting import hitting_objective, solve_hitting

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


def test_ilqg_agrees_with_shooting():
    ilqg = pytest.importorskip("impedance_transfer.ilqg")  # noqa: F841
    from impedance_transfer.forward import solve_hitting_batch

    plant = HumanWrist.full_muscle_model()
    a = solve_hitting_batch(plant, [[0.0, 0.0]], W, Q_T, 0.2, 0.01, solver="ilqg")
    b = solve_hitting_batch(plant, [[0.0, 0.0]], W, Q_T, 0.2, 0.01, solver="shooting")
    # independent optimisers: the better of the two local optima is within 2 % of the other
    assert abs(a.cost[0] - b.cost[0]) <= 0.02 * abs(b.cost[0])


@pytest.fixture(scope="module")
def quick_study():
    pytest.importorskip("impedance_transfer.mwal")
    from impedance_transfer.experiments import human_hitting as hh

    return hh, hh.run(hh.HumanHittingSettings.quick())


def test_learnt_weights_and_transfer(quick_study, tmp_path):
    hh, r = quick_study
    s = hh.summarise(r)
    w = np.asarray(s["mwal"]["weights"])
    assert w.shape == (3,) and abs(w.sum() - 1) < 1e-9 and np.all(w > 0)
    # learnt weights within a small angle of the hidden ones (raw and value-scaled)
    assert s["truth"]["weight_angle_deg"] < 2.0
    assert s["truth"]["weight_angle_value_scaled_deg"] < 10.0
    # convergence is reported by |delta w| and shrinks
    dw = s["mwal"]["delta_w"]
    assert len(dw) == r.settings.mwal_iterations and dw[-1] < 0.1 * dw[0]
    # the paper's finding: inverse-optimal hits the ball harder than direct imitation
    io, di = s["robot"]["inverse_optimal"], s["robot"]["direct"]
    assert io["mean_impact_velocity"] > di["mean_impact_velocity"]
    assert io["mean_miss_deg"] < 2.0  # and accurately
    paths = hh.write(r, tmp_path)
    d = json.loads(paths["json"].read_text())
    assert {"identification", "mwal", "robot", "truth"} <= set(d)
    assert paths["png"].stat().st_size > 10_000


def test_settings_validation():
    from impedance_transfer.experiments.human_hitting import HumanHittingSettings

    with pytest.raises(ValueError, match="mwal_alpha must be > 0"):
        HumanHittingSettings(mwal_alpha=-300).validate()
    with pytest.raises(ValueError, match="robot must be"):
        HumanHittingSettings(robot="maccepa").validate()


@pytest.mark.slow
def test_full_study_cli(tmp_path):
    pytest.importorskip("impedance_transfer.mwal")
    from impedance_transfer.cli import main

    assert main(["reproduce", "human-hitting", "--out", str(tmp_path), "--no-progress"]) == 0
    d = json.loads((tmp_path / "human_hitting.json").read_text())
    assert d["robot"]["inverse_optimal"]["mean_impact_velocity"] > \
        d["robot"]["direct"]["mean_impact_velocity"]
