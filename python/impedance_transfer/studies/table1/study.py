"""The simulation study of Sec. IV-A: Table I and Figs. 5-6.

Expert: the wrist, cost (33) with the paper's weights, demonstrations by ILQG from
q(0) ~ U[-20, 0] deg, qdot(0) = 0 (seeded), in one of two regimes (:mod:`.expert`):
"printed" (the parameters of ``docs/models.md``, the default) or "paper_cost" (g_r fitted so
that the expert's mean cost is the paper's -0.026). Robots: the Edinburgh SEA and the MACCEPA,
calibrated to that expert by ``calibration.calibrated_robots`` (computed, not typed in).
MWAL (Algorithm 1, P = 150) learns the weights on the expert's dynamics, pooled over the
demonstrations and per demonstration. Evaluation on fresh random start states: the expert's
optimal trajectory from each is transferred directly (SEA only) and by features; the
inverse-optimal route solves ILQG on each robot with the learnt weights. Every robot trajectory
is scored with the true expert cost (33) (``hitting.hitting_values``, ILQG's discretisation).

Per-regime defaults (``REGIME_DEFAULTS``; each can be set explicitly):

- printed: MWAL alpha = -1e4, not the paper's -300: the printed wrist hits at about 46 rad/s,
  the impact velocity dominates the footnote-11 normalised value vectors, the normalised value
  differences are ~1e-3 .. 1e-6 and at -300 the weights barely move in 150 iterations
  (55 -> 50 deg from the truth, value gap 1e-4); -1e4 is the rate with the smallest final value
  gap, the norm of e_hat - p_hat (a criterion that needs no true weights; 3e-6, 4.4 deg), -2e4
  overshoots onto (1, 0, 0). MACCEPA kappa by the stiffness range (``docs/models.md``).
- paper_cost: the paper's alpha = -300 (weights about 2 deg from the truth) and the MACCEPA's
  kappa by the torque criterion (the paper's "similar capabilities in terms of the approximate
  torque, equilibrium position, and stiffness ranges"; by stiffness the MACCEPA is about twice
  as strong as the wrist and overshoots q* by about 12 deg on the feature route).

``run`` computes, ``write`` stores DIR/table1.json, DIR/table1.md, DIR/fig5.png, DIR/fig6.png.
The JSON is a pure function of the settings (seed included) except its ``seconds`` entry.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from tqdm import tqdm

from ... import _checks, ilqg
from ...hitting import BASIS_NAMES, HittingTask, solve_hitting
from ...mwal import (
    ForwardResult,
    ForwardSolver,
    MWALResult,
    MWALSettings,
    weight_error,
)
from ...pipeline import (
    FeatureSettings,
    LearnedWeights,
    Trajectory,
    demonstrate,
    direct,
    feature,
    inverse_optimal,
    learn_weights,
    score,
)
from ...plants import Plant
from ...plotting import plot_fig5, plot_fig6
from ..bounds import size
from .calibration import MACCEPA_CRITERIA, calibrated_robots
from .expert import EXPERT_REGIMES, expert_for

#: Table I of the paper (mean, sd), and the expert's demonstration cost.
PAPER: dict[str, Any] = {
    "expert": (-0.026, 0.002),
    "edinburgh_sea": {
        "direct": (-0.014, 0.005),
        "feature": (-0.017, 0.007),
        "inverse_optimal": (-0.027, 0.004),
    },
    "maccepa": {"feature": (-0.017, 0.006), "inverse_optimal": (-0.066, 0.003)},
}
ROBOT_LABELS = {"edinburgh_sea": "Edinburgh SEA (Swinger)", "maccepa": "MACCEPA"}
ROUTES = {
    "edinburgh_sea": ("direct", "feature", "inverse_optimal"),
    "maccepa": ("feature", "inverse_optimal"),
}


#: Defaults that depend on the expert regime (see the module docstring).
REGIME_DEFAULTS: dict[str, dict[str, Any]] = {
    "printed": {
        "alpha": -1.0e4,
        "maccepa_calibration": "stiffness",
        "alpha_reason": "the paper's -300 leaves the weights about 50 deg from the truth "
        "after 150 iterations (value gap 1e-4): the impact velocity dominates the "
        "normalised value vectors; -1e4 gives the smallest final value gap",
    },
    "paper_cost": {
        "alpha": -300.0,
        "maccepa_calibration": "torque",
        "alpha_reason": "the paper's rate",
    },
}


@dataclass(frozen=True)
class Table1Settings:
    """Study size and parameters (defaults: the paper's Sec. IV-A).

    Parameters
    ----------
    seed : int, optional
        Seed of the start states.
    n_demonstrations : int, optional
        J, the expert's demonstrations.
    n_evaluation : int, optional
        Fresh start states the routes are scored on.
    start_deg : tuple of float, optional
        The start angles' range (low, high) [deg].
    mwal_iterations : int, optional
        P, MWAL's iterations.
    alpha : float, optional
        MWAL's rate (cost convention, negative); None: the regime's (``REGIME_DEFAULTS``).
    per_demonstration : bool, optional
        Also run one MWAL chain per demonstration.
    task : HittingTask, optional
        The hitting task (eq. 33).
    feature : FeatureSettings, optional
        The feature route's tracker use.
    inverse_kkt : bool, optional
        Also learn the weights by inverse KKT from the same demonstrations and add the
        ``inverse_optimal_kkt`` route (MWAL's routes and numbers are unchanged by it).
    expert : {'printed', 'paper_cost'}, optional
        The expert regime (:mod:`.expert`).
    sea_q0_target : float, optional
        The SEA's equilibrium range [rad]; None: the expert's own, capped at 1 rad
        (``calibration.SEA_Q0_LIMIT``; the printed wrist's +-1.857 rad is beyond the SEA's
        reach).
    maccepa_calibration : {'torque', 'stiffness'}, optional
        What the MACCEPA's spring constant matches: the expert's torques under the feature
        correspondence, or the expert's stiffness range (:mod:`impedance_transfer.studies.table1.calibration`); None: the
        regime's.
    reach_tolerance_deg : float, optional
        How close to q* [deg] a terminal angle counts as reaching it.
    ilqg_gradient_tolerance : float, optional
        ILQG's projected-gradient tolerance.
    wrist : dict, optional
        ``HumanWrist`` parameters that replace the printed ones (``expert.expert_for``; for
        sensitivity sweeps); default none.
    """

    seed: int = 0
    n_demonstrations: int = 20
    n_evaluation: int = 50
    start_deg: tuple[float, float] = (-20.0, 0.0)
    mwal_iterations: int = 150
    alpha: float | None = None  # MWAL rate; None = the regime's (REGIME_DEFAULTS)
    per_demonstration: bool = True
    task: HittingTask = field(default_factory=HittingTask)
    feature: FeatureSettings = field(default_factory=FeatureSettings)
    inverse_kkt: bool = True
    # The expert: "printed" (the paper's parameters) or "paper_cost" (g_r fitted so that the
    # expert's mean cost is the paper's -0.026; .expert).
    expert: str = "printed"
    # The SEA's equilibrium range [rad]; None = the expert's own, capped at 1 rad
    # (calibration.SEA_Q0_LIMIT; the printed wrist's +-1.857 rad is beyond the SEA's reach).
    sea_q0_target: float | None = None
    # What the MACCEPA's spring constant matches: "torque" (the expert's torques under the
    # feature correspondence) or "stiffness" (the expert's stiffness range); .calibration.
    maccepa_calibration: str | None = None  # None = the regime's (REGIME_DEFAULTS)
    reach_tolerance_deg: float = 2.0
    # ILQG's projected-gradient tolerance, 1e-8 rather than the solver default 1e-9: the
    # warm-started MWAL solves reach the same optimum at either (the line search takes
    # round-off-level steps there); 1e-8 saves their last iterations.
    ilqg_gradient_tolerance: float = 1e-8
    # HumanWrist parameters replacing the printed ones (sensitivity sweeps); {} = as printed.
    wrist: dict[str, Any] = field(default_factory=dict)

    def resolved(self, name: str) -> Any:
        """The setting ``name`` with None replaced by the expert regime's default.

        Parameters
        ----------
        name : str
            "alpha" or "maccepa_calibration" (or any other setting, returned as it is).

        Returns
        -------
        object
        """
        v = getattr(self, name)
        return REGIME_DEFAULTS[self.expert][name] if v is None else v

    def ilqg_settings(self) -> ilqg.IlqgSettings:
        """The ILQG settings of the study's solves."""
        return ilqg.IlqgSettings(gradient_tolerance=self.ilqg_gradient_tolerance)

    @classmethod
    def quick(cls, seed: int = 0, **overrides: Any) -> Table1Settings:
        """A reduced study for CI: 6 demonstrations, 12 evaluation starts (MWAL's full P = 150:
        at the paper's alpha = -300, 60 iterations leave the weights short of converged).

        Parameters
        ----------
        seed : int, optional
            Seed of the start states.
        **overrides
            Other settings by name.

        Returns
        -------
        Table1Settings
        """
        kw: dict[str, Any] = {"n_demonstrations": 6, "n_evaluation": 12}
        kw.update(overrides)
        return cls(seed=seed, **kw)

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
        if self.expert not in EXPERT_REGIMES:
            raise ValueError(f"expert must be one of {EXPERT_REGIMES}, got {self.expert!r}")
        for name in ("n_demonstrations", "n_evaluation", "mwal_iterations"):
            size(name, getattr(self, name))  # studies.bounds.SIZE_BOUNDS
        if self.resolved("maccepa_calibration") not in MACCEPA_CRITERIA:
            raise ValueError(
                f"maccepa_calibration must be one of {MACCEPA_CRITERIA}, got "
                f"{self.maccepa_calibration!r}"
            )
        a = self.resolved("alpha")
        if not (np.isfinite(a) and a < 0):
            raise ValueError(f"alpha must be negative (cost convention), got {a!r}")
        if self.sea_q0_target is not None and not (
            np.isfinite(self.sea_q0_target) and self.sea_q0_target > 0
        ):
            raise ValueError(
                f"sea_q0_target must be positive [rad] or None, got {self.sea_q0_target!r}"
            )
        lo, hi = self.start_deg
        if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
            raise ValueError(f"start_deg must be a finite (low, high) pair, got {self.start_deg!r}")


@dataclass
class Table1Result:
    """Everything the study computed: the JSON summary, trajectories for the figures, MWAL.

    Parameters
    ----------
    summary : dict
        What :func:`summarise` returns (the content of table1.json).
    seconds : dict
        Wall time of each stage [s].
    examples : dict
        "expert" and "ROBOT/ROUTE" -> the trajectory from the first evaluation start.
    mwal_pooled : MWALResult
        MWAL over all demonstrations.
    mwal_per_demonstration : MWALResult or None
        One chain per demonstration (None unless ``per_demonstration``).
    plants : dict, optional
        "expert" and the robots' names -> the plants.
    """

    summary: dict[str, Any]
    seconds: dict[str, float]
    examples: dict[str, Trajectory]
    mwal_pooled: MWALResult
    mwal_per_demonstration: MWALResult | None
    plants: dict[str, Plant] = field(default_factory=dict)  # "expert" and the robots


def stats(values: ArrayLike) -> dict[str, float | int]:
    """Mean, sample standard deviation (0 for one value) and count.

    Parameters
    ----------
    values : array_like
        The values.

    Returns
    -------
    dict
        "mean", "sd", "n".
    """
    v = np.asarray(values, dtype=float)
    return {
        "mean": float(np.mean(v)),
        "sd": float(np.std(v, ddof=1)) if v.size > 1 else 0.0,
        "n": int(v.size),
    }


def start_states(
    rng: np.random.Generator, n: int, start_deg: tuple[float, float]
) -> NDArray[np.float64]:
    """Random start states at rest, q(0) ~ U[start_deg] (Sec. IV-A).

    Parameters
    ----------
    rng : numpy.random.Generator
        The random generator.
    n : int
        Number of start states.
    start_deg : tuple of float
        (low, high) [deg].

    Returns
    -------
    numpy.ndarray
        (q [rad], qdot = 0), shape ``(n, 2)``.
    """
    n = _checks.integer("n (start states)", n, lo=0, hi=10**6)  # as HittingTask.start_states
    q = np.deg2rad(rng.uniform(start_deg[0], start_deg[1], n))
    return np.stack([q, np.zeros(n)], axis=1)


def ilqg_forward(
    plant: Plant, task: HittingTask, settings: ilqg.IlqgSettings | None = None
) -> ForwardSolver:
    """MWAL's step 6 on ``plant``: batched ILQG, warm started per start state from the
    previous iteration.

    Parameters
    ----------
    plant : impedance_transfer.plants.Plant
        The model the policies are optimal for.
    task : HittingTask
        Target, horizon and time step (its weights are MWAL's).
    settings : IlqgSettings, optional
        ILQG settings.

    Returns
    -------
    ForwardSolver
        The forward solver for :func:`impedance_transfer.mwal.mwal`.
    """

    def forward(weights: NDArray[np.float64], x0: NDArray[np.float64], warm: Any) -> ForwardResult:
        sol = solve_hitting(plant, x0, weights, task, u_init=warm, settings=settings)
        return ForwardResult(
            psi=sol.psi,
            warm_start=sol.controls,
            states=sol.states,
            controls=sol.controls,
            ok=sol.ok,
        )

    return forward


def run(settings: Table1Settings | None = None, progress: bool = False) -> Table1Result:
    """Run the study: calibration, demonstrations, MWAL, the three routes, the scores.

    Parameters
    ----------
    settings : Table1Settings, optional
        Default ``Table1Settings()`` (the paper's sizes).
    progress : bool, optional
        A progress bar on stderr.

    Returns
    -------
    Table1Result

    Raises
    ------
    ValueError
        If the settings are invalid.
    RuntimeError
        If ILQG fails on the expert while fitting the "paper_cost" regime.
    """
    s = Table1Settings() if settings is None else settings
    s.validate()
    task = s.task
    w_true = np.asarray(task.weights, dtype=float)
    seconds: dict[str, float] = {}
    n_mwal = s.mwal_iterations * (2 if s.per_demonstration else 1)
    bar = None
    if progress:
        bar = tqdm(total=n_mwal + 6, desc="table1", unit="step", leave=False)

    def tick(n: int = 1) -> None:
        if bar is not None:
            bar.update(n)

    rng = np.random.default_rng(s.seed)
    X0_demo = start_states(rng, s.n_demonstrations, s.start_deg)
    X0_eval = start_states(rng, s.n_evaluation, s.start_deg)
    ils = s.ilqg_settings()

    # The expert (in its regime) and the robots calibrated to it.
    t0 = time.perf_counter()
    expert, expert_record = expert_for(
        s.expert, s.start_deg, task, settings=ils, wrist_params=s.wrist
    )
    robots, calibration = calibrated_robots(
        s.sea_q0_target, expert, s.resolved("maccepa_calibration")
    )
    calibration["expert"] = expert_record
    seconds["calibration"] = time.perf_counter() - t0
    tick()

    # Demonstrations: ILQG on the expert with the true weights.
    t0 = time.perf_counter()
    demo_set = demonstrate(expert, task, X0_demo, settings=ils, name="human_wrist")
    demo_psi = np.stack([np.asarray(t.policy.psi) for t in demo_set.trajectories])
    seconds["demos"] = time.perf_counter() - t0
    tick()

    # The weights on the expert's dynamics: MWAL (pooled, and one chain per demonstration)
    # and inverse KKT.
    t0 = time.perf_counter()
    alpha = s.resolved("alpha")
    ms = MWALSettings(alpha=alpha, iterations=s.mwal_iterations, convention="cost")
    pooled_w = learn_weights(
        demo_set, expert, task, "mwal", mwal_settings=ms, settings=ils, callback=lambda p: tick()
    )
    assert pooled_w.mwal is not None
    pooled = pooled_w.mwal
    per_demo = None
    if s.per_demonstration:
        per_demo = learn_weights(
            demo_set,
            expert,
            task,
            "mwal",
            mwal_settings=MWALSettings(
                alpha=alpha, iterations=s.mwal_iterations, mode="per_demonstration"
            ),
            settings=ils,
            callback=lambda p: tick(),
        ).mwal
    seconds["mwal"] = time.perf_counter() - t0
    kkt: LearnedWeights | None = None
    if s.inverse_kkt:
        kkt = learn_weights(demo_set, expert, task, "kkt", settings=ils)
        seconds["inverse_kkt"] = kkt.seconds

    # Evaluation starts: the expert's own optimal trajectories (the material of the direct and
    # feature routes, and the expert's reference score).
    t0 = time.perf_counter()
    ev_set = demonstrate(expert, task, X0_eval, settings=ils, name="human_wrist")
    seconds["evaluation"] = time.perf_counter() - t0
    tick()

    # Transfer to each robot by each route; every trajectory scored by the true cost (33).
    t0 = time.perf_counter()
    scored: dict[str, dict[str, list[Trajectory]]] = {}
    for name, robot in robots.items():
        routes: dict[str, list[Trajectory]] = {}
        if "direct" in ROUTES[name]:
            routes["direct"] = [direct(expert, robot, d, task, name) for d in ev_set.trajectories]
        routes["feature"] = [
            feature(expert, robot, d, task, name, settings=s.feature) for d in ev_set.trajectories
        ]
        routes["inverse_optimal"] = inverse_optimal(
            robot, X0_eval, pooled.weights, task, name, settings=ils
        )
        if per_demo is not None:
            W_eval = per_demo.weights[np.arange(s.n_evaluation) % s.n_demonstrations]
            # warm started from the pooled weights' optimum (same robot, nearby weights)
            warm = np.stack([t.controls for t in routes["inverse_optimal"]])
            routes["inverse_optimal_per_demonstration"] = inverse_optimal(
                robot,
                X0_eval,
                W_eval,
                task,
                name,
                settings=ils,
                u_init=warm,
                route="inverse_optimal_per_demonstration",
            )
        if kkt is not None:
            routes["inverse_optimal_kkt"] = inverse_optimal(
                robot, X0_eval, kkt.weights, task, name, settings=ils, route="inverse_optimal_kkt"
            )
        scored[name] = routes
        tick()
    seconds["transfer"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    expert_eval = [
        score(expert, task, d.states[0], d.controls, "expert", d.plant, d.states, d.ok)
        for d in ev_set.trajectories
    ]
    summary = summarise(
        s, w_true, demo_psi, pooled, per_demo, expert_eval, scored, calibration, kkt
    )
    seconds["evaluation"] += time.perf_counter() - t0
    tick()
    if bar is not None:
        bar.close()
    seconds["total"] = float(sum(seconds.values()))
    examples = {"expert": expert_eval[0]}
    for name, routes in scored.items():
        for route, trs in routes.items():
            examples[f"{name}/{route}"] = trs[0]
    return Table1Result(
        summary=summary,
        seconds=seconds,
        examples=examples,
        mwal_pooled=pooled,
        mwal_per_demonstration=per_demo,
        plants={"expert": expert, **robots},
    )


def summarise(
    s: Table1Settings,
    w_true: NDArray[np.float64],
    demo_psi: NDArray[np.float64],
    pooled: MWALResult,
    per_demo: MWALResult | None,
    expert_eval: list[Trajectory],
    scored: dict[str, dict[str, list[Trajectory]]],
    calibration: dict[str, Any],
    kkt: LearnedWeights | None = None,
) -> dict[str, Any]:
    """The JSON summary of the study (table1.json without its ``seconds``).

    Parameters
    ----------
    s : Table1Settings
        The settings.
    w_true : numpy.ndarray
        The true weights of eq. (33).
    demo_psi : numpy.ndarray
        The expert's demonstrations' per-basis values, shape ``(J, 3)``.
    pooled, per_demo : MWALResult
        MWAL pooled and per demonstration (None when not run).
    expert_eval : list of Trajectory
        The expert's optimal trajectories from the evaluation starts.
    scored : dict
        Robot -> route -> the trajectories from the evaluation starts.
    calibration : dict
        The record of the robots' calibration and the expert.
    kkt : LearnedWeights, optional
        The inverse-KKT weights, when learnt.

    Returns
    -------
    dict
        Per robot and route the cost statistics and reach, the orderings, the learnt weights,
        per-demonstration MWAL and the settings.
    """
    tol = np.deg2rad(s.reach_tolerance_deg)
    angle, norm = weight_error(pooled.weights, w_true)
    out: dict[str, Any] = {
        "expert": stats(demo_psi @ w_true),
        "expert_evaluation_starts": stats([t.cost for t in expert_eval]),
    }
    ordering: dict[str, Any] = {}
    for name, routes in scored.items():
        block: dict[str, Any] = {}
        for route, trs in routes.items():
            if route.endswith("per_demonstration") or route.endswith("_kkt"):
                continue
            c = [t.cost for t in trs]
            err = np.array([abs(t.states[-1, 0] - s.task.q_target) for t in trs])
            block[route] = {
                **stats(c),
                "reached_fraction": float(np.mean(err < tol)),
                "terminal_error_deg_mean": float(np.rad2deg(err.mean())),
                "impact_velocity_mean": float(np.mean([t.states[-1, 1] for t in trs])),
                "solver_ok_fraction": float(np.mean([t.ok for t in trs])),
            }
            if route == "feature":  # normalised feature error of the tracked commands
                block[route]["tracking_error_rms_mean"] = float(
                    np.mean([t.info["tracking_error_rms"] for t in trs])
                )
        out[name] = block
        means = {r: block[r]["mean"] for r in block}
        ordering[name] = {
            "best_to_worst": sorted(means, key=means.__getitem__),
            "inverse_optimal_beats_feature": means["inverse_optimal"] < means["feature"],
            "inverse_optimal_beats_direct": (means["inverse_optimal"] < means["direct"])
            if "direct" in means
            else None,
            "inverse_optimal_beats_expert": means["inverse_optimal"] < out["expert"]["mean"],
            "feature_reaches_target": block["feature"]["reached_fraction"] >= 0.5,
        }
    out["ordering"] = ordering
    out["weights"] = {
        "true": w_true.tolist(),
        "learned": np.asarray(pooled.weights).tolist(),
        "angle_deg": float(angle),
        "norm_error": float(norm),
        "mwal_status": pooled.status.name,
        "angle_deg_history_every_10": (
            None if pooled.history.angle_deg is None else pooled.history.angle_deg[::10, 0].tolist()
        ),
        "delta_w_last": float(pooled.history.delta_w[-1, 0]),
        "forward_failures": int(pooled.history.forward_failures.sum()),
    }
    if kkt is not None:
        assert kkt.kkt is not None
        a_k, n_k = weight_error(kkt.weights, w_true)
        kkt_block: dict[str, Any] = {
            "weights": np.asarray(kkt.weights).tolist(),
            "angle_deg": float(a_k),
            "norm_error": float(n_k),
            "residual": kkt.kkt.residual,
            "singular_values": kkt.kkt.singular_values.tolist(),
            "identified": kkt.kkt.identified,
        }
        for name, routes in scored.items():
            c = [t.cost for t in routes["inverse_optimal_kkt"]]
            means = {r: out[name][r]["mean"] for r in out[name]}
            means_k = {**means, "inverse_optimal": float(np.mean(c))}
            kkt_block[name] = {
                "inverse_optimal": stats(c),
                "best_to_worst": sorted(means_k, key=means_k.__getitem__),
                "inverse_optimal_beats_feature": means_k["inverse_optimal"] < means["feature"],
                "inverse_optimal_beats_direct": (means_k["inverse_optimal"] < means["direct"])
                if "direct" in means
                else None,
                "inverse_optimal_beats_expert": means_k["inverse_optimal"] < out["expert"]["mean"],
            }
        out["inverse_kkt"] = kkt_block
    if per_demo is not None:
        a, _ = weight_error(per_demo.weights, w_true)
        out["per_demonstration"] = {
            "weights": np.asarray(per_demo.weights).tolist(),
            "angle_deg": a.tolist(),
            "angle_deg_median": float(np.median(a)),
            **{
                name: {
                    "inverse_optimal": stats(
                        [t.cost for t in routes["inverse_optimal_per_demonstration"]]
                    )
                }
                for name, routes in scored.items()
            },
        }
    st = asdict(s)
    st["task"]["basis_names"] = list(BASIS_NAMES)
    st["robots"] = calibration
    st["alpha"] = s.resolved("alpha")
    st["maccepa_calibration"] = s.resolved("maccepa_calibration")
    st["mwal"] = {
        "alpha": s.resolved("alpha"),
        "alpha_paper": -300.0,
        "alpha_reason": REGIME_DEFAULTS[s.expert]["alpha_reason"]
        if s.alpha is None
        else "set explicitly",
        "iterations": s.mwal_iterations,
        "beta": pooled.beta,
        "convention": "cost",
        "normalise_values": True,
        "select": "last",
        "value_gap_final": float(pooled.history.value_gap[-1, 0]),
    }
    out["settings"] = st
    return out


def markdown(summary: dict[str, Any], seconds: dict[str, float]) -> str:
    """The study as Markdown (table1.md): Table I beside the paper's numbers, and its checks.

    Parameters
    ----------
    summary : dict
        What :func:`summarise` returns.
    seconds : dict
        Wall time of each stage [s].

    Returns
    -------
    str
    """

    def cell(d: dict[str, Any] | None) -> str:
        return "-" if d is None else f"{d['mean']:.4f} ± {d['sd']:.4f}"

    def pcell(p: tuple[float, float] | None) -> str:
        return "-" if p is None else f"{p[0]:.3f} ± {p[1]:.3f}"

    st = summary["settings"]
    ex = st["robots"]["expert"]
    regime = (
        f"expert regime: {ex['regime']}"
        + (
            f" (g_r = {ex['g_r']:.5f} m fitted to the paper's expert cost {ex['target']})"
            if ex["regime"] == "paper_cost"
            else " (the paper's printed wrist parameters)"
        )
        + f"; MACCEPA calibrated by {st['maccepa_calibration']}"
    )
    lines = [
        "# Table I: average cost (33) of imitated trajectories",
        "",
        f"{st['n_evaluation']} random start states; ours (paper); {regime}.",
        "",
        "| robot | direct | feature | inverse optimal |",
        "|---|---|---|---|",
    ]
    for name in ("edinburgh_sea", "maccepa"):
        b = summary[name]
        row = [ROBOT_LABELS[name]]
        for r in ("direct", "feature", "inverse_optimal"):
            row.append(f"{cell(b.get(r))} ({pcell(PAPER[name].get(r))})")
        lines.append("| " + " | ".join(row) + " |")
    e = summary["expert"]
    lines += [
        "",
        f"Expert during demonstrations: {cell(e)} (paper: {pcell(PAPER['expert'])}).",
        "",
        "Ordering (best to worst): "
        + "; ".join(
            f"{ROBOT_LABELS[n]}: {' < '.join(o['best_to_worst'])}"
            for n, o in summary["ordering"].items()
        ),
        "",
        (
            f"MWAL weights: learned {np.round(summary['weights']['learned'], 5).tolist()}, "
            f"true {summary['weights']['true']}, angle {summary['weights']['angle_deg']:.3f} deg."
        ),
        "",
        (
            f"Mean |q(T) - q*| [deg] and fraction within {summary['settings']['reach_tolerance_deg']}"
            " deg, mean qdot(T) [rad/s]:"
        ),
        "",
        "| robot | direct | feature | inverse optimal |",
        "|---|---|---|---|",
    ]
    for name in ("edinburgh_sea", "maccepa"):
        b = summary[name]
        row = [ROBOT_LABELS[name]] + [
            "-"
            if r not in b
            else (
                f"{b[r]['terminal_error_deg_mean']:.1f}, "
                f"{b[r]['reached_fraction']:.2f}, "
                f"{b[r]['impact_velocity_mean']:.1f}"
            )
            for r in ("direct", "feature", "inverse_optimal")
        ]
        lines.append("| " + " | ".join(row) + " |")
    pd = summary.get("per_demonstration")
    if pd is not None:
        lines += [
            "",
            "Per-demonstration MWAL (one chain per demonstration; evaluation start i uses chain "
            f"i mod J): median angle {pd['angle_deg_median']:.2f} deg; inverse optimal "
            + "; ".join(
                f"{ROBOT_LABELS[n]} {cell(pd[n]['inverse_optimal'])}"
                for n in ("edinburgh_sea", "maccepa")
            )
            + ".",
        ]
    m = summary["settings"]["mwal"]
    checks = []
    for n, o in summary["ordering"].items():
        items = [
            k
            for k in (
                "inverse_optimal_beats_feature",
                "inverse_optimal_beats_direct",
                "inverse_optimal_beats_expert",
                "feature_reaches_target",
            )
            if o.get(k) is not None
        ]
        checks.append(f"{ROBOT_LABELS[n]}: " + ", ".join(f"{k} {o[k]}" for k in items))
    lines += [
        "",
        "Ordering checks: " + "; ".join(checks) + ".",
        "",
        (
            f"MWAL alpha = {m['alpha']:g} (paper {m['alpha_paper']:g}: {m['alpha_reason']}); "
            f"P = {m['iterations']}, final value gap {m['value_gap_final']:.2e}."
        ),
        "",
        (
            "Absolute numbers differ from the paper: with the printed wrist parameters the "
            "expert's converged optimum is about -0.11, not -0.026 (impact velocity about 46 "
            "rad/s; see README and docs/models.md); the ordering is what is compared. "
            "`--expert paper-cost` runs the study with g_r fitted to the paper's expert cost."
            if ex["regime"] == "printed"
            else "The expert's g_r is fitted so that its mean cost over a grid of starts equals the "
            "paper's; the robots' numbers are computed, not fitted."
        ),
        "",
        "Seconds: " + ", ".join(f"{k} {v:.2f}" for k, v in seconds.items()),
        "",
    ]
    return "\n".join(lines)


def write(result: Table1Result, out: Path) -> dict[str, Path]:
    """Write DIR/table1.json, DIR/table1.md, DIR/fig5.png and DIR/fig6.png.

    Parameters
    ----------
    result : Table1Result
        What :func:`run` returns.
    out : Path
        Output folder (created).

    Returns
    -------
    dict
        "json", "md", "fig5", "fig6" -> the paths written.

    Raises
    ------
    OSError
        If the folder or a file cannot be written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    doc = dict(result.summary)
    doc["seconds"] = {k: round(v, 4) for k, v in result.seconds.items()}
    paths = {"json": out / "table1.json", "md": out / "table1.md"}
    paths["json"].write_text(json.dumps(doc, indent=2, sort_keys=True) + "\n")
    paths["md"].write_text(markdown(result.summary, result.seconds))
    ex = result.examples
    q_target = result.summary["settings"]["task"]["q_target"]
    robots = result.summary["settings"]["robots"]
    q0_max = robots["targets"]["q0_max"]
    q0_range = {"expert": (-q0_max, q0_max)}  # the expert wrist's range is symmetric
    for name in ("edinburgh_sea", "maccepa"):
        r = robots[name]["ranges"]
        q0_range[name] = (r["q0_min"][0], r["q0_max"][0])
    cols5 = [("Expert (wrist)", ex["expert"], q0_range["expert"])]
    for key, title in (
        ("edinburgh_sea/direct", "SEA direct"),
        ("edinburgh_sea/feature", "SEA feature"),
        ("edinburgh_sea/inverse_optimal", "SEA inv. opt."),
        ("maccepa/feature", "MACCEPA feature"),
        ("maccepa/inverse_optimal", "MACCEPA inv. opt."),
    ):
        cols5.append((title, ex[key], q0_range[key.split("/")[0]]))
    paths["fig5"] = out / "fig5.png"
    plot_fig5(cols5, q_target, path=paths["fig5"])
    act = ("$u_1$ flexor activation [-]", "$u_2$ extensor activation [-]")
    rad = ("$u_1$ [rad]", "$u_2$ [rad]")

    def box(name: str) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
        return result.plants[name].command_bounds if name in result.plants else None

    cols6 = [
        ("Expert (wrist)", ex["expert"], act, box("expert")),
        ("SEA feature", ex["edinburgh_sea/feature"], rad, box("edinburgh_sea")),
        ("MACCEPA feature", ex["maccepa/feature"], rad, box("maccepa")),
        ("SEA inv. opt.", ex["edinburgh_sea/inverse_optimal"], rad, box("edinburgh_sea")),
        ("MACCEPA inv. opt.", ex["maccepa/inverse_optimal"], rad, box("maccepa")),
    ]
    paths["fig6"] = out / "fig6.png"
    plot_fig6(cols6, path=paths["fig6"])
    return paths


def main(
    out: Path, quick: bool = False, seed: int = 0, progress: bool = True, expert: str = "printed"
) -> Table1Result:
    """Run the study and write its files into ``out`` (:func:`write`).

    Parameters
    ----------
    out : Path
        Output folder (created).
    quick : bool, optional
        The reduced study (:meth:`Table1Settings.quick`).
    seed : int, optional
        Seed of the start states.
    progress : bool, optional
        A progress bar on stderr.
    expert : {'printed', 'paper_cost'}, optional
        The expert regime.

    Returns
    -------
    Table1Result

    Raises
    ------
    ValueError
        If the settings are invalid.
    OSError
        If the folder or a file cannot be written.
    """
    s = (
        Table1Settings.quick(seed, expert=expert)
        if quick
        else Table1Settings(seed=seed, expert=expert)
    )
    res = run(s, progress=progress)
    write(res, out)
    return res
