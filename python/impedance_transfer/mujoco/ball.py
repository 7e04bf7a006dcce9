"""The planar hitting task with a real ball: the hand strikes a ball resting on a table.

The arm's free motion is the library's model (the MJCF bodies and the torque law of
:mod:`.engines`); MuJoCo adds what the model leaves out: a ball on the table, the contact
between the hand and the ball, and the arm's own response to the impact through its links'
inertia and its actuators' compliance. The outcome of a route is then the ball's velocity after
the impact, beside the model's hand speed at the hitting time T (the speed basis of the task's
cost) that the arm study ranks routes by.

Set-up (:class:`BallSettings`): the arm moves in the horizontal plane at the height of the
ball's centre; the hand is a sphere at the hand point of link 2; the ball (a tennis ball by
default: 57 g, 33.5 mm radius, the mid-points of the ITF's rules, a thin shell with I = 2/3 m
r^2) rests on the table with its centre at ``target + (r_hand + r_ball) n``, n the hitting
direction, so that a hand reaching the target at T touches the ball there, moving along n.
The commands are held over the task's steps and MuJoCo integrates at a finer step
(``physics_dt``, RK4) so that the contact is resolved; after T the last command is
held for ``after`` seconds. The contact is MuJoCo's soft contact with time constant
``contact_timeconst`` and damping ratio ``contact_dampratio`` (0.09: a coefficient of
restitution of about 0.75 for a linear spring-damper, exp(-zeta pi / sqrt(1 - zeta^2)), that of
a tennis ball on a hard surface). The exit velocity is the ball's planar velocity when the
hand-ball contact first ends (a miss: zero).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _checks
from ..plants import Integrator, Plant
from .engines import MujocoPlant
from .mjcf import _f, model_xml

__all__ = ["BallHit", "BallHitting", "BallSettings", "hit_ball"]


@dataclass(frozen=True)
class BallSettings:
    """The ball, the hand and the contact (module docstring).

    Parameters
    ----------
    ball_mass, ball_radius : float
        [kg], [m].
    hand_radius : float
        Radius of the hand sphere [m].
    physics_dt : float
        MuJoCo's step [s]; the task's step must be a whole number of them. The default
        resolves the contact (about 1.5 ms) in a dozen steps: the ball's exit speed changes
        by 0.3 % from 1.25e-4 s to 5e-5 s.
    model_substeps : int
        RK4 substeps per task step of the model's rollout that gives the model's hand speed (10,
        as the arm study's scoring: the qbmove arm's exponential springs are too stiff for RK4
        at the task's step).
    after : float
        Time the last command is held after T [s], for the impact to finish.
    contact_timeconst, contact_dampratio : float
        MuJoCo's ``solref`` of the hand-ball contact.
    friction : float
        Sliding friction of the ball on the table and on the hand.
    """

    ball_mass: float = 0.057
    ball_radius: float = 0.0335
    hand_radius: float = 0.03
    physics_dt: float = 1.25e-4
    model_substeps: int = 10
    after: float = 0.2
    contact_timeconst: float = 0.005
    contact_dampratio: float = 0.09
    friction: float = 0.5

    def __post_init__(self) -> None:
        _checks.field_types(self)
        for name in (
            "physics_dt",
            "ball_mass",
            "ball_radius",
            "hand_radius",
            "after",
            "contact_timeconst",
            "contact_dampratio",
            "friction",
        ):
            _checks.real(name, getattr(self, name), lo=0.0, lo_open=True)
        _checks.integer("model_substeps", self.model_substeps, lo=1, hi=1000)

    def substeps(self, dt: float) -> int:
        """MuJoCo steps per task step of ``dt`` [s]."""
        n = dt / self.physics_dt
        if not (round(n) >= 1 and abs(n - round(n)) < 1e-6 * n):
            raise ValueError(
                f"the task's step {dt!r} s must be a whole number of physics_dt = "
                f"{self.physics_dt!r} s"
            )
        return int(round(n))


@dataclass(frozen=True)
class BallHit:
    """One route's strike.

    Attributes
    ----------
    ball_speed : float
        The ball's planar speed after the impact [m/s] (0 for a miss).
    ball_velocity : numpy.ndarray
        Its planar velocity (2,) [m/s].
    ball_speed_along : float
        Its velocity along the hitting direction [m/s].
    hand_speed_model : float
        The model's hand velocity along the hitting direction at T (the library's RK4 with
        ``model_substeps`` per task step, no ball) [m/s]: what the task's speed basis rewards
        (NaN where that rollout diverges).
    hand_miss_model : float
        The model's distance of the hand from the target at T [m] (NaN likewise).
    hit : bool
        Whether the hand touched the ball.
    contact_time : float
        Time of the first hand-ball contact [s] (NaN for a miss).
    contact_duration : float
        Length of the first contact [s] (NaN for a miss).
    hand_speed_at_contact : float
        MuJoCo's hand speed at the first contact [m/s] (NaN for a miss).
    """

    ball_speed: float
    ball_velocity: NDArray[np.float64]
    ball_speed_along: float
    hand_speed_model: float
    hand_miss_model: float
    hit: bool
    contact_time: float
    contact_duration: float
    hand_speed_at_contact: float


@dataclass(frozen=True)
class BallHitting:
    """Every route's strike and the routes ranked two ways.

    Attributes
    ----------
    hits : dict of str to BallHit
        Per route.
    order_by_ball : list of str
        Routes by ball exit speed, fastest first.
    order_by_hand : list of str
        Routes by the model's hand speed along the direction at T, fastest first.
    kendall_tau : float
        Rank correlation of the two orderings (1: the same order; NaN for fewer than 2 routes).
    settings : BallSettings
        The ball set-up used.
    """

    hits: dict[str, BallHit]
    order_by_ball: list[str]
    order_by_hand: list[str]
    kendall_tau: float
    settings: BallSettings = field(default_factory=BallSettings)

    @property
    def same_order(self) -> bool:
        """Whether ball speed and model hand speed rank the routes identically."""
        return self.order_by_ball == self.order_by_hand


def _kendall_tau(a: list[float], b: list[float]) -> float:
    n = len(a)
    if n < 2:
        return float("nan")
    s = 0.0
    for i in range(n):
        for j in range(i + 1, n):
            s += np.sign(a[i] - a[j]) * np.sign(b[i] - b[j])
    return float(s / (n * (n - 1) / 2))


def _scene(plant: Plant, task: Any, st: BallSettings, dt: float, servo: bool) -> str:
    n = np.array(
        [math.cos(math.radians(task.direction_deg)), math.sin(math.radians(task.direction_deg))]
    )
    centre = np.asarray(task.target, dtype=float) + (st.hand_radius + st.ball_radius) * n
    rb, m = st.ball_radius, st.ball_mass
    i_shell = 2.0 / 3.0 * m * rb * rb
    solref = f"{_f(st.contact_timeconst)} {_f(st.contact_dampratio)}"
    # contype/conaffinity: hand 1/1, ball 3/3, table 2/2: the hand touches the ball only.
    table = (
        f'<geom name="table" type="plane" size="2 2 0.01" pos="0 0 {_f(-rb)}" contype="2" '
        f'conaffinity="2" friction="{_f(st.friction)} 0.005 0.0001" rgba="0.6 0.6 0.6 1"/>'
    )
    ball = (
        f'<body name="ball" pos="{_f(centre[0])} {_f(centre[1])} 0"><freejoint name="ball"/>'
        f'<inertial pos="0 0 0" mass="{_f(m)}" diaginertia="{_f(i_shell)} {_f(i_shell)} {_f(i_shell)}"/>'
        f'<geom name="ball" type="sphere" size="{_f(rb)}" contype="3" conaffinity="3" '
        f'friction="{_f(st.friction)} 0.005 0.0001" solref="{solref}" rgba="0.8 0.9 0.2 1"/>'
        "</body>"
    )
    length = plant.params["L2"]
    hand = (
        f'<geom name="hand" type="sphere" size="{_f(st.hand_radius)}" pos="{_f(length)} 0 0" '
        f'contype="1" conaffinity="1" mass="0" solref="{solref}" rgba="0.9 0.4 0.4 1"/>'
    )
    return model_xml(
        plant, dt, servo=servo, extra_worldbody=table + ball, gravity=9.81, hand_geom=hand
    )


def _strike(
    plant: Plant,
    U: NDArray[np.float64],
    x0: NDArray[np.float64],
    task: Any,
    st: BallSettings,
    servo: bool,
) -> tuple[NDArray[np.float64], bool, float, float, float]:
    sub = st.substeps(float(task.dt))
    h = float(task.dt) / sub
    sim = MujocoPlant(plant, h, servo=servo, xml=_scene(plant, task, st, h, servo))
    mj, m, d = sim.mj, sim.model, sim.data
    hand_g = mj.mj_name2id(m, mj.mjtObj.mjOBJ_GEOM, "hand")
    ball_g = mj.mj_name2id(m, mj.mjtObj.mjOBJ_GEOM, "ball")
    ball_j = mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, "ball")
    vadr = int(m.jnt_dofadr[ball_j])
    sim.set_state(x0)
    if any({int(c.geom1), int(c.geom2)} == {hand_g, ball_g} for c in d.contact[: d.ncon]):
        raise ValueError("the hand touches the ball at the start: move the start or the target")
    site = mj.mj_name2id(m, mj.mjtObj.mjOBJ_SITE, "hand")
    jacp = np.zeros((3, m.nv))
    started = ended = -1.0
    hand_speed = float("nan")
    steps = U.shape[0] * sub + int(round(st.after / h))
    with sim.attached() as errors:
        for k in range(steps):
            u = U[min(k // sub, U.shape[0] - 1)]
            sim.step(u, errors)
            if sim.diverged():
                raise RuntimeError(f"MuJoCo diverged at t = {d.time:.4f} s (unstable simulation)")
            touching = any(
                {int(c.geom1), int(c.geom2)} == {hand_g, ball_g} for c in d.contact[: d.ncon]
            )
            if touching and started < 0:
                started = float(d.time)
                mj.mj_jacSite(m, d, jacp, None, site)
                hand_speed = float(np.linalg.norm(jacp[:2, : plant.P] @ d.qvel[: plant.P]))
            elif started >= 0 and not touching:
                ended = float(d.time)
                break
    if started < 0:
        return np.zeros(2), False, float("nan"), float("nan"), float("nan")
    duration = (ended if ended >= 0 else float(d.time)) - started
    return np.array(d.qvel[vadr : vadr + 2], dtype=float), True, started, duration, hand_speed


def hit_ball(
    robot: Plant,
    routes: dict[str, ArrayLike],
    x0: ArrayLike,
    task: Any,
    settings: BallSettings | None = None,
    *,
    servo: bool = False,
) -> BallHitting:
    """Strike the ball with every route's commands; rank the routes by ball and by hand speed.

    Parameters
    ----------
    robot : Plant
        A two-link arm (``has_hand``).
    routes : dict of str to array_like
        Route name -> commands, shape ``(T, S)`` with T = ``task.steps``.
    x0 : array_like
        The arm's start (q, qdot[, theta, thetadot]), at rest away from the ball.
    task : HittingTask2D
        The planar hitting task (``impedance_transfer.studies.arm.tasks``): its ``target``,
        ``direction_deg``, ``dt`` and ``steps``.
    settings : BallSettings, optional
        The ball set-up.
    servo : bool, optional
        Apply the commands through the servo-lag model.

    Returns
    -------
    BallHitting

    Raises
    ------
    ValueError
        If the robot has no hand, a route's commands are misshapen, non-finite or outside the
        box, or the hand touches the ball at the start.
    MujocoMissing
        Without the mujoco package.
    """
    if not isinstance(robot, Plant) or not robot.has_hand:
        raise ValueError(f"robot must be a two-link arm plant (has_hand), got {robot!r}")
    st = BallSettings() if settings is None else settings
    if not routes:
        raise ValueError("routes must name at least one route")
    T = int(task.steps)
    nx = 2 * robot.P + (2 * robot.S if servo else 0)
    x = np.asarray(x0, dtype=float)
    if x.shape != (nx,) or not np.all(np.isfinite(x)):
        raise ValueError(f"x0 must be {nx} finite values, got {x.tolist()}")
    n = np.array(
        [math.cos(math.radians(task.direction_deg)), math.sin(math.radians(task.direction_deg))]
    )
    dyn = robot.dynamics(servo=servo)
    hits: dict[str, BallHit] = {}
    for name, commands in routes.items():
        U = np.asarray(commands, dtype=float)
        if U.shape != (T, robot.S):
            raise ValueError(f"routes[{name!r}] must have shape ({T}, {robot.S}), got {U.shape}")
        robot.check_commands(U, f"routes[{name!r}]")
        k = st.model_substeps
        X = np.asarray(
            dyn.rollout(x, np.repeat(U, k, axis=0), float(task.dt) / k, Integrator.rk4),
            dtype=float,
        )
        if np.all(np.isfinite(X)):
            v_hand = float(np.asarray(dyn.hand_velocity(X[-1]), dtype=float) @ n)
            miss = float(np.linalg.norm(np.asarray(dyn.hand_position(X[-1])) - task.target))
        else:  # the model's rollout diverged at the task's step
            v_hand = miss = float("nan")
        vel, hit, t_c, dur, v_c = _strike(robot, U, x, task, st, servo)
        hits[name] = BallHit(
            ball_speed=float(np.linalg.norm(vel)),
            ball_velocity=vel,
            ball_speed_along=float(vel @ n),
            hand_speed_model=v_hand,
            hand_miss_model=miss,
            hit=hit,
            contact_time=t_c,
            contact_duration=dur,
            hand_speed_at_contact=v_c,
        )
    names = list(hits)

    def fastest_first(speed: float) -> tuple[bool, float]:
        return (math.isnan(speed), -speed)  # NaN (a diverged model) last

    by_ball = sorted(names, key=lambda r: fastest_first(hits[r].ball_speed))
    by_hand = sorted(names, key=lambda r: fastest_first(hits[r].hand_speed_model))
    tau = _kendall_tau(
        [hits[r].ball_speed for r in names], [hits[r].hand_speed_model for r in names]
    )
    return BallHitting(hits, by_ball, by_hand, tau, st)
