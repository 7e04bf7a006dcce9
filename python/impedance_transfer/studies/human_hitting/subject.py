"""Realistic synthetic recordings of the hitting experiment (Sec. IV-C, Fig. 8).

No public recordings of the rig exist, so this module plays the human subject: a wrist with
the full muscle model (command-dependent damping, eqs. 25-29) and its own, hidden parameters
hits a ball at q* = 34 deg as hard as possible, optimally for chosen hidden weights of eq. 33,
from 5 start positions {10, 0, -10, -20, -30} deg, 3 trials each, 0.2 s movements, sampled at
500 Hz. What makes it a recording rather than a simulation:

- a noise-aware controller: the subject plans with ILQG (:mod:`impedance_transfer.ilqg`)
  under signal-dependent motor noise (``ilqg.Noise``, control-multiplicative, Todorov's model)
  and executes the closed-loop ILQG policy u = u*_t + L_t (x - x*_t) at the control rate, so
  the start scatter and the noise are partly corrected on the way, as a human would;
- motor noise: the executed activation of each control step is u (1 + sigma_motor eps),
  signal-dependent, clipped to [0, 1];
- EMG-like activations: the electrodes record the executed activation with multiplicative
  and additive band-limited noise (envelope noise), never negative;
- sensor noise: white noise on the measured angle (the magnetic tracker);
- timing jitter: a random rest before movement onset, and the start angle scattered around
  its nominal position;
- an impact: when the paddle reaches q* the ball takes part of its momentum (velocity drops
  by a restitution factor) and the rig logs the impact time; the recording runs on after it.

Everything is seeded.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
from numpy.typing import NDArray
from scipy import optimize, signal

from ... import _checks, ilqg
from ...emg.io import WRIST_CHANNELS, TrialRecording, write_trial
from ...hitting import HittingTask, solve_hitting
from ...plants import HumanWrist, Plant
from ..bounds import size

__all__ = [
    "SubjectParams",
    "SyntheticSettings",
    "SyntheticStudy",
    "generate_recordings",
    "holding_command",
    "write_study",
]


@dataclass(frozen=True)
class SubjectParams:
    """The hidden wrist of the synthetic subject (full muscle model, Sec. IV-C).

    Deliberately not the textbook values of ``docs/models.md``, so identification has work to
    do.

    Parameters
    ----------
    inertia : float, optional
        Link inertia [kg m^2].
    g_r : tuple of float, optional
        Rest-length gains of the two muscles [m].
    b0 : float, optional
        Muscle base damping [N s/m].
    g_b : float, optional
        Damping gain [N s/m].
    damping : float, optional
        Joint damping b [N m s/rad].
    """

    inertia: float = 5.0e-3
    g_r: tuple[float, float] = (0.054, 0.047)
    b0: float = 48.0
    g_b: float = 125.0
    damping: float = 5e-3

    def __post_init__(self) -> None:
        _checks.field_types(self)

    def plant(self) -> Plant:
        """The subject's wrist, ``HumanWrist.preset("full_muscle_model")`` with these values."""
        return HumanWrist.preset(
            "full_muscle_model",
            inertia=self.inertia,
            g_r=np.array(self.g_r),
            b0=self.b0,
            g_b=self.g_b,
            damping=self.damping,
        )


