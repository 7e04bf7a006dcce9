"""One example per defect class of the contract (docs/reliability.md): sizes beyond their
bound, exception types, overflow for finite input, errors that name the argument, the bound
C++ tracker's casts, values inside otherwise valid files, and the command line. The fuzz
campaign's generators (``tools/fuzz_cases.py``: ``t_sizes``, ``t_exception_types``,
``t_overflow``, ``t_named``, ``t_core``, ``t_reader_values``, ``t_cli``, ``t_study_sizes``,
``t_threads``, ``t_synthetic_emg``, ``t_helper_sizes``) draw many more of each.
"""

from __future__ import annotations

import math
import time

import impedance_transfer as it
import numpy as np
import pytest
import scipy.io
from impedance_transfer import cli, endpoint, reachable
from impedance_transfer.emg import io as emg_io
from impedance_transfer.emg.io import RecordingError
from impedance_transfer.hitting import HittingTask, hitting_values
from impedance_transfer.sweep import config as sweep_config
from impedance_transfer.sweep.config import SpecError, SpecNotFoundError

K = [[300.0, 20.0], [20.0, 100.0]]


@pytest.fixture(scope="module")
def maccepa():
    return it.Maccepa()


@pytest.fixture(scope="module")
def cloud(maccepa):
    return reachable.reachable_features(maccepa, n=256)


# -- sizes: a documented bound, checked before the work -----------------------------------------
@pytest.mark.parametrize(
    "spec",
    [
        {"range": [0, 10**12]},
        {"range": [0, 10**30, 1]},
        {"linspace": [0.1, 0.5, 10**12]},
        {"geomspace": [0.1, 0.5, sweep_config.MAX_VALUES + 1]},
        {"combinations": [list(range(40)), 20]},
    ],
)
def test_sweep_value_lists_are_bounded_before_they_are_built(spec):
    t0 = time.perf_counter()
    with pytest.raises(SpecError, match=r"seed: .*above the bound of 100000 values per list"):
        sweep_config.expand_values("seed", spec)
    assert time.perf_counter() - t0 < 1.0


def test_sweep_values_at_the_bound_are_built():
    assert len(sweep_config.expand_values("seed", {"range": [0, sweep_config.MAX_VALUES]})) == (
        sweep_config.MAX_VALUES
    )


def test_sweep_grid_configurations_are_counted_before_they_are_built():
    doc = {
        "study": "pkg.mod:fn",
        "grid": {"a": {"range": [0, 100000]}, "b": {"range": [0, 100000]}},
    }
    t0 = time.perf_counter()
    with pytest.raises(SpecError, match=r"configurations number 10000000000, above the bound"):
        sweep_config.spec_from_dict(doc)
    assert time.perf_counter() - t0 < 1.0
    parts = {"study": "pkg.mod:fn", "part": [{"grid": {"a": {"range": [0, 60000]}}}] * 2}
    with pytest.raises(SpecError, match=r"120000 \(60000 \+ 60000 over the parts\)"):
        sweep_config.spec_from_dict(parts)


def test_a_sweep_spec_built_directly_is_bounded_too():
    part = sweep_config.SweepPart(grid={"a": list(range(1000)), "b": list(range(1000))})
    spec = sweep_config.SweepSpec(study="pkg.mod:fn", parts=[part])
    with pytest.raises(SpecError, match="1000000"):
        spec.configurations()


def test_reachable_sizes_are_bounded(maccepa, cloud):
    with pytest.raises(ValueError, match=r"n must be an integer in \[1, 100000\]"):
        reachable.reachable_features(maccepa, n=reachable.MAX_SAMPLES + 1)
    targets = np.zeros((2 * 10**6, cloud.phi.shape[1]))
    with pytest.raises(ValueError, match="target holds 2000000 targets.*split the batch"):
        cloud.distance(targets)
    at = reachable.MAX_PAIRS // cloud.phi.shape[0]
    d = cloud.distance(np.tile(cloud.phi[0], (min(at, 5000), 1)))
    assert d.shape == (min(at, 5000),) and np.all(d == 0.0)


