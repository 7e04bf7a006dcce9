"""XDF (LabRecorder's LSL sessions) into an EmgRecording: a file written here by a small XDF
writer, read back with pyxdf; the EMG stream chosen by type or name."""

from __future__ import annotations

import numpy as np
import pytest
import pyxdf  # noqa: F401 - the optional extra [xdf]; these tests need it
from impedance_transfer import emg
from impedance_transfer.emg import RecordingError
from xdf_writer import Stream, write_xdf

FS = 500.0


def _emg_stream(name="Delsys", n=300, labels=("flexor", "extensor"), fs=FS, t0=1234.5):
    rng = np.random.default_rng(3)
    return Stream(
        name, "EMG", labels, fs, rng.normal(size=(n, len(labels))), t0 + np.arange(n) / fs
    )


def _markers():
    return Stream(
        "Markers", "Markers", ["event"], 0, np.arange(5.0)[:, None], 1234.5 + np.arange(5) * 0.3
    )


def test_xdf_round_trip_by_type_and_by_name(tmp_path):
    s = _emg_stream()
    p = write_xdf(tmp_path / "session.xdf", [_markers(), s])
    rec = emg.read_xdf(p)
    assert isinstance(rec, emg.EmgRecording)
    np.testing.assert_array_equal(rec.data, s.data)
    assert rec.fs == FS and rec.channels == ("flexor", "extensor")
    assert rec.source == str(p)
    by_name = emg.read_xdf(p, stream="Delsys")
    np.testing.assert_array_equal(by_name.data, s.data)
    assert isinstance(emg.read_emg(p), emg.EmgRecording)  # dispatch on .xdf


def test_xdf_selection_errors_name_the_file_and_streams(tmp_path):
    p = write_xdf(tmp_path / "two.xdf", [_emg_stream("A"), _emg_stream("B")])
    with pytest.raises(RecordingError, match=r"two\.xdf: 2 streams with type 'EMG'.*'A'.*'B'"):
        emg.read_xdf(p)
    assert emg.read_xdf(p, stream="B").n_samples == 300
    with pytest.raises(RecordingError, match=r"two\.xdf: no stream with name 'C'"):
        emg.read_xdf(p, stream="C")
    p = write_xdf(tmp_path / "markers.xdf", [_markers()])
    with pytest.raises(RecordingError, match=r"markers\.xdf: no stream with type 'EMG'"):
        emg.read_xdf(p)
    with pytest.raises(RecordingError, match=r"markers\.xdf: stream 'Markers' has no regular"):
        emg.read_xdf(p, stream="Markers")


def test_xdf_labels_fall_back_and_rates_are_checked(tmp_path):
    p = write_xdf(tmp_path / "dup.xdf", [_emg_stream(labels=("x", "x"))])
    assert emg.read_xdf(p).channels == ("ch1", "ch2")
    p = write_xdf(tmp_path / "fast.xdf", [_emg_stream(fs=5e6)])
    with pytest.raises(RecordingError, match=r"fast\.xdf: .*not a physical sample rate"):
        emg.read_xdf(p)


def test_corrupt_xdf_is_a_recording_error(tmp_path):
    p = write_xdf(tmp_path / "ok.xdf", [_emg_stream()])
    raw = p.read_bytes()
    bad = tmp_path / "garbage.xdf"
    bad.write_bytes(b"not an xdf file at all" * 4)
    with pytest.raises(RecordingError, match=r"garbage\.xdf: not a readable XDF"):
        emg.read_xdf(bad)
    cut = tmp_path / "truncated.xdf"
    cut.write_bytes(raw[: len(raw) // 2])  # the samples chunk cut: no samples survive
    with pytest.raises(RecordingError, match=r"truncated\.xdf"):
        emg.read_xdf(cut)


def test_teleop_reads_an_xdf_session(tmp_path, capsys):
    from impedance_transfer.cli import main

    t = np.arange(1500) / FS
    burst = (np.sin(2 * np.pi * 0.8 * t) > 0).astype(float)
    rng = np.random.default_rng(4)
    data = rng.normal(size=(t.size, 3)) * np.column_stack(
        [0.1 + burst, 1.1 - burst, np.ones_like(t)]
    )
    s = Stream("Amp", "EMG", ["flexor", "extensor", "trapezius"], FS, data, 50.0 + t)
    p = write_xdf(tmp_path / "live.xdf", [_markers(), s])
    out = tmp_path / "out"
    assert (
        main(["teleop", "--emg", str(p), "--robots", "maccepa", "--no-progress", "--out", str(out)])
        == 0
    )
    assert "live.xdf" in capsys.readouterr().out
    assert (out / "teleop_maccepa.png").is_file()
    assert main(["teleop", "--emg", str(p), "--channels", "flexor,biceps"]) == 2
    err = capsys.readouterr().err
    assert "--channels" in err and "biceps" in err and "trapezius" in err
