"""Synthetic EMG for the 25 s three-phase teleoperation protocol (Sec. IV-B).

:func:`teleop_activations` gives the protocol's true (flexor, extensor) activations,
:func:`synthesise_emg` raw EMG for any activations (amplitude-modulated band-limited noise plus
sensor noise), :func:`synthetic_teleop_emg` a whole seeded session with its rest and m.v.c.
calibration recordings.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.signal
from numpy.typing import ArrayLike, NDArray

from .. import _checks
from .filters import _positive, as_signal
from .io import WRIST_CHANNELS, EmgRecording

__all__ = [
    "SyntheticEmg",
    "TeleopProtocol",
    "synthesise_emg",
    "synthetic_teleop_emg",
    "teleop_activations",
]


#: The bound on the samples of :func:`synthetic_teleop_emg`'s recordings (the protocol and its
#: two calibrations, two channels): 10^7 samples, 0.7 GB of arrays while they are drawn.
MAX_SYNTHETIC_SAMPLES = 10**7


@dataclass(frozen=True)
class TeleopProtocol:
    """Activation profile of the three-phase protocol of Sec. IV-B (values are free choices).

    Phases: [0, t1) relaxed left-right movement (alternating flexor/extensor bursts over a low
    tone), [t1, t2) co-contraction spikes at q = 0, [t2, duration) tensed left-right movement
    (alternating bursts over a high co-contraction level).

    Parameters
    ----------
    duration : float, optional
        Length of the protocol [s].
    t1, t2 : float, optional
        Ends of phases 1 and 2 [s], 0 < t1 < t2 < duration.
    period : float, optional
        One full left-right cycle [s].
    relaxed_tone : float, optional
        Co-contraction level of the relaxed phases (activation).
    movement_amplitude : float, optional
        Amplitude of the alternating bursts (activation).
    spikes : int, optional
        Number of co-contraction spikes in phase 2.
    spike_amplitude : float, optional
        Their height (activation).
    spike_width : float, optional
        Their width [s].
    tensed_level : float, optional
        Co-contraction level of phase 3 (activation).
    ramp : float, optional
        Time [s] over which the co-contraction level rises into phase 3.

    Raises
    ------
    ValueError
        If the phases are not ordered, a duration is not positive, or an activation level is
        outside [0, 1] (also as a sum of levels).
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
        _checks.field_types(self)
        _positive("duration", self.duration)
        if not 0 < self.t1 < self.t2 < self.duration:
            raise ValueError(
                f"need 0 < t1 < t2 < duration, got t1={self.t1}, t2={self.t2}, "
                f"duration={self.duration}"
            )
        _positive("period", self.period)
        _positive("spike_width", self.spike_width)
        _checks.integer("spikes", self.spikes, lo=1, hi=1000)  # one raised cosine each
        for n in ("relaxed_tone", "movement_amplitude", "spike_amplitude", "tensed_level"):
            v = getattr(self, n)
            if not 0 <= v <= 1:
                raise ValueError(f"{n} must be an activation in [0, 1], got {v!r}")
        if self.tensed_level + self.movement_amplitude > 1 or (
            self.relaxed_tone + self.spike_amplitude > 1
        ):
            raise ValueError("activation levels add up to more than 1")

    def phase_bounds(self) -> dict[str, tuple[float, float]]:
        """The three phases by name ("relaxed", "cocontraction", "tensed"): (start, end) [s]."""
        return {
            "relaxed": (0.0, self.t1),
            "cocontraction": (self.t1, self.t2),
            "tensed": (self.t2, self.duration),
        }

    def spike_times(self) -> NDArray[np.float64]:
        """Centres [s] of the co-contraction spikes, evenly spaced inside phase 2."""
        w = (self.t2 - self.t1) / self.spikes
        return self.t1 + w * (np.arange(self.spikes, dtype=float) + 0.5)


