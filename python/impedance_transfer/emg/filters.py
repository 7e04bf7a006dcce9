"""EMG envelope filters and rest/m.v.c. normalisation (Sec. IV-B).

The chain: raw surface EMG -> band-pass -> full-wave rectification -> low-pass envelope ->
per-channel normalisation so that rest maps to 0 and maximum voluntary contraction (m.v.c.)
to 1.

Shapes: signals are time-major, ``(N, C)`` for N samples of C channels (the layout of an LSL
chunk). Filters are Butterworth in second-order sections (``scipy.signal``):

- offline files: zero-phase (``sosfiltfilt``), no delay;
- streams: causal (``sosfilt``) with the filter state carried from chunk to chunk, with the same
  coefficients; :class:`StreamingEmgFilter` reproduces :meth:`EmgFilter.causal` sample for sample
  whatever the chunking.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.signal

__all__ = [
    "EmgFilter",
    "FilterSettings",
    "Normaliser",
    "StreamingEmgFilter",
    "as_signal",
]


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
