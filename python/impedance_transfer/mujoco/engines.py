"""Execute a command sequence on a plant in MuJoCo or with the library's integrator.

``execute(plant, commands, x0, dt, engine="mujoco")`` builds the plant's MJCF model
(:mod:`.mjcf`) and steps it with MuJoCo's RK4 at ``dt``. At every evaluation of the equations
of motion (each RK4 stage) a passive-force callback applies the plant's own torque law
tau(q, qdot, theta or u) at MuJoCo's current joint state, plus the off-diagonal joint damping
and the hand force field where there are any; with servo lag a user actuator-dynamics callback
gives thetaddot = alpha^2 (u - theta) - 2 alpha thetadot. So both engines integrate the same
differential equation by the same method, and they differ only in how the rigid-body terms are
computed: MuJoCo's recursive algorithms on the MJCF bodies against the library's closed-form
M(q) and C(q, qdot) (links.hpp). docs/mujoco.md gives the deviations.

``engine="library"`` is the library's rollout (``Plant.dynamics(...).rollout``, RK4).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _checks
from ..pipeline.trajectory import Trajectory
from ..plants import Integrator, Plant
from .mjcf import body_spec, model_xml

__all__ = ["ENGINES", "MujocoMissing", "execute", "require_mujoco"]

ENGINES = ("mujoco", "library")


class MujocoMissing(ImportError):
    """The optional ``mujoco`` package is not installed (``pip install "impedance-transfer[mujoco]"``)."""


def require_mujoco() -> Any:
    """Import and return the ``mujoco`` module, or raise :class:`MujocoMissing`."""
    try:
        import mujoco
    except ImportError as exc:
        raise MujocoMissing(
            'MuJoCo execution needs the mujoco package: pip install "impedance-transfer[mujoco]"'
        ) from exc
    return mujoco


@contextmanager
def _callbacks(mj: Any, passive: Any, act_dyn: Any) -> Iterator[list[BaseException]]:
    """Install MuJoCo's global callbacks for one execution; errors raised inside them are
    collected (an exception cannot cross MuJoCo's C stack) and the callbacks removed after."""
    errors: list[BaseException] = []

    def guard(fn: Any) -> Any:
        def wrapped(*args: Any) -> Any:
            if errors:
                return 0.0
            try:
                return fn(*args)
            except BaseException as exc:  # re-raised by the caller after the step
                errors.append(exc)
                return 0.0

        return wrapped

    mj.set_mjcb_passive(guard(passive))
    if act_dyn is not None:
        mj.set_mjcb_act_dyn(guard(act_dyn))
    try:
        yield errors
    finally:
        mj.set_mjcb_passive(None)
        mj.set_mjcb_act_dyn(None)


class MujocoPlant:
    """A plant's MJCF model with its torque law attached (one execution at a time).

    Parameters
    ----------
    plant : Plant
        The plant.
    dt : float
        The physics step [s].
    servo : bool
        Whether the commands reach the actuators through the servo-lag model.
    servo_alpha : float
        Servo bandwidth [1/s].
    force_field : HandForceField, optional
        A hand force field (arms only).
    xml : str, optional
        A model to use instead of ``model_xml(plant, dt, servo=servo)`` (the contact task adds
        a table and a ball); its first bodies must be the plant's.
    """

    def __init__(
        self,
        plant: Plant,
        dt: float,
        *,
        servo: bool = False,
        servo_alpha: float = 25.0,
        force_field: Any = None,
        xml: str | None = None,
    ) -> None:
        self.mj = require_mujoco()
        self.plant = plant
        self.servo = servo
        self.alpha = _checks.real("servo_alpha [1/s]", servo_alpha, lo=0.0, lo_open=True)
        self.P, self.S = plant.P, plant.S
        self.nx = 2 * self.P + (2 * self.S if servo else 0)
        self.model = self.mj.MjModel.from_xml_string(
            xml if xml is not None else model_xml(plant, dt, servo=servo)
        )
        self.data = self.mj.MjData(self.model)
        spec = body_spec(plant)
        self._b_off = spec.damping_off_diagonal
        self._has_b_off = bool(np.any(self._b_off != 0))
        self._torque = plant.core.torque  # the library's torque law, no box check
        self._u = np.zeros(self.S)
        self._field = force_field
        if force_field is not None:
            self._site = self.mj.mj_name2id(self.model, self.mj.mjtObj.mjOBJ_SITE, "hand")
            self._jacp = np.zeros((3, self.model.nv))
            self._kf = np.asarray(force_field.stiffness, dtype=float)
            self._bf = np.asarray(force_field.damping, dtype=float)
            self._of = np.asarray(force_field.origin, dtype=float)

    # -- state ------------------------------------------------------------------------------
    def set_state(self, x0: NDArray[np.float64]) -> None:
        """Reset MuJoCo's data to the library state x = (q, qdot[, theta, thetadot])."""
        d, P, S = self.data, self.P, self.S
        self.mj.mj_resetData(self.model, d)
        d.qpos[:P] = x0[:P]
        d.qvel[:P] = x0[P : 2 * P]
        if self.servo:
            d.act[0::2] = x0[2 * P : 2 * P + S]
            d.act[1::2] = x0[2 * P + S :]
        self.mj.mj_forward(self.model, d)

    def state(self) -> NDArray[np.float64]:
        """The library state x of MuJoCo's data."""
        d, P = self.data, self.P
        parts = [d.qpos[:P], d.qvel[:P]]
        if self.servo:
            parts += [d.act[0::2], d.act[1::2]]
        return np.concatenate(parts)

    # -- the callbacks ----------------------------------------------------------------------
    def _passive(self, m: Any, d: Any) -> None:
        P = self.P
        q, qdot = d.qpos[:P], d.qvel[:P]
        motor = d.act[0::2] if self.servo else self._u
        if not (
            np.all(np.isfinite(q)) and np.all(np.isfinite(qdot)) and np.all(np.isfinite(motor))
        ):
            return  # diverged: MuJoCo flags the state and execute() stops
        tau = np.atleast_1d(np.asarray(self._torque(q, qdot, motor), dtype=float))
        if self._has_b_off:
            tau = tau - self._b_off @ qdot
        if self._field is not None:
            self.mj.mj_jacSite(m, d, self._jacp, None, self._site)
            J = self._jacp[:2, :P]
            x = d.site_xpos[self._site, :2]
            F = self._kf @ (x - self._of) + self._bf @ (J @ qdot)
            tau = tau + J.T @ F
        d.qfrc_passive[:P] += tau

    def _act_dyn(self, m: Any, d: Any, i: int) -> float:
        # actuator 2k holds theta_k, 2k + 1 holds thetadot_k (its control is u_k)
        if i % 2 == 0:
            return float(d.act[i + 1])
        a = self.alpha
        return float(a * a * (d.ctrl[i] - d.act[i - 1]) - 2.0 * a * d.act[i])

    # -- stepping ---------------------------------------------------------------------------
    @contextmanager
    def attached(self) -> Iterator[list[BaseException]]:
        """The torque law installed as MuJoCo's callbacks for the duration of the block."""
        with _callbacks(self.mj, self._passive, self._act_dyn if self.servo else None) as errs:
            yield errs

    def step(self, u: NDArray[np.float64], errors: list[BaseException]) -> None:
        """One physics step under command ``u`` (inside :meth:`attached`)."""
        self._u = u
        if self.servo:
            self.data.ctrl[1::2] = u
        self.mj.mj_step(self.model, self.data)
        if errors:
            raise errors[0]

    def diverged(self) -> bool:
        """Whether MuJoCo flagged an unstable or non-finite acceleration (and reset its data)."""
        w = self.data.warning
        bad = (self.mj.mjtWarning.mjWARN_BADQACC, self.mj.mjtWarning.mjWARN_BADQVEL)
        return any(int(w[int(k)].number) > 0 for k in bad)


def _check(
    plant: Plant, commands: ArrayLike, x0: ArrayLike, dt: float, servo: bool, force_field: Any
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    if not isinstance(plant, Plant):
        raise TypeError(f"plant must be an impedance_transfer Plant, got {type(plant).__name__}")
    if (
        isinstance(dt, bool)
        or not isinstance(dt, (int, float))
        or not (math.isfinite(dt) and 0 < dt <= 10)
    ):
        raise ValueError(f"dt must be a number in (0, 10] s, got {dt!r}")
    U = np.asarray(commands, dtype=float)
    if U.ndim != 2 or U.shape[1] != plant.S or U.shape[0] < 1:
        raise ValueError(f"commands must have shape (T >= 1, {plant.S}), got {U.shape}")
    plant.check_commands(U, "commands")
    if servo and not plant.has_servo:
        raise ValueError(f"{type(plant).__name__} has no servo-lag model (servo=True)")
    nx = 2 * plant.P + (2 * plant.S if servo else 0)
    x = np.asarray(x0, dtype=float)
    if x.shape != (nx,):
        raise ValueError(
            f"x0 must have shape ({nx},) (q, qdot{', theta, thetadot' if servo else ''}), "
            f"got {x.shape}"
        )
    if not np.all(np.isfinite(x)):
        raise ValueError(f"x0 must be finite, got {x.tolist()}")
    if force_field is not None and not plant.has_hand:
        raise ValueError(f"{type(plant).__name__} has no hand: force_field needs an arm")
    return U, x, float(dt)


def execute(
    plant: Plant,
    commands: ArrayLike,
    x0: ArrayLike,
    dt: float,
    engine: str = "mujoco",
    force_field: Any = None,
    *,
    servo: bool = False,
    servo_alpha: float = 25.0,
) -> Trajectory:
    """Execute ``commands`` (each held over one step) on ``plant`` from ``x0``.

    Parameters
    ----------
    plant : Plant
        Any registered plant.
    commands : array_like
        Commands, shape ``(T, S)``, inside the plant's command box.
    x0 : array_like
        Initial state: ``(q, qdot)``, shape ``(2 P,)``, or with ``servo`` ``(q, qdot, theta,
        thetadot)``, shape ``(2 P + 2 S,)``.
    dt : float
        The step [s], in (0, 10].
    engine : {"mujoco", "library"}, optional
        MuJoCo (RK4 on the MJCF model, the torque law applied at every stage) or the
        library's RK4 rollout.
    force_field : HandForceField, optional
        A hand force field (arms only, e.g. :func:`impedance_transfer.arm.divergent_field`).
    servo : bool, optional
        Apply the commands through the servo-lag model (plants with ``has_servo``).
    servo_alpha : float, optional
        Servo bandwidth alpha [1/s].

    Returns
    -------
    Trajectory
        ``route`` = the engine's name, states ``(T + 1, NX)`` (rows after a divergence NaN,
        ``ok`` False), the commands, ``dt``; ``info`` has ``engine``, ``servo`` and, for
        MuJoCo, its version.

    Raises
    ------
    ValueError
        On a bad shape, a non-finite value, a command outside the box, a bad ``dt`` or
        engine, ``servo`` for a plant without it, or a force field for a plant without a hand.
    MujocoMissing
        For ``engine="mujoco"`` without the mujoco package.
    """
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    U, x, h = _check(plant, commands, x0, dt, servo, force_field)
    info: dict[str, Any] = {"engine": engine, "servo": servo, "servo_alpha": servo_alpha}
    if engine == "library":
        dyn = plant.dynamics(servo=servo, servo_alpha=servo_alpha, force_field=force_field)
        X = np.asarray(dyn.rollout(x, U, h, Integrator.rk4), dtype=float)
        bad = ~np.all(np.isfinite(X), axis=1)
        if bad.any():
            X[int(np.argmax(bad)) :] = np.nan
        return Trajectory(engine, plant.name, X, U, h, ok=not bad.any(), info=info)
    sim = MujocoPlant(plant, h, servo=servo, servo_alpha=servo_alpha, force_field=force_field)
    info["mujoco_version"] = sim.mj.__version__
    X = np.full((U.shape[0] + 1, sim.nx), np.nan)
    X[0] = x
    sim.set_state(x)
    ok = True
    with sim.attached() as errors:
        for t in range(U.shape[0]):
            sim.step(U[t], errors)
            X[t + 1] = sim.state()
            if sim.diverged() or not np.all(np.isfinite(X[t + 1])):
                X[t + 1 :] = np.nan
                ok = False
                info["diverged_at_step"] = t
                break
    return Trajectory(engine, plant.name, X, U, h, ok=ok, info=info)
