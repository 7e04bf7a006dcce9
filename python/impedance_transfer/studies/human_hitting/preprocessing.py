"""Preprocessing of recorded hitting trials (Sec. IV-C).

The paper's steps: 1) smooth the signals with a Butterworth filter, 2) align the trials in
time around the impact with the ball, 3) average the trials from each start position into
J = 5 mean trajectories used as training data. In code:

- :func:`butter_smooth`: zero-phase Butterworth low-pass (``scipy.signal.sosfiltfilt``), for
  the angle and for the EMG envelopes (the electrodes of Sec. IV-B deliver rectified,
  normalised envelopes; the filter removes what noise is left).
- :func:`velocity`: joint velocity by central differences of the smoothed angle.
- :func:`detect_impact`: first upward crossing of the target angle q* (linear interpolation),
  used when a recording carries no impact time of its own.
- :func:`align_trial`: smooth, differentiate, cut the window [t_impact - T, t_impact] and
  resample it onto a grid relative to impact (tau in [-T, 0]).
- :func:`mean_trajectories`: group aligned trials by start position and average them, on the
  model's control grid: states sampled at the grid points, commands averaged over each
  zero-order-hold interval (what a piecewise-constant command must equal to deliver the same
  mean activation).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import signal

from ... import _checks
from ...emg.io import WRIST_CHANNELS, RecordingError, TrialRecording

__all__ = [
    "AlignedTrial",
    "MeanTrajectory",
    "PreprocessSettings",
    "align_trial",
    "align_trials",
    "butter_smooth",
    "detect_impact",
    "interval_average",
    "mean_trajectories",
    "velocity",
]


@dataclass(frozen=True)
class PreprocessSettings:
    """Parameters of the preprocessing.

    Parameters
    ----------
    angle_cutoff_hz, emg_cutoff_hz : float, optional
        Butterworth cut-off frequencies [Hz] of the angle and of the EMG.
    order : int, optional
        Filter order (the zero-phase pass doubles it).
    q_target : float, optional
        Ball position q* [rad] (Sec. IV-C: 34 deg), for impact detection.
    horizon : float, optional
        Movement duration T before impact [s] (0.2 s).
    dt : float, optional
        The model's control step [s] for the mean trajectories.
    channels : tuple of str, optional
        EMG channels in command order (flexor = u1 first).
    start_positions_deg : tuple of float, optional
        Labels to snap unlabelled trials to [deg].
    label_tolerance_deg : float, optional
        How far a trial's initial angle may be from its label [deg].
    use_recorded_impact : bool, optional
        Take the file's impact time when it has one (else detect it).
    """

    angle_cutoff_hz: float = 30.0
    emg_cutoff_hz: float = 25.0
    order: int = 4
    q_target: float = math.radians(34.0)
    horizon: float = 0.2
    dt: float = 0.01
    channels: tuple[str, ...] = WRIST_CHANNELS
    start_positions_deg: tuple[float, ...] = (10.0, 0.0, -10.0, -20.0, -30.0)
    label_tolerance_deg: float = 7.5
    use_recorded_impact: bool = True

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number or bool setting has the wrong type.
        ValueError
            If a setting is out of range or the horizon is not a whole number of steps.
        """
        _checks.field_types(self)
        for name in ("angle_cutoff_hz", "emg_cutoff_hz", "horizon", "dt", "label_tolerance_deg"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be positive and finite, got {v!r}")
        if int(self.order) != self.order or not 1 <= self.order <= 10:
            raise ValueError(f"order must be an integer in [1, 10], got {self.order!r}")
        steps = self.horizon / self.dt
        if abs(steps - round(steps)) > 1e-6 * steps:
            raise ValueError(
                f"horizon / dt must be an integer number of steps, got {self.horizon!r} / {self.dt!r}"
            )
        if not math.isfinite(self.q_target):
            raise ValueError(f"q_target must be finite, got {self.q_target!r}")

    @property
    def steps(self) -> int:
        """N = horizon / dt."""
        return round(self.horizon / self.dt)


@dataclass(frozen=True)
class AlignedTrial:
    """One trial after smoothing and alignment, on the native sample grid before impact.

    Parameters
    ----------
    tau : numpy.ndarray
        Time relative to impact [s], from -T to 0, shape ``(n,)``.
    q, qdot : numpy.ndarray
        Angle [rad] and velocity [rad/s], shape ``(n,)``.
    u : numpy.ndarray
        Smoothed EMG (the commands), shape ``(n, S)``.
    impact_time : float
        The impact [s] in the file's clock.
    start_position_deg : float
        The start-position label [deg].
    source : str
        The file.
    smoothed : dict, optional
        The full-length smoothed signals ("time", "q", "qdot", "u"), for plotting.
    """

    tau: NDArray[np.float64]
    q: NDArray[np.float64]
    qdot: NDArray[np.float64]
    u: NDArray[np.float64]
    impact_time: float
    start_position_deg: float
    source: str
    smoothed: dict[str, NDArray[np.float64]] = field(default_factory=dict, repr=False)

    @property
    def dt(self) -> float:
        """The sample interval [s]."""
        return float(self.tau[1] - self.tau[0])

    @property
    def states(self) -> NDArray[np.float64]:
        """(q, qdot), shape ``(n, 2)``."""
        return np.column_stack([self.q, self.qdot])

    def segment(
        self,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float]:
        """The trial as a rollout problem.

        The recording convention is a zero-order hold: the EMG sample at t_k is the
        activation over [t_k, t_k+1), so U holds the first n-1 samples.

        Returns
        -------
        x0 : numpy.ndarray
            The start state, shape ``(2,)``.
        U : numpy.ndarray
            Commands, shape ``(n - 1, S)``.
        X : numpy.ndarray
            States, shape ``(n, 2)``.
        dt : float
            The sample interval [s].
        """
        U = self.u[:-1]
        return self.states[0].copy(), U, self.states, self.dt


@dataclass(frozen=True)
class MeanTrajectory:
    """Mean of the aligned trials from one start position, on the model grid.

    Parameters
    ----------
    start_position_deg : float
        The start-position label [deg].
    t : numpy.ndarray
        Times from 0 (= impact - T) to T [s], shape ``(N + 1,)``.
    states : numpy.ndarray
        Mean (q, qdot), shape ``(N + 1, 2)``.
    controls : numpy.ndarray
        Mean commands averaged over each step, shape ``(N, S)``.
    q_std : numpy.ndarray
        Spread of q across the trials [rad], shape ``(N + 1,)``.
    n_trials : int
        Trials averaged.
    sources : tuple of str
        Their files.
    """

    start_position_deg: float
    t: NDArray[np.float64]
    states: NDArray[np.float64]
    controls: NDArray[np.float64]
    q_std: NDArray[np.float64]
    n_trials: int
    sources: tuple[str, ...]

    @property
    def dt(self) -> float:
        """The model's control step [s]."""
        return float(self.t[1] - self.t[0])


def butter_smooth(x: ArrayLike, cutoff_hz: float, fs: float, order: int = 4) -> NDArray[np.float64]:
    """Zero-phase Butterworth low-pass along axis 0 (forward-backward, sosfiltfilt).

    Parameters
    ----------
    x : array_like
        Signal, time along axis 0.
    cutoff_hz : float
        Cut-off [Hz], in (0, fs / 2).
    fs : float
        Sample rate [Hz].
    order : int, optional
        Filter order.

    Returns
    -------
    numpy.ndarray
        The smoothed signal, the shape of ``x``.

    Raises
    ------
    ValueError
        If ``fs`` is not positive or the cut-off not in (0, fs / 2).
    """
    x = np.asarray(x, dtype=float)
    if not (math.isfinite(fs) and fs > 0):
        raise ValueError(f"fs must be a positive sample rate [Hz], got {fs!r}")
    if not (0 < cutoff_hz < 0.5 * fs):
        raise ValueError(f"cutoff_hz must lie in (0, fs/2 = {0.5 * fs:g}) Hz, got {cutoff_hz!r}")
    order = _checks.integer("order", order, lo=1, hi=10)  # as PreprocessSettings.order
    sos = signal.butter(order, cutoff_hz, btype="low", fs=fs, output="sos")
    padlen = min(3 * (2 * len(sos) + 1), x.shape[0] - 1)
    return signal.sosfiltfilt(sos, x, axis=0, padlen=padlen)


def velocity(q: ArrayLike, dt: float) -> NDArray[np.float64]:
    """qdot by second-order central differences (one-sided at the ends).

    Parameters
    ----------
    q : array_like
        Angle [rad], time along axis 0.
    dt : float
        Sample interval [s].

    Returns
    -------
    numpy.ndarray
        Velocity [rad/s], the shape of ``q``.
    """
    return np.gradient(np.asarray(q, dtype=float), float(dt), edge_order=2, axis=0)


def detect_impact(
    time: ArrayLike, q: ArrayLike, q_target: float, t_min: float = -np.inf
) -> float | None:
    """Time of the first upward crossing of q_target after t_min (linear interpolation).

    Parameters
    ----------
    time : array_like
        Sample times [s], shape ``(n,)``.
    q : array_like
        Angle [rad], shape ``(n,)``.
    q_target : float
        q* [rad].
    t_min : float, optional
        Crossings at or before this time [s] are ignored.

    Returns
    -------
    float or None
        The crossing time [s], or None when q never crosses q*.
    """
    time = np.asarray(time, dtype=float)
    q = np.asarray(q, dtype=float)
    above = q >= q_target
    for k in range(1, len(q)):
        if above[k] and not above[k - 1] and time[k] > t_min:
            s = (q_target - q[k - 1]) / (q[k] - q[k - 1])
            return float(time[k - 1] + s * (time[k] - time[k - 1]))
    return None


def _label(rec: TrialRecording, q_start: float, s: PreprocessSettings) -> float:
    if rec.start_position_deg is not None:
        return float(rec.start_position_deg)
    if not s.start_positions_deg:
        raise RecordingError(rec.source, "has no start_position_deg label and no labels to snap to")
    deg = math.degrees(q_start)
    lab = min(s.start_positions_deg, key=lambda p: abs(p - deg))
    if abs(lab - deg) > s.label_tolerance_deg:
        raise RecordingError(
            rec.source,
            f"has no start_position_deg label and its initial angle {deg:.1f} deg is more than "
            f"{s.label_tolerance_deg} deg from every start position {list(s.start_positions_deg)}",
        )
    return float(lab)


def align_trial(rec: TrialRecording, settings: PreprocessSettings | None = None) -> AlignedTrial:
    """Smooth one recording, find its impact, and cut the T seconds before it.

    Parameters
    ----------
    rec : impedance_transfer.emg.TrialRecording
        The recording.
    settings : PreprocessSettings, optional
        Default ``PreprocessSettings()``.

    Returns
    -------
    AlignedTrial

    Raises
    ------
    RecordingError
        When there is no impact (no recorded time and the angle never crosses q*), when the
        recording starts less than T before impact, or when it has no label and its initial
        angle is far from every start position (the message names the file).
    ValueError
        If the settings are invalid.
    """
    s = settings or PreprocessSettings()
    s.validate()
    fs = rec.sample_rate
    if s.use_recorded_impact and rec.impact_time is not None:
        t_imp = rec.impact_time
    else:
        q_full = butter_smooth(rec.angle, s.angle_cutoff_hz, fs, s.order)
        detected = detect_impact(rec.time, q_full, s.q_target)
        if detected is None:
            raise RecordingError(
                rec.source,
                f"no impact: no impact_time in the file and the smoothed angle never reaches "
                f"q* = {math.degrees(s.q_target):.1f} deg (max {math.degrees(q_full.max()):.1f} deg)",
            )
        t_imp = detected
    # Filter only up to the first sample at or after impact: the collision's velocity drop
    # must not leak backwards through the zero-phase filter into the approach.
    k_end = int(np.searchsorted(rec.time, t_imp - 1e-12)) + 1
    k_end = max(min(k_end, rec.n_samples), 2 * 3 * (s.order + 1))
    k_end = min(k_end, rec.n_samples)
    time = rec.time[:k_end]
    q_s = butter_smooth(rec.angle[:k_end], s.angle_cutoff_hz, fs, s.order)
    qd_s = velocity(q_s, rec.dt)
    u_s = butter_smooth(rec.commands(s.channels)[:k_end], s.emg_cutoff_hz, fs, s.order)
    t0 = t_imp - s.horizon
    if t0 < rec.time[0] - 1e-9:
        raise RecordingError(
            rec.source,
            f"starts {t_imp - rec.time[0]:.4f} s before impact, need the full horizon "
            f"T = {s.horizon} s",
        )
    n = round(s.horizon * fs) + 1
    tau = np.linspace(-s.horizon, 0.0, n)
    t = t_imp + tau
    q = np.interp(t, time, q_s)
    qd = np.interp(t, time, qd_s)
    # linear interpolation of held samples = the average over the shifted hold interval
    u = np.column_stack([np.interp(t, time, u_s[:, c]) for c in range(u_s.shape[1])])
    return AlignedTrial(
        tau=tau,
        q=q,
        qdot=qd,
        u=u,
        impact_time=float(t_imp),
        start_position_deg=_label(rec, q[0], s),
        source=rec.source,
        smoothed={"time": time, "q": q_s, "qdot": qd_s, "u": u_s},
    )


def align_trials(
    recs: Sequence[TrialRecording], settings: PreprocessSettings | None = None
) -> list[AlignedTrial]:
    """:func:`align_trial` on each recording; all must share one sample rate.

    Parameters
    ----------
    recs : sequence of TrialRecording
        The recordings.
    settings : PreprocessSettings, optional
        Default ``PreprocessSettings()``.

    Returns
    -------
    list of AlignedTrial

    Raises
    ------
    ValueError
        If ``recs`` is empty or the rates differ.
    RecordingError
        As for :func:`align_trial`.
    """
    if not recs:
        raise ValueError("recs is empty: no recordings to preprocess")
    rates = {round(r.sample_rate, 6) for r in recs}
    if len(rates) > 1:
        raise ValueError(f"recordings have different sample rates {sorted(rates)} Hz")
    return [align_trial(r, settings) for r in recs]


def interval_average(
    tau: ArrayLike, y: ArrayLike, edges: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Mean over each interval [edges[k], edges[k+1]] of the zero-order-hold signal y(tau)
    (y[k] held over [tau[k], tau[k+1]), the last sample held on).

    Parameters
    ----------
    tau : array_like
        Sample times [s], shape ``(n,)``, increasing.
    y : array_like
        Samples, shape ``(n, ...)``.
    edges : numpy.ndarray
        Interval edges [s], shape ``(m + 1,)``, increasing.

    Returns
    -------
    numpy.ndarray
        The interval means, shape ``(m, ...)``.
    """
    y = np.asarray(y, dtype=float)
    y2 = y.reshape(y.shape[0], -1)
    tau = np.asarray(tau, dtype=float)
    # the cumulative integral of a held signal is piecewise linear: interpolation is exact
    step = np.diff(tau)
    cum = np.vstack([np.zeros((1, y2.shape[1])), np.cumsum(y2[:-1] * step[:, None], axis=0)])
    tt = np.append(tau, tau[-1] + step[-1])
    cum = np.vstack([cum, cum[-1] + y2[-1] * step[-1]])
    at = np.column_stack([np.interp(edges, tt, cum[:, c]) for c in range(y2.shape[1])])
    out = np.diff(at, axis=0) / np.diff(edges)[:, None]
    return out.reshape((len(edges) - 1,) + y.shape[1:])


def mean_trajectories(
    trials: Sequence[AlignedTrial], settings: PreprocessSettings | None = None
) -> list[MeanTrajectory]:
    """Average the aligned trials of each start position onto the model grid (J groups).

    Parameters
    ----------
    trials : sequence of AlignedTrial
        The aligned trials.
    settings : PreprocessSettings, optional
        Default ``PreprocessSettings()``.

    Returns
    -------
    list of MeanTrajectory
        One per start position, in descending start position (10, 0, ..., -30 deg for the
        rig).

    Raises
    ------
    ValueError
        If ``trials`` is empty or the settings are invalid.
    """
    s = settings or PreprocessSettings()
    s.validate()
    if not trials:
        raise ValueError("trials is empty: nothing to average")
    groups: dict[float, list[AlignedTrial]] = {}
    for tr in trials:
        groups.setdefault(tr.start_position_deg, []).append(tr)
    N = s.steps
    t = np.linspace(0.0, s.horizon, N + 1)
    out = []
    for lab in sorted(groups, reverse=True):
        g = groups[lab]
        Xs, Us = [], []
        for tr in g:
            tt = tr.tau - tr.tau[0]
            Xs.append(np.column_stack([np.interp(t, tt, tr.q), np.interp(t, tt, tr.qdot)]))
            Us.append(interval_average(tt, tr.u, t))
        Xs_a = np.stack(Xs)
        out.append(
            MeanTrajectory(
                start_position_deg=lab,
                t=t,
                states=Xs_a.mean(axis=0),
                controls=np.stack(Us).mean(axis=0),
                q_std=Xs_a[:, :, 0].std(axis=0),
                n_trials=len(g),
                sources=tuple(tr.source for tr in g),
            )
        )
    return out
