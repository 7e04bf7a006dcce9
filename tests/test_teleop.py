"""Teleoperation study (Sec. IV-B, Fig. 7): metrics, inputs, and the paper's qualitative results."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import shared_data_dir
from impedance_transfer import emg, plants
from impedance_transfer.cli import main as cli_main
from impedance_transfer.studies import teleoperation as tele

DATA = shared_data_dir()
BIOPATREC = None if DATA is None else DATA / "biopatrec" / "1.mat"
has_biopatrec = pytest.mark.skipif(
    BIOPATREC is None or not BIOPATREC.is_file(),
    reason="BioPatRec recordings (../shared/data/biopatrec) not present",
)

# A reduced protocol: the same three phases in 6 s (two left-right cycles, two spikes, ...)
SHORT = emg.TeleopProtocol(
    duration=6.0, t1=2.0, t2=4.0, period=1.0, spikes=2, spike_width=0.5, ramp=0.25
)


# -- metrics on signals with known answers ---------------------------------------------------
def test_rmse_is_normalised_by_robot_ranges_and_skips_start():
    r = plants.Maccepa().ranges()
    t = np.arange(2000) * 1e-3
    target = np.column_stack([np.sin(t), 1.0 + 0 * t])
    realised = target + 0.1 * (r.upper - r.lower)
    realised[:500] += 5.0  # start-up transient, excluded
    np.testing.assert_allclose(tele.tracking_rmse(t, target, realised, r, skip=0.5), [0.1, 0.1])
    with pytest.raises(ValueError, match="skip"):
        tele.tracking_rmse(t, target, realised, r, skip=10.0)


def test_lag_recovers_a_known_delay():
    t = np.arange(6000) * 1e-3
    rng = np.random.default_rng(2)
    x = np.convolve(rng.standard_normal(t.size + 400), np.ones(200) / 200, "same")[: t.size + 73]
    target = x[73:][:, None]
    realised = x[:-73][:, None]  # realised(t) = target(t - 73 ms)
    target = np.hstack([target, np.ones_like(target)])
    realised = np.hstack([realised, np.ones_like(realised)])
    lag = tele.tracking_lag(t, target, realised, skip=0.5, max_lag=0.5)
    assert lag[0] == pytest.approx(0.073, abs=1e-9)
    assert np.isnan(lag[1])  # constant column: no lag defined
    r = plants.FeatureRanges(lower=np.array([-1.0, 0.0]), upper=np.array([1.0, 2.0]), P=1)
    assert tele.tracking_rmse(t, target, realised, r, 0.5)[0] > 0.01
    np.testing.assert_allclose(tele.aligned_rmse(t, target, realised, r, 0.5, lag), 0.0, atol=1e-15)


def test_spike_match_counts_matched_peaks():
    t = np.arange(4000) * 1e-3
    drive = sum(np.exp(-(((t - c) / 0.05) ** 2)) for c in (1.0, 2.0, 3.0))
    response = sum(np.exp(-(((t - c - 0.1) / 0.08) ** 2)) for c in (1.0, 3.0))
    m = tele.spike_match(t, drive, response, (0.5, 3.5), height=0.4, tolerance=0.2)
    assert len(m["drive_peaks"]) == 3 and len(m["response_peaks"]) == 2
    assert m["matched"] == 2


def test_settings_validate():
    with pytest.raises(ValueError, match="robot 'pr2'"):
        tele.TeleopSettings(robots=("pr2",))
    with pytest.raises(ValueError, match="control_dt"):
        tele.TeleopSettings(control_dt=0.0)


# -- inputs ----------------------------------------------------------------------------------
def test_csv_input_round_trip_and_crop(tmp_path):
    s = emg.synthetic_teleop_emg(seed=1, protocol=SHORT)
    path = emg.write_csv(
        s.recording.select(["extensor", "flexor"], rename=["EXT", "FLX"]), tmp_path / "session.csv"
    )
    inp = tele.load_emg_input(path, channels=["FLX", "EXT"])
    np.testing.assert_array_equal(inp.recording.data, s.recording.data)
    assert inp.recording.channels == emg.WRIST_CHANNELS
    c = inp.cropped(1.5)
    assert c.recording.n_samples == 750
    with pytest.raises(ValueError, match="no channel 'flexor'"):
        tele.load_emg_input(path)


@has_biopatrec
def test_biopatrec_input_phases_and_calibration():
    inp = tele.load_emg_input(BIOPATREC)
    assert inp.recording.fs == 2000.0 and inp.recording.n_samples == 3 * 36000
    assert list(inp.phases) == ["Extend Hand", "Flex Hand", "Close Hand"]
    assert np.all(inp.normaliser.mvc > 3 * inp.normaliser.rest)


# -- the study ---------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def short_result():
    return tele.run(tele.synthetic_input(seed=0, protocol=SHORT))


def test_short_study_tracks_q0_and_k_with_small_delay(short_result):
    res = short_result
    assert set(res.robots) == {"maccepa", "edinburgh_sea"}
    # causal EMG envelope vs the generator's true activation (includes the filter's ~0.1 s delay)
    assert res.activation_error < 0.12
    s = res.settings
    # expected delay: tracker time constant 1 / kappa_p plus the servo's 2 / alpha (80 ms)
    delay = 1.0 / s.kappa_p + 2.0 / s.servo_alpha
    for name, r in res.robots.items():
        assert np.all(np.isfinite(r.phi)) and np.all(np.isfinite(r.u))
        assert np.all(r.u >= r.command_lower - 1e-9) and np.all(r.u <= r.command_upper + 1e-9)
        # commanded servo speed stays within the rate limit
        assert np.abs(np.diff(r.u, axis=0)).max() <= s.rate_limit * s.control_dt * (1 + 1e-9)
        # normalised RMSE after 0.5 s (realised = at the servo positions); this protocol moves
        # twice as fast as the 25 s one, so the delay costs more here
        assert r.rmse[0] < 0.08 and r.rmse[1] < 0.18, (name, r.rmse)
        for j in range(2):  # q0 and k follow with a small delay, the servos' (Sec. IV-B)
            assert 0.5 * delay < r.lag[j] < 1.5 * delay, (name, r.lag, delay)
        # the error is mostly that delay: with it taken out, it more than halves, and what is
        # left is small ("tracks this movement with considerable accuracy")
        assert np.all(r.rmse_aligned < 0.5 * r.rmse), (name, r.rmse_aligned, r.rmse)
        assert r.rmse_aligned[0] < 0.03 and r.rmse_aligned[1] < 0.05, (name, r.rmse_aligned)
    # the MACCEPA reaches every (q0, k) pair of its ranges (q0 = u1, k linear in u2)
    assert res.robots["maccepa"].reach_rmse < 0.005


def test_servo_lag_is_the_delay(short_result):
    """Without servo lag realised = the commands' features and only the tracker's delay is
    left; the servo adds about 2 / alpha to it."""
    s = tele.TeleopSettings(servo=False, robots=("maccepa",))
    free = tele.run(tele.synthetic_input(seed=0, protocol=SHORT), s).robots["maccepa"]
    np.testing.assert_array_equal(free.phi, free.phi_command)
    np.testing.assert_array_equal(free.theta, free.u)
    assert np.all(free.lag < 2.0 / s.kappa_p), free.lag
    lagged = short_result.robots["maccepa"]
    extra = lagged.lag - free.lag
    servo = 2.0 / short_result.settings.servo_alpha
    assert np.all((extra > 0.7 * servo) & (extra < 1.3 * servo)), (extra, servo)
    # the servo run's tracker is the same: its command features track as well as without lag
    np.testing.assert_allclose(lagged.rmse_command, free.rmse, rtol=0.05)


def test_reachable_distance_of_the_sea_and_maccepa():
    sea, mac = plants.EdinburghSEA(), plants.Maccepa()
    rs, rm = sea.ranges(), mac.ranges()
    inside = sea.features(np.array([[0.3, 1.9], [2.0, 0.5], [1.0, 1.0]]))
    d, near = tele.reachable_distance(sea, rs, inside, 101)
    assert np.all(d < 2.0 / 100)  # at most about a grid spacing
    assert np.all(np.abs(rs.normalise(near) - rs.normalise(inside)) <= d[:, None] + 1e-12)
    corners = rs.denormalise(np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.5]]))
    d, _ = tele.reachable_distance(sea, rs, corners, 101)
    assert d[0] > 0.1 and d[1] > 0.1  # extreme q0 at the lowest stiffness: not reachable
    assert d[2] < 0.02  # the centre is
    d, _ = tele.reachable_distance(mac, rm, rm.denormalise(np.array([[0.0, 0.0], [1, 1]])), 101)
    assert np.all(d < 0.02)  # the MACCEPA's reachable set is its whole range rectangle


def test_maccepa_realises_stiffness_with_u2(short_result):
    r = short_result.robots["maccepa"]
    assert r.k_command_corr[1] > 0.95  # k linear in the pretension u2 at equilibrium
    assert abs(r.k_command_corr[0]) < 0.3
    phase2 = (short_result.t >= SHORT.t1) & (short_result.t < SHORT.t2)
    span = r.command_upper - r.command_lower
    swing = np.ptp(r.u[phase2], axis=0) / span
    assert swing[1] > 3 * swing[0]  # co-contraction spikes move u2, barely u1


def test_each_cocontraction_spike_gives_a_stiffness_spike(short_result):
    for name, r in short_result.robots.items():
        assert len(r.spikes["drive_peaks"]) == SHORT.spikes, (name, r.spikes)
        assert r.spikes["matched"] == SHORT.spikes, (name, r.spikes)


def test_flexor_activation_raises_robot_q0(short_result):
    res = short_result
    d = res.activation[:, 0] - res.activation[:, 1]
    for name, r in res.robots.items():
        n = int(round(r.lag[0] / res.settings.control_dt))  # compare at the tracking delay
        assert np.corrcoef(d[: d.size - n], r.phi[n:, 0])[0, 1] > 0.9, name


def test_cli_writes_json_and_figures(tmp_path):
    argv = ["teleop", "--out", str(tmp_path), "--duration", "2.0", "--robots", "maccepa"]
    assert cli_main(argv) == 0
    rep = json.loads((tmp_path / "teleop.json").read_text())
    assert rep["duration_s"] == pytest.approx(2.0, abs=2e-3)
    assert set(rep["robots"]) == {"maccepa"}
    assert all(np.isfinite(v["rmse_q0"]) for v in rep["robots"].values())
    for name in rep["robots"]:
        png = (tmp_path / f"teleop_{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000


@pytest.mark.slow
def test_full_25s_study():
    res = tele.run()
    delay = 1.0 / res.settings.kappa_p + 2.0 / res.settings.servo_alpha
    for name, r in res.robots.items():
        assert r.rmse[0] < 0.08 and r.rmse[1] < 0.12, (name, r.rmse)
        assert np.all((r.lag > 0.5 * delay) & (r.lag < 1.5 * delay)), (name, r.lag)
        assert r.rmse_aligned[0] < 0.03 and r.rmse_aligned[1] < 0.03, (name, r.rmse_aligned)
        assert r.spikes["matched"] == 3
    assert res.robots["maccepa"].k_command_corr[1] > 0.95


@pytest.fixture(scope="module")
def biopatrec_result():
    inp = tele.load_emg_input(BIOPATREC)
    return inp, tele.run(inp)


@has_biopatrec
def test_biopatrec_study_flexion_moves_q0_up(biopatrec_result):
    inp, res = biopatrec_result
    r = res.robots["maccepa"]
    t = res.t

    def mean_in(phase: str) -> float:
        a, b = inp.phases[phase]
        return float(r.phi[(t >= a) & (t < b), 0].mean())

    assert mean_in("Flex Hand") > mean_in("Close Hand") > mean_in("Extend Hand")
    assert np.all(np.isfinite(r.phi))


@has_biopatrec
def test_biopatrec_sea_q0_error_is_its_reachable_set(biopatrec_result):
    """The Edinburgh SEA's q0 error on the recording stays high with the lag removed because
    the per-feature range mapping (Fig. 7 caption) asks for strong extension at moderate
    stiffness, which the SEA cannot realise together; the MACCEPA can."""
    inp, res = biopatrec_result
    human = emg.ActivationToImpedance().human_ranges
    for r in res.robots.values():  # targets: the human features mapped onto the robot ranges
        np.testing.assert_allclose(r.phi_target, r.ranges.map_from(human, res.phi_human))
        nh, nr = human.normalise(res.phi_human), r.ranges.normalise(r.phi_target)
        np.testing.assert_allclose(nh, nr, atol=1e-12)
    mac, sea = res.robots["maccepa"], res.robots["edinburgh_sea"]
    assert mac.reach_rmse < 0.005 and mac.rmse_aligned[0] < 0.02
    assert sea.reach_rmse > 0.03  # a real floor, far above the grid resolution
    # the SEA's lag-free q0 error is that floor: the tracker finds the nearest reachable point
    assert 0.8 * sea.reach_rmse < sea.rmse_aligned[0] < 1.3 * sea.reach_rmse

    def floor(phase: str) -> float:
        a, b = inp.phases[phase]
        m = (res.t >= a + res.settings.skip) & (res.t < b)
        return float(np.sqrt(np.mean(sea.reach_distance[m] ** 2)))

    # it sits in the extension trials (extensor alone: q0 far negative at moderate k)
    ext, flex, close = floor("Extend Hand"), floor("Flex Hand"), floor("Close Hand")
    assert ext > 1.5 * sea.reach_rmse and max(flex, close) < 0.5 * ext, (ext, flex, close)
