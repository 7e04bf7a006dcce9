"""Recordings and their files: raw EMG (:class:`EmgRecording`) and hitting trials
(:class:`TrialRecording`).

Raw EMG: data (N, C) at a sampling rate fs, named channels, optional labelled segments; read
from CSV (:func:`read_csv`), NPZ (:func:`read_npz`) or a BioPatRec ``recSession`` .mat file
(:func:`read_biopatrec`, a :class:`BioPatRecSession` of several movements); :func:`read_emg`
dispatches on the suffix.

Channel convention: activations are ordered (flexor, extensor), the wrist model's u = (u1, u2)
(MODELS.md: A = (0.025, -0.025), flexor first; raising u1 raises q0): :data:`WRIST_CHANNELS`.

Hitting trials (Sec. IV-C). A trial holds what the rig of Fig. 8 measures at 500 Hz: the
hinge (wrist) angle from the magnetic motion sensor and the normalised EMG of the forearm
muscles (0 at rest, 1 at maximum voluntary contraction, as in Sec. IV-B), plus optional
metadata: the start-position label and the impact time with the ball.

Two file formats carry the same fields (:func:`read_trial`, :func:`write_trial`).

CSV (``.csv``): optional metadata lines ``# key: value`` first, then one header line, then
one row per sample::

    # format: impedance-transfer-recording/1
    # start_position_deg: -10
    # impact_time: 0.2314
    # angle_unit: rad
    # sample_rate: 500
    time,angle,emg_flexor,emg_extensor
    0.000,-0.17453,0.0012,0.0031
    ...

Columns: ``time`` [s], ``angle`` [rad, or deg with ``angle_unit: deg``], and one column per
EMG channel named ``emg_<channel>``. Any further ``# key: value`` lines are kept in
``TrialRecording.metadata``.

NPZ (``.npz``): arrays ``time`` (N,), ``angle`` (N,), ``emg`` (N, C), ``channels`` (C,) of
strings, and optional scalars ``start_position_deg``, ``impact_time``, ``sample_rate``,
``angle_unit``.

The reader validates (every problem raises :class:`RecordingError`, a ValueError, whose
message starts with the file name): required columns or arrays present, expected channels
present, equal lengths, numbers parse, no NaN/inf, strictly increasing time, a uniform sample
rate (every interval within ``rate_tolerance`` of the median) that agrees with a declared
``sample_rate``, enough samples, an impact time inside the recording.
"""

from __future__ import annotations

import csv
import io
import math
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import scipy.io

from .filters import _positive, as_signal

__all__ = [
    "BIOPATREC_WRIST_CHANNELS",
    "TRIAL_FORMAT",
    "WRIST_CHANNELS",
    "BioPatRecSession",
    "EmgRecording",
    "RecordingError",
    "TrialRecording",
    "read_biopatrec",
    "read_csv",
    "read_emg",
    "read_npz",
    "read_trial",
    "read_trials",
    "write_csv",
    "write_npz",
    "write_trial",
]

#: Activation order used everywhere: the wrist model's u = (u1 flexor, u2 extensor).
WRIST_CHANNELS: tuple[str, ...] = ("flexor", "extensor")
#: BioPatRec 10mov4chForearmUntargeted: channel 3 is over the flexors, channel 1 over the
#: extensors (shared/data/biopatrec/README.md); 0-based indices in WRIST_CHANNELS order.
BIOPATREC_WRIST_CHANNELS = (2, 0)


