"""EMG to muscle activation: filtering, normalisation, readers and a synthetic generator.

The chain of Sec. IV-B: raw surface EMG -> band-pass -> full-wave rectification -> low-pass
envelope -> per-channel normalisation so that rest maps to 0 and maximum voluntary contraction
(m.v.c.) to 1. The activations then drive the wrist model (eqs. 31-32) through
:class:`ActivationToImpedance`, which maps the human's q0 and k onto a robot's admissible ranges
(Fig. 7 caption).

Shapes: signals are time-major, ``(N, C)`` for N samples of C channels (the layout of an LSL
chunk). Filters are Butterworth in second-order sections (``scipy.signal``):

- offline files: zero-phase (``sosfiltfilt``), no delay;
- streams: causal (``sosfilt``) with the filter state carried from chunk to chunk, with the same
  coefficients; :class:`StreamingEmgFilter` reproduces :meth:`EmgFilter.causal` sample for sample
  whatever the chunking.

Channel convention: activations are ordered (flexor, extensor), the wrist model's u = (u1, u2)
(MODELS.md: A = (0.025, -0.025), flexor first; raising u1 raises q0).
"""

from __future__ import annotations

import csv
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import scipy.io
import scipy.signal

from .. import plants

__all__ = [
    "BIOPATREC_WRIST_CHANNELS",
    "WRIST_CHANNELS",
    "ActivationToImpedance",
    "BioPatRecSession",
    "EmgFilter",
    "EmgRecording",
    "FilterSettings",
    "Normaliser",
    "StreamingEmgFilter",
    "SyntheticEmg",
    "TeleopProtocol",
    "read_biopatrec",
    "read_csv",
    "read_emg",
    "read_npz",
    "synthesise_emg",
    "synthetic_teleop_emg",
    "teleop_activations",
    "write_csv",
    "write_npz",
]

#: Activation order used everywhere: the wrist model's u = (u1 flexor, u2 extensor).
WRIST_CHANNELS = ("flexor", "extensor")
#: BioPatRec 10mov4chForearmUntargeted: channel 3 is over the flexors, channel 1 over the
#: extensors (shared/data/biopatrec/README.md); 0-based indices in WRIST_CHANNELS order.
BIOPATREC_WRIST_CHANNELS = (2, 0)


# ---------------------------------------------------------------------------------------------
# Filtering
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FilterSettings:
    """Butterworth band-pass + rectification + low-pass envelope (Sec. IV-B, step 1).

    band: pass band [Hz] of the raw-signal filter, or None for no band-pass. The upper edge is
        clipped to ``nyquist_fraction`` of the Nyquist frequency, so the default 20-450 Hz band
        (surface-EMG practice) becomes 20-225 Hz at the paper's 500 Hz rate.
    band_order: Butterworth order of the band-pass prototype (the band-pass has twice the poles).
    powerline: mains frequency [Hz] to notch out (50 or 60), or None.
    powerline_q: quality factor of the notch.
    envelope_cutoff: cut-off [Hz] of the low-pass that smooths the rectified signal.
    envelope_order: its Butterworth order.
    """

    band: tuple[float, float] | None = (20.0, 450.0)
    band_order: int = 4
    nyquist_fraction: float = 0.9
    powerline: float | None = None
    powerline_q: float = 30.0
    envelope_cutoff: float = 3.0
    envelope_order: int = 2


def _positive(name: str, value: Any) -> float:
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return v