def test_chunked_projection_equals_the_one_shot_search(cloud, maccepa):
    rng = np.random.default_rng(3)
    r = maccepa.ranges()
    t = r.lower + (r.upper - r.lower) * rng.uniform(-0.2, 1.2, (3000, len(r.lower)))
    got = cloud.project(t)
    w = np.where(r.span > 1e-12, r.span, 1.0)
    d2 = np.sum(((cloud.phi[None] - t[:, None]) / w) ** 2, axis=2)
    i = np.argmin(d2, axis=1)
    np.testing.assert_array_equal(got.u, cloud.u[i])
    np.testing.assert_array_equal(got.distance, np.sqrt(d2[np.arange(len(i)), i] / len(w)))


def test_ellipse_points_n_is_bounded():
    assert endpoint.ellipse_points(K, 1e-3, endpoint.MAX_ELLIPSE_POINTS).shape == (10**4, 2)
    with pytest.raises(ValueError, match=r"n must be an integer in \[2, 10000\]"):
        endpoint.ellipse_points(K, 1e-3, 10**4 + 1)


def test_biopatrec_repetitions_are_bounded(tmp_path):
    p = tmp_path / "rep.mat"
    session = {"sF": 1000.0, "tdata": np.ones((50, 2, 1)), "mov": np.array(["rest"], dtype=object)}
    scipy.io.savemat(p, {"recSession": {**session, "nR": 1e9, "cT": 0.01, "rT": 0.0}})
    with pytest.raises(RecordingError, match=r"rep\.mat: recSession\.nR = 1000000000\.0 is not"):
        emg_io.read_biopatrec(p)
    scipy.io.savemat(p, {"recSession": {**session, "nR": 3.0, "cT": 1e-9, "rT": 0.0}})
    with pytest.raises(RecordingError, match=r"rep\.mat: recSession\.cT = 1e-09"):
        emg_io.read_biopatrec(p)


# -- the studies' sizes and the other size arguments outside the core ----------------------
def _raises_at_once(fn, match, exc=ValueError):
    t0 = time.perf_counter()
    with pytest.raises(exc, match=match):
        fn()
    assert time.perf_counter() - t0 < 1.0  # checked before any solve


def test_study_settings_are_bounded():
    from impedance_transfer.studies.arm.study import ArmStudySettings
    from impedance_transfer.studies.bounds import SIZE_BOUNDS
    from impedance_transfer.studies.table1 import Table1Settings

    Table1Settings(n_demonstrations=1000, mwal_iterations=10**5).validate()
    Table1Settings(n_evaluation=8.0).validate()  # a sweep's integral float
    with pytest.raises(ValueError, match=r"n_demonstrations must be an integer in \[1, 1000\]"):
        Table1Settings(n_demonstrations=1001).validate()
    with pytest.raises(TypeError, match="mwal_iterations must be an integer, got inf"):
        ArmStudySettings(mwal_iterations=math.inf).validate()
    with pytest.raises(ValueError, match=r"reachable_samples must be an integer in \[1, 100000\]"):
        ArmStudySettings(reachable_samples=10**6).validate()
    assert SIZE_BOUNDS["demo_iterations"][1] == 10**5  # ILQG's max_iterations bound


def test_study_functions_check_their_sizes_before_the_study():
    from impedance_transfer.studies import ranges
    from impedance_transfer.studies.sweeps import ioc, parameter_off, robustness

    _raises_at_once(lambda: ranges.run(10**5), r"grid must be an integer in \[2, 1000\]")
    _raises_at_once(lambda: ranges.command_map(it.Maccepa(), 1001), r"grid .*got 1001")
    _raises_at_once(lambda: ioc.identification_task(n_demonstrations=10**12), "n_demonstrations")
    _raises_at_once(lambda: robustness.table1_task(mwal_iterations=10**6), "mwal_iterations")
    _raises_at_once(lambda: parameter_off.fit_single("T", n_scan=1), r"n_scan .*\[2, 1000\]")
    _raises_at_once(lambda: parameter_off.behaviour({}, n_starts="5"), "n_starts", TypeError)


def test_probe_commands_and_route_settings_are_bounded():
    from impedance_transfer.mujoco.compare import MAX_PROBE_STEPS, probe_commands
    from impedance_transfer.pipeline.routes import FeatureSettings

    assert probe_commands(it.Maccepa(), 10, 1e-3).shape == (10, 2)
    _raises_at_once(
        lambda: probe_commands(it.Maccepa(), MAX_PROBE_STEPS + 1, 1e-3),
        r"steps must be an integer in \[1, 1000000\]",
    )
    with pytest.raises(ValueError, match=r"settle_periods must be an integer in \[0, 1000000\]"):
        FeatureSettings(settle_periods=10**9)
    assert FeatureSettings(start_grid=21.0).start_grid == 21.0