# ---------------------------------------------------------------------------------------------
# Raw EMG
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class EmgRecording:
    """Raw EMG: data (N, C) sampled at fs [Hz], named channels, optional labelled segments.

    ``segments`` maps a label (e.g. a movement name, 'rest') to a list of (start, stop)
    sample ranges.
    """

    data: np.ndarray
    fs: float
    channels: tuple[str, ...]
    source: str = ""
    segments: dict[str, list[tuple[int, int]]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        data = as_signal(self.data, "data")
        _positive("fs", self.fs)
        chans = tuple(str(c) for c in self.channels)
        if len(chans) != data.shape[1]:
            raise ValueError(
                f"{len(chans)} channel names {chans} for data with {data.shape[1]} columns"
            )
        if len(set(chans)) != len(chans):
            raise ValueError(f"channel names must be unique, got {chans}")
        object.__setattr__(self, "data", data)
        object.__setattr__(self, "fs", float(self.fs))
        object.__setattr__(self, "channels", chans)

    @property
    def n_samples(self) -> int:
        return self.data.shape[0]

    @property
    def duration(self) -> float:
        return self.n_samples / self.fs

    @property
    def time(self) -> np.ndarray:
        return np.arange(self.n_samples) / self.fs

    def index(self, name: str) -> int:
        try:
            return self.channels.index(name)
        except ValueError:
            raise ValueError(
                f"channel {name!r} not in recording {self.source or '<memory>'}: "
                f"{list(self.channels)}"
            ) from None

    def select(
        self, names: Sequence[str | int], rename: Sequence[str] | None = None
    ) -> EmgRecording:
        """Columns by name or 0-based index, in the given order (optionally renamed)."""
        idx = [n if isinstance(n, (int, np.integer)) else self.index(n) for n in names]
        for i in idx:
            if not 0 <= i < self.data.shape[1]:
                raise ValueError(
                    f"channel index {i} out of range for {self.data.shape[1]} "
                    f"channels in {self.source or '<memory>'}"
                )
        chans = tuple(rename) if rename is not None else tuple(self.channels[i] for i in idx)
        return replace(self, data=self.data[:, idx], channels=chans)

    def segment_mask(self, label: str) -> np.ndarray:
        """Boolean (N,) mask of the samples in the segments labelled ``label``."""
        if label not in self.segments:
            raise ValueError(
                f"no segment {label!r} in {self.source or '<memory>'}; "
                f"labels: {sorted(self.segments)}"
            )
        m = np.zeros(self.n_samples, dtype=bool)
        for a, b in self.segments[label]:
            m[a:b] = True
        return m


def _file(path: Any) -> Path:
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"EMG file {str(p)!r} does not exist or is not a file")
    return p


def _uniform_fs(t: np.ndarray, path: Path, rtol: float = 1e-3) -> float:
    if t.shape[0] < 2:
        raise ValueError(f"{path}: need at least two samples to infer fs from the time column")
    dt = np.diff(t)
    med = float(np.median(dt))
    if not med > 0:
        raise ValueError(f"{path}: time column is not increasing (median step {med!r})")
    bad = np.abs(dt - med) > rtol * med + 1e-12
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ValueError(
            f"{path}: time column is not uniformly sampled: step {dt[i]!r} s at row {i + 1} "
            f"vs median {med!r} s (dropped samples?)"
        )
    return 1.0 / med


def read_csv(path: Any, fs: float | None = None, time_column: str = "time") -> EmgRecording:
    """CSV with a header row: a time column [s] (named ``time_column``) and named channels.

    Without a time column, pass ``fs``. With both, they must agree to 0.1 %.
    """
    p = _file(path)
    with p.open(newline="") as fh:
        reader = csv.reader(fh)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise ValueError(f"{p}: empty CSV file") from None
        rows = []
        for lineno, row in enumerate(reader, start=2):
            if not row or all(not c.strip() for c in row):
                continue
            if len(row) != len(header):
                raise ValueError(
                    f"{p}: line {lineno} has {len(row)} fields, the header has {len(header)}"
                )
            try:
                rows.append([float(c) for c in row])
            except ValueError:
                raise ValueError(f"{p}: line {lineno} has a non-numeric field: {row}") from None
    if not rows:
        raise ValueError(f"{p}: no data rows under the header {header}")
    arr = np.array(rows)
    if not np.all(np.isfinite(arr)):
        i = int(np.argwhere(~np.isfinite(arr))[0, 0])
        raise ValueError(f"{p}: non-finite value on data row {i + 1}")
    if time_column in header:
        j = header.index(time_column)
        f_t = _uniform_fs(arr[:, j], p)
        if fs is not None and abs(_positive("fs", fs) - f_t) > 1e-3 * f_t:
            raise ValueError(f"{p}: fs = {fs} disagrees with the time column ({f_t:.6g} Hz)")
        fs_out = f_t if fs is None else float(fs)
        keep = [i for i in range(len(header)) if i != j]
    else:
        if fs is None:
            raise ValueError(f"{p}: no {time_column!r} column in header {header}; pass fs")
        fs_out = _positive("fs", fs)
        keep = list(range(len(header)))
    if not keep:
        raise ValueError(f"{p}: no channel columns besides {time_column!r}")
    return EmgRecording(arr[:, keep], fs_out, tuple(header[i] for i in keep), source=str(p))


