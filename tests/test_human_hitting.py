"""Sec. IV-C pipeline: ILQG forward solves certified by single shooting, synthetic
demonstrations, MWAL + transfer to the SEA.

The ILQG-vs-shooting tests solve exactly the problems the study solves (the wrist over 0.2 s;
the Edinburgh SEA with servo lag over 0.5 s) with the test-side shooting solver
(tests/hitting_shooting.py: adjoint gradient, L-BFGS-B, its own cost evaluation).
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
from hitting_shooting import ShootingSettings, hitting_objective
from hitting_shooting import hitting_psi as shooting_psi
from hitting_shooting import solve_hitting as shooting_solve
from impedance_transfer.cli import main
from impedance_transfer.hitting import HittingTask, hitting_psi, solve_hitting
from impedance_transfer.plants import EdinburghSEA, HumanWrist, integrator
from impedance_transfer.studies import human_hitting as hh
from impedance_transfer.studies.human_hitting import HumanHittingSettings
from impedance_transfer.studies.human_hitting.subject import (
    SyntheticSettings,
    generate_recordings,
    write_study,
)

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
    r = shooting_solve(HumanWrist.full_muscle_model(), [0.0, 0.0], W, Q_T, 0.2, 0.01)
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
    a = solve_hitting(plant, X0, W, HittingTask(q_target=Q_T, horizon=T, dt=dt), servo=servo)
    assert np.all(a.ok), a.status
    for j, x0 in enumerate(X0):
        b = shooting_solve(
            plant, x0, W, Q_T, T, dt, servo=servo, settings=ShootingSettings(starts=2)
        )
        # ILQG's own psi equals the test-side evaluation of its trajectory
        psi_own = shooting_psi(plant, a.states[j], a.controls[j], dt, Q_T, servo)
        np.testing.assert_allclose(a.psi[j], psi_own, rtol=1e-9, atol=1e-12)
        # independent optimisers on the same discrete problem: ILQG no worse than shooting
        # from its own starts (up to 1e-4 relative) ...
        assert a.cost[j] <= b.cost + 1e-4 * abs(b.cost), (j, a.cost[j], b.cost)
        # ... and a local optimum: shooting started at ILQG's commands cannot improve on it
        c = shooting_solve(
            plant,
            x0,
            W,
            Q_T,
            T,
            dt,
            servo=servo,
            u_init=a.controls[j],
            settings=ShootingSettings(starts=0),
        )
        assert c.cost >= a.cost[j] - 1e-6 * abs(a.cost[j]), (j, a.cost[j], c.cost)


def test_ilqg_psi_matches_library_hitting_psi():
    plant = HumanWrist.full_muscle_model()
    task = HittingTask(q_target=Q_T, horizon=0.2, dt=0.01)
    a = solve_hitting(plant, [[0.0, 0.0], [-0.3, 0.0]], W, task)
    for x, u, p in zip(a.states, a.controls, a.psi):
        np.testing.assert_allclose(hitting_psi(plant, x, u, 0.01, Q_T), p, rtol=1e-9, atol=1e-12)
    # per-row weights are solved per distinct weight vector, in input order
    W2 = np.array([W, [0.99, 0.008, 0.002]])
    b = solve_hitting(plant, [[0.0, 0.0], [0.0, 0.0]], W2, task)
    np.testing.assert_allclose(b.psi[0], a.psi[0], rtol=1e-9)
    assert b.psi[1, 1] < b.psi[0, 1]  # more speed weight: faster (psi_2 = -qdot(T))
    with pytest.raises(ValueError, match="weights must have shape"):
        solve_hitting(plant, [[0.0, 0.0]], [1.0, 0.0], task)
    with pytest.raises(ValueError, match="u_init must have shape"):
        solve_hitting(plant, [[0.0, 0.0]], W, task, u_init=np.zeros((20, 2)))


def test_synthetic_subject_is_an_ilqg_controller():
    """Noise-free, no jitter: the closed-loop ILQG policy reproduces the open-loop plan (the
    gains act only on deviations); the noise-aware plan differs from the deterministic one
    (ilqg.Noise is used) and still hits the ball."""
    quiet = {
        "start_positions_deg": (0.0,),
        "trials_per_start": 1,
        "sigma_motor": 0.0,
        "sigma_emg_mult": 0.0,
        "sigma_emg_add": 0.0,
        "sigma_angle_deg": 0.0,
        "start_jitter_deg": 0.0,
        "plan_with_noise": False,
    }
    a = generate_recordings(SyntheticSettings(feedback=True, **quiet)).recordings[0]
    b = generate_recordings(SyntheticSettings(feedback=False, **quiet)).recordings[0]
    assert np.max(np.abs(a.angle - b.angle)) < 1e-5
    assert np.max(np.abs(a.emg - b.emg)) < 1e-3
    det = generate_recordings(
        SyntheticSettings(start_positions_deg=(0.0,), trials_per_start=1, plan_with_noise=False)
    )
    noisy = generate_recordings(SyntheticSettings(start_positions_deg=(0.0,), trials_per_start=1))
    dU = np.abs(noisy.optimal_controls[0.0] - det.optimal_controls[0.0]).max()
    assert dU > 1e-3, dU
    assert noisy.info["plan_status"][0.0] == "converged"
    assert abs(math.degrees(noisy.optimal_states[0.0][-1, 0]) - 34.0) < 1.0
    assert noisy.gains[0.0].shape == (20, 2, 2)


@pytest.fixture(scope="module")
def quick_study():
    return hh.run(HumanHittingSettings.quick())


def test_learnt_weights_and_transfer(quick_study, tmp_path):
    r = quick_study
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
    # all forward optimal control is ILQG, and every solve converged
    assert s["solver"].startswith("ilqg")
    fs = s["forward_stats"]
    assert fs["solves"] == r.settings.mwal_iterations * len(r.means) and fs["not_converged"] == 0
    assert fs["robot"]["status"] == ["converged"] * len(r.means)
    paths = hh.write(r, tmp_path)
    d = json.loads(paths["json"].read_text())
    assert {"identification", "mwal", "robot", "truth"} <= set(d)
    assert paths["png"].stat().st_size > 10_000


def test_study_reads_a_recordings_folder(quick_study, tmp_path):
    """write_study -> the study's ``--recordings DIR`` path: the trials and truth.json written
    for the quick synthetic experiment give back its truth and, to file precision, its
    learnt weights."""
    r = quick_study
    folder = tmp_path / "recordings"
    paths = write_study(generate_recordings(r.settings.synthetic, r.settings.subject), folder)
    assert len(paths) == len(r.recordings) and (folder / "truth.json").is_file()
    again = hh.run(replace(r.settings, recordings=folder))
    assert [m.n_trials for m in again.means] == [m.n_trials for m in r.means]
    assert again.truth == json.loads(json.dumps(r.truth))
    np.testing.assert_allclose(again.weights, r.weights, rtol=1e-5)


def test_settings_validation():
    with pytest.raises(ValueError, match="mwal_alpha must be > 0"):
        HumanHittingSettings(mwal_alpha=-300).validate()
    with pytest.raises(ValueError, match="robot must be"):
        HumanHittingSettings(robot="maccepa").validate()


@pytest.mark.slow
def test_full_study_cli(tmp_path):
    assert main(["reproduce", "human-hitting", "--out", str(tmp_path), "--no-progress"]) == 0
    d = json.loads((tmp_path / "human_hitting.json").read_text())
    assert (
        d["robot"]["inverse_optimal"]["mean_impact_velocity"]
        > d["robot"]["direct"]["mean_impact_velocity"]
    )
    assert d["mwal"]["iterations"] == 20 and "alpha = +300" in d["mwal"]["convention"]
    assert d["truth"]["weight_angle_value_scaled_deg"] < 5.0
    assert d["forward_stats"]["not_converged"] == 0
