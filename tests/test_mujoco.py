"""Execution in MuJoCo (impedance_transfer.mujoco): the MJCF bodies against the library's
rigid-body model, MuJoCo against the library's integrator on every registered plant, and the
ball-hitting contact task. The tests that run MuJoCo skip where the mujoco package is missing."""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from impedance_transfer import arm, ilqg
from impedance_transfer.mujoco import MujocoMissing, body_spec, execute, model_xml, require_mujoco
from impedance_transfer.mujoco.compare import STUDY_HORIZONS, deviation_table, probe_commands
from impedance_transfer.plants import REGISTRY, CoupledVsaArm, HumanWrist, IdealVSA2, Maccepa

try:
    import mujoco
except ImportError:
    mujoco = None

needs_mujoco = pytest.mark.skipif(
    mujoco is None, reason='mujoco is not installed (pip install "impedance-transfer[mujoco]")'
)
ARMS = sorted(n for n, c in REGISTRY.items() if c.has_hand)
TOLERANCE = 1e-4  # rad: the agreement asked of the two engines


# -- MJCF, no MuJoCo needed -------------------------------------------------------------------
@pytest.mark.parametrize("name", ARMS)
def test_arm_body_is_the_library_arm(name: str) -> None:
    plant = REGISTRY[name]()
    spec = body_spec(plant)
    p = plant.params
    assert spec.kind == "two_link_arm"
    for i, link in enumerate(spec.links, start=1):
        assert link == {
            "length": p[f"L{i}"],
            "com": p[f"Lg{i}"],
            "mass": p[f"m{i}"],
            "inertia": p[f"I{i}"],
        }
    np.testing.assert_array_equal(spec.damping, plant.damping)


def test_one_joint_body_and_a_coupled_inertia() -> None:
    spec = body_spec(Maccepa(inertia=0.01, damping=0.2))
    assert spec.kind == "joints" and spec.links[0]["inertia"] == 0.01 and spec.links[0]["com"] == 0
    assert spec.damping.tolist() == [[0.2]]
    with pytest.raises(ValueError, match="couples the joints"):
        body_spec(IdealVSA2(inertia=[[0.0045, 0.001], [0.001, 0.0045]]))


def test_model_xml_checks_its_arguments() -> None:
    with pytest.raises(ValueError, match="no servo-lag model"):
        model_xml(HumanWrist(), 1e-3, servo=True)
    with pytest.raises(ValueError, match="dt must be"):
        model_xml(Maccepa(), 0.0)
    with pytest.raises(TypeError, match="Plant"):
        body_spec("maccepa")  # type: ignore[arg-type]


def test_missing_mujoco_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco raises ImportError
    with pytest.raises(MujocoMissing, match=r"impedance-transfer\[mujoco\]"):
        require_mujoco()
    plant = Maccepa()
    with pytest.raises(MujocoMissing):
        execute(plant, np.tile([0.0, 1.0], (3, 1)), [0.0, 0.0], 1e-3)


def test_execute_rejects_bad_input() -> None:
    plant = Maccepa()
    U = np.tile([0.0, 1.0], (5, 1))
    with pytest.raises(ValueError, match="engine must be one of"):
        execute(plant, U, [0.0, 0.0], 1e-3, engine="bullet")
    with pytest.raises(ValueError, match=r"commands must have shape \(T >= 1, 2\)"):
        execute(plant, U[:, :1], [0.0, 0.0], 1e-3)
    with pytest.raises(ValueError, match=r"x0 must have shape \(6,\)"):
        execute(plant, U, [0.0, 0.0], 1e-3, servo=True)
    with pytest.raises(ValueError, match="x0 must be finite"):
        execute(plant, U, [np.nan, 0.0], 1e-3)
    with pytest.raises(ValueError, match="dt must be"):
        execute(plant, U, [0.0, 0.0], -1.0)
    with pytest.raises(ValueError, match="commands"):
        execute(plant, U + 100.0, [0.0, 0.0], 1e-3)
    with pytest.raises(ValueError, match="no servo-lag model"):
        execute(HumanWrist(), np.full((3, 2), 0.2), [0.0] * 6, 1e-3, servo=True)
    field = arm.divergent_field(50.0, (0.0, 0.3), (0.0, 0.5))
    with pytest.raises(ValueError, match="force_field needs an arm"):
        execute(plant, U, [0.0, 0.0], 1e-3, force_field=field)