def write_csv(rec: EmgRecording, path: Any, time_column: str = "time") -> Path:
    """Write ``rec`` as CSV (time column first) readable by :func:`read_csv`."""
    p = Path(path)
    with p.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([time_column, *rec.channels])
        for t, row in zip(rec.time, rec.data):
            w.writerow([repr(float(t)), *(repr(float(v)) for v in row)])
    return p


def read_npz(path: Any) -> EmgRecording:
    """NPZ with ``emg`` (N, C), ``fs`` [Hz] (or ``time`` (N,) [s]) and optional ``channels``."""
    p = _file(path)
    try:
        z = np.load(p, allow_pickle=False)
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
        raise ValueError(f"{p}: not a readable NPZ file ({e})") from None
    with z:
        key = next((k for k in ("emg", "data") if k in z.files), None)
        if key is None:
            raise ValueError(f"{p}: no 'emg' (or 'data') array; keys: {z.files}")
        data = np.asarray(z[key], dtype=float)
        if data.ndim == 1:
            data = data[:, None]
        if data.ndim != 2:
            raise ValueError(f"{p}: '{key}' must be (N, C), got shape {data.shape}")
        if "fs" in z.files:
            fs = float(np.asarray(z["fs"]).reshape(-1)[0])
        elif "time" in z.files:
            fs = _uniform_fs(np.asarray(z["time"], dtype=float).reshape(-1), p)
        else:
            raise ValueError(f"{p}: needs 'fs' or 'time'; keys: {z.files}")
        if "channels" in z.files:
            chans = tuple(str(c) for c in np.asarray(z["channels"]).reshape(-1))
        else:
            chans = tuple(f"ch{i + 1}" for i in range(data.shape[1]))
    if not np.all(np.isfinite(data)):
        i = int(np.argwhere(~np.isfinite(data))[0, 0])
        raise ValueError(f"{p}: non-finite sample at row {i}")
    try:
        return EmgRecording(data, fs, chans, source=str(p))
    except ValueError as e:
        raise ValueError(f"{p}: {e}") from None


def write_npz(rec: EmgRecording, path: Any) -> Path:
    """Write ``rec`` as NPZ readable by :func:`read_npz`."""
    p = Path(path)
    np.savez(p, emg=rec.data, fs=np.array(rec.fs), channels=np.array(rec.channels))
    return p


@dataclass(frozen=True)
class BioPatRecSession:
    """A BioPatRec ``recSession``: tdata (N, C, M) of M movements, each nR repetitions of
    ``contraction_time`` s contraction followed by ``rest_time`` s rest (contraction first).
    """

    tdata: np.ndarray
    fs: float
    movements: tuple[str, ...]
    contraction_time: float
    rest_time: float
    repetitions: int
    source: str = ""

    @property
    def channels(self) -> tuple[str, ...]:
        return tuple(f"ch{i + 1}" for i in range(self.tdata.shape[1]))

    def movement_index(self, name: str) -> int:
        for i, m in enumerate(self.movements):
            if m.lower() == name.lower():
                return i
        raise ValueError(f"movement {name!r} not in {self.source}: {list(self.movements)}")

    def _segments(self) -> dict[str, list[tuple[int, int]]]:
        n = self.tdata.shape[0]
        c = int(round(self.contraction_time * self.fs))
        r = int(round(self.rest_time * self.fs))
        con, rest = [], []
        for k in range(self.repetitions):
            a = k * (c + r)
            if a >= n:
                break
            con.append((a, min(a + c, n)))
            if a + c < n:
                rest.append((a + c, min(a + c + r, n)))
        return {"contraction": con, "rest": rest}

    def concatenate(self, names: Sequence[str]) -> EmgRecording:
        """Movements back to back; segments labelled by movement name plus 'contraction'/'rest'."""
        if not names:
            raise ValueError("names must list at least one movement")
        n = self.tdata.shape[0]
        base = self._segments()
        data, segs = [], {"contraction": [], "rest": []}
        for j, name in enumerate(names):
            m = self.movement_index(name)
            data.append(self.tdata[:, :, m])
            off = j * n
            segs.setdefault(self.movements[m], []).append((off, off + n))
            for lab in ("contraction", "rest"):
                segs[lab] += [(a + off, b + off) for a, b in base[lab]]
        return EmgRecording(
            np.concatenate(data),
            self.fs,
            self.channels,
            source=f"{self.source} {list(names)}",
            segments=segs,
        )


