"""Online EMG-to-impedance chain, one chunk at a time (transport-free; :mod:`.lsl` carries it
over LSL).

raw EMG chunk -> :class:`~impedance_transfer.emg.StreamingEmgFilter` (causal, state carried)
-> :class:`~impedance_transfer.emg.Normaliser` -> wrist model q0, k (eqs. 31-32) -> robot
ranges (Fig. 7 caption) -> optional tracker step (eq. 18) per sample.

Stream faults are reported, never raised, in each chunk's :class:`ChunkInfo`:

- non-finite raw samples (NaN/inf), and samples beyond +-``MAX_ABS_SAMPLE`` (10^12, which
  would overflow the filter state), are replaced by the channel's last good raw sample (0
  before the first), so the filter state stays finite; they are counted in ``nan_samples``;
- timestamp steps longer than ``gap_tolerance / fs`` count as dropped samples
  (``dropped_samples``, ``gaps``); the filter runs on the samples received;
- out-of-order or repeated timestamps are counted in ``disordered`` (the step after one may
  then also read as a gap: stamps are taken as sent);
- non-finite timestamps (NaN, inf) are counted in ``bad_timestamps`` and left out of the gap
  and order checks, which go on from the last finite stamp; the samples are processed.

A malformed call, not bad stream data, raises at once: samples that are not (n, C), timestamps
that are not one-dimensional or not one per sample.

Fed the same samples in any chunking, the outputs equal one causal pass over the whole signal
(:func:`causal_reference`), sample for sample.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _checks
from ..emg.filters import MAX_ABS_SAMPLE, EmgFilter, Normaliser, as_signal
from ..emg.mapping import ActivationToImpedance
from ..tracker import TrackerStatus

__all__ = [
    "ChunkInfo",
    "ChunkOutput",
    "OnlinePipeline",
    "OnlineSettings",
    "StreamStatus",
    "causal_reference",
]


class StreamStatus(enum.Enum):
    """What happened to the stream in one chunk (or one run, see lsl.run_online)."""

    ok = "ok"
    nan_samples = "nan_samples"  # non-finite raw samples were replaced (see module doc)
    dropped_samples = "dropped_samples"  # timestamp gaps: samples missing upstream
    disordered = "disordered"  # timestamps not increasing
    bad_timestamps = "bad_timestamps"  # NaN/inf timestamps (left out of the time checks)
    stalled = "stalled"  # no sample arrived within the stall timeout
    completed = "completed"  # the requested number of samples was consumed
    duration = "duration"  # the requested wall-clock duration elapsed


@dataclass(frozen=True)
class OnlineSettings:
    """Settings of the online chain.

    Parameters
    ----------
    gap_tolerance : float, optional
        A timestamp step above ``gap_tolerance / fs`` is a gap (dropped samples); > 1.

    Raises
    ------
    ValueError
        If ``gap_tolerance`` is not above 1.
    """

    gap_tolerance: float = 1.5

    def __post_init__(self) -> None:
        _checks.field_types(self)
        if not float(self.gap_tolerance) > 1.0:
            raise ValueError(
                f"gap_tolerance must exceed 1 (sample periods), got {self.gap_tolerance!r}"
            )


@dataclass
class ChunkInfo:
    """Per-chunk stream report; ``status`` lists every fault seen, or [ok].

    Parameters
    ----------
    n_samples : int, optional
        Samples in the chunk.
    nan_samples : int, optional
        Samples with a non-finite or out-of-range value (replaced by the channel's last good
        sample).
    dropped_samples : int, optional
        Samples missing upstream, from the timestamp gaps.
    gaps : list of (int, int), optional
        (sample index, missing count) of each gap.
    disordered : int, optional
        Timestamps not above the previous one.
    bad_timestamps : int, optional
        Non-finite timestamps.
    tracker_status : list of (int, TrackerStatus), optional
        (sample index, tracker status) at the first sample and wherever the status changes.
    """

    n_samples: int = 0
    nan_samples: int = 0
    dropped_samples: int = 0
    gaps: list[tuple[int, int]] = field(default_factory=list)  # (sample index, missing count)
    disordered: int = 0
    bad_timestamps: int = 0
    # (sample index, tracker status) at the first sample and wherever the status changes
    tracker_status: list[tuple[int, Any]] = field(default_factory=list)

    @property
    def status(self) -> list[StreamStatus]:
        """Every fault seen (:class:`StreamStatus`), or ``[StreamStatus.ok]``."""
        out = []
        if self.nan_samples:
            out.append(StreamStatus.nan_samples)
        if self.dropped_samples:
            out.append(StreamStatus.dropped_samples)
        if self.disordered:
            out.append(StreamStatus.disordered)
        if self.bad_timestamps:
            out.append(StreamStatus.bad_timestamps)
        return out or [StreamStatus.ok]

    def merge(self, other: ChunkInfo) -> None:
        """Add another chunk's counts and lists to this one (in place).

        Parameters
        ----------
        other : ChunkInfo
            The report of a later chunk.
        """
        self.n_samples += other.n_samples
        self.nan_samples += other.nan_samples
        self.dropped_samples += other.dropped_samples
        self.gaps += other.gaps
        self.disordered += other.disordered
        self.bad_timestamps += other.bad_timestamps
        self.tracker_status += other.tracker_status


@dataclass(frozen=True)
class ChunkOutput:
    """Outputs for one chunk of n samples.

    Parameters
    ----------
    activation : numpy.ndarray
        Activations, shape ``(n, C)``.
    phi_human : numpy.ndarray
        The wrist's (q0, k), shape ``(n, NF)``.
    phi_target : numpy.ndarray or None
        The targets on the robot's ranges, shape ``(n, NF)``; None without a robot.
    u : numpy.ndarray or None
        The command sent after each sample's tracker step, i.e. the one held over the next
        control period, shape ``(n, S)``; None without a tracker. For a stream started at
        ``u_init``, u equals ``Tracker.track(phi_target, u_init).u_after``
        (``TrackerResult.u[t]`` is the command held over period t, so its row 0 is u_init
        itself).
    timestamps : numpy.ndarray or None
        The stamps as received, shape ``(n,)``; None if not given.
    info : ChunkInfo
        The chunk's stream report.
    """

    activation: NDArray[np.float64]
    phi_human: NDArray[np.float64]
    phi_target: NDArray[np.float64] | None
    u: NDArray[np.float64] | None
    timestamps: NDArray[np.float64] | None
    info: ChunkInfo


class _SteppingTracker(Protocol):
    """What the pipeline steps: ``step(u, phi_target) -> (u_next, info)``."""

    def step(
        self, u: NDArray[np.float64], phi_target: NDArray[np.float64], /
    ) -> tuple[Any, Any]: ...


class OnlinePipeline:
    """Stateful chunk-wise EMG -> activation -> impedance targets -> tracker commands.

    Parameters
    ----------
    filt : impedance_transfer.emg.EmgFilter
        The envelope filter; its fs is the stream's rate.
    normaliser : impedance_transfer.emg.Normaliser
        Rest/m.v.c. levels per channel, channels in (flexor, extensor) order.
    mapping : impedance_transfer.emg.ActivationToImpedance, optional
        Activations to human and robot features; default: the wrist alone (no robot).
    tracker : impedance_transfer.tracker.Tracker, optional
        Stepped once per sample from ``u_init`` (or any object with
        ``step(u, phi_target) -> (u_next, info)``, ``info.status`` a TrackerStatus), so its
        ``settings.dt`` must be the stream's sample period 1 / ``filt.fs`` (a tracker with
        another ``settings.dt`` is rejected; one without ``settings.dt`` is taken to run at
        the stream's rate).
    u_init : array_like, optional
        The robot's initial command, shape ``(S,)``; required with a tracker.
    settings : OnlineSettings, optional
        Default ``OnlineSettings()``.

    Raises
    ------
    ValueError
        If the normaliser's channels are not the wrist model's two, a tracker comes without a
        robot mapping or a valid ``u_init``, or the tracker's dt is not 1 / ``filt.fs``.

    Attributes
    ----------
    u : numpy.ndarray or None
        The command after the last sample, shape ``(S,)`` (None without a tracker).
    samples : int
        Samples consumed since the last :meth:`reset`.
    """

    def __init__(
        self,
        filt: EmgFilter,
        normaliser: Normaliser,
        mapping: ActivationToImpedance | None = None,
        tracker: _SteppingTracker | None = None,
        u_init: ArrayLike | None = None,
        settings: OnlineSettings | None = None,
    ) -> None:
        self.filter = filt
        self.normaliser = normaliser
        self.mapping = ActivationToImpedance() if mapping is None else mapping
        if normaliser.channels != self.mapping.human.S:
            raise ValueError(
                f"normaliser has {normaliser.channels} channels, the wrist model needs "
                f"{self.mapping.human.S} (flexor, extensor)"
            )
        self.tracker = tracker
        self.settings = OnlineSettings() if settings is None else settings
        self._u_init: NDArray[np.float64] | None = None
        if tracker is not None:
            robot = self.mapping.robot
            if robot is None:
                raise ValueError("a tracker needs mapping with a robot (robot targets)")
            dt = getattr(getattr(tracker, "settings", None), "dt", None)
            period = 1.0 / float(filt.fs)
            if dt is not None and abs(float(dt) - period) > 1e-9 * period:
                raise ValueError(
                    f"tracker dt = {float(dt):g} s does not match the stream's sample period "
                    f"1 / {float(filt.fs):g} Hz = {period:g} s: the pipeline steps the "
                    "tracker once per sample (eq. 18 integrates over dt); build it with "
                    f"TrackerSettings(dt={period:g})"
                )
            if u_init is None:
                raise ValueError("u_init (the robot's initial command) is required with a tracker")
            self._u_init = np.asarray(u_init, dtype=float).reshape(-1).copy()
            S = robot.S
            if self._u_init.shape != (S,) or not np.all(np.isfinite(self._u_init)):
                raise ValueError(f"u_init must be {S} finite commands, got {u_init!r}")
        self.reset()

    @property
    def channels(self) -> int:
        """Number of EMG channels C."""
        return self.normaliser.channels

    def reset(self) -> None:
        """Back to the start of a stream: zero filter state, the command back at ``u_init``,
        no timestamps seen."""
        self.stream = self.filter.stream(self.channels)
        self._last_finite = np.zeros(self.channels)
        self._last_t: float | None = None  # the last finite timestamp
        self._unstamped = 0  # samples received after it with non-finite stamps
        self.u = None if self._u_init is None else self._u_init.copy()
        self._last_status: Any = None
        self.samples = 0

    def _clean(self, x: NDArray[np.float64], info: ChunkInfo) -> NDArray[np.float64]:
        bad = ~(np.abs(x) <= MAX_ABS_SAMPLE)  # NaN, inf, or so large it would overflow the filter
        if not bad.any():
            if x.shape[0]:
                self._last_finite = x[-1].copy()
            return x
        info.nan_samples += int(bad.any(axis=1).sum())
        x = x.copy()
        for i in range(x.shape[0]):  # sample-and-hold per channel
            row = bad[i]
            x[i, row] = self._last_finite[row]
            self._last_finite = x[i].copy()
        return x

    def _check_time(self, ts: NDArray[np.float64], info: ChunkInfo) -> None:
        finite = np.isfinite(ts)
        idx = np.flatnonzero(finite)  # samples with a finite stamp, in arrival order
        info.bad_timestamps += int(ts.shape[0] - idx.shape[0])
        if idx.shape[0] == 0:
            self._unstamped += ts.shape[0]
            return
        good = ts[idx]
        with np.errstate(over="ignore"):  # stamps a clock jump apart: an inf step is a gap
            if self._last_t is None:
                dt = np.diff(good)
            else:
                dt = np.diff(np.concatenate([[self._last_t], good]))
        if self._last_t is None:
            at, between = idx[1:], np.diff(idx) - 1
        else:  # the last finite stamp sits _unstamped samples before this chunk
            at = idx
            between = np.diff(np.concatenate([[-1 - self._unstamped], idx])) - 1
        info.disordered += int(np.sum(dt <= 0))
        period = 1.0 / self.filter.fs
        with np.errstate(over="ignore"):
            steps = np.minimum(np.round(dt / period), 2.0**62)  # a clock jump stays an int
        for j in np.flatnonzero(dt > self.settings.gap_tolerance * period):
            # periods spanned, less the received samples whose stamps were not finite
            missing = int(steps[j]) - 1 - int(between[j])
            if missing > 0:
                info.dropped_samples += missing
                info.gaps.append((self.samples + int(at[j]), missing))
        self._last_t = float(good[-1])
        self._unstamped = int(ts.shape[0] - 1 - idx[-1])

    def process(self, samples: ArrayLike, timestamps: ArrayLike | None = None) -> ChunkOutput:
        """Consume the next chunk of the stream.

        Parameters
        ----------
        samples : array_like
            Raw EMG, shape ``(n, C)``; n may be 0. NaN/inf samples are held (see the module
            docstring).
        timestamps : array_like, optional
            Their stamps [s], shape ``(n,)``; NaN/inf, repeated, out-of-order stamps and gaps
            are reported in the output's ``info``, never raised.

        Returns
        -------
        ChunkOutput

        Raises
        ------
        TypeError
            If ``samples`` or ``timestamps`` holds complex numbers, strings or other objects.
        ValueError
            If ``samples`` is not (n, C) with the pipeline's C channels, or ``timestamps`` is
            not one-dimensional with n entries (a malformed call, not stream data).
        """
        x = as_signal(samples, "samples", self.channels)
        info = ChunkInfo(n_samples=x.shape[0])
        ts = None
        if timestamps is not None:
            ts = _checks.real_array("timestamps", timestamps, finite=False)
            if ts.ndim != 1:
                raise ValueError(
                    f"timestamps must be one-dimensional, one per sample, got shape {ts.shape}"
                )
            if ts.shape[0] != x.shape[0]:
                raise ValueError(f"timestamps has {ts.shape[0]} entries for {x.shape[0]} samples")
            self._check_time(ts, info)
        x = self._clean(x, info)
        env = self.stream.process(x)
        act = self.normaliser(env)
        if not self.normaliser.clip:  # the wrist model's command box is [0, 1]
            act = np.clip(act, 0.0, 1.0)
        phi_h = self.mapping.human_features(act)
        phi_t = None
        if self.mapping.robot_ranges is not None:
            phi_t = self.mapping.robot_ranges.map_from(self.mapping.human_ranges, phi_h)
        u_out = None
        if self.tracker is not None:
            if self.u is None or phi_t is None:  # the constructor rules both out
                raise RuntimeError("a tracker needs a robot mapping and an initial command u")
            u_out = np.empty((x.shape[0], self.u.shape[0]))
            for i in range(x.shape[0]):
                u_next, tinfo = self.tracker.step(self.u, phi_t[i])
                self.u = np.asarray(u_next, dtype=float).reshape(-1)
                u_out[i] = self.u
                status = getattr(tinfo, "status", tinfo)
                if isinstance(status, (int, np.integer)):  # C++ bits -> named TrackerStatus
                    status = TrackerStatus(int(status))
                if self.samples + i == 0 or status != self._last_status:
                    info.tracker_status.append((self.samples + i, status))
                self._last_status = status
        self.samples += x.shape[0]
        return ChunkOutput(act, phi_h, phi_t, u_out, ts, info)


def causal_reference(
    raw: ArrayLike, filt: EmgFilter, normaliser: Normaliser, mapping: ActivationToImpedance
) -> dict[str, NDArray[np.float64]]:
    """One causal pass over a whole finite recording: what a stream must reproduce.

    Parameters
    ----------
    raw : array_like
        Raw EMG, shape ``(N, C)``.
    filt : impedance_transfer.emg.EmgFilter
        The envelope filter.
    normaliser : impedance_transfer.emg.Normaliser
        Rest/m.v.c. levels.
    mapping : impedance_transfer.emg.ActivationToImpedance
        Activations to features.

    Returns
    -------
    dict
        "activation" ``(N, C)``, "phi_human" ``(N, NF)`` and, with a robot, "phi_target"
        ``(N, NF)``.

    Raises
    ------
    ValueError
        If ``raw`` is misshapen or holds a non-finite sample.
    """
    env = filt.causal(raw)
    act = np.clip(normaliser(env), 0.0, 1.0)
    phi_h = mapping.human_features(act)
    out = {"activation": act, "phi_human": phi_h}
    if mapping.robot_ranges is not None:
        out["phi_target"] = mapping.robot_ranges.map_from(mapping.human_ranges, phi_h)
    return out
