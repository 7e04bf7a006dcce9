"""Recordings of human hitting trials (Sec. IV-C): format, validating reader, writer.

A trial holds what the rig of Fig. 8 measures at 500 Hz: the hinge (wrist) angle from the
magnetic motion sensor and the normalised EMG of the forearm muscles (0 at rest, 1 at maximum
voluntary contraction, as in Sec. IV-B), plus optional metadata: the start-position label and
the impact time with the ball.

Two file formats carry the same fields.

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
``Recording.metadata``.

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
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "DEFAULT_CHANNELS",
    "FORMAT_TAG",
    "Recording",
    "RecordingError",
    "read_recording",
    "read_recordings",
    "write_recording",
]

FORMAT_TAG = "impedance-transfer-recording/1"
#: EMG channels of the wrist rig, flexor first (the wrist model's muscle order, MODELS.md).
DEFAULT_CHANNELS: tuple[str, ...] = ("flexor", "extensor")
_META_FLOAT = ("start_position_deg", "impact_time", "sample_rate")


class RecordingError(ValueError):
    """A recording file is malformed; the message names the file and the problem."""

    def __init__(self, source: str | Path, problem: str) -> None:
        self.source = str(source)
        self.problem = problem
        super().__init__(f"{source}: {problem}")


@dataclass(frozen=True)
class Recording:
    """One hitting trial.

    time (N,) [s], strictly increasing, uniform; angle (N,) [rad]; emg (N, C) normalised
    activations, column c is channel ``channels[c]``; start_position_deg: the start-position
    label [deg] or None; impact_time [s] or None; source: where it was read from (for error
    messages); metadata: any further key/value pairs of the file.
    """

    time: np.ndarray
    angle: np.ndarray
    emg: np.ndarray
    channels: tuple[str, ...] = DEFAULT_CHANNELS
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

    def commands(self, channels: Sequence[str] = DEFAULT_CHANNELS) -> np.ndarray:
        """EMG columns in the given channel order, (N, len(channels)): the wrist commands."""
        return np.stack([self.channel(c) for c in channels], axis=1)

    def validated(self, **kw: Any) -> Recording:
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
# Validation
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
    expected_channels: Sequence[str] | None = DEFAULT_CHANNELS,
    expected_rate: float | None = None,
    rate_tolerance: float = 0.01,
    min_samples: int = 10,
) -> Recording:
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
    return Recording(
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
# Readers
# ---------------------------------------------------------------------------------------------


def _read_csv(path: Path) -> tuple[dict[str, str], list[str], np.ndarray]:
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


def read_recording(
    path: str | Path,
    *,
    expected_channels: Sequence[str] | None = DEFAULT_CHANNELS,
    expected_rate: float | None = None,
    rate_tolerance: float = 0.01,
    min_samples: int = 10,
) -> Recording:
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
        meta, header, data = _read_csv(path)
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
    if meta.get("format", FORMAT_TAG) != FORMAT_TAG:
        raise RecordingError(path, f"format {meta['format']!r} is not {FORMAT_TAG!r}")
    declared = _meta_float(path, meta, "sample_rate")
    start = _meta_float(path, meta, "start_position_deg")
    impact = _meta_float(path, meta, "impact_time")
    extra = {k: v for k, v in meta.items() if k not in _META_FLOAT + ("format", "angle_unit")}
    return _validate(
        path, time, angle, emg, channels, start, impact,
        declared_rate=declared, metadata=extra, **checks,
    )


def read_recordings(
    directory: str | Path, pattern: str = "*", **kw: Any
) -> list[Recording]:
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
    return [read_recording(p, **kw) for p in files]


# ---------------------------------------------------------------------------------------------
# Writer
# ---------------------------------------------------------------------------------------------


def write_recording(rec: Recording, path: str | Path, *, precision: int = 9) -> Path:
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
        out.write(f"# format: {FORMAT_TAG}\n")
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
        extra: dict[str, Any] = {"format": FORMAT_TAG, "angle_unit": "rad",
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


def with_source(recs: Iterable[Recording], source: str) -> list[Recording]:
    """Copies of recordings with a new source label (for in-memory pipelines)."""
    return [replace(r, source=f"{source}[{i}]") for i, r in enumerate(recs)]