def read_biopatrec(path: Any) -> BioPatRecSession:
    """A BioPatRec recSession .mat file (MATLAB v5 struct ``recSession``)."""
    p = _file(path)
    try:
        mat = scipy.io.loadmat(p, squeeze_me=True, struct_as_record=False)
    except (OSError, ValueError, TypeError, IndexError, NotImplementedError) as e:  # not MAT
        raise ValueError(f"{p}: not a readable MATLAB .mat file ({e})") from None
    if "recSession" not in mat:
        keys = [k for k in mat if not k.startswith("__")]
        raise ValueError(f"{p}: no 'recSession' struct (BioPatRec); variables: {keys}")
    r = mat["recSession"]
    fields = set(getattr(r, "_fieldnames", []))
    missing = {"sF", "tdata", "mov"} - fields
    if missing:
        raise ValueError(f"{p}: recSession lacks field(s) {sorted(missing)}; has {sorted(fields)}")
    tdata = np.asarray(r.tdata, dtype=float)
    if tdata.ndim == 2:
        tdata = tdata[:, :, None]
    if tdata.ndim != 3:
        raise ValueError(
            f"{p}: recSession.tdata must be (samples, channels, movements), got shape {tdata.shape}"
        )
    movs = tuple(str(m) for m in np.atleast_1d(r.mov))
    if len(movs) != tdata.shape[2]:
        raise ValueError(
            f"{p}: {len(movs)} movement names for tdata with {tdata.shape[2]} movements"
        )
    if not np.all(np.isfinite(tdata)):
        raise ValueError(f"{p}: recSession.tdata contains non-finite samples")
    fs = float(r.sF)
    if not fs > 0:
        raise ValueError(f"{p}: recSession.sF = {r.sF!r} is not a positive sampling rate")
    ct = float(getattr(r, "cT", tdata.shape[0] / fs))
    rt = float(getattr(r, "rT", 0.0))
    nr = int(getattr(r, "nR", 1))
    return BioPatRecSession(tdata, fs, movs, ct, rt, nr, source=str(p))


def read_emg(path: Any, **kw: Any) -> EmgRecording | BioPatRecSession:
    """Dispatch on the suffix: .csv, .npz, or .mat (BioPatRec session)."""
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == ".csv":
        return read_csv(p, **kw)
    if suffix == ".npz":
        return read_npz(p)
    if suffix == ".mat":
        return read_biopatrec(p)
    raise ValueError(f"EMG file {str(p)!r}: unknown format {suffix!r} (use .csv, .npz or .mat)")


# ---------------------------------------------------------------------------------------------
# Hitting trials
# ---------------------------------------------------------------------------------------------
#: The format tag of a hitting-trial file (``# format:`` line, ``format`` array).
TRIAL_FORMAT = "impedance-transfer-recording/1"
_META_FLOAT = ("start_position_deg", "impact_time", "sample_rate")


class RecordingError(ValueError):
    """A recording file is malformed; the message names the file and the problem."""

    def __init__(self, source: str | Path, problem: str) -> None:
        self.source = str(source)
        self.problem = problem
        super().__init__(f"{source}: {problem}")


@dataclass(frozen=True)
class TrialRecording:
    """One hitting trial.

    time (N,) [s], strictly increasing, uniform; angle (N,) [rad]; emg (N, C) normalised
    activations, column c is channel ``channels[c]``; start_position_deg: the start-position
    label [deg] or None; impact_time [s] or None; source: where it was read from (for error
    messages); metadata: any further key/value pairs of the file.
    """

    time: np.ndarray
    angle: np.ndarray
    emg: np.ndarray
    channels: tuple[str, ...] = WRIST_CHANNELS
    start_position_deg: float | None = None
    impact_time: float | None = None
    source: str = "<memory>"
    metadata: dict[str, str] = field(default_factory=dict)

    @property
    def n_samples(self) -> int:
        return int(self.time.shape[0])

    @property
    def dt(self) -> float:
        """Sample interval [s] (median of the intervals)."""
        return float(np.median(np.diff(self.time)))

    @property
    def sample_rate(self) -> float:
        return 1.0 / self.dt

    def channel(self, name: str) -> np.ndarray:
        if name not in self.channels:
            raise ValueError(f"{self.source}: no EMG channel {name!r}; has {list(self.channels)}")
        return self.emg[:, self.channels.index(name)]

    def commands(self, channels: Sequence[str] = WRIST_CHANNELS) -> np.ndarray:
        """EMG columns in the given channel order, (N, len(channels)): the wrist commands."""
        return np.stack([self.channel(c) for c in channels], axis=1)

    def validated(self, **kw: Any) -> TrialRecording:
        """Run the reader's checks on an in-memory recording; returns it (arrays as float)."""
        return _validate(
            self.source,
            self.time,
            self.angle,
            self.emg,
            self.channels,
            self.start_position_deg,
            self.impact_time,
            declared_rate=None,
            metadata=self.metadata,
            **kw,
        )