# -- MuJoCo against the library ---------------------------------------------------------------
@needs_mujoco
@pytest.mark.parametrize("name", ARMS)
def test_mujoco_mass_matrix_is_the_library_mass_matrix(name: str) -> None:
    plant = REGISTRY[name]()
    m = mujoco.MjModel.from_xml_string(model_xml(plant, 1e-3))
    d = mujoco.MjData(m)
    M = np.zeros((2, 2))
    for q in np.random.default_rng(0).uniform(-np.pi, np.pi, (20, 2)):
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        try:
            mujoco.mj_fullM(m, d, M)  # mujoco >= 4
        except TypeError:
            mujoco.mj_fullM(m, M, d.qM)
        np.testing.assert_allclose(M, plant.mass_matrix(q), rtol=1e-12, atol=1e-14)


@needs_mujoco
def test_every_registered_plant_is_compared() -> None:
    covered = {n for h in STUDY_HORIZONS for n in h.plants}
    assert covered == set(REGISTRY)
    servo = {n for h in STUDY_HORIZONS if h.servo for n in h.plants}
    assert servo == {n for n, c in REGISTRY.items() if c.has_servo}


def _check_rows(rows: list[dict]) -> None:
    for r in rows:
        where = f"{r['study']} / {r['plant']}"
        assert r["mujoco_diverged_at"] is None and r["library_diverged_at"] is None, where
        assert r["compared_steps"] == r["steps"], where
        assert r["max_dq"] < TOLERANCE, where
        assert r["q_range"] > 0.05, f"{where}: the commands should move the joints"


@needs_mujoco
def test_mujoco_agrees_with_the_library_short() -> None:
    """Every (study, plant), horizons cut to 1 s (the slow test runs the full 25 s)."""
    _check_rows(deviation_table(seed=0, max_horizon=1.0))


@needs_mujoco
@pytest.mark.slow
def test_mujoco_agrees_with_the_library_over_the_studies_horizons() -> None:
    _check_rows(deviation_table(seed=0))


@needs_mujoco
def test_the_comparison_sees_a_wrong_body() -> None:
    """The same arm with the inertias read about the joint axes (the parallel-axis mistake of
    docs/arm.md) leaves the library's trajectory by far more than the tolerance."""
    from impedance_transfer.mujoco.engines import MujocoPlant

    plant = CoupledVsaArm()
    p = plant.params
    xml = model_xml(plant, 0.01)
    for i in (1, 2):
        inertia = p[f"I{i}"]
        wrong = inertia - p[f"m{i}"] * p[f"Lg{i}"] ** 2  # what a joint-axis reading would give
        xml = xml.replace(
            f"{inertia!r} {inertia!r} {inertia!r}", f"{abs(wrong)!r} " * 2 + f"{abs(wrong)!r}"
        )
    U = probe_commands(plant, 30, 0.01, seed=3)
    x0 = np.concatenate([np.atleast_1d(plant.equilibrium(U[0])), np.zeros(2)])
    sim = MujocoPlant(plant, 0.01, xml=xml)
    sim.set_state(x0)
    X = [x0]
    with sim.attached() as errors:
        for u in U:
            sim.step(u, errors)
            X.append(sim.state())
    ref = execute(plant, U, x0, 0.01, "library")
    assert np.max(np.abs(np.array(X)[:, :2] - ref.states[:, :2])) > 100 * TOLERANCE


@needs_mujoco
def test_execute_returns_the_routes_trajectory_type() -> None:
    from impedance_transfer.pipeline.trajectory import Trajectory

    plant = Maccepa()
    U = probe_commands(plant, 50, 1e-3, seed=1)
    x0 = np.array([0.1, 0.0, *U[0], 0.0, 0.0])
    for engine in ("mujoco", "library"):
        tr = execute(plant, U, x0, 1e-3, engine, servo=True)
        assert isinstance(tr, Trajectory)
        assert tr.route == engine and tr.plant == "maccepa" and tr.ok
        assert tr.states.shape == (51, 6) and tr.steps == 50 and tr.dt == 1e-3
        np.testing.assert_array_equal(tr.controls, U)
        np.testing.assert_array_equal(tr.states[0], x0)
    assert execute(plant, U, x0, 1e-3, servo=True).info["mujoco_version"] == mujoco.__version__