def test_synthetic_emg_sizes_are_bounded():
    from impedance_transfer.emg import synthetic

    _raises_at_once(lambda: synthetic.synthetic_teleop_emg(1e9), r"2\.9e\+10 samples, above")
    with pytest.raises(ValueError, match=r"spikes must be an integer in \[1, 1000\]"):
        synthetic.TeleopProtocol(spikes=0)


def test_synthetic_emg_sizes_just_past_the_bound_raise_at_once():
    from impedance_transfer.emg import synthetic

    at = synthetic.MAX_SYNTHETIC_SAMPLES / (synthetic.TeleopProtocol().duration + 2 * 2.0)
    _raises_at_once(lambda: synthetic.synthetic_teleop_emg(at * (1 + 1e-9)), r"above the bound")
    with pytest.raises(ValueError, match="calibration_time"):
        synthetic.synthetic_teleop_emg(500.0, calibration_time=math.inf)
    with pytest.raises(TypeError, match="spikes must be an integer"):
        synthetic.TeleopProtocol(spikes=math.inf)  # type: ignore[arg-type]
    s = synthetic.synthetic_teleop_emg(50.0, calibration_time=0.5)
    assert s.recording.data.shape == (1250, 2) and s.rest.data.shape == (25, 2)


def _wrist_hitting():
    from impedance_transfer import ilqg

    task = HittingTask()
    return it.HumanWrist(), task, ilqg.hitting_cost(q_target=task.q_target), np.array([-0.17, 0])


@pytest.mark.parametrize("threads", [1025, 10**12, -1])
@pytest.mark.parametrize(
    "which", ["ilqg.solve", "solve_hitting", "Task.solve", "open_loop.solve", "solve_by_weights"]
)
def test_thread_counts_are_bounded(which, threads):
    from impedance_transfer import hitting, ilqg, open_loop
    from impedance_transfer.pipeline.task import solve_by_weights

    p, task, cost, x0 = _wrist_hitting()
    calls = {
        "ilqg.solve": lambda th: ilqg.solve(p, x0, cost, threads=th).cost,
        "solve_hitting": lambda th: (
            hitting.solve_hitting(
                p, np.tile(x0, (2, 1)), [[1e4, 1.0, 1e-3], [2e4, 1.0, 1e-3]], task, threads=th
            ).psi
        ),
        "Task.solve": lambda th: task.solve(p, x0, [1e4, 1.0, 1e-3], threads=th)[0].cost,
        "open_loop.solve": lambda th: (
            open_loop.solve(
                p, x0, cost, task.horizon, task.dt, samples=4, max_iterations=3, threads=th
            ).cost
        ),
        "solve_by_weights": lambda th: solve_by_weights(
            np.array([[1.0], [2.0]]), lambda rows, w, t: [float(w[0])] * len(rows), th
        ),
    }
    _raises_at_once(lambda: calls[which](threads), r"threads must be an integer in \[0, 1024\]")
    with pytest.raises(TypeError, match="threads must be an integer"):
        calls[which]("2")
    # at the bound: the solvers start at most one thread per share of work; the same result
    np.testing.assert_array_equal(calls[which](1024), calls[which](1))


def test_thread_counts_above_the_cores_run_on_the_cores():
    import os

    from impedance_transfer import _checks

    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    assert _checks.threads(0) == 0  # all cores, chosen by the C++ core
    assert _checks.threads(1) == 1
    assert _checks.threads(_checks.MAX_THREADS) == cores


def test_sweep_workers_are_bounded():
    from impedance_transfer.sweep import backends

    with pytest.raises(ValueError, match=r"workers must be an integer in \[1, 1024\], got 1025"):
        backends.make_backend("process", 1025)
    with pytest.raises(TypeError, match="workers must be an integer"):
        backends.ProcessBackend(workers=2.5)  # type: ignore[arg-type]