# ---------------------------------------------------------------------------------------------
# Hitting trials: validation
# ---------------------------------------------------------------------------------------------


def _validate(
    source: str | Path,
    time: Any,
    angle: Any,
    emg: Any,
    channels: Sequence[str],
    start_position_deg: float | None,
    impact_time: float | None,
    *,
    declared_rate: float | None,
    metadata: dict[str, str],
    expected_channels: Sequence[str] | None = WRIST_CHANNELS,
    expected_rate: float | None = None,
    rate_tolerance: float = 0.01,
    min_samples: int = 10,
) -> TrialRecording:
    def fail(problem: str) -> RecordingError:
        return RecordingError(source, problem)

    t = np.asarray(time, dtype=float)
    q = np.asarray(angle, dtype=float)
    e = np.asarray(emg, dtype=float)
    if t.ndim != 1:
        raise fail(f"time must be one-dimensional, got shape {t.shape}")
    if q.ndim != 1:
        raise fail(f"angle must be one-dimensional, got shape {q.shape}")
    if e.ndim == 1:
        e = e.reshape(-1, 1)
    if e.ndim != 2:
        raise fail(f"emg must be (samples, channels), got shape {e.shape}")
    channels = tuple(str(c) for c in channels)
    if e.shape[1] != len(channels):
        raise fail(f"emg has {e.shape[1]} columns but {len(channels)} channel names {channels}")
    if len(set(channels)) != len(channels):
        raise fail(f"duplicate EMG channel names {channels}")
    if len(channels) == 0:
        raise fail("no EMG channels")
    if expected_channels is not None:
        missing = [c for c in expected_channels if c not in channels]
        if missing:
            raise fail(f"missing EMG channel(s) {missing}; found {list(channels)}")
    n = t.shape[0]
    if q.shape[0] != n or e.shape[0] != n:
        raise fail(
            f"lengths differ: time has {n} samples, angle {q.shape[0]}, emg {e.shape[0]}"
        )
    if n < min_samples:
        raise fail(f"only {n} samples, need at least {min_samples}")
    for name, arr in (("time", t), ("angle", q), ("emg", e)):
        bad = ~np.isfinite(arr)
        if np.any(bad):
            idx = np.argwhere(bad)[0]
            row = int(idx[0])
            where = f"sample {row}" + (f", channel {channels[int(idx[1])]!r}" if arr.ndim == 2 else "")
            raise fail(f"{name} has a non-finite value ({arr[tuple(idx)]!r}) at {where}")
    d = np.diff(t)
    if np.any(d <= 0):
        i = int(np.argmax(d <= 0))
        raise fail(
            f"time is not strictly increasing at sample {i + 1} "
            f"({t[i]!r} -> {t[i + 1]!r})"
        )
    med = float(np.median(d))
    dev = np.abs(d - med) / med
    if np.any(dev > rate_tolerance):
        i = int(np.argmax(dev))
        raise fail(
            f"sample rate is not uniform: interval {i} -> {i + 1} is {d[i]:.6g} s, the median "
            f"is {med:.6g} s ({100 * dev[i]:.1f}% off, tolerance {100 * rate_tolerance:.1f}%)"
        )
    rate = 1.0 / med
    for label, r in (("declared sample_rate", declared_rate), ("expected sample rate", expected_rate)):
        if r is not None and abs(rate - r) > rate_tolerance * r:
            raise fail(f"{label} is {r:g} Hz but the time column gives {rate:.6g} Hz")
    if impact_time is not None:
        it = float(impact_time)
        if not math.isfinite(it) or not (t[0] <= it <= t[-1]):
            raise fail(f"impact_time {impact_time!r} lies outside the recording [{t[0]}, {t[-1]}] s")
    if start_position_deg is not None and not math.isfinite(float(start_position_deg)):
        raise fail(f"start_position_deg is not finite: {start_position_deg!r}")
    return TrialRecording(
        time=t,
        angle=q,
        emg=np.ascontiguousarray(e),
        channels=channels,
        start_position_deg=None if start_position_deg is None else float(start_position_deg),
        impact_time=None if impact_time is None else float(impact_time),
        source=str(source),
        metadata=dict(metadata),
    )