@dataclass(frozen=True)
class SyntheticSettings:
    """Design of the synthetic experiment.

    Parameters
    ----------
    weights : tuple of float, optional
        Hidden weights of eq. 33 (w1 accuracy, w2 speed, w3 effort), sum 1.
    q_target_deg : float, optional
        Ball position q* [deg].
    start_positions_deg : tuple of float, optional
        Start positions [deg].
    trials_per_start : int, optional
        Trials from each.
    horizon : float, optional
        Movement duration T [s].
    control_dt : float, optional
        Step of the optimal command [s].
    fs : float, optional
        Sample rate [Hz].
    sigma_motor : float, optional
        Signal-dependent motor noise (relative, per control step).
    sigma_emg_mult, sigma_emg_add : float, optional
        EMG envelope noise, relative and absolute.
    emg_noise_hz : float, optional
        Bandwidth of the EMG envelope noise [Hz].
    sigma_angle_deg : float, optional
        Angle sensor noise [deg].
    start_jitter_deg : float, optional
        Scatter of the start angle [deg].
    rest_range : tuple of float, optional
        Range of the random rest before onset [s].
    post_impact : float, optional
        Recording after impact [s].
    restitution : float, optional
        Fraction of the paddle velocity kept at impact.
    plan_with_noise : bool, optional
        The ILQG plan accounts for the motor noise (``ilqg.Noise(multiplicative=sigma_motor)``).
    feedback : bool, optional
        Execute the closed-loop ILQG policy (else the open-loop plan).
    seed : int, optional
        Seed of every random draw.
    """

    weights: tuple[float, float, float] = (0.997, 0.0025, 0.0005)
    q_target_deg: float = 34.0
    start_positions_deg: tuple[float, ...] = (10.0, 0.0, -10.0, -20.0, -30.0)
    trials_per_start: int = 3
    horizon: float = 0.2
    control_dt: float = 0.01
    fs: float = 500.0
    sigma_motor: float = 0.05
    sigma_emg_mult: float = 0.10
    sigma_emg_add: float = 0.01
    emg_noise_hz: float = 60.0
    sigma_angle_deg: float = 0.15
    start_jitter_deg: float = 0.5
    rest_range: tuple[float, float] = (0.04, 0.10)
    post_impact: float = 0.04
    restitution: float = 0.6
    plan_with_noise: bool = True
    feedback: bool = True
    seed: int = 0

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number or bool setting has the wrong type.
        ValueError
            If a setting is out of range, or the control step is not a whole number of
            samples or the horizon not a whole number of control steps.
        """
        _checks.field_types(self)
        w = np.asarray(self.weights, dtype=float)
        if w.shape != (3,) or np.any(w <= 0) or not np.all(np.isfinite(w)):
            raise ValueError(f"weights must be 3 positive numbers, got {self.weights!r}")
        size("trials_per_start", self.trials_per_start)  # studies.bounds.SIZE_BOUNDS
        if not self.start_positions_deg:
            raise ValueError("start_positions_deg is empty")
        r = self.fs * self.control_dt
        if abs(r - round(r)) > 1e-9 or r < 1:
            raise ValueError(
                f"control_dt * fs must be a positive integer, got {self.control_dt!r} * {self.fs!r}"
            )
        n = self.horizon / self.control_dt
        if abs(n - round(n)) > 1e-9:
            raise ValueError(f"horizon / control_dt must be an integer, got {self.horizon!r}")
        for name in (
            "sigma_motor",
            "sigma_emg_mult",
            "sigma_emg_add",
            "sigma_angle_deg",
            "start_jitter_deg",
            "post_impact",
        ):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be >= 0, got {v!r}")
        if not (0 <= self.restitution <= 1):
            raise ValueError(f"restitution must lie in [0, 1], got {self.restitution!r}")
        lo, hi = self.rest_range
        if not (0 <= lo <= hi):
            raise ValueError(f"rest_range must be 0 <= lo <= hi, got {self.rest_range!r}")


@dataclass
class SyntheticStudy:
    """Generated recordings with the ground truth that produced them.

    Parameters
    ----------
    recordings : list of TrialRecording
        The trials.
    subject : SubjectParams
        The hidden wrist.
    settings : SyntheticSettings
        The design.
    optimal_controls : dict
        Per start [deg]: the noiseless optimum, shape ``(N, 2)``.
    optimal_states : dict
        Per start [deg]: its states, shape ``(N + 1, 2)``.
    gains : dict
        Per start [deg]: the ILQG feedback gains L_t, shape ``(N, S, 2)``.
    info : dict, optional
        "redraws" (trials drawn again because the paddle missed the ball) and "plan_status"
        (ILQG status per start: 'converged', or 'max_iterations' / 'stalled' with the best
        plan found).
    """

    recordings: list[TrialRecording]
    subject: SubjectParams
    settings: SyntheticSettings
    optimal_controls: dict[float, NDArray[np.float64]]
    optimal_states: dict[float, NDArray[np.float64]]
    gains: dict[float, NDArray[np.float64]]
    info: dict[str, Any] = field(default_factory=dict)

    def truth(self) -> dict[str, Any]:
        """The ground truth as a JSON-ready dict (truth.json): subject, weights, settings."""
        return {
            "subject": asdict(self.subject),
            "weights": list(self.settings.weights),
            "settings": asdict(self.settings),
            "solver": "ilqg",
        }


def holding_command(plant: Plant, q: float) -> NDArray[np.float64]:
    """Least-effort command that holds the joint at q (one command at its lower bound).

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        A one-joint, two-command plant whose u1 raises and u2 lowers q0 (the wrist, the
        Edinburgh SEA).
    q : float
        The angle [rad].

    Returns
    -------
    numpy.ndarray
        The command, shape ``(2,)``.

    Raises
    ------
    ValueError
        If q cannot be held inside the command box.
    """
    lo, hi = plant.command_bounds
    if abs(q) < 1e-12:
        return lo.copy()
    k = 0 if q > 0 else 1

    def resid(a: float) -> float:
        u = lo.copy()
        u[k] = a
        return float(plant.equilibrium(u)) - q

    if resid(hi[k]) * resid(lo[k]) > 0:
        raise ValueError(f"q = {q!r} rad cannot be held inside the command box")
    a = optimize.brentq(resid, lo[k], hi[k], xtol=1e-12)
    u = lo.copy()
    u[k] = a
    return u


def _band_noise(
    rng: np.random.Generator, n: int, cutoff: float, fs: float, cols: int
) -> NDArray[np.float64]:
    """Unit-variance Gaussian noise low-passed at cutoff [Hz]."""
    x = rng.standard_normal((n + 200, cols))
    if cutoff < 0.5 * fs:
        sos = signal.butter(2, cutoff, fs=fs, output="sos")
        x = signal.sosfilt(sos, x, axis=0)
        x = x / x[200:].std(axis=0)
    return x[200:]


def generate_recordings(
    settings: SyntheticSettings | None = None,
    subject: SubjectParams | None = None,
    *,
    progress: Callable[[str], None] | None = None,
) -> SyntheticStudy:
    """Generate the synthetic experiment: trials_per_start trials from each start position.

    Parameters
    ----------
    settings : SyntheticSettings, optional
        Default ``SyntheticSettings()``.
    subject : SubjectParams, optional
        Default ``SubjectParams()``.
    progress : callable, optional
        Called with a status line per ILQG plan.

    Returns
    -------
    SyntheticStudy

    Raises
    ------
    ValueError
        If the settings are invalid.
    RuntimeError
        If ILQG diverges from a start, or the subject misses the ball ten times in a row
        (the hidden weights give no hitting movement).
    """
    s = settings or SyntheticSettings()
    s.validate()
    subj = subject or SubjectParams()
    plant = subj.plant()
    rng = np.random.default_rng(s.seed)
    q_target = math.radians(s.q_target_deg)
    fs = s.fs
    dt = 1.0 / fs
    rep = round(s.control_dt * fs)
    lo, hi = plant.command_bounds
    recs: list[TrialRecording] = []
    opt_U: dict[float, NDArray[np.float64]] = {}
    opt_X: dict[float, NDArray[np.float64]] = {}
    opt_L: dict[float, NDArray[np.float64]] = {}
    redraws = 0
    n_ctrl = round(s.horizon / s.control_dt)
    X0 = np.array([[math.radians(d), 0.0] for d in s.start_positions_deg])
    noise = ilqg.Noise(multiplicative=s.sigma_motor) if s.plan_with_noise else None
    task = HittingTask(q_target=q_target, horizon=s.horizon, dt=s.control_dt)
    plans = solve_hitting(plant, X0, s.weights, task, noise=noise).results
    plan_status = {}
    for start, plan in zip(s.start_positions_deg, plans):
        plan_status[start] = plan.status.name
        if plan.status == ilqg.IlqgStatus.diverged or not np.all(np.isfinite(plan.states)):
            raise RuntimeError(
                f"ILQG diverged from {start} deg: the hidden weights {s.weights} give no "
                f"well-posed hitting movement"
            )
        U, X = plan.controls, plan.states
        opt_U[start], opt_X[start], opt_L[start] = U, X, plan.gains
        if progress:
            progress(
                f"ILQG plan from {start:+.0f} deg: q(T) = {math.degrees(X[-1, 0]):.1f} deg, "
                f"qdot(T) = {X[-1, 1]:.2f} rad/s ({plan.iterations} iterations)"
            )
        for trial in range(s.trials_per_start):
            for _attempt in range(10):
                q0 = math.radians(start) + math.radians(s.start_jitter_deg) * rng.standard_normal()
                u_hold = holding_command(plant, q0)
                n_rest = round(rng.uniform(*s.rest_range) * fs)
                n_post = round(s.post_impact * fs) + rep * 4  # room for a late impact
                eps = 1.0 + s.sigma_motor * rng.standard_normal(U.shape)
                x = plant.simulate(np.array([q0, 0.0]), np.tile(u_hold, (n_rest, 1)), dt)
                parts, cmds = [x], [np.tile(u_hold, (n_rest, 1))]
                for k in range(n_ctrl):  # closed-loop (or open-loop) noisy execution
                    u = plan.policy(k, x[-1], lo, hi) if s.feedback else U[k]
                    u_k = np.tile(np.clip(u * eps[k], lo, hi), (rep, 1))
                    x = plant.simulate(x[-1], u_k, dt)
                    parts.append(x[1:])
                    cmds.append(u_k)
                u_last = cmds[-1][-1]
                x = plant.simulate(x[-1], np.tile(u_last, (n_post, 1)), dt)
                parts.append(x[1:])
                cmds.append(np.tile(u_last, (n_post, 1)))
                Xs, cmd = np.vstack(parts), np.vstack(cmds)
                t = np.arange(Xs.shape[0], dtype=float) * dt
                k_imp = next(
                    (k for k in range(n_rest + 1, Xs.shape[0]) if Xs[k, 0] >= q_target), None
                )
                if k_imp is not None and k_imp < Xs.shape[0] - round(s.post_impact * fs):
                    break
                redraws += 1
            else:
                raise RuntimeError(
                    f"the subject missed the ball 10 times from {start} deg: the hidden weights "
                    f"{s.weights} do not give a hitting movement"
                )
            fr = (q_target - Xs[k_imp - 1, 0]) / (Xs[k_imp, 0] - Xs[k_imp - 1, 0])
            t_imp = float(t[k_imp - 1] + fr * dt)
            # ball impact: the paddle keeps a fraction of its velocity, recording runs on
            x_after = Xs[k_imp].copy()
            x_after[1] *= s.restitution
            rest = plant.simulate(x_after, cmd[k_imp:], dt)
            Xs = np.vstack([Xs[: k_imp + 1], rest[1:]])
            n_keep = k_imp + round(s.post_impact * fs) + 1
            Xs, t, cmd_k = Xs[:n_keep], t[:n_keep], cmd[:n_keep]
            # cmd row k is held over [t_k, t_k+1); the sample at t_k records it
            noise_m = _band_noise(rng, n_keep, s.emg_noise_hz, fs, 2)
            noise_a = _band_noise(rng, n_keep, s.emg_noise_hz, fs, 2)
            emg = np.maximum(
                cmd_k * (1 + s.sigma_emg_mult * noise_m) + s.sigma_emg_add * noise_a, 0.0
            )
            angle = Xs[:, 0] + math.radians(s.sigma_angle_deg) * rng.standard_normal(n_keep)
            recs.append(
                TrialRecording(
                    time=t,
                    angle=angle,
                    emg=emg,
                    channels=WRIST_CHANNELS,
                    start_position_deg=float(start),
                    impact_time=t_imp,
                    source=f"synthetic/start{start:+.0f}_trial{trial + 1}",
                    metadata={"subject": "synthetic", "trial": str(trial + 1)},
                ).validated()
            )
    return SyntheticStudy(
        recordings=recs,
        subject=subj,
        settings=s,
        optimal_controls=opt_U,
        optimal_states=opt_X,
        gains=opt_L,
        info={"redraws": redraws, "plan_status": plan_status},
    )


def write_study(study: SyntheticStudy, directory: str | Path, fmt: str = "csv") -> list[Path]:
    """Write each recording as ``start<deg>_trial<k>.<fmt>`` and the truth as truth.json.

    Parameters
    ----------
    study : SyntheticStudy
        The generated experiment.
    directory : str or Path
        Output folder (created).
    fmt : {'csv', 'npz'}, optional
        The recordings' format.

    Returns
    -------
    list of Path
        The recordings written.

    Raises
    ------
    ValueError
        If ``fmt`` is unknown.
    OSError
        If a file cannot be written.
    """
    if fmt not in ("csv", "npz"):
        raise ValueError(f"fmt must be 'csv' or 'npz', got {fmt!r}")
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    paths = []
    for r in study.recordings:
        name = r.source.split("/")[-1]
        paths.append(write_trial(r, d / f"{name}.{fmt}"))
    (d / "truth.json").write_text(json.dumps(study.truth(), indent=2))
    return paths