def test_study_helper_sizes_are_bounded():
    from impedance_transfer.inverse_kkt import KktSystem, solve_kkt
    from impedance_transfer.studies.arm import scoring, tasks
    from impedance_transfer.studies.human_hitting.preprocessing import butter_smooth
    from impedance_transfer.studies.sweeps.parameter_off import PARAMETERS
    from impedance_transfer.studies.table1.study import start_states
    from impedance_transfer.studies.teleoperation.metrics import tracking_lag

    rng = np.random.default_rng(0)
    arm, task = it.plants.REGISTRY["human_arm"](), tasks.FieldReachingTask()
    starts = r"n \(start states\) must be an integer in \[0, 1000000\]"
    _raises_at_once(lambda: task.start_states(arm, rng, 10**7), starts)
    _raises_at_once(lambda: start_states(rng, 10**12, (-20.0, 0.0)), starts)
    x0, U = task.start_states(arm, rng, 1)[0], np.full((task.steps, arm.S), 0.5)
    _raises_at_once(
        lambda: scoring.noisy_rollouts(arm, task, x0, U, rng, 10**4 + 1),
        r"n must be an integer in \[1, 10000\]",
    )
    _raises_at_once(lambda: PARAMETERS["T"].scan(10**9), r"n must be an integer in \[2, 1000\]")
    _raises_at_once(
        lambda: butter_smooth(np.ones(50), 5.0, 100.0, order=10**6),
        r"order must be an integer in \[1, 10\]",
    )
    system = KktSystem(matrix=np.eye(2), sign=np.array([0, 1]), psi=np.zeros((1, 2)))
    with pytest.raises(TypeError, match="max_active_set_iterations must be an integer"):
        solve_kkt(system, max_active_set_iterations=math.inf)  # type: ignore[arg-type]
    t = np.arange(100) * 0.01
    with pytest.raises(ValueError, match="max_lag must be finite"):
        tracking_lag(t, np.sin(t)[:, None], np.sin(t)[:, None], 0.0, math.inf)


def test_lsl_reader_sizes_are_bounded():
    lsl = pytest.importorskip("impedance_transfer.streaming.lsl", reason="pylsl is not installed")

    class Inlet:
        fs, n_channels, query = 2000.0, 2, "stub"

    _raises_at_once(
        lambda: lsl.run_online(Inlet(), None, max_samples=lsl.MAX_RUN_SAMPLES + 1),
        r"max_samples must be an integer in \[1, 10000000\]",
    )
    _raises_at_once(
        lambda: lsl.run_online(Inlet(), None, duration=1e6), r"duration .*5000 s at 2000 Hz"
    )
    _raises_at_once(lambda: lsl.EmgInlet(name="x", max_buflen=10**6), "max_buflen")


# -- exception types: ValueError / TypeError (or their documented subclasses) -----------------
def test_infinite_counts_are_type_errors(maccepa):
    with pytest.raises(TypeError, match="n must be an integer, got inf"):
        reachable.reachable_features(maccepa, n=math.inf)
    with pytest.raises(TypeError, match="n must be an integer, got inf"):
        endpoint.ellipse_points(K, 1e-3, math.inf)
    with pytest.raises(ValueError, match="scale must be finite"):
        endpoint.ellipse_points(K, math.inf)


def test_load_spec_of_a_missing_file_or_a_folder_names_it(tmp_path):
    for path in (tmp_path / "none.toml", tmp_path):
        with pytest.raises(SpecNotFoundError, match=rf"{path}: no such sweep specification"):
            sweep_config.load_spec(path)
    assert issubclass(SpecNotFoundError, SpecError) and issubclass(SpecNotFoundError, OSError)
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"study = '\xff\xfe'")
    with pytest.raises(SpecError, match=r"bad\.toml: not UTF-8"):
        sweep_config.load_spec(bad)
    with pytest.raises(TypeError, match="path must be a str or Path"):
        sweep_config.load_spec(None)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "reader", ["read_emg", "read_csv", "read_npz", "read_biopatrec", "read_trial"]
)
def test_readers_of_a_folder_or_a_wrong_type_raise_the_documented_types(reader, tmp_path):
    with pytest.raises(RecordingError, match=str(tmp_path)):
        getattr(emg_io, reader)(tmp_path)
    with pytest.raises(TypeError, match="path must be a str or Path"):
        getattr(emg_io, reader)(3)


# -- non-finite results for finite input --------------------------------------------------------
def test_map_from_rejects_none_and_overflowing_ranges():
    wrist, mac = it.HumanWrist().ranges(), it.Maccepa().ranges()
    with pytest.raises(TypeError, match="phi must be an array of real numbers, got None"):
        mac.map_from(wrist, None)
    huge = it.plants.FeatureRanges(np.array([-1e308, 0.0]), np.array([1e308, 1.0]), 1)
    with pytest.raises(ValueError, match="phi = .* maps to non-finite features"):
        huge.map_from(wrist, [0.1, 0.5])  # the width 2e308 overflows
    assert np.all(np.isfinite(mac.map_from(wrist, [0.0, 1.0])))