def _meta_float(source: Path, meta: dict[str, str], key: str) -> float | None:
    if key not in meta or meta[key].strip().lower() in ("", "none", "nan"):
        return None
    try:
        return float(meta[key])
    except ValueError:
        raise RecordingError(source, f"metadata {key!r} is not a number: {meta[key]!r}") from None


def _angle_scale(source: Path, unit: str | None) -> float:
    u = (unit or "rad").strip().lower()
    if u in ("rad", "radian", "radians"):
        return 1.0
    if u in ("deg", "degree", "degrees"):
        return math.pi / 180.0
    raise RecordingError(source, f"angle_unit must be 'rad' or 'deg', got {unit!r}")


# ---------------------------------------------------------------------------------------------
# Hitting trials: readers
# ---------------------------------------------------------------------------------------------


def _read_trial_csv(path: Path) -> tuple[dict[str, str], list[str], np.ndarray]:
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise RecordingError(path, "is not a text (CSV) file") from None
    meta: dict[str, str] = {}
    lines = text.splitlines()
    k = 0
    while k < len(lines) and (lines[k].startswith("#") or not lines[k].strip()):
        body = lines[k].lstrip("#").strip()
        if body:
            if ":" not in body:
                raise RecordingError(path, f"line {k + 1}: metadata must read '# key: value', got {lines[k]!r}")
            key, value = body.split(":", 1)
            meta[key.strip()] = value.strip()
        k += 1
    if k == len(lines):
        raise RecordingError(path, "has no header line (expected e.g. 'time,angle,emg_flexor,emg_extensor')")
    reader = csv.reader(io.StringIO("\n".join(lines[k:])))
    header = [h.strip() for h in next(reader)]
    rows: list[list[float]] = []
    for r, row in enumerate(reader):
        line_no = k + 2 + r
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise RecordingError(
                path, f"line {line_no}: {len(row)} fields, the header has {len(header)}"
            )
        try:
            rows.append([float(c) for c in row])
        except ValueError:
            raise RecordingError(path, f"line {line_no}: not a number in {row!r}") from None
    data = np.array(rows, dtype=float).reshape(-1, len(header))
    return meta, header, data


def read_trial(
    path: str | Path,
    *,
    expected_channels: Sequence[str] | None = WRIST_CHANNELS,
    expected_rate: float | None = None,
    rate_tolerance: float = 0.01,
    min_samples: int = 10,
) -> TrialRecording:
    """Read and validate one recording (``.csv`` or ``.npz``); angle returned in rad.

    expected_channels: EMG channels that must be present (None: any, at least one);
    expected_rate: sample rate [Hz] the file must have (None: any uniform rate);
    rate_tolerance: relative tolerance on each sample interval and on the rate.
    Raises RecordingError (a ValueError) naming the file and the problem.
    """
    path = Path(path)
    if not path.is_file():
        raise RecordingError(path, "no such file")
    checks = {
        "expected_channels": expected_channels,
        "expected_rate": expected_rate,
        "rate_tolerance": rate_tolerance,
        "min_samples": min_samples,
    }
    suffix = path.suffix.lower()
    if suffix == ".csv":
        meta, header, data = _read_trial_csv(path)
        for col in ("time", "angle"):
            if col not in header:
                raise RecordingError(path, f"missing column {col!r}; header is {header}")
        if len(set(header)) != len(header):
            raise RecordingError(path, f"duplicate column names in header {header}")
        emg_cols = [h for h in header if h.startswith("emg_")]
        unknown = [h for h in header if h not in ("time", "angle") and h not in emg_cols]
        if unknown:
            raise RecordingError(path, f"unknown column(s) {unknown}; EMG columns must be named emg_<channel>")
        if not emg_cols:
            raise RecordingError(path, f"no EMG columns (named emg_<channel>) in header {header}")
        col = {h: i for i, h in enumerate(header)}
        time = data[:, col["time"]]
        angle = data[:, col["angle"]] * _angle_scale(path, meta.get("angle_unit"))
        emg = data[:, [col[h] for h in emg_cols]]
        channels = [h[4:] for h in emg_cols]
    elif suffix == ".npz":
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files}
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:  # not an NPZ
            raise RecordingError(path, f"cannot be read as NPZ ({type(exc).__name__}: {exc})") from None
        for key in ("time", "angle", "emg", "channels"):
            if key not in arrays:
                raise RecordingError(path, f"missing array {key!r}; has {sorted(arrays)}")
        meta = {
            k: str(np.asarray(v).item())
            for k, v in arrays.items()
            if k not in ("time", "angle", "emg", "channels") and np.asarray(v).ndim == 0
        }
        time = arrays["time"]
        angle = np.asarray(arrays["angle"], dtype=float) * _angle_scale(path, meta.get("angle_unit"))
        emg = arrays["emg"]
        channels = [str(c) for c in np.atleast_1d(arrays["channels"])]
    else:
        raise RecordingError(path, f"unknown recording format {suffix!r} (expected .csv or .npz)")
    if meta.get("format", TRIAL_FORMAT) != TRIAL_FORMAT:
        raise RecordingError(path, f"format {meta['format']!r} is not {TRIAL_FORMAT!r}")
    declared = _meta_float(path, meta, "sample_rate")
    start = _meta_float(path, meta, "start_position_deg")
    impact = _meta_float(path, meta, "impact_time")
    extra = {k: v for k, v in meta.items() if k not in _META_FLOAT + ("format", "angle_unit")}
    return _validate(
        path, time, angle, emg, channels, start, impact,
        declared_rate=declared, metadata=extra, **checks,
    )


