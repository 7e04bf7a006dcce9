"""The two arm tasks of the arm study (docs/arm.md, docs/studies/arm.md), with their defaults.

- :class:`HittingTask2D`: hitting in the plane. From rest near ``start``, reach ``target`` at
  T with the largest hand speed along ``direction_deg``, with effort
  (``impedance_transfer.arm.planar_hitting_cost``).
- :class:`FieldReachingTask`: a forward reach from ``start`` to ``target`` through the
  divergent field of Burdet et al. (2001), ``F = beta n n' (x - start)`` across the line,
  arriving at rest near the straight line, with effort
  (``impedance_transfer.arm.field_reaching_cost`` and ``divergent_field``). Success of a
  noisy rollout: the hand ends within ``success_radius`` of the target and never strays more
  than ``lateral_limit`` from the line.

Field strength. Burdet et al. used 400 N/m on human subjects whose endpoint stiffness is a few
hundred N/m. The model arm (Katayama and Kawato's muscles) is about five times less stiff:
along this reach its lateral endpoint stiffness is 19-43 N/m relaxed and 57-129 N/m at full
co-contraction, so a field of 200-400 N/m exceeds anything it can co-contract against. The
default beta = 50 N/m keeps the experiment's logic for this arm: the relaxed arm is unstable
across the line (over most of the reach), the co-contracted arm is stable (a test checks both).

Noise. The executed command is ``u + m (u - lower) eps``, eps ~ N(0, I): signal-dependent in
the command normalised by its box (for the human's activations and the motor commands with
lower bound 0 this is Li and Todorov's ``m u``). ILQG gets the same model through
``ilqg.Noise(additive=-m lower, multiplicative=m)`` (exact, since every lower bound is <= 0).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ... import _checks, arm, ilqg
from ...pipeline.task import Task
from ...pipeline.task import command_noise as command_noise
from ...plants import Plant
from ..bounds import size

__all__ = ["SUBSTEPS", "FieldReachingTask", "HittingTask2D", "command_noise", "start_states"]

#: RK4 substeps per task step when a trajectory is simulated for scoring. The qbmove arm's
#: exponential springs reach joint stiffnesses of thousands of N m/rad at large deflections
#: (K = 2 a k cosh(a d) cosh(a (q - r))), where RK4 at the task's dt = 10-20 ms diverges;
#: 1-2 ms resolves them. Commands stay held over each task step.
SUBSTEPS = 10
#: Upper bound of ``start_states(n)`` (one inverse kinematics each), as the pipeline tasks'.
MAX_START_STATES = 10**6


def _check_point(p: tuple[float, float], name: str) -> None:
    if len(p) != 2 or not all(math.isfinite(v) for v in p):
        raise ValueError(f"{name} must be a finite hand position (x, y) [m], got {p!r}")


def _check_common(t: Any) -> None:
    _check_point(t.start, "start")
    _check_point(t.target, "target")
    if not (math.isfinite(t.dt) and t.dt > 0):
        raise ValueError(f"dt must be a positive time step [s], got {t.dt!r}")
    n = t.horizon / t.dt
    if not (math.isfinite(n) and round(n) >= 1 and abs(n - round(n)) < 1e-9 * max(1.0, n)):
        raise ValueError(
            f"horizon = {t.horizon!r} s must be a whole number of steps dt = {t.dt!r} s"
        )
    if not (math.isfinite(t.noise) and t.noise >= 0):
        raise ValueError(f"noise must be finite and >= 0, got {t.noise!r}")
    if not (math.isfinite(t.start_spread) and t.start_spread >= 0):
        raise ValueError(f"start_spread must be finite and >= 0 [m], got {t.start_spread!r}")


@dataclass(frozen=True)
class HittingTask2D(Task):
    """Hitting in the plane.

    Parameters
    ----------
    start : tuple of float
        Nominal hand start [m] (shoulder at the origin); starts are drawn around it.
    start_spread : float
        Half-width of the square the starts are drawn from [m].
    target : tuple of float
        Target point x* [m].
    direction_deg : float
        Direction of the hit [deg] from the x axis (90: forward, away from the body).
    horizon, dt : float
        T and the time step [s].
    weights : tuple of float
        (position, speed, effort) weights of ``planar_hitting_cost``; the position weight acts
        on both coordinates, so the cost has 4 bases.
    noise : float
        m, the signal-dependent noise level (see the module docstring).
    """

    start: tuple[float, float] = (0.15, 0.35)
    start_spread: float = 0.02
    target: tuple[float, float] = (0.0, 0.50)
    direction_deg: float = 90.0
    horizon: float = 0.3
    dt: float = 0.01
    weights: tuple[float, float, float] = (100.0, 1.0, 1e-3)
    noise: float = 0.2
    name = "hitting"

    substeps = SUBSTEPS

    def start_states(self, plant: Plant, rng: np.random.Generator, n: int) -> NDArray[np.float64]:
        """Starts at rest, hands uniform in the square of half-width ``start_spread``
        (:func:`start_states`)."""
        return start_states(plant, self, rng, n)[0]

    def __post_init__(self) -> None:
        _checks.field_types(self)
        _check_common(self)
        if len(self.weights) != 3 or not all(math.isfinite(w) and w > 0 for w in self.weights):
            raise ValueError(f"weights must be 3 positive values, got {self.weights!r}")
        if not math.isfinite(self.direction_deg):
            raise ValueError(f"direction_deg must be finite, got {self.direction_deg!r}")

    @property
    def steps(self) -> int:
        """N = T / dt."""
        return round(self.horizon / self.dt)

    def cost(self) -> ilqg.Cost:
        """The task's cost (4 bases: x error, y error, -speed, effort)."""
        return arm.planar_hitting_cost(self.target, math.radians(self.direction_deg), self.weights)

    def force_field(self) -> Any:
        """No force field (None)."""
        return None

    def as_dict(self) -> dict[str, Any]:
        """The settings as a JSON-ready dict, with the basis names and true weights."""
        d = asdict(self)
        c = self.cost()
        d.update(name=self.name, basis_names=c.names, true_weights=c.weights.tolist())
        return d


