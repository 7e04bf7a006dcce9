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
from numpy.typing import ArrayLike, NDArray

from .. import _checks

__all__ = [
    "MAX_ABS_SAMPLE",
    "MAX_FILTER_ORDER",
    "MAX_FILTER_RATE",
    "EmgFilter",
    "FilterSettings",
    "Normaliser",
    "StreamingEmgFilter",
    "as_signal",
]


#: Highest Butterworth order of a filter stage (beyond it the design is numerically poor and
#: the state grows without purpose).
MAX_FILTER_ORDER = 20
#: Highest sample rate (and band edge) [Hz] a filter is designed for (the readers' bound).
MAX_FILTER_RATE = 1e6
#: Lowest band edge, notch or cut-off frequency [Hz] (a lower one designs a degenerate filter).
MIN_FILTER_FREQUENCY = 1e-3
#: Largest magnitude of a raw sample (in any unit: volts, millivolts or ADC counts are far
#: below it); larger samples would overflow the filter states.
MAX_ABS_SAMPLE = 1e12


@dataclass(frozen=True)
class FilterSettings:
    """Butterworth band-pass + rectification + low-pass envelope (Sec. IV-B, step 1).

    Parameters
    ----------
    band : tuple of float or None, optional
        Pass band (low, high) [Hz] of the raw-signal filter, or None for no band-pass. The
        upper edge is clipped to ``nyquist_fraction`` of the Nyquist frequency, so the default
        20-450 Hz band (surface-EMG practice) becomes 20-225 Hz at the paper's 500 Hz rate.
    band_order : int, optional
        Butterworth order of the band-pass prototype (the band-pass has twice the poles).
    nyquist_fraction : float, optional
        The fraction of the Nyquist frequency, in (0, 1), that the band's upper edge is
        clipped to.
    powerline : float or None, optional
        Mains frequency [Hz] to notch out (50 or 60), or None.
    powerline_q : float, optional
        Quality factor of the notch.
    envelope_cutoff : float, optional
        Cut-off [Hz] of the low-pass that smooths the rectified signal.
    envelope_order : int, optional
        Its Butterworth order.

    Raises
    ------
    TypeError
        If a field has the wrong type (an order that is not an integer, a band that is not a
        pair).
    ValueError
        If a frequency is not finite or outside [10^-3, 10^6] Hz, an order is outside
        [1, MAX_FILTER_ORDER] (20), or ``nyquist_fraction`` is not in (0, 1].
    """

    band: tuple[float, float] | None = (20.0, 450.0)
    band_order: int = 4
    nyquist_fraction: float = 0.9
    powerline: float | None = None
    powerline_q: float = 30.0
    envelope_cutoff: float = 3.0
    envelope_order: int = 2

    def __post_init__(self) -> None:
        """Types and bounds of every field (the rate-dependent checks are EmgFilter's)."""
        if self.band is not None:
            if isinstance(self.band, (str, bytes)) or not hasattr(self.band, "__len__"):
                raise TypeError(f"band must be (low, high) in Hz or None, got {self.band!r}")
            if len(self.band) != 2:
                raise ValueError(f"band must be (low, high) in Hz, got {self.band!r}")
            for i, edge in enumerate(self.band):
                _checks.real(f"band[{i}] [Hz]", edge, lo=MIN_FILTER_FREQUENCY, hi=MAX_FILTER_RATE)
        _checks.integer("band_order", self.band_order, lo=1, hi=MAX_FILTER_ORDER)
        _checks.real("nyquist_fraction", self.nyquist_fraction, lo=0.0, lo_open=True, hi=1.0)
        if self.powerline is not None:
            _checks.real(
                "powerline [Hz]", self.powerline, lo=MIN_FILTER_FREQUENCY, hi=MAX_FILTER_RATE
            )
        _checks.real("powerline_q", self.powerline_q, lo=0.0, lo_open=True, hi=1e6)
        _checks.real(
            "envelope_cutoff [Hz]",
            self.envelope_cutoff,
            lo=MIN_FILTER_FREQUENCY,
            hi=MAX_FILTER_RATE,
        )
        _checks.integer("envelope_order", self.envelope_order, lo=1, hi=MAX_FILTER_ORDER)


def _positive(name: str, value: Any) -> float:
    return _checks.real(name, value, lo=0.0, lo_open=True)


def _order(name: str, value: Any, hi: int = MAX_FILTER_ORDER) -> int:
    return _checks.integer(name, value, lo=1, hi=hi)


