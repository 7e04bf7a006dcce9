"""Tests of the eq. (18) tracker: closed-loop convergence, the nearest reachable point for
targets outside the admissible set (against an independent optimiser), nullspace and priority
behaviour, box and rate limits, bad input, step == batch, the real-time loop binary."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest
from conftest import cpp_binary
from impedance_transfer import plants
from impedance_transfer.tracker import Tracker, TrackerSettings, TrackerStatus, feature_names
from scipy.optimize import minimize

ROBOTS = plants.ROBOTS  # every robot of the registry


@pytest.fixture(scope="module", params=list(ROBOTS))
def robot(request):
    return ROBOTS[request.param]()


def normalised_error(robot, phi, target):
    r = robot.ranges()
    w = r.upper - r.lower
    w = np.where(w > 1e-12, w, 1.0)
    return np.abs((np.asarray(phi) - target) / w)


def interior_command(robot, rng, lo_frac=0.15, hi_frac=0.85):
    lo, hi = robot.command_bounds
    return lo + rng.uniform(lo_frac, hi_frac, robot.S) * (hi - lo)


# -- closed-loop convergence ---------------------------------------------------------------------
def test_constant_reachable_target_is_reached(robot):
    """From a start on the same sheet of the feature map, a constant target is reached.

    Eq. (18) is a local (closed-loop inverse kinematics) method: where the feature map folds
    (the Edinburgh SEA's det J changes sign inside the box), a start on the other sheet ends at
    a box-constrained least-squares point instead; that case is the next test's subject.
    """
    rng = np.random.default_rng(3)
    tr = Tracker(robot)
    lo, hi = robot.command_bounds
    done = 0
    while done < 3:
        u_star = interior_command(robot, rng)
        u_init = np.clip(u_star + rng.uniform(-0.2, 0.2, robot.S) * (hi - lo), lo, hi)
        dets = [
            np.linalg.det(jacobian(robot, u)) if robot.S == len(feature_names(robot.P)) else 1.0
            for u in np.linspace(u_init, u_star, 5)
        ]
        if robot.name == "edinburgh_sea" and not (min(dets) > 0.05 or max(dets) < -0.05):
            continue  # the straight path crosses the fold
        target = robot.features(u_star)
        res = tr.track(np.tile(target, (4000, 1)), u_init)
        # Certificate independent of the tracker's own features: the Python plant API.
        phi_end = robot.features(res.u_next)
        assert np.max(normalised_error(robot, phi_end, target)) < 1e-6
        assert np.all(res.u >= lo - 1e-12) and np.all(res.u <= hi + 1e-12)
        # The error decays (first order, rate kappa_p) rather than jumping there.
        assert np.max(np.abs(res.error[0])) > 1e-3
        done += 1


def jacobian(robot, u):
    """Feature Jacobian d phi / du from the plant API (square for the 1-DOF robots)."""
    imp = robot.impedance(u)
    return np.vstack([np.atleast_2d(imp.J_q0), np.atleast_2d(imp.J_k)[:1]])


def cost_on_box(robot, target, weights, starts):
    """Independent optimiser: min over the box of |W (phi(u) - target)|^2 by L-BFGS-B."""
    lo, hi = robot.command_bounds

    def f(u):
        return float(np.sum((weights * (robot.features(np.clip(u, lo, hi)) - target)) ** 2))

    return min(minimize(f, u0, method="L-BFGS-B", bounds=list(zip(lo, hi))).fun for u0 in starts)


def projected_gradient(robot, u, target, weights):
    """KKT residual of min |W (phi(u) - target)|^2 on the box (exact J from the plant API)."""
    lo, hi = robot.command_bounds
    g = 2 * jacobian(robot, u).T @ (weights**2 * (robot.features(u) - target))
    g = np.where((u <= lo + 1e-12) & (g > 0), 0.0, g)
    g = np.where((u >= hi - 1e-12) & (g < 0), 0.0, g)
    return np.abs(g * (hi - lo)).max()


@pytest.mark.parametrize("name", ["maccepa", "edinburgh_sea", "ideal_vsa"])
def test_target_outside_approaches_nearest_reachable_point(name):
    """Unreachable targets: the command stays in the box, finite, and ends at a KKT point of
    the box-constrained least-squares feature error (normalised), no worse than L-BFGS-B from
    the same start; for the MACCEPA and ideal VSA (one minimum) as good as a multistart."""
    robot = ROBOTS[name]()
    r = robot.ranges()
    w = r.upper - r.lower
    lo, hi = robot.command_bounds
    tr = Tracker(robot)
    rng = np.random.default_rng(11)
    targets = [
        np.array([0.5 * (r.lower[0] + r.upper[0]), r.upper[1] + 0.5 * w[1]]),  # k too high
        np.array([r.upper[0] + 0.3 * w[0], r.lower[1] + 0.3 * w[1]]),  # q0 beyond range
        np.array([r.lower[0] - 0.2 * w[0], r.lower[1] - 0.4 * w[1]]),  # both below
    ]
    u_init = 0.5 * (lo + hi)
    for target in targets:
        res = tr.track(np.tile(target, (8000, 1)), u_init)
        assert np.all(np.isfinite(res.u)) and np.all(np.isfinite(res.phi))
        assert np.all(res.u >= lo - 1e-12) and np.all(res.u <= hi + 1e-12)
        u_end = res.u_next
        tracked_cost = float(np.sum(((robot.features(u_end) - target) / w) ** 2))
        assert projected_gradient(robot, u_end, target, 1.0 / w) < 1e-6
        local = cost_on_box(robot, target, 1.0 / w, [u_init])
        assert tracked_cost <= local * (1 + 1e-3) + 1e-8, (target, tracked_cost, local)
        if name != "edinburgh_sea":
            starts = [lo + rng.uniform(0, 1, robot.S) * (hi - lo) for _ in range(6)]
            best = cost_on_box(robot, target, 1.0 / w, starts + [lo, hi])
            assert tracked_cost <= best * (1 + 1e-3) + 1e-8, (target, tracked_cost, best)


# -- nullspace and priorities ------------------------------------------------------------------
@pytest.mark.parametrize("name", ["edinburgh_sea", "maccepa"])
def test_nullspace_moves_commands_not_tracked_features(name):
    robot = ROBOTS[name]()
    lo, hi = robot.command_bounds
    u_init = lo + np.array([0.6, 0.6]) * (hi - lo)
    q0_target = robot.features(lo + np.array([0.55, 0.5]) * (hi - lo))[0]
    phi_t = np.tile([q0_target, 0.0], (6000, 1))  # k target ignored (not tracked)
    pref = lo + np.array([0.3, 0.2]) * (hi - lo)
    base = TrackerSettings(features=("q0",))
    plain = Tracker(robot, base).track(phi_t, u_init)
    pulled = Tracker(
        robot, TrackerSettings(features=("q0",), nullspace_gain=3.0, preferred_command=pref)
    ).track(phi_t, u_init)
    for res in (plain, pulled):
        q0_end = robot.features(res.u_next)[0]
        assert abs(q0_end - q0_target) < 1e-6
        assert np.all(res.error[:, 1] == 0)  # k untracked
    # Same tracked feature, different commands: the nullspace term did the difference.
    assert np.linalg.norm(pulled.u_next - plain.u_next) > 0.05 * np.linalg.norm(hi - lo)
    assert np.linalg.norm(pulled.u_next - pref) < np.linalg.norm(plain.u_next - pref)
    # After convergence the nullspace motion keeps q0 on target while u keeps moving.
    late = slice(1500, 6000)
    assert np.max(np.abs(pulled.q0[late] - q0_target)) < 1e-4
    assert np.ptp(pulled.u[late], axis=0).max() > 1e-3


def test_nullspace_with_feature_mask_on_two_joints():
    robot = plants.IdealVSA2()
    lo, hi = robot.command_bounds
    names = feature_names(2)
    assert names == ("q0_0", "q0_1", "K_00", "K_01", "K_11")
    u_init = 0.5 * (lo + hi)
    target = robot.features(lo + 0.3 * (hi - lo))
    pref = u_init.copy()
    pref[3] = lo[3]  # prefer the lowest stiffness of joint 2 (untracked)
    s = TrackerSettings(
        features=("q0_0", "q0_1", "K_00"), nullspace_gain=2.0, preferred_command=pref
    )
    res = Tracker(robot, s).track(np.tile(target, (5000, 1)), u_init)
    phi = robot.features(res.u_next)
    assert np.max(np.abs(phi[[0, 1, 2]] - target[[0, 1, 2]])) < 1e-6
    assert abs(res.u_next[3] - lo[3]) < 1e-3 * (hi[3] - lo[3])  # moved only by u0


def test_low_priority_feature_yields_to_primary():
    robot = plants.EdinburghSEA()
    r = robot.ranges()
    w = r.upper - r.lower
    lo, hi = robot.command_bounds
    target = np.array([r.lower[0] + 0.7 * w[0], r.upper[1] + 0.5 * w[1]])  # k unreachable
    T = 6000
    strict = Tracker(robot, TrackerSettings(low_priority=("k",))).track(
        np.tile(target, (T, 1)), 0.5 * (lo + hi)
    )
    equal = Tracker(robot).track(np.tile(target, (T, 1)), 0.5 * (lo + hi))
    e_strict = robot.features(strict.u_next) - target
    e_equal = robot.features(equal.u_next) - target
    assert abs(e_strict[0]) < 1e-6  # primary q0 exact
    assert abs(e_equal[0]) > 1e-4  # least squares trades q0 for k
    assert abs(e_strict[1]) > abs(e_equal[1])


# -- limits ------------------------------------------------------------------------------------------
def test_rate_limits_respected(robot):
    lo, hi = robot.command_bounds
    rate = 0.4 * (hi - lo)  # per second
    tr = Tracker(robot, TrackerSettings(rate_limit=rate))
    target = robot.features(lo + 0.9 * (hi - lo))
    res = tr.track(
        np.tile(target, (6000, 1)), lo + 0.1 * (hi - lo)
    )  # 2 s rate-limited, then settle
    u_all = np.vstack([res.u, res.u_next])
    rates = np.abs(np.diff(u_all, axis=0)) / tr.settings.dt
    assert np.all(rates <= rate * (1 + 1e-9))
    assert res.flagged(TrackerStatus.rate_limited)[:10].all()
    assert np.max(normalised_error(robot, robot.features(res.u_next), target)) < 1e-6


# -- bad input ------------------------------------------------------------------------------------------
def test_bad_input_raises_value_error():
    robot = plants.Maccepa()
    tr = Tracker(robot)
    u = 0.5 * np.add(*robot.command_bounds)
    with pytest.raises(ValueError, match="phi_target"):
        tr.step(u, [np.nan, 1.0])
    with pytest.raises(ValueError, match="phi_target"):
        tr.track(np.array([[0.0, 1.0], [np.inf, 1.0]]), u)
    with pytest.raises(ValueError, match="phi_target"):
        tr.step(u, [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="u"):
        tr.step([np.nan, 0.5], [0.0, 1.0])
    with pytest.raises(ValueError, match="outside the admissible command box"):
        tr.step([5.0, 0.5], [0.0, 1.0])
    with pytest.raises(ValueError, match="kappa_p"):
        Tracker(robot, TrackerSettings(kappa_p=-1.0))
    with pytest.raises(ValueError, match="rate_limit"):
        Tracker(robot, TrackerSettings(rate_limit=0.0))
    with pytest.raises(ValueError, match="unknown feature"):
        Tracker(robot, TrackerSettings(features=("stiffness",)))
    with pytest.raises(ValueError, match="preferred_command"):
        Tracker(robot, TrackerSettings(preferred_command=[0.0, 10.0]))
    with pytest.raises(TypeError):
        Tracker(robot.core)


def test_core_step_reports_nan_without_raising():
    """The real-time C++ step never raises: it holds the command and sets a status bit."""
    robot = plants.Maccepa()
    tr = Tracker(robot)
    u = 0.5 * np.add(*robot.command_bounds)
    un, info = tr.core.step(u, np.array([np.nan, 1.0]))
    assert info.status & TrackerStatus.non_finite_target
    np.testing.assert_array_equal(un, u)
    un, info = tr.core.step(np.array([np.nan, 0.5]), np.array([0.0, 1.0]))
    assert info.status & TrackerStatus.non_finite_command
    assert np.all(np.isfinite(un))


def test_saturating_commands_report_status():
    robot = plants.Maccepa()
    r = robot.ranges()
    tr = Tracker(robot)
    lo, hi = robot.command_bounds
    target = np.array([r.upper[0] + 1.0, r.upper[1] * 3])
    res = tr.track(np.tile(target, (3000, 1)), 0.5 * (lo + hi))
    assert res.flagged(TrackerStatus.box_active)[-100:].all()
    np.testing.assert_allclose(res.u_next, hi, atol=1e-12)
    assert np.all(np.isfinite(res.phi))


# -- step == batch, simulation --------------------------------------------------------------------
def test_step_equals_batch(robot):
    rng = np.random.default_rng(5)
    tr = Tracker(robot, TrackerSettings(rate_limit=2.0, nullspace_gain=0.5))
    r = robot.ranges()
    t = np.arange(500) * tr.settings.dt
    targets = r.lower + (r.upper - r.lower) * (0.5 + 0.3 * np.sin(2 * np.pi * 2 * t)[:, None])
    u_init = interior_command(robot, rng)
    batch = tr.track(targets, u_init)
    tr.reset(u_init)
    u = u_init
    for i in range(len(t)):
        np.testing.assert_array_equal(u, batch.u[i])
        u, info = tr.step(u, targets[i])
        np.testing.assert_array_equal(info.phi, batch.phi[i])
        assert info.status == batch.status[i]
    np.testing.assert_array_equal(u, batch.u_next)
    np.testing.assert_array_equal(batch.u_after[:-1], batch.u[1:])


@pytest.mark.parametrize("servo", [False, True])
def test_simulated_joint_follows_equilibrium(servo):
    robot = plants.Maccepa()
    lo, hi = robot.command_bounds
    tr = Tracker(robot)
    target = robot.features(lo + 0.7 * (hi - lo))
    res = tr.track(np.tile(target, (4000, 1)), 0.5 * (lo + hi), simulate=True, servo=servo)
    assert res.x.shape == (4001, 6 if servo else 2)
    assert np.all(np.isfinite(res.x))
    # The co-simulation is the plant's own dynamics driven by the commands.
    x_ref = robot.simulate(res.x[0], res.u, tr.settings.dt, servo=servo)
    np.testing.assert_allclose(res.x, x_ref, rtol=0, atol=1e-12)
    # The lightly damped joint oscillates about the tracked equilibrium, decaying.
    q = res.q
    assert abs(np.mean(q[-1000:]) - target[0]) < 0.05
    assert np.ptp(q[-1000:]) < 0.5 * np.ptp(q[500:1500])
    # The joint lags the equilibrium: early on it is further from the target than q0.
    assert abs(q[50] - target[0]) > abs(res.q0[50] - target[0])


# -- the real-time loop binary (its step allocates nothing: cpp/tests/test_tracker.cpp) -------------
def test_rt_loop_binary_runs_at_10khz():
    exe = cpp_binary("impedance-transfer-bench-rt_loop")
    out = subprocess.run(
        [exe, "--rate", "10000", "--duration", "1", "--json"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["period_ns"] == 100000 and d["cycles"] == 10000
    lat = d["step_latency_ns"]
    assert 0 < lat["median"] <= lat["p99"] <= lat["p99.9"] <= lat["max"]
    # The loop tracks its reference (timing on a shared CI machine is not asserted).
    assert d["tracking_rmse_normalised"]["q0"] < 0.05
    assert d["tracking_rmse_normalised"]["k"] < 0.05
    bad = subprocess.run(
        [exe, "--rate", "0"], capture_output=True, text=True, timeout=10, check=False
    )
    assert bad.returncode == 2 and "--rate" in bad.stderr


def test_command_for_finds_the_target_on_a_folded_map():
    """The SEA's box centre sits on its fold; command_for starts on the right sheet."""
    robot = plants.EdinburghSEA()
    tr = Tracker(robot)
    lo, hi = robot.command_bounds
    rng = np.random.default_rng(17)
    for _ in range(3):
        target = robot.features(lo + rng.uniform(0.05, 0.95, 2) * (hi - lo))
        u = tr.command_for(target)
        assert np.all(u >= lo) and np.all(u <= hi)
        assert np.max(normalised_error(robot, robot.features(u), target)) < 1e-6
        # The grid's features are computed once per tracker; a fresh tracker agrees exactly.
        np.testing.assert_array_equal(u, Tracker(robot).command_for(target))
    assert len(tr._grid_cache) == 1


# -- results as data: pickle and copy --------------------------------------------------------
TRACK_FIELDS = ("u", "phi", "error", "status", "newton_iterations", "sigma_min", "u_next", "x")


@pytest.mark.parametrize("simulate", [False, True], ids=["features", "simulated"])
def test_a_track_result_and_a_step_info_pickle(simulate):
    import copy
    import pickle

    robot = plants.CoupledVsaArm()
    tr = Tracker(robot)
    lo, hi = robot.command_bounds
    u = 0.5 * (lo + hi)
    target = np.tile(robot.features(u), (20, 1)) * (1 + 0.02 * np.linspace(0, 1, 20)[:, None])
    r = tr.track(target, u, simulate=simulate)
    for q in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        for name in TRACK_FIELDS:
            a, b = getattr(r, name), getattr(q, name)
            assert (a is None) == (b is None), name
            if a is not None:
                np.testing.assert_array_equal(a, b, err_msg=name)
        assert (q.dt, q.P, q.servo) == (r.dt, r.P, r.servo)
        np.testing.assert_array_equal(q.k, r.k)
    _, info = tr.step(u, target[0])
    back = pickle.loads(pickle.dumps(info))
    assert back.status == info.status and back.newton_iterations == info.newton_iterations
    np.testing.assert_array_equal(back.phi, info.phi)
    state = r.__getstate__()
    bad = (state[0][:-1], *state[1:])  # one command row short
    q = type(r).__new__(type(r))
    with pytest.raises(ValueError, match="shapes do not fit"):
        q.__setstate__(bad)