def _smoothstep(x: NDArray[np.float64]) -> NDArray[np.float64]:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def teleop_activations(t: ArrayLike, protocol: TeleopProtocol | None = None) -> NDArray[np.float64]:
    """The protocol's true activations.

    Parameters
    ----------
    t : array_like
        Times [s], shape ``(N,)``.
    protocol : TeleopProtocol, optional
        Default ``TeleopProtocol()``.

    Returns
    -------
    numpy.ndarray
        (flexor, extensor) activations in [0, 1], shape ``(N, 2)``.
    """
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
    activation: ArrayLike,
    fs: float,
    *,
    seed: int = 0,
    carrier_band: tuple[float, float] = (20.0, 150.0),
    gain: float = 1.0,
    baseline_noise: float = 0.02,
    powerline_amplitude: float = 0.0,
    powerline_hz: float = 50.0,
    offset: float = 0.0,
) -> NDArray[np.float64]:
    """Raw EMG: amplitude-modulated band-limited Gaussian noise plus sensor noise.

    Per channel: ``gain * a(t) * carrier(t) + baseline_noise * w(t) + powerline + offset``, with
    the carrier white Gaussian noise band-passed to ``carrier_band`` (clipped below Nyquist) and
    scaled to unit RMS, w white Gaussian, the powerline a sinusoid of random phase. Seeded.

    Parameters
    ----------
    activation : array_like
        Activations a(t), shape ``(N, C)`` or ``(N,)``, non-negative.
    fs : float
        Sample rate [Hz].
    seed : int, optional
        Seed of the noise.
    carrier_band : tuple of float, optional
        Band (low, high) [Hz] of the carrier; the upper edge is clipped to 0.45 fs.
    gain : float, optional
        Amplitude of the modulated carrier.
    baseline_noise : float, optional
        Standard deviation of the sensor noise w.
    powerline_amplitude : float, optional
        Amplitude of the mains interference (0: none).
    powerline_hz : float, optional
        Its frequency [Hz].
    offset : float, optional
        A constant offset.

    Returns
    -------
    numpy.ndarray
        Raw EMG, shape ``(N, C)``.

    Raises
    ------
    ValueError
        If the activations are negative or not finite, ``fs`` is not positive, or the carrier
        band is empty at ``fs``.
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
    """A synthetic session: the protocol recording, its true activations and calibration.

    Parameters
    ----------
    recording : EmgRecording
        The protocol's raw EMG (flexor, extensor), with the phases as segments.
    activation : numpy.ndarray
        The true activations, shape ``(N, 2)``.
    rest, mvc : EmgRecording
        The calibration recordings at rest and at a sustained m.v.c.
    protocol : TeleopProtocol
        The protocol.
    """

    recording: EmgRecording
    activation: NDArray[np.float64]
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

    Parameters
    ----------
    fs : float, optional
        Sample rate [Hz].
    seed : int, optional
        Seed; the calibration recordings use ``seed + 1`` and ``seed + 2``.
    protocol : TeleopProtocol, optional
        Default ``TeleopProtocol()``.
    calibration_time : float, optional
        Length of each calibration recording [s].
    **emg_kw
        Passed to :func:`synthesise_emg` (gain, noise, powerline, ...).

    Returns
    -------
    SyntheticEmg

    Raises
    ------
    ValueError
        If ``fs`` or ``calibration_time`` is not positive, the recordings would hold more than
        :data:`MAX_SYNTHETIC_SAMPLES` samples, or as for :func:`synthesise_emg`.
    """
    p = TeleopProtocol() if protocol is None else protocol
    fs = _positive("fs", fs)
    cal = _positive("calibration_time", calibration_time)
    total = (p.duration + 2 * cal) * fs
    if total > MAX_SYNTHETIC_SAMPLES:  # checked before any sample is drawn
        raise ValueError(
            f"fs = {fs:g} Hz over the protocol's {p.duration:g} s and two calibrations of "
            f"calibration_time = {cal:g} s asks for {total:.3g} samples, above the bound of "
            f"{MAX_SYNTHETIC_SAMPLES:.0e}"
        )
    n = int(round(p.duration * fs))
    act = teleop_activations(np.arange(n) / fs, p)
    raw = synthesise_emg(act, fs, seed=seed, **emg_kw)
    nc = int(round(cal * fs))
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