def as_signal(x: ArrayLike, name: str = "x", channels: int | None = None) -> NDArray[np.float64]:
    """A time-major signal as a float array of shape ``(N, C)``.

    Parameters
    ----------
    x : array_like
        Samples, shape ``(N,)`` (one channel) or ``(N, C)``.
    name : str, optional
        The argument's name in the error message.
    channels : int, optional
        The number of channels ``x`` must have; default: any.

    Returns
    -------
    numpy.ndarray
        ``x`` as floats, shape ``(N, C)``.

    Raises
    ------
    TypeError
        If ``x`` holds complex numbers, strings or other objects.
    ValueError
        If ``x`` is not 1-d or 2-d, is ragged, or has another number of channels than
        ``channels``; the message names ``name``.
    """
    arr = _checks.real_array(name, x, finite=False)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2:
        raise ValueError(f"{name} must have shape (N,) or (N, C), got {arr.shape}")
    if arr.shape[1] == 0:
        raise ValueError(f"{name} has no channels (shape {arr.shape})")
    if channels is not None and arr.shape[1] != channels:
        raise ValueError(f"{name} must have {channels} channel(s), got shape {arr.shape}")
    return arr


def check_samples(x: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    """``x`` if every sample is finite and within +-MAX_ABS_SAMPLE, else a ValueError naming
    ``name`` and the first bad row (larger samples would overflow the filters' states)."""
    bad = ~(np.abs(x) <= MAX_ABS_SAMPLE)
    if bad.any():
        i = int(np.argwhere(bad)[0, 0])
        what = "a non-finite" if not np.all(np.isfinite(x[i])) else "an out-of-range"
        raise ValueError(
            f"{name} contains {what} sample at row {i}: {x[i].tolist()} "
            f"(samples must be finite and within +-{MAX_ABS_SAMPLE:g})"
        )
    return x


class EmgFilter:
    """EMG envelope filter at sampling rate ``fs`` [Hz]; the SOS coefficients are built once.

    :meth:`offline` applies the filters forward-backward (zero phase), :meth:`causal` forward
    only; :meth:`stream` gives a stateful filter for live chunks.

    Parameters
    ----------
    fs : float
        Sampling rate [Hz].
    settings : FilterSettings, optional
        Default ``FilterSettings()``.

    Raises
    ------
    ValueError
        If ``fs`` or a setting is not positive, or a band edge, the notch or the envelope
        cut-off is not below the Nyquist frequency (the message names the setting).

    Attributes
    ----------
    fs : float
        Sampling rate [Hz].
    settings : FilterSettings
        The settings.
    band : tuple of float or None
        The pass band actually used [Hz] (the upper edge clipped), or None.
    pre_sos : numpy.ndarray or None
        Second-order sections of the raw-signal filter (band-pass, then the optional notch),
        or None without either.
    envelope_sos : numpy.ndarray
        Second-order sections of the envelope low-pass.
    """

    def __init__(self, fs: float, settings: FilterSettings | None = None) -> None:
        self.fs = _checks.real("fs [Hz]", fs, lo=0.0, lo_open=True, hi=MAX_FILTER_RATE)
        self.settings = s = FilterSettings() if settings is None else settings
        if not isinstance(s, FilterSettings):
            raise TypeError(f"settings must be a FilterSettings, got {type(s).__name__}")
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
        self.pre_sos: NDArray[np.float64] | None = np.vstack(sections) if sections else None
        fc = _positive("settings.envelope_cutoff", s.envelope_cutoff)
        if fc >= nyq:
            raise ValueError(
                f"settings.envelope_cutoff = {fc} Hz is not below the Nyquist frequency {nyq} Hz"
            )
        self.envelope_sos: NDArray[np.float64] = scipy.signal.butter(
            _order("settings.envelope_order", s.envelope_order),
            fc,
            btype="lowpass",
            fs=self.fs,
            output="sos",
        )

    def __repr__(self) -> str:
        return f"EmgFilter(fs={self.fs}, band={self.band}, settings={self.settings})"

    def _check(self, x: ArrayLike) -> NDArray[np.float64]:
        return check_samples(as_signal(x), "x")

    def offline(self, x: ArrayLike) -> NDArray[np.float64]:
        """Zero-phase envelope of raw EMG, for recorded files.

        Parameters
        ----------
        x : array_like
            Raw EMG, shape ``(N, C)`` or ``(N,)``.

        Returns
        -------
        numpy.ndarray
            The envelope, shape ``(N, C)``.

        Raises
        ------
        ValueError
            If ``x`` is misshapen, holds a non-finite sample, or is too short for zero-phase
            filtering.
        """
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

    def causal(self, x: ArrayLike) -> NDArray[np.float64]:
        """Causal envelope from a zero initial state: what a live stream produces.

        Parameters
        ----------
        x : array_like
            Raw EMG, shape ``(N, C)`` or ``(N,)``.

        Returns
        -------
        numpy.ndarray
            The envelope, shape ``(N, C)``.

        Raises
        ------
        ValueError
            If ``x`` is misshapen or holds a non-finite sample.
        """
        arr = self._check(x)
        if arr.shape[0] == 0:
            return arr.copy()
        y = arr if self.pre_sos is None else scipy.signal.sosfilt(self.pre_sos, arr, axis=0)
        return scipy.signal.sosfilt(self.envelope_sos, np.abs(y), axis=0)

    def stream(self, channels: int) -> StreamingEmgFilter:
        """A stateful causal filter, equal to :meth:`causal` whatever the chunking.

        Parameters
        ----------
        channels : int
            Number of channels C.

        Returns
        -------
        StreamingEmgFilter

        Raises
        ------
        ValueError
            If ``channels`` is not a positive integer.
        """
        return StreamingEmgFilter(self, channels)


class StreamingEmgFilter:
    """Causal envelope filter that carries its state across chunks (live streams).

    ``process(chunk)`` for chunks ``(n, C)`` in order gives, concatenated, exactly
    ``EmgFilter.causal`` of the whole signal. Non-finite samples are refused (ValueError);
    the LSL pipeline handles them before they get here.

    Parameters
    ----------
    filt : EmgFilter
        The filter whose coefficients are applied.
    channels : int
        Number of channels C.

    Raises
    ------
    ValueError
        If ``channels`` is not a positive integer.

    Attributes
    ----------
    samples : int
        Samples processed since the last :meth:`reset`.
    """

    def __init__(self, filt: EmgFilter, channels: int) -> None:
        self.filter = filt
        self.channels = _order("channels", channels, hi=100_000)
        self.reset()

    def reset(self) -> None:
        """Back to the zero initial state."""
        c = self.channels
        f = self.filter
        self._zi_pre: NDArray[np.float64] | None = (
            None if f.pre_sos is None else np.zeros((len(f.pre_sos), 2, c))
        )
        self._zi_env = np.zeros((len(f.envelope_sos), 2, c))
        self.samples = 0

    def process(self, chunk: ArrayLike) -> NDArray[np.float64]:
        """Envelope of the next chunk.

        Parameters
        ----------
        chunk : array_like
            Raw EMG, shape ``(n, C)`` (or ``(n,)`` for one channel); n may be 0.

        Returns
        -------
        numpy.ndarray
            The envelope, shape ``(n, C)``.

        Raises
        ------
        ValueError
            If the chunk has the wrong number of channels or holds a non-finite sample.
        """
        x = check_samples(as_signal(chunk, "chunk", self.channels), "chunk")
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
def _statistic(env: NDArray[np.float64], stat: str | float, name: str) -> NDArray[np.float64]:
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

    Parameters
    ----------
    rest, mvc : array_like
        Envelope levels at rest and at maximum voluntary contraction, shape ``(C,)`` each;
        stored as float arrays.
    clip : bool, optional
        Clip the activation to [0, 1] (the wrist model's admissible command box).

    Raises
    ------
    ValueError
        If ``rest`` and ``mvc`` are not equal-length vectors of finite values, or a channel's
        m.v.c. level does not exceed its rest level.
    """

    rest: NDArray[np.float64]
    mvc: NDArray[np.float64]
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
        """Number of channels C."""
        return self.rest.shape[0]

    @classmethod
    def from_calibration(
        cls,
        rest_envelope: ArrayLike,
        mvc_envelope: ArrayLike,
        *,
        rest_stat: str | float = "mean",
        mvc_stat: str | float = "mean",
        clip: bool = True,
    ) -> Normaliser:
        """Levels from calibration segments recorded at rest and at m.v.c.

        Parameters
        ----------
        rest_envelope, mvc_envelope : array_like
            Envelopes of the two segments, shape ``(n, C)`` each (n may differ).
        rest_stat, mvc_stat : {'mean', 'median', 'max', 'min'} or float, optional
            The statistic of each segment that gives its level, or a percentile in [0, 100]
            (a sustained m.v.c. hold suits 'mean'; peaks of repeated contractions a high
            percentile).
        clip : bool, optional
            As for :class:`Normaliser`.

        Returns
        -------
        Normaliser

        Raises
        ------
        ValueError
            If a segment is empty or misshapen, a statistic is unknown or a percentile out of
            range, or the levels fail the checks of :class:`Normaliser`.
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

    def __call__(self, envelope: ArrayLike) -> NDArray[np.float64]:
        """Activations from an envelope.

        Parameters
        ----------
        envelope : array_like
            Shape ``(N, C)``.

        Returns
        -------
        numpy.ndarray
            Activations, shape ``(N, C)`` (in [0, 1] with ``clip``).

        Raises
        ------
        ValueError
            If the envelope has another number of channels.
        """
        e = as_signal(envelope, "envelope", self.channels)
        a = (e - self.rest) / (self.mvc - self.rest)
        return np.clip(a, 0.0, 1.0) if self.clip else a

    def as_dict(self) -> dict[str, Any]:
        """The levels and the clip flag as a JSON-ready dict."""
        return {"rest": self.rest.tolist(), "mvc": self.mvc.tolist(), "clip": self.clip}