def read_trials(
    directory: str | Path, pattern: str = "*", **kw: Any
) -> list[TrialRecording]:
    """Read every ``.csv``/``.npz`` recording in a directory (sorted by name).

    Raises RecordingError for the first malformed file, and when none is found.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise RecordingError(directory, "is not a directory")
    files = sorted(
        p for p in directory.glob(pattern) if p.is_file() and p.suffix.lower() in (".csv", ".npz")
    )
    if not files:
        raise RecordingError(directory, f"holds no .csv or .npz recordings matching {pattern!r}")
    return [read_trial(p, **kw) for p in files]


# ---------------------------------------------------------------------------------------------
# Hitting trials: writer
# ---------------------------------------------------------------------------------------------


def write_trial(rec: TrialRecording, path: str | Path, *, precision: int = 9) -> Path:
    """Write a recording as CSV or NPZ (by the suffix); angle stored in rad.

    The recording is validated first (without the channel-set check), so a writer never
    produces a file its reader rejects.
    """
    path = Path(path)
    rec = rec.validated(expected_channels=None, min_samples=1)
    suffix = path.suffix.lower()
    path.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".csv":
        out = io.StringIO()
        out.write(f"# format: {TRIAL_FORMAT}\n")
        if rec.start_position_deg is not None:
            out.write(f"# start_position_deg: {rec.start_position_deg:.{precision}g}\n")
        if rec.impact_time is not None:
            out.write(f"# impact_time: {rec.impact_time:.{precision}g}\n")
        out.write("# angle_unit: rad\n")
        out.write(f"# sample_rate: {rec.sample_rate:.{precision}g}\n")
        for k, v in rec.metadata.items():
            out.write(f"# {k}: {v}\n")
        out.write(",".join(["time", "angle"] + [f"emg_{c}" for c in rec.channels]) + "\n")
        data = np.column_stack([rec.time, rec.angle, rec.emg])
        np.savetxt(out, data, delimiter=",", fmt=f"%.{precision}g")
        path.write_text(out.getvalue())
    elif suffix == ".npz":
        extra: dict[str, Any] = {"format": TRIAL_FORMAT, "angle_unit": "rad",
                                 "sample_rate": rec.sample_rate}
        if rec.start_position_deg is not None:
            extra["start_position_deg"] = rec.start_position_deg
        if rec.impact_time is not None:
            extra["impact_time"] = rec.impact_time
        extra.update({k: str(v) for k, v in rec.metadata.items()})
        np.savez(path, time=rec.time, angle=rec.angle, emg=rec.emg,
                 channels=np.array(rec.channels), **extra)
    else:
        raise ValueError(f"path must end in .csv or .npz, got {str(path)!r}")
    return path