@needs_mujoco
def test_a_divergence_is_reported_not_raised() -> None:
    plant = REGISTRY["qbmove"]()
    lo, hi = plant.command_bounds
    U = np.tile(hi, (40, 1))  # the stiffest command, far from the start: RK4 at 10 ms blows up
    x0 = np.array([0.0, 0.0])
    tr = execute(plant, U, x0, 0.01, "mujoco")
    ref = execute(plant, U, x0, 0.01, "library")
    assert not ref.ok and not tr.ok
    first_bad = int(np.argmax(~np.all(np.isfinite(tr.states), axis=1)))
    assert np.all(np.isnan(tr.states[first_bad:])) and first_bad >= 1


# -- the ball ---------------------------------------------------------------------------------
def _hitting_task():
    from impedance_transfer.studies.arm.tasks import HittingTask2D

    return HittingTask2D()


def _start(plant, hand: tuple[float, float]) -> np.ndarray:
    """At rest with the hand at ``hand`` (elbow-down inverse kinematics)."""
    x, y = hand
    L1, L2 = plant.params["L1"], plant.params["L2"]
    q2 = math.acos((x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2))
    q1 = math.atan2(y, x) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
    return np.array([q1, q2, 0.0, 0.0])


@needs_mujoco
def test_ball_is_struck_by_a_hitting_route_and_not_by_a_still_arm() -> None:
    from impedance_transfer.mujoco.ball import hit_ball

    task = _hitting_task()
    robot = CoupledVsaArm()
    x0 = _start(robot, task.start)
    sol = ilqg.solve(robot, x0, task.cost(), horizon=task.horizon, dt=task.dt)
    lo, hi = robot.command_bounds
    still = np.tile(0.5 * (lo + hi), (task.steps, 1))
    res = hit_ball(robot, {"inverse_optimal": sol.controls, "still": still}, x0, task)
    hit, miss = res.hits["inverse_optimal"], res.hits["still"]
    assert hit.hit and hit.hand_miss_model < 0.02
    # a 57 g ball from an arm of several kg: between the hand speed and (1 + e) times it
    assert hit.hand_speed_at_contact < hit.ball_speed < 2.0 * hit.hand_speed_at_contact
    assert hit.ball_speed_along > 0.9 * hit.ball_speed  # sent along the hitting direction
    assert 0.0 < hit.contact_duration < 0.01
    assert abs(hit.contact_time - task.horizon) < 0.05
    assert not miss.hit and miss.ball_speed == 0.0 and math.isnan(miss.contact_time)
    assert res.order_by_ball[0] == "inverse_optimal"
    assert set(res.order_by_ball) == set(res.order_by_hand) == {"inverse_optimal", "still"}
    assert -1.0 <= res.kendall_tau <= 1.0


@needs_mujoco
def test_ball_rejects_bad_input() -> None:
    from impedance_transfer.mujoco.ball import BallSettings, hit_ball

    task = _hitting_task()
    robot = CoupledVsaArm()
    x0 = _start(robot, task.start)
    U = np.tile(robot.command_bounds[0], (task.steps, 1))
    with pytest.raises(ValueError, match="two-link arm"):
        hit_ball(Maccepa(), {"a": U}, x0, task)
    with pytest.raises(ValueError, match=r"routes\['a'\] must have shape"):
        hit_ball(robot, {"a": U[:-1]}, x0, task)
    with pytest.raises(ValueError, match="at least one route"):
        hit_ball(robot, {}, x0, task)
    with pytest.raises(ValueError, match="touches the ball at the start"):
        hit_ball(robot, {"a": U}, _start(robot, (0.0, 0.56)), task)
    with pytest.raises(ValueError, match="ball_mass must be"):
        BallSettings(ball_mass=-1.0)
    with pytest.raises(ValueError, match="whole number of physics_dt"):
        hit_ball(robot, {"a": U}, x0, task, BallSettings(physics_dt=3e-3))


@needs_mujoco
def test_the_engine_checks_servo_alpha():
    from impedance_transfer.mujoco.engines import MujocoPlant

    for bad, exc in ((True, TypeError), ("25", TypeError), (0.0, ValueError)):
        with pytest.raises(exc, match=r"servo_alpha \[1/s\] must be"):
            MujocoPlant(Maccepa(), 0.01, servo=True, servo_alpha=bad)
