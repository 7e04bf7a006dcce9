"""Recording format, validating reader, writer, and preprocessing (Sec. IV-C)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from impedance_transfer.emg.io import (
    RecordingError,
    TrialRecording,
    read_trial,
    read_trials,
    write_trial,
)
from impedance_transfer.studies.human_hitting.preprocessing import (
    PreprocessSettings,
    align_trial,
    butter_smooth,
    detect_impact,
    interval_average,
    mean_trajectories,
)


def make_recording(n: int = 200, fs: float = 500.0, seed: int = 0) -> TrialRecording:
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs
    q = np.deg2rad(-10 + 50 * (t / t[-1]) ** 2)  # reaches 40 deg, crosses 34 deg
    emg = np.clip(rng.uniform(0, 1, (n, 2)), 0, 1)
    return TrialRecording(
        time=t, angle=q, emg=emg, start_position_deg=-10.0, impact_time=None, source="mem"
    )


@pytest.mark.parametrize("suffix", [".csv", ".npz"])
def test_roundtrip(tmp_path, suffix):
    rec = make_recording()
    p = write_trial(rec, tmp_path / f"trial{suffix}")
    back = read_trial(p)
    np.testing.assert_allclose(back.time, rec.time, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(back.angle, rec.angle, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(back.emg, rec.emg, rtol=1e-8, atol=1e-12)
    assert back.channels == ("flexor", "extensor")
    assert back.start_position_deg == -10.0 and back.impact_time is None
    assert abs(back.sample_rate - 500.0) < 1e-6


def test_csv_degrees_and_metadata(tmp_path):
    p = tmp_path / "deg.csv"
    rows = "\n".join(f"{k / 500:.6f},{k * 0.1:.6f},0.1,0.2" for k in range(20))
    p.write_text(
        "# angle_unit: deg\n# impact_time: 0.01\n# operator: x\n"
        "time,angle,emg_flexor,emg_extensor\n" + rows + "\n"
    )
    r = read_trial(p)
    assert math.isclose(r.angle[10], math.radians(1.0), rel_tol=1e-9)
    assert r.impact_time == 0.01 and r.metadata == {"operator": "x"}


def _write_csv(path, header, rows, meta=""):
    path.write_text(meta + header + "\n" + "\n".join(rows) + "\n")
    return path


GOOD_ROWS = [f"{k / 500:.6f},0.0,0.1,0.2" for k in range(20)]


@pytest.mark.parametrize(
    "header,rows,meta,problem",
    [
        (
            "time,angle,emg_flexor",
            GOOD_ROWS and [r.rsplit(",", 1)[0] for r in GOOD_ROWS],
            "",
            "missing EMG channel(s) ['extensor']",
        ),
        (
            "time,emg_flexor,emg_extensor",
            [r.split(",", 1)[0] + ",0.1,0.2" for r in GOOD_ROWS],
            "",
            "missing column 'angle'",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS[:5] + ["0.010000,nan,0.1,0.2"] + GOOD_ROWS[6:],
            "",
            "non-finite",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS[:5] + [GOOD_ROWS[3]] + GOOD_ROWS[6:],
            "",
            "not strictly increasing",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS[:5] + ["0.0105,0.0,0.1,0.2"] + GOOD_ROWS[6:],
            "",
            "not uniform",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS,
            "# sample_rate: 1000\n",
            "declared sample_rate is 1000 Hz",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS[:5] + ["0.01,0.0,0.1"] + GOOD_ROWS[6:],
            "",
            "3 fields, the header has 4",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS[:5] + ["0.01,abc,0.1,0.2"],
            "",
            "not a number",
        ),
        (
            "time,angle,emg_flexor,emg_extensor",
            GOOD_ROWS,
            "# impact_time: 5\n",
            "impact_time 5.0 lies outside",
        ),
        ("time,angle,emg_flexor,emg_extensor", GOOD_ROWS[:4], "", "only 4 samples"),
    ],
)
def test_malformed_csv_names_file_and_problem(tmp_path, header, rows, meta, problem):
    p = _write_csv(tmp_path / "bad.csv", header, rows, meta)
    with pytest.raises(RecordingError) as e:
        read_trial(p)
    assert str(p) in str(e.value) and problem in str(e.value), str(e.value)
    assert isinstance(e.value, ValueError)


def test_malformed_npz(tmp_path):
    rec = make_recording()
    p = tmp_path / "short.npz"
    np.savez(p, time=rec.time, angle=rec.angle[:-3], emg=rec.emg, channels=np.array(rec.channels))
    with pytest.raises(RecordingError, match=r"short\.npz: lengths differ: time has 200"):
        read_trial(p)
    p2 = tmp_path / "noemg.npz"
    np.savez(p2, time=rec.time, angle=rec.angle, channels=np.array(rec.channels))
    with pytest.raises(RecordingError, match=r"noemg\.npz: missing array 'emg'"):
        read_trial(p2)
    p3 = tmp_path / "junk.npz"
    p3.write_bytes(b"not a zip")
    with pytest.raises(RecordingError, match=r"junk\.npz: cannot be read as NPZ"):
        read_trial(p3)


def test_directory_errors(tmp_path):
    with pytest.raises(RecordingError, match="holds no .csv or .npz"):
        read_trials(tmp_path)
    with pytest.raises(RecordingError, match="unknown recording format"):
        (tmp_path / "x.txt").write_text("1")
        read_trial(tmp_path / "x.txt")


def test_butterworth_is_zero_phase_and_smooths():
    fs = 500.0
    t = np.arange(400) / fs
    x = np.sin(2 * np.pi * 3 * t)
    noisy = x + 0.2 * np.random.default_rng(1).standard_normal(t.size)
    y = butter_smooth(noisy, 30.0, fs)
    # zero phase: no lag of the 3 Hz component; noise removed
    lag = np.argmax(np.correlate(y, x, "full")) - (t.size - 1)
    assert lag == 0
    assert np.std(y[50:-50] - x[50:-50]) < 0.25 * np.std(noisy - x)
    with pytest.raises(ValueError, match="cutoff_hz"):
        butter_smooth(x, 300.0, fs)


def test_detect_impact_and_interval_average():
    t = np.linspace(0, 1, 11)
    assert math.isclose(detect_impact(t, t * 2, 1.05), 0.525)
    assert detect_impact(t, t, 2.0) is None
    tau = np.arange(10) * 0.1
    y = np.arange(10.0)  # held over [tau_k, tau_k + 0.1)
    avg = interval_average(tau, y, np.array([0.0, 0.2, 0.5]))
    np.testing.assert_allclose(avg, [0.5, 3.0])


def test_alignment_and_means():
    fs = 500.0
    recs = []
    for k, shift in enumerate((0.0, 0.012, 0.03)):
        t = np.arange(250) / fs
        tt = np.clip(t - 0.1 - shift, 0, None)
        q = np.deg2rad(-10 + 1000 * tt**2)  # crosses 34 deg at tt = sqrt(0.044)
        emg = np.column_stack([np.where(tt > 0, 1.0, 0.0), np.zeros_like(t)])
        recs.append(
            TrialRecording(time=t, angle=q, emg=emg, start_position_deg=-10.0, source=f"r{k}")
        )
    s = PreprocessSettings(horizon=0.2, dt=0.01, angle_cutoff_hz=60, emg_cutoff_hz=60)
    al = [align_trial(r, s) for r in recs]
    imp = np.array([a.impact_time for a in al])
    np.testing.assert_allclose(imp - imp[0], [0.0, 0.012, 0.03], atol=1e-3)
    m = mean_trajectories(al, s)
    assert len(m) == 1 and m[0].n_trials == 3 and m[0].states.shape == (21, 2)
    assert abs(math.degrees(m[0].states[-1, 0]) - 34.0) < 0.3
    assert m[0].q_std.max() < math.radians(0.5)  # aligned trials coincide
    # velocity of the smoothed angle matches the analytic one near impact
    assert abs(m[0].states[-1, 1] - math.radians(2000 * math.sqrt(0.044))) < 0.1


def test_no_impact_is_an_error_naming_the_file():
    t = np.arange(200) / 500.0
    rec = TrialRecording(time=t, angle=np.zeros_like(t), emg=np.zeros((200, 2)), source="flat.csv")
    with pytest.raises(RecordingError, match=r"flat\.csv: no impact"):
        align_trial(rec)