def test_distance_of_a_huge_target_is_finite(cloud, maccepa):
    r = maccepa.ranges()
    t = 0.5 * (r.lower + r.upper)
    t[0] = 1e300
    d = cloud.distance(t)
    assert np.isfinite(d[0]) and d[0] > 1e299
    w = r.upper[0] - r.lower[0]
    np.testing.assert_allclose(d[0], 1e300 / w / math.sqrt(len(t)), rtol=1e-6)
    t[0], t[1] = 1.7e308, -1.7e308
    assert np.isfinite(cloud.distance(t)[0])
    near = cloud.project(0.5 * (r.lower + r.upper))
    assert near.distance[0] < 0.1  # the ordinary targets are unaffected


def test_hitting_values_of_a_huge_state_raise_naming_the_states():
    task = HittingTask(horizon=0.05)
    X = np.zeros((task.steps + 1, 2))
    X[-1, 0] = 1e300
    with pytest.raises(ValueError, match=r"states of trajectory 0 .* basis 0"):
        hitting_values(it.HumanWrist(), X, np.full((task.steps, 2), 0.5), task)


def test_orientation_difference_and_ellipse_of_huge_values():
    assert endpoint.orientation_difference(1e308, -1e308) <= 90.0
    assert endpoint.orientation_difference(190.0, 10.0) == 0.0
    with pytest.raises(ValueError, match="K_x = .*beyond the float range"):
        endpoint.ellipse(np.array(K) * 1e300)
    with pytest.raises(ValueError, match="K1 and K2 differ by more than the float range"):
        endpoint.affine_invariant_distance(np.eye(2) * 1e-300, np.eye(2) * 1e300)


# -- errors that name the argument -----------------------------------------------------------------
def test_errors_name_the_argument(maccepa):
    with pytest.raises(ValueError, match=r"u must have shape \(2,\) or \(N, 2\)"):
        maccepa.check_commands(np.ones((3, 3)))
    with pytest.raises(TypeError, match="u must hold real numbers"):
        maccepa.check_commands(["a", "b"])
    with pytest.raises(TypeError, match="a_deg must be a real number"):
        endpoint.orientation_difference("abc", 10.0)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="q_target must be a real number"):
        HittingTask(q_target="a")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="dt must be <= 10"):
        HittingTask(dt=100.0, horizon=1000.0)
    with pytest.raises(TypeError, match="simulate must be True or False"):
        it.Tracker(maccepa).track(np.zeros((2, 2)), [0.0, 1.0], simulate="yes")
    with pytest.raises(TypeError, match="features must be a tuple of feature names"):
        reachable.reachable_features(maccepa, n=4).project([0.0, 1.0], features="q0")


