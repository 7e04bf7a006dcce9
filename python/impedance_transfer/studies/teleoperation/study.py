"""Teleoperation study (Sec. IV-B, Fig. 7): human EMG -> impedance -> tracked on simulated robots.

Chain: raw EMG (synthetic 25 s three-phase protocol by default, or a recording) -> causal
envelope filter and rest/m.v.c. normalisation (the online chain,
:mod:`impedance_transfer.emg`) -> activations resampled to the control period -> the wrist's q0
and k (eqs. 31-32) -> mapped onto each robot's
admissible ranges (Fig. 7 caption, ``FeatureRanges.map_from``) -> tracked by the eq. 18 tracker
(commands rate-limited to the servo speed) on the simulated robot with servo lag
(``Tracker.track(simulate=True, servo=True)``).

"Realised" (Fig. 7, black dashed) is the equilibrium position and stiffness of the actuator as it
is: the features at the simulated servo positions theta, which trail the commands by the servo
lag (about 2 / alpha = 80 ms); the tracker itself feeds back the model features of its commands,
as in the paper. Without servo lag the two coincide.

Reported per robot (:mod:`.metrics`): RMSE of q0 and k between target and realised, both
normalised by the robot's ranges, after the first ``skip`` s (start-up: the EMG filter
settling); the lag of the realised q0 and k behind the target (peak of the cross-correlation)
and the RMSE with that lag taken out; the RMS distance of the targets to the robot's reachable
(q0, k) set (the part of the error no tracker can remove: the per-feature range mapping of
Fig. 7 can ask for (q0, k) pairs a robot cannot realise together); the correlation of each command
with the stiffness target (the paper: the MACCEPA realises stiffness mainly with u2); the match
between co-contraction spikes and stiffness spikes in phase 2; and the fraction of periods with
each tracker status.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from tqdm import tqdm

from ... import _checks, emg, plants, plotting
from ...emg import Normaliser
from ...tracker import Tracker, TrackerSettings, TrackerStatus
from ..bounds import size
from .metrics import aligned_rmse, reachable_distance, spike_match, tracking_lag, tracking_rmse

log = logging.getLogger(__name__)

__all__ = [
    "EmgInput",
    "RobotTracking",
    "TeleopResult",
    "TeleopSettings",
    "load_emg_input",
    "main",
    "run",
    "synthetic_input",
    "table",
    "write",
]


@dataclass(frozen=True)
class TeleopSettings:
    """Study settings; defaults follow Sec. IV-B where the paper gives values.

    Parameters
    ----------
    control_dt : float, optional
        Tracker and simulation period [s].
    kappa_p : float, optional
        Tracking gain of eq. 18 [1/s] (time constant 1 / kappa_p = 20 ms, well inside the
        servo lag).
    servo : bool, optional
        Simulate servo lag.
    servo_alpha : float, optional
        Its bandwidth [1/s] (``docs/models.md``: about 25 1/s, fitted on one MACCEPA).
    rate_limit : float or None, optional
        Largest commanded servo speed [rad/s] (None: unlimited; default 2 pi rad/s, i.e.
        60 deg in 0.17 s, a typical hobby-servo figure and a free choice).
    reach_grid : int, optional
        Points per command of the grid that samples the reachable (q0, k) set.
    skip : float, optional
        Start-up excluded from the RMSE [s].
    max_lag : float, optional
        Largest lag searched by the cross-correlation [s].
    causal : bool, optional
        The online (causal) envelope filter, else zero-phase.
    robots : tuple of str, optional
        ``plants.ROBOTS`` names tracked.
    filter : impedance_transfer.emg.FilterSettings, optional
        The envelope filter.

    Raises
    ------
    ValueError
        If a setting is out of range or a robot unknown.
    """

    control_dt: float = 1e-3
    kappa_p: float = 50.0
    servo: bool = True
    servo_alpha: float = 25.0
    rate_limit: float | None = 2 * np.pi
    reach_grid: int = 201
    skip: float = 0.5
    max_lag: float = 1.0
    causal: bool = True
    robots: tuple[str, ...] = ("maccepa", "edinburgh_sea")
    filter: emg.FilterSettings = field(default_factory=emg.FilterSettings)

    def __post_init__(self) -> None:
        _checks.field_types(self)
        for n in ("control_dt", "kappa_p", "max_lag", "servo_alpha") + (
            ("rate_limit",) if self.rate_limit is not None else ()
        ):
            v = float(getattr(self, n))
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{n} must be positive and finite, got {getattr(self, n)!r}")
        if not float(self.skip) >= 0:
            raise ValueError(f"skip must be >= 0 [s], got {self.skip!r}")
        size("reach_grid", self.reach_grid)  # points per command; studies.bounds.SIZE_BOUNDS
        if not self.robots:
            raise ValueError("robots must name at least one robot")
        for r in self.robots:
            if r not in plants.ROBOTS:
                raise ValueError(f"robot {r!r} is not one of {sorted(plants.ROBOTS)}")


@dataclass(frozen=True)
class EmgInput:
    """Raw EMG (flexor, extensor) with the levels that normalise it, and protocol phases.

    Parameters
    ----------
    recording : impedance_transfer.emg.EmgRecording
        The raw EMG, channels (flexor, extensor).
    normaliser : impedance_transfer.emg.Normaliser
        Its rest and m.v.c. levels.
    phases : dict
        Phase name -> (start, end) [s].
    true_activation : numpy.ndarray, optional
        The true activations, shape ``(N, 2)``, for synthetic input.
    description : str, optional
        Where the input came from.
    """

    recording: emg.EmgRecording
    normaliser: Normaliser
    phases: dict[str, tuple[float, float]]
    true_activation: NDArray[np.float64] | None = None
    description: str = ""

    def cropped(self, duration: float | None) -> EmgInput:
        """The first ``duration`` s (all of it when None or longer).

        Parameters
        ----------
        duration : float or None
            [s].

        Returns
        -------
        EmgInput

        Raises
        ------
        ValueError
            If ``duration`` is not positive.
        """
        if duration is None:
            return self
        d = float(duration)
        if not d > 0:
            raise ValueError(f"duration must be positive [s], got {duration!r}")
        n = min(self.recording.n_samples, int(round(d * self.recording.fs)))
        rec = emg.EmgRecording(
            self.recording.data[:n],
            self.recording.fs,
            self.recording.channels,
            self.recording.source,
        )
        phases = {k: (a, min(b, n / rec.fs)) for k, (a, b) in self.phases.items() if a < n / rec.fs}
        act = None if self.true_activation is None else self.true_activation[:n]
        return EmgInput(
            rec, self.normaliser, phases, act, f"{self.description}, first {n / rec.fs:g} s"
        )


def synthetic_input(
    fs: float = 500.0,
    seed: int = 0,
    protocol: emg.TeleopProtocol | None = None,
    settings: emg.FilterSettings | None = None,
    **emg_kw: Any,
) -> EmgInput:
    """The built-in 25 s protocol, calibrated on its own rest and m.v.c. recordings.

    Parameters
    ----------
    fs : float, optional
        Sample rate [Hz].
    seed : int, optional
        Seed of the synthetic EMG.
    protocol : impedance_transfer.emg.TeleopProtocol, optional
        Default ``TeleopProtocol()``.
    settings : impedance_transfer.emg.FilterSettings, optional
        The envelope filter of the calibration.
    **emg_kw
        Passed to :func:`impedance_transfer.emg.synthesise_emg`.

    Returns
    -------
    EmgInput
    """
    s = emg.synthetic_teleop_emg(fs, seed=seed, protocol=protocol, **emg_kw)
    f = emg.EmgFilter(fs, settings)
    norm = emg.Normaliser.from_calibration(f.offline(s.rest.data), f.offline(s.mvc.data))
    return EmgInput(
        s.recording,
        norm,
        s.protocol.phase_bounds(),
        s.activation,
        f"synthetic 3-phase protocol, fs = {fs:g} Hz, seed = {seed}",
    )


def load_emg_input(
    path: str | Path | emg.EmgRecording | emg.BioPatRecSession,
    channels: Sequence[str] | None = None,
    settings: emg.FilterSettings | None = None,
    movements: Sequence[str] = ("Extend Hand", "Flex Hand", "Close Hand"),
) -> EmgInput:
    """A recording (a path for :func:`emg.read_emg`, or what it returns) as study input.

    BioPatRec .mat: ``movements`` back to back, channels (flexor, extensor) = (ch3, ch1) unless
    given; rest level = median envelope over the rest periods, m.v.c. = 99th percentile over the
    contractions (no separate m.v.c. trial exists). CSV/NPZ: ``channels`` (default 'flexor',
    'extensor') name the columns; with no calibration trials, rest = 5th and m.v.c. = 99th
    percentile of the recording's own envelope.

    Parameters
    ----------
    path : str, Path, EmgRecording or BioPatRecSession
        The recording, or its file.
    channels : sequence of str, optional
        The (flexor, extensor) channels.
    settings : impedance_transfer.emg.FilterSettings, optional
        The envelope filter of the calibration.
    movements : sequence of str, optional
        The BioPatRec movements used.

    Returns
    -------
    EmgInput

    Raises
    ------
    RecordingError
        If the file cannot be read or lacks a channel.
    ValueError
        If a movement is unknown or the calibration levels are degenerate.
    """
    src = path if isinstance(path, (emg.EmgRecording, emg.BioPatRecSession)) else emg.read_emg(path)
    if isinstance(src, emg.BioPatRecSession):
        rec = src.concatenate(list(movements))
        names = (
            list(channels) if channels else [src.channels[i] for i in emg.BIOPATREC_WRIST_CHANNELS]
        )
        rec = rec.select(names, rename=emg.WRIST_CHANNELS)
        f = emg.EmgFilter(rec.fs, settings)
        env = f.offline(rec.data)
        norm = emg.Normaliser.from_calibration(
            env[rec.segment_mask("rest")],
            env[rec.segment_mask("contraction")],
            rest_stat="median",
            mvc_stat=99.0,
        )
        n = src.tdata.shape[0] / rec.fs
        phases = {m: (j * n, (j + 1) * n) for j, m in enumerate(movements)}
        desc = (
            f"BioPatRec {Path(src.source).name} {list(movements)}, channels {names} "
            "as (flexor, extensor)"
        )
    else:
        names = list(channels) if channels else list(emg.WRIST_CHANNELS)
        rec = src.select(names, rename=emg.WRIST_CHANNELS)
        f = emg.EmgFilter(rec.fs, settings)
        env = f.offline(rec.data)
        norm = emg.Normaliser.from_calibration(env, env, rest_stat=5.0, mvc_stat=99.0)
        phases = {}
        desc = f"{Path(src.source).name}, channels {names} as (flexor, extensor)"
    return EmgInput(rec, norm, phases, None, desc)


# -- study ------------------------------------------------------------------------------------
@dataclass
class RobotTracking:
    """One robot's run: targets, realised features, commands, metrics.

    Parameters
    ----------
    name : str
        The robot's registry name.
    phi_target : numpy.ndarray
        Targets on the robot's ranges, shape ``(T, NF)``.
    phi : numpy.ndarray
        Realised (q0, k), the features at the servo positions, shape ``(T, NF)``.
    phi_command : numpy.ndarray
        Model features of the commands (the tracker's feedback), shape ``(T, NF)``.
    u : numpy.ndarray
        Commands, shape ``(T, S)``.
    theta : numpy.ndarray
        Servo positions (u without servo lag), shape ``(T, S)``.
    x : numpy.ndarray or None
        Simulated states, shape ``(T + 1, NX)``.
    ranges : impedance_transfer.plants.FeatureRanges
        The robot's ranges.
    command_lower, command_upper : numpy.ndarray
        Its command box, shape ``(S,)`` each.
    status : numpy.ndarray
        TrackerStatus bits per period, shape ``(T,)``.
    rmse : numpy.ndarray
        Normalised RMSE of (q0, k).
    lag : numpy.ndarray
        Lag of the realised (q0, k) behind the targets [s].
    rmse_aligned : numpy.ndarray
        Normalised RMSE of (q0, k) with the lag taken out.
    rmse_command : numpy.ndarray
        Normalised RMSE of the command features (the tracker alone).
    reach_distance : numpy.ndarray
        Normalised distance of each target to the reachable set, shape ``(T,)``.
    phi_reachable : numpy.ndarray
        The nearest reachable features to each target, shape ``(T, NF)``.
    k_command_corr : numpy.ndarray
        Correlation of each command with the stiffness target, shape ``(S,)``.
    spikes : dict
        Co-contraction vs stiffness spikes in phase 2 (:func:`.metrics.spike_match`).
    reach_rmse : float, optional
        RMS of ``reach_distance`` after the start-up: the error floor.
    """

    name: str
    phi_target: NDArray[np.float64]
    phi: NDArray[np.float64]
    phi_command: NDArray[np.float64]
    u: NDArray[np.float64]
    theta: NDArray[np.float64]
    x: NDArray[np.float64] | None
    ranges: plants.FeatureRanges
    command_lower: NDArray[np.float64]
    command_upper: NDArray[np.float64]
    status: NDArray[np.int_]
    rmse: NDArray[np.float64]
    lag: NDArray[np.float64]
    rmse_aligned: NDArray[np.float64]
    rmse_command: NDArray[np.float64]
    reach_distance: NDArray[np.float64]
    phi_reachable: NDArray[np.float64]
    k_command_corr: NDArray[np.float64]
    spikes: dict[str, Any]
    reach_rmse: float = float("nan")

    def status_fractions(self) -> dict[str, float]:
        """Fraction of control periods with each TrackerStatus bit set (only bits seen).

        Returns
        -------
        dict
            Bit name -> fraction of the periods.
        """
        st = np.asarray(self.status)
        out: dict[str, float] = {}
        for f in TrackerStatus:
            if f.name is not None and int(f) and np.any(st & int(f)):
                out[f.name] = float(np.mean((st & int(f)) != 0))
        return out

    def summary(self) -> dict[str, Any]:
        """The metrics as a JSON-ready dict."""
        return {
            "rmse_q0": float(self.rmse[0]),
            "rmse_k": float(self.rmse[1]),
            "lag_q0_s": float(self.lag[0]),
            "lag_k_s": float(self.lag[1]),
            "rmse_aligned_q0": float(self.rmse_aligned[0]),
            "rmse_aligned_k": float(self.rmse_aligned[1]),
            "rmse_command_q0": float(self.rmse_command[0]),
            "rmse_command_k": float(self.rmse_command[1]),
            "reach_rmse": float(self.reach_rmse),
            "k_command_corr": self.k_command_corr.tolist(),
            "spikes": self.spikes,
            "status_fractions": self.status_fractions(),
            "ranges": self.ranges.as_dict(),
        }


@dataclass
class TeleopResult:
    """The whole study: EMG, activations, human features, and each robot's tracking.

    Parameters
    ----------
    description : str
        Where the input came from.
    settings : TeleopSettings
        The settings.
    t_emg : numpy.ndarray
        EMG sample times [s], shape ``(N,)``.
    emg : numpy.ndarray
        Raw EMG (flexor, extensor), shape ``(N, 2)``.
    activation_emg : numpy.ndarray
        Activations at the EMG rate, shape ``(N, 2)``.
    t : numpy.ndarray
        Control times [s], shape ``(T,)``.
    activation : numpy.ndarray
        Activations on the control grid, shape ``(T, 2)``.
    phi_human : numpy.ndarray
        The wrist's (q0, k), shape ``(T, 2)``.
    phases : dict
        Phase name -> (start, end) [s].
    normaliser : impedance_transfer.emg.Normaliser
        The rest and m.v.c. levels.
    robots : dict
        Robot name -> :class:`RobotTracking`.
    activation_error : float, optional
        Mean absolute error of the activations, for synthetic input.
    """

    description: str
    settings: TeleopSettings
    t_emg: NDArray[np.float64]
    emg: NDArray[np.float64]
    activation_emg: NDArray[np.float64]
    t: NDArray[np.float64]
    activation: NDArray[np.float64]
    phi_human: NDArray[np.float64]
    phases: dict[str, tuple[float, float]]
    normaliser: Normaliser
    robots: dict[str, RobotTracking]
    activation_error: float | None = None

    def summary(self) -> dict[str, Any]:
        """The study as a JSON-ready dict (teleop.json)."""
        s = asdict(self.settings)
        return {
            "description": self.description,
            "settings": s,
            "duration_s": float(self.t[-1] - self.t[0] + self.settings.control_dt),
            "phases": {k: list(v) for k, v in self.phases.items()},
            "normaliser": self.normaliser.as_dict(),
            "activation_mean_abs_error": self.activation_error,
            "robots": {n: r.summary() for n, r in self.robots.items()},
        }


def activations_on_grid(
    inp: EmgInput, settings: TeleopSettings
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Envelope -> activations at the EMG rate, then linearly resampled to the control grid.

    Parameters
    ----------
    inp : EmgInput
        The EMG.
    settings : TeleopSettings
        The filter, its causality and the control period.

    Returns
    -------
    t_emg : numpy.ndarray
        EMG sample times [s], shape ``(N,)``.
    a_emg : numpy.ndarray
        Activations at the EMG rate, shape ``(N, 2)``.
    t : numpy.ndarray
        Control times [s], shape ``(T,)``.
    a : numpy.ndarray
        Activations on the control grid, shape ``(T, 2)``.
    """
    f = emg.EmgFilter(inp.recording.fs, settings.filter)
    raw = inp.recording.data
    env = f.causal(raw) if settings.causal else f.offline(raw)
    a_emg = np.clip(inp.normaliser(env), 0.0, 1.0)
    t_emg = inp.recording.time
    dt = plants.check_dt(settings.control_dt)
    t = np.arange(int(np.floor(t_emg[-1] / dt)) + 1, dtype=float) * dt
    a = np.column_stack([np.interp(t, t_emg, a_emg[:, j]) for j in range(a_emg.shape[1])])
    return t_emg, a_emg, t, a


def track_robot(
    name: str,
    phi_target_human: NDArray[np.float64],
    human_ranges: plants.FeatureRanges,
    t: NDArray[np.float64],
    activation: NDArray[np.float64],
    phases: dict[str, tuple[float, float]],
    settings: TeleopSettings,
) -> RobotTracking:
    """Map the human's features onto one robot, track them on the simulated robot and measure.

    Parameters
    ----------
    name : str
        The robot's ``plants.ROBOTS`` name.
    phi_target_human : numpy.ndarray
        The wrist's features, shape ``(T, NF)``.
    human_ranges : impedance_transfer.plants.FeatureRanges
        The wrist's ranges.
    t : numpy.ndarray
        Control times [s], shape ``(T,)``.
    activation : numpy.ndarray
        Activations, shape ``(T, 2)`` (for the spike match).
    phases : dict
        Phase name -> (start, end) [s].
    settings : TeleopSettings
        The study's settings.

    Returns
    -------
    RobotTracking

    Raises
    ------
    ValueError
        If ``name`` is not a robot.
    """
    if name not in plants.ROBOTS:
        raise ValueError(f"robot {name!r} is not one of {sorted(plants.ROBOTS)}")
    robot = plants.ROBOTS[name]()
    rr = robot.ranges()
    phi_t = rr.map_from(human_ranges, phi_target_human)  # Fig. 7 caption: human -> robot ranges
    lo, hi = robot.command_bounds
    tracker = Tracker(
        robot,
        TrackerSettings(
            kappa_p=settings.kappa_p, dt=settings.control_dt, rate_limit=settings.rate_limit
        ),
    )
    # start on the sheet of the feature map that matches the first target (the SEA's map folds
    # near its box centre; eq. 18 is local), at rest with the servos settled there
    u_init = tracker.command_for(phi_t[0])
    res = tracker.track(
        phi_t,
        u_init,
        simulate=True,
        servo=settings.servo,
        servo_alpha=settings.servo_alpha,
    )
    phi_cmd = np.asarray(res.phi)
    u = np.asarray(res.u)
    x = np.asarray(res.x)
    if settings.servo:  # x = (q, qdot, theta, thetadot): the actuator's motors at time t
        P, S = robot.P, robot.S
        theta = np.clip(x[:-1, 2 * P : 2 * P + S], lo, hi)  # clip: rounding at the box faces
        phi = robot.features(theta)
    else:
        theta, phi = u, phi_cmd
    rmse = tracking_rmse(t, phi_t, phi, rr, settings.skip)
    lag = tracking_lag(t, phi_t, phi, settings.skip, settings.max_lag)
    aligned = aligned_rmse(t, phi_t, phi, rr, settings.skip, lag)
    rmse_cmd = tracking_rmse(t, phi_t, phi_cmd, rr, settings.skip)
    reach, phi_reach = reachable_distance(robot, rr, phi_t, settings.reach_grid)
    keep = t >= t[0] + settings.skip
    corr = np.array(
        [
            float(np.corrcoef(u[:, i], phi_t[:, 1])[0, 1]) if np.std(u[:, i]) > 1e-12 else 0.0
            for i in range(u.shape[1])
        ]
    )
    window = phases.get("cocontraction", (float(t[0]), float(t[-1]) + 1))
    spikes = spike_match(
        t, np.minimum(activation[:, 0], activation[:, 1]), phi[:, 1], window, height=0.4
    )
    return RobotTracking(
        name=name,
        phi_target=phi_t,
        phi=phi,
        phi_command=phi_cmd,
        u=u,
        theta=theta,
        x=x,
        ranges=rr,
        command_lower=lo,
        command_upper=hi,
        status=np.asarray(res.status),
        rmse=rmse,
        lag=lag,
        rmse_aligned=aligned,
        rmse_command=rmse_cmd,
        reach_distance=reach,
        phi_reachable=phi_reach,
        k_command_corr=corr,
        spikes=spikes,
        reach_rmse=float(np.sqrt(np.mean(reach[keep] ** 2))),
    )


def run(
    inp: EmgInput | None = None, settings: TeleopSettings | None = None, progress: bool = False
) -> TeleopResult:
    """Run the study on ``inp`` (default: the synthetic 25 s protocol).

    Parameters
    ----------
    inp : EmgInput, optional
        The EMG; default: :func:`synthetic_input` with the settings' filter.
    settings : TeleopSettings, optional
        Default ``TeleopSettings()``.
    progress : bool, optional
        A progress bar over the robots on stderr.

    Returns
    -------
    TeleopResult
    """
    settings = TeleopSettings() if settings is None else settings
    inp = synthetic_input(settings=settings.filter) if inp is None else inp
    t_emg, a_emg, t, a = activations_on_grid(inp, settings)
    mapping = emg.ActivationToImpedance()
    phi_h = mapping.human_features(a)
    err = None
    if inp.true_activation is not None:
        err = float(np.mean(np.abs(a_emg - inp.true_activation)))
    robots = {}
    for name in tqdm(settings.robots, desc="tracking", disable=not progress):
        robots[name] = track_robot(name, phi_h, mapping.human_ranges, t, a, inp.phases, settings)
    return TeleopResult(
        inp.description,
        settings,
        t_emg,
        inp.recording.data,
        a_emg,
        t,
        a,
        phi_h,
        inp.phases,
        inp.normaliser,
        robots,
        err,
    )


def write(res: TeleopResult, out: Path) -> dict[str, Path]:
    """Write DIR/teleop.json and one Fig. 7-style DIR/teleop_ROBOT.png per robot.

    Parameters
    ----------
    res : TeleopResult
        What :func:`run` returns.
    out : Path
        Output folder (created).

    Returns
    -------
    dict
        "json" and each robot's name -> the paths written.

    Raises
    ------
    OSError
        If the folder or a file cannot be written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"json": out / "teleop.json"}
    paths["json"].write_text(json.dumps(res.summary(), indent=2))
    for name in res.robots:
        paths[name] = out / f"teleop_{name}.png"
        plotting.plot_teleop(res, name, path=paths[name])
    return paths


def table(res: TeleopResult) -> str:
    """The per-robot metrics of ``res`` as a text table.

    Parameters
    ----------
    res : TeleopResult
        What :func:`run` returns.

    Returns
    -------
    str
    """
    lines = [
        res.description,
        (
            f"{'robot':<16}{'RMSE q0':>9}{'RMSE k':>9}{'lag q0 [s]':>12}{'lag k [s]':>11}"
            f"{'aligned q0':>12}{'aligned k':>11}{'reach':>8}  corr(u, k target)"
        ),
    ]
    for name, r in res.robots.items():
        lines.append(
            f"{name:<16}{r.rmse[0]:>9.4f}{r.rmse[1]:>9.4f}{r.lag[0]:>12.3f}{r.lag[1]:>11.3f}"
            f"{r.rmse_aligned[0]:>12.4f}{r.rmse_aligned[1]:>11.4f}{r.reach_rmse:>8.4f}"
            f"  {np.round(r.k_command_corr, 3).tolist()}"
        )
    lines.append(
        "RMSE normalised by each robot's ranges, after the first "
        f"{res.settings.skip:g} s; realised = features at the servo positions; reach = "
        "RMS distance of the targets to the robot's reachable (q0, k) set"
    )
    return "\n".join(lines)


def main(
    emg_path: Path | None = None,
    out: Path = Path("out"),
    channels: Sequence[str] | None = None,
    settings: TeleopSettings | None = None,
    seed: int = 0,
    duration: float | None = None,
    progress: bool = True,
) -> TeleopResult:
    """Run, write teleop.json and Fig. 7-style PNGs into ``out``, print the metrics table.

    Parameters
    ----------
    emg_path : Path, optional
        A recording for :func:`load_emg_input`; None: the synthetic 25 s protocol.
    out : Path, optional
        Output folder.
    channels : sequence of str, optional
        (flexor, extensor) channel names in the recording.
    settings : TeleopSettings, optional
        Default ``TeleopSettings()``.
    seed : int, optional
        Seed of the synthetic EMG.
    duration : float, optional
        Use only the first ``duration`` s [s].
    progress : bool, optional
        A progress bar on stderr.

    Returns
    -------
    TeleopResult

    Raises
    ------
    RecordingError
        If the recording cannot be read or lacks the channels.
    ValueError
        If ``duration`` is not positive.
    """
    settings = TeleopSettings() if settings is None else settings
    inp = (
        synthetic_input(seed=seed, settings=settings.filter)
        if emg_path is None
        else load_emg_input(emg_path, channels, settings.filter)
    ).cropped(duration)
    res = run(inp, settings, progress=progress)
    paths = write(res, out)
    print(table(res))
    log.info("wrote %s", ", ".join(str(p) for p in paths.values()))
    return res
