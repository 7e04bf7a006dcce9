"""Every reader of emg.io raises RecordingError, naming the file, for a file it cannot use:
truncated or byte-flipped files, the wrong format behind a suffix, non-UTF-8 text, and
physically impossible metadata. Each corrupt file is written here."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.io
from impedance_transfer import emg
from impedance_transfer.emg import RecordingError, TrialRecording

FS = 500.0


@pytest.fixture
def rec():
    rng = np.random.default_rng(0)
    return emg.EmgRecording(rng.normal(size=(400, 2)), FS, ("flexor", "extensor"))


@pytest.fixture
def trial():
    t = np.arange(200) / FS
    e = np.column_stack([0.5 + 0.4 * np.sin(t), 0.5 - 0.4 * np.sin(t)])
    return TrialRecording(t, 0.3 * np.sin(4 * t), e)


def _biopatrec(path, *, compress=True, **override):
    rng = np.random.default_rng(1)
    fields = {
        "sF": 2000.0,
        "tdata": rng.normal(size=(4000, 4, 2)),
        "mov": np.array(["Flex Hand", "Extend Hand"], dtype=object),
        "cT": 1.0,
        "rT": 1.0,
        "nR": 1.0,
    }
    fields.update(override)
    scipy.io.savemat(path, {"recSession": fields}, do_compression=compress)
    return path


def _flip(path, offset, mask=0xFF):
    raw = bytearray(path.read_bytes())
    raw[offset] ^= mask
    path.write_bytes(bytes(raw))
    return path


def _npy_payload(raw: bytes) -> int:
    """Offset of the first data byte of the first array in an uncompressed NPZ."""
    head = raw.index(b"\x93NUMPY")
    header_len = int.from_bytes(raw[head + 8 : head + 10], "little")
    return head + 10 + header_len


def test_recording_error_is_one_documented_value_error():
    assert issubclass(RecordingError, ValueError)
    e = RecordingError("x.csv", "broken")
    assert str(e) == "x.csv: broken" and e.source == "x.csv" and e.problem == "broken"


# -- .mat (BioPatRec) --------------------------------------------------------------------------


def test_valid_biopatrec_reads(tmp_path):
    s = emg.read_biopatrec(_biopatrec(tmp_path / "ok.mat"))
    assert s.tdata.shape == (4000, 4, 2) and s.fs == 2000.0 and s.repetitions == 1


@pytest.mark.parametrize("keep", [0.5, 0.9, 0.99])
def test_truncated_mat(tmp_path, keep):
    p = _biopatrec(tmp_path / "cut.mat")
    raw = p.read_bytes()
    p.write_bytes(raw[: int(keep * len(raw))])
    with pytest.raises(RecordingError, match=r"cut\.mat: not a readable MATLAB"):
        emg.read_biopatrec(p)


def test_byte_flipped_compressed_mat(tmp_path):
    p = _biopatrec(tmp_path / "flip.mat")
    _flip(p, len(p.read_bytes()) // 2)  # inside the zlib stream: its checksum fails
    with pytest.raises(RecordingError, match=r"flip\.mat: not a readable MATLAB"):
        emg.read_biopatrec(p)


@pytest.mark.parametrize(
    "override, problem",
    [
        ({"sF": 0.0}, "not a physical sample rate"),
        ({"sF": -2000.0}, "not a physical sample rate"),
        ({"sF": np.inf}, "not a physical sample rate"),
        ({"sF": 2e7}, "not a physical sample rate"),
        ({"nR": -3.0}, "not a positive number of repetitions"),
        ({"nR": 1.5}, "not a positive number of repetitions"),
        ({"cT": -1.0}, "not a positive contraction time"),
        ({"rT": -1.0}, "not a rest time"),
        ({"tdata": np.zeros((0, 4, 2))}, "empty"),
    ],
)
def test_impossible_biopatrec_metadata(tmp_path, override, problem):
    p = _biopatrec(tmp_path / "meta.mat", **override)
    with pytest.raises(RecordingError, match=rf"meta\.mat: .*{problem}"):
        emg.read_biopatrec(p)


# -- .npz ---------------------------------------------------------------------------------------


def test_byte_flipped_npz_fails_when_read(tmp_path, rec, trial):
    """A flipped data byte of a stored (uncompressed) member passes np.load and fails its CRC
    when the array is read: it must still be a RecordingError."""
    p = emg.write_npz(rec, tmp_path / "flip.npz")
    _flip(p, _npy_payload(p.read_bytes()) + 16, 0x01)
    with pytest.raises(RecordingError, match=r"flip\.npz: cannot be read as NPZ.*BadZipFile"):
        emg.read_npz(p)
    p = emg.write_trial(trial, tmp_path / "tflip.npz")
    _flip(p, _npy_payload(p.read_bytes()) + 16, 0x01)
    with pytest.raises(RecordingError, match=r"tflip\.npz: cannot be read as NPZ"):
        emg.read_trial(p)


def test_truncated_npz(tmp_path, rec):
    p = emg.write_npz(rec, tmp_path / "cut.npz")
    raw = p.read_bytes()
    p.write_bytes(raw[: len(raw) // 2])
    with pytest.raises(RecordingError, match=r"cut\.npz: cannot be read as NPZ"):
        emg.read_npz(p)


def test_npy_renamed_npz(tmp_path, rec, trial):
    p = tmp_path / "array.npy"
    np.save(p, rec.data)
    q = p.rename(tmp_path / "array.npz")
    with pytest.raises(RecordingError, match=r"array\.npz: is a single \.npy array"):
        emg.read_npz(q)
    with pytest.raises(RecordingError, match=r"array\.npz: is a single \.npy array"):
        emg.read_trial(q)


@pytest.mark.parametrize("fs", [0.0, -500.0, math.inf, math.nan, 2e6])
def test_npz_impossible_rate(tmp_path, rec, fs):
    p = tmp_path / "rate.npz"
    np.savez(p, emg=rec.data, fs=np.array(fs))
    with pytest.raises(RecordingError, match=r"rate\.npz: fs .* not a physical sample rate"):
        emg.read_npz(p)


@pytest.mark.parametrize("shape", [(0, 2), (10, 0), (0,)])
def test_npz_empty_emg(tmp_path, shape):
    p = tmp_path / "empty.npz"
    np.savez(p, emg=np.zeros(shape), fs=np.array(FS))
    with pytest.raises(RecordingError, match=r"empty\.npz: EMG is empty"):
        emg.read_npz(p)


def test_npz_non_numeric_emg(tmp_path):
    p = tmp_path / "text.npz"
    np.savez(p, emg=np.array(["a", "b"]), fs=np.array(FS))
    with pytest.raises(RecordingError, match=r"text\.npz: 'emg' is not numeric"):
        emg.read_npz(p)


# -- .csv ---------------------------------------------------------------------------------------


def test_non_utf8_csv(tmp_path):
    p = tmp_path / "latin1.csv"
    p.write_bytes("time,fléxor\n0.000,1\n0.002,2\n".encode("latin-1"))
    with pytest.raises(RecordingError, match=r"latin1\.csv: is not UTF-8 text \(byte 0xe9"):
        emg.read_csv(p)
    p = tmp_path / "trial_latin1.csv"
    p.write_bytes("# note: café\ntime,angle,emg_flexor\n".encode("latin-1"))
    with pytest.raises(RecordingError, match=r"trial_latin1\.csv: is not UTF-8 text"):
        emg.read_trial(p)
    p = tmp_path / "binary.csv"
    p.write_bytes(bytes(range(256)))
    with pytest.raises(RecordingError, match=r"binary\.csv"):
        emg.read_csv(p)


def test_csv_time_in_the_wrong_unit_is_unphysical(tmp_path):
    """Time in microseconds read as seconds: 500 kHz is possible, 500 MHz is not."""
    p = tmp_path / "us.csv"
    t = np.arange(20) * 2e-9
    p.write_text("time,flexor\n" + "".join(f"{a!r},{i}\n" for i, a in enumerate(t.tolist())))
    with pytest.raises(RecordingError, match=r"us\.csv: .*not a physical sample rate"):
        emg.read_csv(p)
    q = tmp_path / "nofs.csv"
    q.write_text("flexor\n1\n2\n")
    with pytest.raises(RecordingError, match=r"nofs\.csv: fs .*not a physical"):
        emg.read_csv(q, fs=-1.0)


@pytest.mark.parametrize("rate", ["0", "-500", "inf", "5e7"])
def test_trial_declared_rate_impossible(tmp_path, trial, rate):
    p = emg.write_trial(trial, tmp_path / "t.csv")
    text = p.read_text().replace("# sample_rate: 500", f"# sample_rate: {rate}")
    p.write_text(text)
    with pytest.raises(RecordingError, match=r"t\.csv: declared sample_rate .*not a physical"):
        emg.read_trial(p)


def test_errors_from_every_reader_are_recording_errors(tmp_path):
    missing = tmp_path / "missing.npz"
    for reader in (emg.read_csv, emg.read_npz, emg.read_biopatrec, emg.read_emg, emg.read_trial):
        with pytest.raises(RecordingError, match="missing.npz"):
            reader(missing)
    with pytest.raises(RecordingError, match=r"x\.wav: unknown format"):
        emg.read_emg(tmp_path / "x.wav")
    r = emg.EmgRecording(np.zeros((3, 1)), FS, ("a",), source="s.csv")
    with pytest.raises(RecordingError, match=r"s\.csv: no channel 'b'"):
        r.select(["b"])