@dataclass(frozen=True)
class FieldReachingTask(Task):
    """Reaching through a divergent force field.

    Parameters
    ----------
    start, target : tuple of float
        Reach endpoints [m]; the reach runs along y (forward), the field pushes along x.
    start_spread : float
        Half-width of the square the starts are drawn from [m].
    beta : float
        Field strength [N/m] (see the module docstring for the default).
    horizon, dt : float
        T and the time step [s].
    weights : tuple of float
        (terminal position, terminal velocity, lateral deviation, effort) weights of
        ``field_reaching_cost`` (6 bases).
    noise : float
        m, the signal-dependent noise level.
    rollouts : int
        Noisy rollouts per start state for the success rate.
    success_radius, lateral_limit : float
        Success: ``norm(x_h(T) - target) < success_radius`` and
        ``max_t abs(lateral) < lateral_limit`` [m].
    """

    start: tuple[float, float] = (0.0, 0.30)
    target: tuple[float, float] = (0.0, 0.45)
    start_spread: float = 0.005
    beta: float = 50.0
    horizon: float = 0.5
    dt: float = 0.02
    weights: tuple[float, float, float, float] = (1000.0, 1.0, 200.0, 1e-3)
    noise: float = 0.2
    rollouts: int = 100
    success_radius: float = 0.02
    lateral_limit: float = 0.03
    name = "field"

    substeps = SUBSTEPS

    def start_states(self, plant: Plant, rng: np.random.Generator, n: int) -> NDArray[np.float64]:
        """Starts at rest, hands uniform in the square of half-width ``start_spread``
        (:func:`start_states`)."""
        return start_states(plant, self, rng, n)[0]

    def __post_init__(self) -> None:
        _checks.field_types(self)
        _check_common(self)
        if not (math.isfinite(self.beta) and self.beta >= 0):
            raise ValueError(f"beta must be finite and >= 0 [N/m], got {self.beta!r}")
        if len(self.weights) != 4 or not all(math.isfinite(w) and w > 0 for w in self.weights):
            raise ValueError(f"weights must be 4 positive values, got {self.weights!r}")
        size("rollouts", self.rollouts)  # studies.bounds.SIZE_BOUNDS
        for name in ("success_radius", "lateral_limit"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be positive [m], got {v!r}")
        if abs(self.target[0] - self.start[0]) > 1e-12:
            raise ValueError("the reach must run along y (start and target share x)")

    @property
    def steps(self) -> int:
        """N = T / dt."""
        return round(self.horizon / self.dt)

    def cost(self) -> ilqg.Cost:
        """The task's cost (6 bases)."""
        return arm.field_reaching_cost(self.start, self.target, self.weights)

    def force_field(self) -> Any:
        """The divergent field ``arm.divergent_field(beta, start, target)``."""
        return arm.divergent_field(self.beta, self.start, self.target)

    def lateral(self, hand: NDArray[np.float64]) -> NDArray[np.float64]:
        """Signed lateral deviation from the line [m] of hand positions (..., 2)."""
        return np.asarray(hand)[..., 0] - self.start[0]

    def success(self, plant: Plant, states: NDArray[np.float64]) -> bool | None:
        """The hand ends within ``success_radius`` of the target and never strays more than
        ``lateral_limit`` from the line."""
        if not np.all(np.isfinite(states)):
            return False
        hand = np.asarray(plant.dynamics().hand_position(states))
        end = float(np.linalg.norm(hand[-1] - np.asarray(self.target)))
        return end < self.success_radius and float(np.max(np.abs(self.lateral(hand)))) < (
            self.lateral_limit
        )

    def as_dict(self) -> dict[str, Any]:
        """The settings as a JSON-ready dict, with the basis names and true weights."""
        d = asdict(self)
        c = self.cost()
        d.update(name=self.name, basis_names=c.names, true_weights=c.weights.tolist())
        return d


def start_states(
    plant: Plant, task: HittingTask2D | FieldReachingTask, rng: np.random.Generator, n: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Start states at rest, hands uniform in the square of half-width ``start_spread``.

    Parameters
    ----------
    plant : Plant
        An arm (inverse kinematics, elbow flexed).
    task : HittingTask2D or FieldReachingTask
        The task.
    rng : numpy.random.Generator
        The random generator.
    n : int
        Number of starts.

    Returns
    -------
    X0 : numpy.ndarray
        (q, qdot = 0), shape ``(n, 4)``.
    hands : numpy.ndarray
        The hand starts [m], shape ``(n, 2)``.
    """
    n = _checks.integer("n (start states)", n, lo=0, hi=MAX_START_STATES)
    hands = np.asarray(task.start) + rng.uniform(-1, 1, (n, 2)) * task.start_spread
    X0 = np.array([np.r_[arm.inverse_kinematics(plant, h), 0.0, 0.0] for h in hands])
    return X0, hands