def _order(name: str, value: Any) -> int:
    if isinstance(value, bool) or int(value) != value or int(value) < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def as_signal(x: Any, name: str = "x", channels: int | None = None) -> np.ndarray:
    """A (N, C) float array from (N,) or (N, C); ValueError naming ``name`` otherwise."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2:
        raise ValueError(f"{name} must have shape (N,) or (N, C), got {arr.shape}")
    if channels is not None and arr.shape[1] != channels:
        raise ValueError(f"{name} must have {channels} channel(s), got shape {arr.shape}")
    return arr


class EmgFilter:
    """EMG envelope filter at sampling rate ``fs`` [Hz]; the SOS coefficients are built once.

    ``pre_sos`` filters the raw signal (band-pass, then the optional notch); ``envelope_sos``
    low-passes the rectified signal. :meth:`offline` applies both forward-backward (zero phase),
    :meth:`causal` forward only; :meth:`stream` gives a stateful filter for live chunks.
    """

    def __init__(self, fs: float, settings: FilterSettings | None = None) -> None:
        self.fs = _positive("fs", fs)
        self.settings = s = FilterSettings() if settings is None else settings
        nyq = 0.5 * self.fs
        sections = []
        self.band: tuple[float, float] | None = None
        if s.band is not None:
            if len(s.band) != 2:
                raise ValueError(f"settings.band must be (low, high) in Hz, got {s.band!r}")
            lo = _positive("settings.band[0]", s.band[0])
            hi = _positive("settings.band[1]", s.band[1])
            frac = float(s.nyquist_fraction)
            if not 0 < frac < 1:
                raise ValueError(f"settings.nyquist_fraction must be in (0, 1), got {frac!r}")
            hi = min(hi, frac * nyq)
            if not lo < hi:
                raise ValueError(
                    f"settings.band = {s.band!r} leaves no pass band at fs = {self.fs} Hz "
                    f"(upper edge clipped to {hi:.4g} Hz)"
                )
            self.band = (lo, hi)
            order = _order("settings.band_order", s.band_order)
            sections.append(
                scipy.signal.butter(order, [lo, hi], btype="bandpass", fs=self.fs, output="sos")
            )
        if s.powerline is not None:
            f0 = _positive("settings.powerline", s.powerline)
            if f0 >= nyq:
                raise ValueError(
                    f"settings.powerline = {f0} Hz is not below the Nyquist frequency {nyq} Hz"
                )
            b, a = scipy.signal.iirnotch(
                f0, _positive("settings.powerline_q", s.powerline_q), fs=self.fs
            )
            sections.append(scipy.signal.tf2sos(b, a))
        self.pre_sos = np.vstack(sections) if sections else None
        fc = _positive("settings.envelope_cutoff", s.envelope_cutoff)
        if fc >= nyq:
            raise ValueError(
                f"settings.envelope_cutoff = {fc} Hz is not below the Nyquist frequency {nyq} Hz"
            )
        self.envelope_sos = scipy.signal.butter(
            _order("settings.envelope_order", s.envelope_order),
            fc,
            btype="lowpass",
            fs=self.fs,
            output="sos",
        )

    def __repr__(self) -> str:
        return f"EmgFilter(fs={self.fs}, band={self.band}, settings={self.settings})"

    def _check(self, x: Any) -> np.ndarray:
        arr = as_signal(x)
        if not np.all(np.isfinite(arr)):
            i = int(np.argwhere(~np.isfinite(arr))[0, 0])
            raise ValueError(f"x contains a non-finite sample at row {i}: {arr[i].tolist()}")
        return arr

    def offline(self, x: Any) -> np.ndarray:
        """Zero-phase envelope (N, C) of raw EMG x (N, C) or (N,): for recorded files."""
        arr = self._check(x)
        need = 1 + 3 * 2 * max(
            len(self.envelope_sos), 0 if self.pre_sos is None else len(self.pre_sos)
        )
        if arr.shape[0] <= need:
            raise ValueError(
                f"x has {arr.shape[0]} samples; zero-phase filtering needs more than {need}"
            )
        y = arr if self.pre_sos is None else scipy.signal.sosfiltfilt(self.pre_sos, arr, axis=0)
        return scipy.signal.sosfiltfilt(self.envelope_sos, np.abs(y), axis=0)

    def causal(self, x: Any) -> np.ndarray:
        """Causal envelope (N, C) from a zero initial state: what a live stream produces."""
        arr = self._check(x)
        y = arr if self.pre_sos is None else scipy.signal.sosfilt(self.pre_sos, arr, axis=0)
        return scipy.signal.sosfilt(self.envelope_sos, np.abs(y), axis=0)

    def stream(self, channels: int) -> StreamingEmgFilter:
        """A stateful causal filter for ``channels`` channels, equal to :meth:`causal`."""
        return StreamingEmgFilter(self, channels)


class StreamingEmgFilter:
    """Causal envelope filter that carries its state across chunks (live streams).

    ``process(chunk)`` for chunks (n, C) in order gives, concatenated, exactly
    ``EmgFilter.causal`` of the whole signal. Non-finite samples are refused (ValueError);
    the LSL pipeline handles them before they get here.
    """

    def __init__(self, filt: EmgFilter, channels: int) -> None:
        self.filter = filt
        self.channels = _order("channels", channels)
        self.reset()

    def reset(self) -> None:
        """Back to the zero initial state."""
        c = self.channels
        f = self.filter
        self._zi_pre = None if f.pre_sos is None else np.zeros((len(f.pre_sos), 2, c))
        self._zi_env = np.zeros((len(f.envelope_sos), 2, c))
        self.samples = 0

    def process(self, chunk: Any) -> np.ndarray:
        """Envelope of the next chunk (n, C); n may be 0."""
        x = as_signal(chunk, "chunk", self.channels)
        if not np.all(np.isfinite(x)):
            i = int(np.argwhere(~np.isfinite(x))[0, 0])
            raise ValueError(f"chunk contains a non-finite sample at row {i}: {x[i].tolist()}")
        if x.shape[0] == 0:
            return x.copy()
        f = self.filter
        if f.pre_sos is not None:
            x, self._zi_pre = scipy.signal.sosfilt(f.pre_sos, x, axis=0, zi=self._zi_pre)
        y, self._zi_env = scipy.signal.sosfilt(f.envelope_sos, np.abs(x), axis=0, zi=self._zi_env)
        self.samples += y.shape[0]
        return y


# ---------------------------------------------------------------------------------------------
# Normalisation (Sec. IV-B, step 2): rest -> 0, m.v.c. -> 1, per channel
# ---------------------------------------------------------------------------------------------
def _statistic(env: np.ndarray, stat: str | float, name: str) -> np.ndarray:
    if isinstance(stat, str):
        if stat == "mean":
            return env.mean(axis=0)
        if stat == "median":
            return np.median(env, axis=0)
        if stat == "max":
            return env.max(axis=0)
        if stat == "min":
            return env.min(axis=0)
        raise ValueError(
            f"{name} must be 'mean', 'median', 'max', 'min' or a percentile, got {stat!r}"
        )
    p = float(stat)
    if not 0 <= p <= 100:
        raise ValueError(f"{name} percentile must be in [0, 100], got {stat!r}")
    return np.percentile(env, p, axis=0)


@dataclass(frozen=True)
class Normaliser:
    """Per-channel affine map a = (e - rest) / (mvc - rest) of an envelope e (Sec. IV-B).

    rest, mvc: envelope levels (C,) at rest and at maximum voluntary contraction.
    clip: clip the activation to [0, 1] (the wrist model's admissible command box).
    """

    rest: np.ndarray
    mvc: np.ndarray
    clip: bool = True

    def __post_init__(self) -> None:
        rest = np.atleast_1d(np.asarray(self.rest, dtype=float))
        mvc = np.atleast_1d(np.asarray(self.mvc, dtype=float))
        if rest.shape != mvc.shape or rest.ndim != 1:
            raise ValueError(f"rest {rest.shape} and mvc {mvc.shape} must be equal (C,) vectors")
        for name, v in (("rest", rest), ("mvc", mvc)):
            if not np.all(np.isfinite(v)):
                raise ValueError(f"{name} must be finite, got {v.tolist()}")
        if np.any(mvc <= rest):
            c = int(np.argmax(mvc <= rest))
            raise ValueError(
                f"mvc[{c}] = {mvc[c]!r} must exceed rest[{c}] = {rest[c]!r} (channel {c})"
            )
        object.__setattr__(self, "rest", rest)
        object.__setattr__(self, "mvc", mvc)

    @property
    def channels(self) -> int:
        return self.rest.shape[0]

    @classmethod
    def from_calibration(
        cls,
        rest_envelope: Any,
        mvc_envelope: Any,
        *,
        rest_stat: str | float = "mean",
        mvc_stat: str | float = "mean",
        clip: bool = True,
    ) -> Normaliser:
        """Levels from calibration segments: envelopes (n, C) recorded at rest and at m.v.c.

        ``rest_stat`` / ``mvc_stat``: 'mean', 'median', 'max', 'min' or a percentile in [0, 100]
        of each segment (a sustained m.v.c. hold suits 'mean'; peaks of repeated contractions a
        high percentile).
        """
        r = as_signal(rest_envelope, "rest_envelope")
        m = as_signal(mvc_envelope, "mvc_envelope", r.shape[1])
        if r.shape[0] == 0 or m.shape[0] == 0:
            raise ValueError("calibration segments must not be empty")
        return cls(
            rest=_statistic(r, rest_stat, "rest_stat"),
            mvc=_statistic(m, mvc_stat, "mvc_stat"),
            clip=clip,
        )

    def __call__(self, envelope: Any) -> np.ndarray:
        """Activations (N, C) from an envelope (N, C)."""
        e = as_signal(envelope, "envelope", self.channels)
        a = (e - self.rest) / (self.mvc - self.rest)
        return np.clip(a, 0.0, 1.0) if self.clip else a

    def as_dict(self) -> dict[str, Any]:
        return {"rest": self.rest.tolist(), "mvc": self.mvc.tolist(), "clip": self.clip}


# ---------------------------------------------------------------------------------------------
# Recordings and readers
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

    def movement(self, name: str) -> EmgRecording:
        """One movement's recording, with 'contraction' and 'rest' segments."""
        m = self.movement_index(name)
        return EmgRecording(
            self.tdata[:, :, m],
            self.fs,
            self.channels,
            source=f"{self.source} [{self.movements[m]}]",
            segments=self._segments(),
        )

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
# Synthetic EMG for the 25 s teleoperation protocol (Sec. IV-B)
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TeleopProtocol:
    """Activation profile of the three-phase protocol of Sec. IV-B (values are free choices).

    Phases: [0, t1) relaxed left-right movement (alternating flexor/extensor bursts over a low
    tone), [t1, t2) co-contraction spikes at q = 0, [t2, duration) tensed left-right movement
    (alternating bursts over a high co-contraction level). ``period`` [s] is one full
    left-right cycle; ``ramp`` [s] smooths the change of co-contraction level into phase 3.
    """

    duration: float = 25.0
    t1: float = 8.0
    t2: float = 16.0
    period: float = 2.0
    relaxed_tone: float = 0.02
    movement_amplitude: float = 0.35
    spikes: int = 3
    spike_amplitude: float = 0.75
    spike_width: float = 1.0
    tensed_level: float = 0.45
    ramp: float = 0.5

    def __post_init__(self) -> None:
        _positive("duration", self.duration)
        if not 0 < self.t1 < self.t2 < self.duration:
            raise ValueError(
                f"need 0 < t1 < t2 < duration, got t1={self.t1}, t2={self.t2}, "
                f"duration={self.duration}"
            )
        _positive("period", self.period)
        _positive("spike_width", self.spike_width)
        for n in ("relaxed_tone", "movement_amplitude", "spike_amplitude", "tensed_level"):
            v = getattr(self, n)
            if not 0 <= v <= 1:
                raise ValueError(f"{n} must be an activation in [0, 1], got {v!r}")
        if self.tensed_level + self.movement_amplitude > 1 or (
            self.relaxed_tone + self.spike_amplitude > 1
        ):
            raise ValueError("activation levels add up to more than 1")

    def phase_bounds(self) -> dict[str, tuple[float, float]]:
        return {
            "relaxed": (0.0, self.t1),
            "cocontraction": (self.t1, self.t2),
            "tensed": (self.t2, self.duration),
        }

    def spike_times(self) -> np.ndarray:
        """Centres [s] of the co-contraction spikes, evenly spaced inside phase 2."""
        w = (self.t2 - self.t1) / self.spikes
        return self.t1 + w * (np.arange(self.spikes) + 0.5)


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def teleop_activations(t: Any, protocol: TeleopProtocol | None = None) -> np.ndarray:
    """True activations (N, 2) = (flexor, extensor) in [0, 1] at times t [s]."""
    p = TeleopProtocol() if protocol is None else protocol
    t = np.asarray(t, dtype=float).reshape(-1)
    s = np.sin(2.0 * np.pi * t / p.period)
    moving = (t < p.t1) | (t >= p.t2)
    m = np.where(moving, p.movement_amplitude, 0.0)
    # co-contraction level: relaxed tone, then smooth ramp up to the tensed level at t2
    c = p.relaxed_tone + (p.tensed_level - p.relaxed_tone) * _smoothstep((t - p.t2) / p.ramp)
    # phase 2: raised-cosine spikes on both muscles
    for tc in p.spike_times():
        x = (t - tc) / p.spike_width
        c = c + p.spike_amplitude * np.where(
            np.abs(x) < 0.5, 0.5 * (1 + np.cos(2 * np.pi * x)), 0.0
        )
    flex = c + m * np.maximum(s, 0.0)
    ext = c + m * np.maximum(-s, 0.0)
    # left-right bursts rise smoothly from rest at each phase start (sin is 0 there when the
    # phases hold whole half-periods; the clip guards user protocols that do not)
    return np.clip(np.stack([flex, ext], axis=1), 0.0, 1.0)


def synthesise_emg(
    activation: Any,
    fs: float,
    *,
    seed: int = 0,
    carrier_band: tuple[float, float] = (20.0, 150.0),
    gain: float = 1.0,
    baseline_noise: float = 0.02,
    powerline_amplitude: float = 0.0,
    powerline_hz: float = 50.0,
    offset: float = 0.0,
) -> np.ndarray:
    """Raw EMG (N, C): amplitude-modulated band-limited Gaussian noise plus sensor noise.

    Per channel: ``gain * a(t) * carrier(t) + baseline_noise * w(t) + powerline + offset``, with
    the carrier white Gaussian noise band-passed to ``carrier_band`` (clipped below Nyquist) and
    scaled to unit RMS, w white Gaussian, the powerline a sinusoid of random phase. Seeded.
    """
    a = as_signal(activation, "activation")
    if np.any(a < 0) or not np.all(np.isfinite(a)):
        raise ValueError("activation must be finite and non-negative")
    fs = _positive("fs", fs)
    rng = np.random.default_rng(seed)
    n, c = a.shape
    lo, hi = carrier_band
    hi = min(float(hi), 0.45 * fs)
    if not 0 < lo < hi:
        raise ValueError(f"carrier_band {carrier_band!r} leaves no band at fs = {fs} Hz")
    sos = scipy.signal.butter(4, [lo, hi], btype="bandpass", fs=fs, output="sos")
    warm = int(fs)  # discard the filter's start-up transient
    carrier = scipy.signal.sosfilt(sos, rng.standard_normal((n + warm, c)), axis=0)[warm:]
    carrier /= np.sqrt(np.mean(carrier**2, axis=0))
    x = gain * a * carrier + baseline_noise * rng.standard_normal((n, c)) + offset
    if powerline_amplitude:
        t = np.arange(n) / fs
        phase = rng.uniform(0, 2 * np.pi, size=c)
        x = x + powerline_amplitude * np.sin(2 * np.pi * powerline_hz * t[:, None] + phase)
    return x


@dataclass(frozen=True)
class SyntheticEmg:
    """A synthetic session: the protocol recording, its true activations and calibration."""

    recording: EmgRecording
    activation: np.ndarray
    rest: EmgRecording
    mvc: EmgRecording
    protocol: TeleopProtocol


def synthetic_teleop_emg(
    fs: float = 500.0,
    *,
    seed: int = 0,
    protocol: TeleopProtocol | None = None,
    calibration_time: float = 2.0,
    **emg_kw: Any,
) -> SyntheticEmg:
    """The 25 s protocol at fs [Hz] (paper: 500 Hz), channels (flexor, extensor), seeded.

    Also returns a rest and a sustained m.v.c. recording of ``calibration_time`` s each (the
    calibration a subject performs before the session), from independent noise.
    """
    p = TeleopProtocol() if protocol is None else protocol
    fs = _positive("fs", fs)
    n = int(round(p.duration * fs))
    act = teleop_activations(np.arange(n) / fs, p)
    raw = synthesise_emg(act, fs, seed=seed, **emg_kw)
    nc = int(round(_positive("calibration_time", calibration_time) * fs))
    rest = synthesise_emg(np.zeros((nc, 2)), fs, seed=seed + 1, **emg_kw)
    mvc = synthesise_emg(np.ones((nc, 2)), fs, seed=seed + 2, **emg_kw)
    segs = {k: [(int(round(a * fs)), int(round(b * fs)))] for k, (a, b) in p.phase_bounds().items()}
    return SyntheticEmg(
        recording=EmgRecording(
            raw, fs, WRIST_CHANNELS, source=f"synthetic(seed={seed})", segments=segs
        ),
        activation=act,
        rest=EmgRecording(rest, fs, WRIST_CHANNELS, source="synthetic rest"),
        mvc=EmgRecording(mvc, fs, WRIST_CHANNELS, source="synthetic mvc"),
        protocol=p,
    )


# ---------------------------------------------------------------------------------------------
# Activations -> human impedance (eqs. 31-32) -> robot targets (Fig. 7 caption)
# ---------------------------------------------------------------------------------------------
class ActivationToImpedance:
    """Human impedance phi_h = (q0, k) from activations u = (u1 flexor, u2 extensor) through
    the wrist model (eqs. 31-32, via ``HumanWrist.features``), and its image on a robot:
    ``robot_ranges.map_from(human_ranges, phi_h)`` so that the human's extreme q0 and k land on
    the robot's (Fig. 7 caption).
    """

    def __init__(
        self, robot: plants.Plant | None = None, human: plants.HumanWrist | None = None
    ) -> None:
        self.human = plants.HumanWrist() if human is None else human
        self.robot = robot
        self.human_ranges = self.human.ranges()
        self.robot_ranges = None if robot is None else robot.ranges()
        if self.robot_ranges is not None and (
            self.robot_ranges.lower.shape != self.human_ranges.lower.shape
        ):
            raise ValueError(
                f"robot {type(robot).__name__} has {self.robot_ranges.lower.shape[0]} features, "
                f"the human model {self.human_ranges.lower.shape[0]}"
            )

    def human_features(self, activation: Any) -> np.ndarray:
        """phi_h (N, NF) of activations (N, 2); activations must lie in [0, 1]."""
        a = as_signal(activation, "activation", self.human.S)
        if a.shape[0] == 0:
            return np.zeros((0, self.human_ranges.lower.shape[0]))
        return np.atleast_2d(self.human.features(a))

    def robot_targets(self, activation: Any) -> np.ndarray:
        """phi_h carried onto the robot's admissible ranges (N, NF)."""
        if self.robot_ranges is None:
            raise ValueError("robot_targets needs a robot plant")
        return self.robot_ranges.map_from(self.human_ranges, self.human_features(activation))
