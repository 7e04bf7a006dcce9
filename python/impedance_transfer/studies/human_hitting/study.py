"""Sec. IV-C: learning hitting from recorded human demonstrations, transfer to the Edinburgh SEA.

Pipeline (Fig. 2, outer path, on recordings). All optimal control is ILQG
(:mod:`impedance_transfer.ilqg`, batched over the start positions by
:func:`impedance_transfer.hitting.solve_hitting`):

1. read and validate the recordings (``--recordings DIR``,
   :func:`impedance_transfer.emg.read_trials`), or generate the synthetic experiment
   (:mod:`.subject`) when none are given;
2. preprocess (:mod:`.preprocessing`): Butterworth smoothing, alignment around impact, J = 5
   mean trajectories;
3. identify the wrist model from the aligned trials (:mod:`.identification`);
4. MWAL (Algorithm 1) on the mean trajectories with the fitted model: P = 20 iterations,
   alpha = +300 in the *reward* convention (bases are rewards r = -psi, higher is better, as
   in Syed and Schapire and Sec. IV-C; equivalent to alpha = -300 on the cost bases psi),
   with the library's :func:`impedance_transfer.mwal.mwal`; step 6 is one batched ILQG solve
   per iteration, warm-started per start position from the previous iteration's controls;
   effort psi_3 uses the fitted model's torque (eq. 26), as the paper does;
5. transfer to the Edinburgh SEA with servo lag, time-scaled to 0.5 s: ILQG with the learnt
   weights (inverse optimal), and direct imitation (mean EMG normalised to the robot's command
   box, each command held 2.5 times as long), from each start position;
6. JSON summary (fitted parameters, learnt weights, impact velocity and accuracy per route)
   and a Fig. 9-style PNG.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from tqdm import tqdm

from ... import _checks
from ...emg.io import TrialRecording, read_trials
from ...hitting import BASIS_NAMES, HittingTask, impact_metrics
from ...mwal import MWALResult, MWALSettings
from ...pipeline import (
    LearnedWeights,
    Trajectory,
    direct,
    from_recordings,
    inverse_optimal,
    learn_weights,
)
from ...plants import EdinburghSEA, Plant
from ...plotting import plot_fig9
from ..bounds import size
from .identification import Identification, IdentificationSettings, Segment, identify_wrist
from .preprocessing import (
    AlignedTrial,
    MeanTrajectory,
    PreprocessSettings,
    align_trials,
    mean_trajectories,
)
from .subject import SubjectParams, SyntheticSettings, generate_recordings
from .task import ServoHittingTask, psi_by_dynamics

__all__ = [
    "HumanHittingResult",
    "HumanHittingSettings",
    "main",
    "run",
    "scaled_angle",
    "summarise",
    "table",
    "write",
]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class HumanHittingSettings:
    """Settings of the study.

    Parameters
    ----------
    recordings : Path, optional
        Folder of recordings; None: the synthetic experiment of ``synthetic`` and ``subject``.
    synthetic : SyntheticSettings, optional
        The synthetic experiment's design.
    subject : SubjectParams, optional
        The synthetic subject's hidden wrist.
    preprocess : PreprocessSettings, optional
        Smoothing and alignment.
    identification : IdentificationSettings, optional
        The wrist identification (it starts from the textbook full muscle model).
    mwal_iterations : int, optional
        P.
    mwal_alpha : float, optional
        MWAL's rate in the reward convention (> 0).
    robot_horizon : float, optional
        Duration of the time-scaled movement on the robot [s].
    servo : bool, optional
        Simulate the robot's motor lag.
    servo_alpha : float, optional
        Its bandwidth [1/s].
    example_start_deg : float, optional
        The start position shown in the figure [deg].
    robot : {'hardware', 'rescaled'}, optional
        The Edinburgh SEA's measured geometry, or the rescaled default one.
    warm_start : bool, optional
        MWAL's step 6 starts each ILQG solve from the previous iteration's controls for that
        start.
    """

    recordings: Path | None = None
    synthetic: SyntheticSettings = field(default_factory=SyntheticSettings)
    subject: SubjectParams = field(default_factory=SubjectParams)
    preprocess: PreprocessSettings = field(default_factory=PreprocessSettings)
    identification: IdentificationSettings = field(default_factory=IdentificationSettings)
    mwal_iterations: int = 20
    mwal_alpha: float = 300.0
    robot_horizon: float = 0.5
    servo: bool = True
    servo_alpha: float = 25.0
    example_start_deg: float = 0.0
    robot: str = "hardware"
    warm_start: bool = True

    @classmethod
    def quick(cls, seed: int = 0) -> HumanHittingSettings:
        """Reduced study for tests and CI: 2 start positions x 3 trials, P = 8.

        Parameters
        ----------
        seed : int, optional
            Seed of the synthetic experiment.

        Returns
        -------
        HumanHittingSettings
        """
        return cls(
            synthetic=SyntheticSettings(
                start_positions_deg=(0.0, -20.0), trials_per_start=3, seed=seed
            ),
            mwal_iterations=8,
        )

    @classmethod
    def default(cls, seed: int = 0) -> HumanHittingSettings:
        """The full study on the synthetic experiment with ``seed``.

        Parameters
        ----------
        seed : int, optional
            Seed of the synthetic experiment.

        Returns
        -------
        HumanHittingSettings
        """
        return cls(synthetic=SyntheticSettings(seed=seed))

    def with_recordings(self, recordings: str | Path) -> HumanHittingSettings:
        """These settings on the recordings in the folder ``recordings``.

        Parameters
        ----------
        recordings : str or Path
            The folder.

        Returns
        -------
        HumanHittingSettings
        """
        return replace(self, recordings=Path(recordings))

    def validate(self) -> None:
        """Check the settings.

        Raises
        ------
        TypeError
            If a number or bool setting has the wrong type.
        ValueError
            If a setting is out of range or unknown.
        """
        _checks.field_types(self)
        size("mwal_iterations", self.mwal_iterations)  # studies.bounds.SIZE_BOUNDS
        if not (self.mwal_alpha > 0 and math.isfinite(self.mwal_alpha)):
            raise ValueError(
                f"mwal_alpha must be > 0: it is the reward-convention rate (Sec. IV-C: +300), "
                f"got {self.mwal_alpha!r}"
            )
        if self.robot not in ("hardware", "rescaled"):
            raise ValueError(f"robot must be 'hardware' or 'rescaled', got {self.robot!r}")
        if not (self.robot_horizon > 0 and math.isfinite(self.robot_horizon)):
            raise ValueError(f"robot_horizon must be positive [s], got {self.robot_horizon!r}")
        self.preprocess.validate()


@dataclass
class HumanHittingResult:
    """Everything the study computed.

    Parameters
    ----------
    settings : HumanHittingSettings
        The settings.
    recordings : list of TrialRecording
        The recordings read or generated.
    aligned : list of AlignedTrial
        The preprocessed trials.
    means : list of MeanTrajectory
        The J mean trajectories (MWAL's demonstrations).
    identification : Identification
        The fitted wrist.
    mwal : MWALResult
        MWAL on the mean trajectories.
    expert_psi : numpy.ndarray
        The demonstrations' per-basis values, shape ``(J, 3)``.
    weights : numpy.ndarray
        The learnt weights, shape ``(3,)``.
    robot : dict
        Route ("inverse_optimal", "direct") -> "t", "states", "controls", "metrics" (one
        :class:`impedance_transfer.hitting.ImpactMetrics` per start), "psi" (and "ok").
    truth : dict or None
        The synthetic experiment's ground truth, or a recordings folder's truth.json.
    seconds : dict
        Wall time of each stage [s].
    forward_stats : dict, optional
        ILQG counts of MWAL's forward solves and of the robot's solve.
    robot_plant : impedance_transfer.plants.Plant, optional
        The Edinburgh SEA of the transfer.
    inverse_kkt : LearnedWeights, optional
        The weights by inverse KKT from the same mean trajectories (deterministic conditions:
        the subject's planner noise is unknown).
    kkt_route : dict, optional
        Inverse optimal on the robot with those weights: "metrics" per start and "ok".
    """

    settings: HumanHittingSettings
    recordings: list[TrialRecording]
    aligned: list[AlignedTrial]
    means: list[MeanTrajectory]
    identification: Identification
    mwal: MWALResult
    expert_psi: NDArray[np.float64]
    weights: NDArray[np.float64]
    robot: dict[str, dict[str, Any]]
    truth: dict[str, Any] | None
    seconds: dict[str, float]
    forward_stats: dict[str, Any] = field(default_factory=dict)
    robot_plant: Plant | None = None
    inverse_kkt: LearnedWeights | None = None
    kkt_route: dict[str, Any] | None = None


def scaled_angle(w: ArrayLike, w_ref: ArrayLike, scale: ArrayLike) -> float:
    """Angle between w * scale and w_ref * scale: weights compared by the share of the cost
    each basis carries, which raw weights of very different basis magnitudes hide.

    Parameters
    ----------
    w, w_ref : array_like
        The two weight vectors, shape ``(I,)``.
    scale : array_like
        A typical magnitude of each basis (the mean absolute psi_i), shape ``(I,)``.

    Returns
    -------
    float
        The angle [deg].
    """
    a = np.asarray(w, dtype=float) * scale
    b = np.asarray(w_ref, dtype=float) * scale
    c = float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))
    return math.degrees(math.acos(min(1.0, max(-1.0, c))))


def _robot_start(robot: Plant, q: float, servo: bool) -> NDArray[np.float64]:
    if not servo:
        return np.array([q, 0.0])
    return ServoHittingTask.start_state(robot, q)


@dataclass(frozen=True)
class _KnownWeights(HittingTask):
    """The demonstrations' task: the ground truth's weights where one is known (synthetic
    experiment); psi with the fitted model's actuator torque (eq. 26), which also takes the
    recorded commands that leave the model's box."""

    known: bool = False

    @property
    def weights_known(self) -> bool:
        return self.known

    def values(self, plant: Plant, X: ArrayLike, U: ArrayLike) -> NDArray[np.float64]:
        return psi_by_dynamics(self, plant, X, U)


def _with_truth(task: HittingTask, w_true: NDArray[np.float64] | None) -> HittingTask:
    if w_true is None:
        return _KnownWeights(
            weights=task.weights, q_target=task.q_target, horizon=task.horizon, dt=task.dt
        )
    return _KnownWeights(
        weights=(float(w_true[0]), float(w_true[1]), float(w_true[2])),
        q_target=task.q_target,
        horizon=task.horizon,
        dt=task.dt,
        known=True,
    )


def run(settings: HumanHittingSettings | None = None, progress: bool = False) -> HumanHittingResult:
    """Run the study.

    Parameters
    ----------
    settings : HumanHittingSettings, optional
        Default: the full synthetic study.
    progress : bool, optional
        A progress bar over the MWAL iterations on stderr. Status lines go to this module's
        logger (INFO per stage, DEBUG per ILQG plan).

    Returns
    -------
    HumanHittingResult

    Raises
    ------
    RecordingError
        If a recording in ``settings.recordings`` is malformed (the message names the file).
    ValueError
        If the settings are invalid.
    """
    s = settings or HumanHittingSettings()
    s.validate()
    say = log.info
    seconds: dict[str, float] = {}
    t0 = time.perf_counter()
    truth = None
    if s.recordings is None:
        study = generate_recordings(s.synthetic, s.subject, progress=log.debug)
        recs = study.recordings
        truth = study.truth()
    else:
        recs = read_trials(s.recordings, expected_channels=s.preprocess.channels)
        tf = Path(s.recordings) / "truth.json"
        truth = json.loads(tf.read_text()) if tf.is_file() else None
    seconds["recordings"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    pp = s.preprocess
    if truth is not None:
        pp = replace(pp, q_target=math.radians(truth["settings"]["q_target_deg"]))
    aligned = align_trials(recs, pp)
    means = mean_trajectories(aligned, pp)
    seconds["preprocessing"] = time.perf_counter() - t0
    say(f"{len(recs)} recordings -> {len(means)} mean trajectories")

    t0 = time.perf_counter()
    segs = [Segment(*a.segment(), source=a.source) for a in aligned]
    ident = identify_wrist(segs, None, s.identification)
    wrist = ident.plant
    seconds["identification"] = time.perf_counter() - t0
    say(f"identified {ident.params} (NMSE {ident.nmse_initial:.4f} -> {ident.nmse:.4f})")

    # The weights from the mean trajectories with the fitted model: MWAL (reward convention,
    # alpha > 0, as Sec. IV-C) and inverse KKT beside it.
    t0 = time.perf_counter()
    dt, q_t = pp.dt, pp.q_target
    w_true = None if truth is None else np.asarray(truth["weights"], dtype=float)
    task = _with_truth(HittingTask(q_target=q_t, horizon=pp.horizon, dt=dt), w_true)
    demo = from_recordings(
        wrist,
        task,
        np.stack([m.states for m in means]),
        np.stack([m.controls for m in means]),
        name="human",
    )
    stats: dict[str, Any] = {"solves": 0, "iterations": 0, "not_converged": 0, "ilqg_s": 0.0}

    def count(results: list[Any]) -> None:
        stats["solves"] += len(results)
        stats["iterations"] += int(sum(r.iterations for r in results))
        stats["not_converged"] += int(sum(not r.converged for r in results))
        stats["ilqg_s"] += float(sum(r.solve_time_s for r in results))

    ms = MWALSettings(alpha=s.mwal_alpha, iterations=s.mwal_iterations, convention="reward")
    with tqdm(
        total=s.mwal_iterations, desc="MWAL", unit="it", leave=False, disable=not progress
    ) as bar:
        learned = learn_weights(
            demo,
            wrist,
            task,
            "mwal",
            mwal_settings=ms,
            warm_start=s.warm_start,
            on_forward=count,
            callback=lambda p: bar.update(1),
        )
    assert learned.mwal is not None
    learnt = learned.mwal
    w = np.asarray(learnt.weights, dtype=float).reshape(-1)
    expert_psi = np.asarray(task.values(wrist, demo.data.states, demo.data.controls))
    seconds["mwal"] = time.perf_counter() - t0
    # inverse KKT reads the commands the model can execute: the mean EMG clipped to its box
    lo_h, hi_h = wrist.command_bounds
    in_box = from_recordings(
        wrist, task, demo.data.states, np.clip(demo.data.controls, lo_h, hi_h), name="human"
    )
    kkt = learn_weights(in_box, wrist, task, "kkt")
    seconds["inverse_kkt"] = kkt.seconds

    # transfer to the Edinburgh SEA, time-scaled to robot_horizon: inverse optimal (ILQG with
    # the learnt weights) and direct (the mean EMG normalised to the robot's command box)
    t0 = time.perf_counter()
    robot = EdinburghSEA.preset("hardware") if s.robot == "hardware" else EdinburghSEA()
    N = pp.steps
    dt_r = s.robot_horizon / N
    starts = [m.start_position_deg for m in means]
    robot_task: HittingTask = (
        ServoHittingTask(q_target=q_t, horizon=s.robot_horizon, dt=dt_r, servo_alpha=s.servo_alpha)
        if s.servo
        else HittingTask(q_target=q_t, horizon=s.robot_horizon, dt=dt_r)
    )
    X0 = np.stack([_robot_start(robot, math.radians(d), s.servo) for d in starts])
    t_r = np.arange(N + 1) * dt_r
    inv = inverse_optimal(robot, X0, w, robot_task, "edinburgh_sea")
    stats["robot"] = {
        "iterations": [int(t.policy.iterations) for t in inv],
        "status": [t.policy.status.name for t in inv],
        "ilqg_s": float(sum(t.policy.solve_time_s for t in inv)),
    }
    direct_tr = [
        direct(
            wrist,
            robot,
            Trajectory("demonstration", "human", m.states, np.clip(m.controls, lo_h, hi_h), dt),
            robot_task,
            "edinburgh_sea",
            x0=x0,
        )
        for m, x0 in zip(means, X0)
    ]
    routes = {}
    for name, trs in (("inverse_optimal", inv), ("direct", direct_tr)):
        Xr = np.stack([t.states for t in trs])
        routes[name] = {
            "t": t_r,
            "states": Xr,
            "controls": np.stack([t.controls for t in trs]),
            "metrics": [impact_metrics(t_r, x, q_t) for x in Xr],
            "psi": np.stack([np.asarray(t.psi) for t in trs]),
        }
    routes["inverse_optimal"]["ok"] = np.array([t.ok for t in inv])
    kkt_inv = inverse_optimal(robot, X0, kkt.weights, robot_task, "edinburgh_sea")
    kkt_route = {
        "metrics": [impact_metrics(t_r, t.states, q_t) for t in kkt_inv],
        "ok": [bool(t.ok) for t in kkt_inv],
    }
    seconds["transfer"] = time.perf_counter() - t0
    return HumanHittingResult(
        settings=s,
        recordings=recs,
        aligned=aligned,
        means=means,
        identification=ident,
        mwal=learnt,
        expert_psi=expert_psi,
        weights=w,
        robot=routes,
        inverse_kkt=kkt,
        kkt_route=kkt_route,
        truth=truth,
        seconds=seconds,
        forward_stats=stats,
        robot_plant=robot,
    )


def summarise(r: HumanHittingResult) -> dict[str, Any]:
    """The study as a JSON-ready dict (human_hitting.json).

    Parameters
    ----------
    r : HumanHittingResult
        What :func:`run` returns.

    Returns
    -------
    dict
        The identification, MWAL's weights and history, per route the impact metrics per
        start and their means, and (with a ground truth) the errors to it.
    """
    s = r.settings
    starts = [m.start_position_deg for m in r.means]
    h = r.mwal.history
    out: dict[str, Any] = {
        "study": "human-hitting (Sec. IV-C, Fig. 9)",
        "source": "synthetic" if s.recordings is None else str(s.recordings),
        "solver": "ilqg (C++ solve_batch)",
        "forward_stats": r.forward_stats,
        "n_recordings": len(r.recordings),
        "start_positions_deg": starts,
        "trials_per_start": [m.n_trials for m in r.means],
        "identification": r.identification.as_dict(),
        "mwal": {
            "convention": f"reward (bases r = -psi), alpha = +{s.mwal_alpha:g}; equivalent to "
            f"alpha = -{s.mwal_alpha:g} on the cost bases psi",
            "iterations": int(r.mwal.iterations),
            "beta": float(r.mwal.beta),
            "status": r.mwal.status.name,
            "bases": list(BASIS_NAMES),
            "weights": r.weights.tolist(),
            "delta_w": np.asarray(h.delta_w).reshape(len(h.delta_w), -1)[:, 0].tolist(),
            "expert_psi_mean": r.expert_psi.mean(axis=0).tolist(),
        },
        "robot": {
            "plant": f"EdinburghSEA ({s.robot} geometry)",
            "servo": s.servo,
            "servo_alpha": s.servo_alpha,
            "horizon_s": s.robot_horizon,
        },
        "seconds": r.seconds,
    }
    if r.inverse_kkt is not None and r.inverse_kkt.kkt is not None:
        k = r.inverse_kkt.kkt
        out["inverse_kkt"] = {
            "conditions": "deterministic (the subject's planner noise is unknown)",
            "weights": np.asarray(r.inverse_kkt.weights).tolist(),
            "residual": k.residual,
            "singular_values": k.singular_values.tolist(),
            "identified": k.identified,
            "rollout_error": k.rollout_error,
        }
        if r.kkt_route is not None:
            ms_k = r.kkt_route["metrics"]
            out["inverse_kkt"]["robot_inverse_optimal"] = {
                "mean_impact_velocity": float(np.mean([m.impact_velocity for m in ms_k])),
                "mean_miss_deg": float(np.mean([math.degrees(m.miss) for m in ms_k])),
                "hits": int(sum(m.crossing_time is not None for m in ms_k)),
                "ok": r.kkt_route["ok"],
            }
    for name, route in r.robot.items():
        ms = route["metrics"]
        out["robot"][name] = {
            "per_start": [dict(start_deg=d, **m.as_dict()) for d, m in zip(starts, ms)],
            "mean_impact_velocity": float(np.mean([m.impact_velocity for m in ms])),
            "mean_qdot_T": float(np.mean([m.qdot_T for m in ms])),
            "mean_miss_deg": float(np.mean([math.degrees(m.miss) for m in ms])),
            "hits": int(sum(m.crossing_time is not None for m in ms)),
            "mean_cost_learnt_weights": float(np.mean(route["psi"] @ r.weights)),
        }
    if r.truth is not None:
        wt = np.asarray(r.truth["weights"], dtype=float)
        scale = np.abs(r.expert_psi).mean(axis=0)
        ang = math.degrees(
            math.acos(
                min(1.0, float(r.weights @ wt / np.linalg.norm(r.weights) / np.linalg.norm(wt)))
            )
        )
        subj = r.truth["subject"]
        true_p = {
            "inertia": subj["inertia"],
            "g_r1": subj["g_r"][0],
            "g_r2": subj["g_r"][1],
            "b0": subj["b0"],
            "g_b": subj["g_b"],
            "damping": subj["damping"],
        }
        fitted = r.identification.params
        if "inverse_kkt" in out and r.inverse_kkt is not None:
            wk = np.asarray(r.inverse_kkt.weights)
            out["inverse_kkt"]["weight_angle_deg"] = math.degrees(
                math.acos(min(1.0, float(wk @ wt / np.linalg.norm(wk) / np.linalg.norm(wt))))
            )
            out["inverse_kkt"]["weight_angle_value_scaled_deg"] = scaled_angle(wk, wt, scale)
        out["truth"] = {
            "weights": wt.tolist(),
            "weight_angle_deg": ang,
            "weight_angle_value_scaled_deg": scaled_angle(r.weights, wt, scale),
            "subject": subj,
            "relative_parameter_error": {
                k: (fitted[k] - true_p[k]) / true_p[k]
                for k in fitted
                if k in true_p and true_p[k] != 0
            },
            "damping_sum_true": 2 * subj["b0"] + subj["g_b"],
        }
    return out


def write(r: HumanHittingResult, out: Path) -> dict[str, Path]:
    """Write DIR/human_hitting.json and the Fig. 9-style DIR/fig9_human_hitting.png.

    Parameters
    ----------
    r : HumanHittingResult
        What :func:`run` returns.
    out : Path
        Output folder (created).

    Returns
    -------
    dict
        "json", "png" -> the paths written.

    Raises
    ------
    OSError
        If the folder or a file cannot be written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarise(r)
    paths = {"json": out / "human_hitting.json"}
    paths["json"].write_text(json.dumps(summary, indent=2))
    ex = r.settings.example_start_deg
    starts = [m.start_position_deg for m in r.means]
    j = int(np.argmin([abs(d - ex) for d in starts]))
    lab = starts[j]
    trials = [a for a in r.aligned if a.start_position_deg == lab]
    paths["png"] = out / "fig9_human_hitting.png"
    plot_fig9(
        human={
            "trials": [{"tau": a.tau, "q": a.q, "qdot": a.qdot, "u": a.u} for a in trials],
            "mean_t": r.means[j].t - r.means[j].t[-1],
            "mean_q": r.means[j].states[:, 0],
            "mean_qdot": r.means[j].states[:, 1],
        },
        robot={
            name: {
                "t": route["t"],
                "q": route["states"][j, :, 0],
                "qdot": route["states"][j, :, 1],
                "u": route["controls"][j],
                "crossing_time": route["metrics"][j].crossing_time,
                "crossing_velocity": route["metrics"][j].crossing_velocity,
            }
            for name, route in r.robot.items()
        },
        q_target=r.settings.preprocess.q_target
        if r.truth is None
        else math.radians(r.truth["settings"]["q_target_deg"]),
        start_deg=lab,
        path=paths["png"],
        command_bounds=r.robot_plant.command_bounds if r.robot_plant is not None else None,
        q0_range=None
        if r.robot_plant is None
        else (float(r.robot_plant.ranges().q0_min[0]), float(r.robot_plant.ranges().q0_max[0])),
    )
    return paths


def table(r: HumanHittingResult) -> str:
    """The transfer's outcome per route (impact velocity, miss, hits) and the learnt weights.

    Parameters
    ----------
    r : HumanHittingResult
        What :func:`run` returns.

    Returns
    -------
    str
        A text table.
    """
    sm = summarise(r)
    lines = [
        (
            f"human hitting ({sm['source']}): {sm['n_recordings']} recordings, start positions "
            f"{sm['start_positions_deg']} deg"
        ),
        f"learnt weights {np.round(r.weights, 5).tolist()} ({', '.join(BASIS_NAMES)})",
        (
            f"{'route':<18}{'impact qdot [rad/s]':>20}{'qdot(T) [rad/s]':>17}{'miss [deg]':>12}"
            f"{'hits':>6}"
        ),
    ]
    for name in ("inverse_optimal", "direct"):
        m = sm["robot"][name]
        lines.append(
            f"{name:<18}{m['mean_impact_velocity']:>20.3f}{m['mean_qdot_T']:>17.3f}"
            f"{m['mean_miss_deg']:>12.2f}{m['hits']:>3}/{len(sm['start_positions_deg'])}"
        )
    if "truth" in sm:
        lines.append(
            f"angle to the hidden weights {sm['truth']['weight_angle_deg']:.2f} deg "
            f"(value-scaled {sm['truth']['weight_angle_value_scaled_deg']:.2f} deg)"
        )
    return "\n".join(lines)


def main(
    out: Path,
    recordings: Path | None = None,
    quick: bool = False,
    seed: int = 0,
    progress: bool = True,
) -> HumanHittingResult:
    """Run the study (synthetic, or on ``recordings``), write its JSON and Fig. 9 into ``out``
    and print :func:`table`.

    Parameters
    ----------
    out : Path
        Output folder (created).
    recordings : Path, optional
        A folder of recordings; None: the synthetic experiment.
    quick : bool, optional
        The reduced study (:meth:`HumanHittingSettings.quick`).
    seed : int, optional
        Seed of the synthetic experiment.
    progress : bool, optional
        A progress bar on stderr.

    Returns
    -------
    HumanHittingResult

    Raises
    ------
    RecordingError
        If a recording is malformed.
    OSError
        If the folder or a file cannot be written.
    """
    s = HumanHittingSettings.quick(seed) if quick else HumanHittingSettings.default(seed)
    if recordings is not None:
        s = s.with_recordings(recordings)
    r = run(s, progress=progress)
    paths = write(r, out)
    print(table(r))
    log.info("wrote %s", ", ".join(str(p) for p in paths.values()))
    return r