# -- the bound C++ tracker (Tracker.core): casts name the argument and the shape ----------------
def test_core_entry_points_name_the_argument_and_the_shape(maccepa):
    core = it.Tracker(maccepa).core
    u, phi = np.array([0.1, 0.5]), np.array([0.1, 1.0])
    with pytest.raises(ValueError, match=r"u must have shape \(2,\), got 6 values in 2 dim"):
        core.step(np.tile(u, (3, 1)), phi)
    with pytest.raises(ValueError, match=r"phi_target must have shape \(2,\)"):
        core.step_status(u, [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="u must hold real numbers"):
        core.step(np.array(["a", "b"]), phi)
    with pytest.raises(ValueError, match="u must hold real numbers, got dtype complex"):
        core.step(u + 1j, phi)
    with pytest.raises(TypeError, match="servo_alpha must be a float"):
        core.track(np.tile(phi, (3, 1)), u, servo_alpha=None)
    with pytest.raises(TypeError, match="simulate must be True or False"):
        core.track(np.tile(phi, (3, 1)), u, simulate="yes")
    with pytest.raises(TypeError, match="method must be an Integrator"):
        core.track(np.tile(phi, (3, 1)), u, method="rk4")
    with pytest.raises(ValueError, match="x0 is empty"):
        core.track(np.tile(phi, (3, 1)), u, simulate=True, x0=[])
    with pytest.raises(TypeError, match="plant must be a Maccepa"):
        type(core)("maccepa", phi, phi)
    with pytest.raises(TypeError, match="settings must be a TrackerSettings"):
        type(core)(maccepa.core, phi, phi, settings={"dt": 0.01})
    # the typed fast path and the converting one give the same step
    a = core.step(u, phi)
    b = core.step(u.tolist(), [0.1, 1])
    np.testing.assert_array_equal(a[0], b[0])
    assert a[1].status == b[1].status


# -- values inside otherwise valid files -----------------------------------------------------------
def test_readers_reject_bad_values_naming_the_file(tmp_path):
    p = tmp_path / "complex.npz"
    np.savez(p, emg=np.ones((20, 2)) + 1j, fs=np.array(1000.0))
    with pytest.raises(RecordingError, match=r"complex\.npz: 'emg' holds complex values"):
        emg_io.read_npz(p)
    np.savez(p, emg=np.ones((20, 2)), fs=np.full((2, 2), 1000.0))
    with pytest.raises(RecordingError, match=r"complex\.npz: fs must be one number"):
        emg_io.read_npz(p)
    m = tmp_path / "vector.mat"
    session = {"sF": np.array([1000.0, 2000.0]), "tdata": np.ones((20, 2, 1))}
    scipy.io.savemat(m, {"recSession": {**session, "mov": np.array(["rest"], dtype=object)}})
    with pytest.raises(RecordingError, match=r"vector\.mat: recSession\.sF must be one number"):
        emg_io.read_biopatrec(m)
    t = np.arange(20) / 500.0
    trial = {"time": t, "emg": np.full((20, 2), 0.2), "channels": np.array(["flexor", "extensor"])}
    q = tmp_path / "trial.npz"
    np.savez(q, angle=np.array(["a"] * 20), **trial)
    with pytest.raises(RecordingError, match=r"trial\.npz: angle is not numeric"):
        emg_io.read_trial(q)
    np.savez(q, angle=0.1 * t, sample_rate=np.full((2, 2), 500.0), **trial)
    with pytest.raises(RecordingError, match=r"trial\.npz: metadata 'sample_rate' must be a"):
        emg_io.read_trial(q)
    np.savez(q, angle=0.1 * t + 1j, **trial)
    with pytest.raises(RecordingError, match=r"trial\.npz: angle holds complex values"):
        emg_io.read_trial(q)


# -- the command line: one line on stderr, exit status 2 -----------------------------------------
@pytest.mark.parametrize(
    ("argv", "name"),
    [
        (["teleop", "--duration", "1e-4"], "--duration"),
        (["teleop", "--servo-alpha", "1e5"], "--servo-alpha"),
        (["teleop", "--kappa-p", "1e300"], "--kappa-p"),
        (["teleop", "--seed", "-1"], "--seed"),
        (["ranges", "--grid", str(10**9)], "--grid"),
        (["sweep", "codesign", "--workers", str(10**9), "--out", "OUT"], "--workers"),
        (["sweep", "codesign", "--max-retries", str(10**9), "--out", "OUT"], "--max-retries"),
    ],
)
def test_cli_bad_option_values_print_one_line_and_exit_2(argv, name, tmp_path, capsys):
    argv = [str(tmp_path / "out") if a == "OUT" else a for a in argv]
    if argv[0] != "sweep":
        argv += ["--out", str(tmp_path / "out")]
    try:
        code = cli.main(argv)
    except SystemExit as e:  # argparse's own errors
        code = e.code
    err = capsys.readouterr().err
    assert code == 2 and name in err and len(err.strip().splitlines()) == 1, err


def test_cli_sweep_of_a_huge_grid_prints_one_line(tmp_path, capsys):
    spec = tmp_path / "huge.toml"
    spec.write_text(
        'study = "pkg.mod:fn"\n[grid]\na = {range = [0, 100000]}\nb = {range = [0, 100000]}\n'
    )
    assert cli.main(["sweep", str(spec), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "huge.toml" in err and "above the bound" in err and len(err.splitlines()) == 1


def test_divergent_field_strength_is_a_real_number():
    from impedance_transfer import arm

    for bad in (True, "50"):
        with pytest.raises(TypeError, match=r"beta \[N/m\] must be a real number"):
            arm.divergent_field(bad, (0.0, 0.3), (0.0, 0.45))
    with pytest.raises(ValueError, match=r"beta \[N/m\] must be >= 0"):
        arm.divergent_field(-1.0, (0.0, 0.3), (0.0, 0.45))
