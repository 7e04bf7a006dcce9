"""ILQG's mode (docs/ilqg-modes.md): ``IlqgSettings.second_order`` unset chooses DDP or iLQR
by rule, a set value forces it, and every result says which mode ran."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from impedance_transfer import arm, ilqg, plants

START, TARGET = (0.0, 0.30), (0.0, 0.45)


def _reach(effort: ilqg.Basis) -> ilqg.Cost:
    """The arm study's reach bases with ``effort`` in place of the torque effort."""
    c = arm.field_reaching_cost(START, TARGET)
    return ilqg.Cost(c.bases[:-1] + (effort,), integrate=c.integrate)


def _solve(
    plant: plants.Plant, cost: ilqg.Cost, second_order: bool | None, horizon: float = 0.5
) -> ilqg.IlqgResult:
    x0 = np.concatenate([arm.inverse_kinematics(plant, START), [0.0, 0.0]])
    s = ilqg.IlqgSettings(max_iterations=400, second_order=second_order)
    return ilqg.solve(plant, x0, cost, horizon=horizon, dt=0.02, settings=s)


def test_default_is_unset_and_round_trips() -> None:
    s = ilqg.IlqgSettings()
    assert s.second_order is None
    assert "second_order=None" in repr(s)
    assert pickle.loads(pickle.dumps(s)).second_order is None
    for v in (True, False):
        assert pickle.loads(pickle.dumps(ilqg.IlqgSettings(second_order=v))).second_order is v


def test_wrong_type_names_the_setting() -> None:
    with pytest.raises(TypeError, match="second_order must be a bool or None"):
        ilqg.IlqgSettings(second_order="yes")  # type: ignore[arg-type]
    s = ilqg.IlqgSettings()
    with pytest.raises(TypeError, match="second_order"):
        s.second_order = 1.5  # type: ignore[assignment]


@pytest.mark.parametrize(
    ("effort", "ddp"),
    [
        (ilqg.command_squared(weight=1e-2), False),  # curvature on every command: iLQR
        (ilqg.command_rate_squared(weight=1e-4), False),
        (ilqg.torque_squared(weight=1e-3), True),  # co-contraction flat in the cost: DDP
        (ilqg.command_squared(command=0, weight=1e-2), True),  # one command only: DDP
    ],
)
def test_rule_on_an_arm(effort: ilqg.Basis, ddp: bool) -> None:
    cost = _reach(effort)
    default = _solve(plants.HumanArm(), cost, None)
    forced = _solve(plants.HumanArm(), cost, ddp)
    assert default.second_order is ddp
    assert forced.second_order is ddp
    # The default run is the forced mode's run, exactly.
    assert default.iterations == forced.iterations
    np.testing.assert_array_equal(default.controls, forced.controls)
    other = _solve(plants.HumanArm(), cost, not ddp)
    assert other.second_order is (not ddp)


def test_one_joint_plants_default_to_ddp() -> None:
    res = ilqg.solve(plants.HumanWrist(), [np.deg2rad(-10), 0.0], ilqg.hitting_cost())
    assert res.converged and res.second_order is True
    res = ilqg.solve(
        plants.HumanWrist(),
        [np.deg2rad(-10), 0.0],
        ilqg.hitting_cost(),
        settings=ilqg.IlqgSettings(second_order=False),
    )
    assert res.second_order is False


def test_both_modes_reach_one_optimum_on_the_arm() -> None:
    """Where both converge, iLQR (the default here) and DDP end at the same cost."""
    cost = _reach(ilqg.command_squared(weight=1e-2))
    a = _solve(plants.HumanArm(), cost, None)
    b = _solve(plants.HumanArm(), cost, True)
    assert a.converged and b.converged
    assert a.cost == pytest.approx(b.cost, rel=1e-7)


def test_rule_ilqr_goes_on_as_ddp_after_half_the_budget() -> None:
    """A 15 cm reach in 0.2 s leaves large residuals: Gauss-Newton crawls (iLQR alone does
    not converge in the budget), so the default switches to DDP at iteration 200 of 400
    and converges to DDP's optimum."""
    cost = _reach(ilqg.command_squared(weight=1e-2))
    ilqr = _solve(plants.HumanArm(), cost, False, horizon=0.2)
    ddp = _solve(plants.HumanArm(), cost, True, horizon=0.2)
    default = _solve(plants.HumanArm(), cost, None, horizon=0.2)
    assert not ilqr.converged and ddp.converged
    assert default.converged and default.second_order is True
    assert default.iterations > 200
    assert default.cost == pytest.approx(ddp.cost, rel=1e-9)


def test_rule_ilqr_keeps_a_small_budget_in_ilqr_mode() -> None:
    """The switch to DDP waits for iteration 100 (kRuleIlqrIterations) even where half the
    budget comes sooner: a re-solve of tens of iterations stays in the cheap mode. On the
    15 cm reach in 0.2 s, which iLQR does not converge, a budget of 100 runs iLQR throughout
    and one of 101 ends in DDP mode."""
    cost = _reach(ilqg.command_squared(weight=1e-2))
    plant = plants.HumanArm()
    x0 = np.concatenate([arm.inverse_kinematics(plant, START), [0.0, 0.0]])
    for k, ddp in ((1, False), (20, False), (100, False), (101, True)):
        s = ilqg.IlqgSettings(max_iterations=k)
        r = ilqg.solve(plant, x0, cost, horizon=0.2, dt=0.02, settings=s)
        assert not r.converged and r.iterations == k
        assert r.second_order is ddp, k


def test_gauss_newton_fallback_converges_the_qbmove_field_reach() -> None:
    """The benchmark's qbmove field reach (bench/arm_reach.hpp: 100 N/m, T = 50, an effort on
    the commands): far from the target the hand error's curvature makes Q_uu indefinite, and
    the fallback to the cost's Gauss-Newton Hessian at mu >= gauss_newton_mu keeps iLQR from
    crawling at a large mu. The solve's path is chaotic (a warm start moved by 1e-12 ends in
    another local minimum after 200-1200 iterations, docs/ilqg-modes.md), so the test takes
    the box midpoint and six such neighbours: every solve converges, and with the fallback the
    median solve needs fewer iterations than without it."""
    plant = plants.QbMoveArm()
    x0 = np.concatenate([arm.inverse_kinematics(plant, START), [0.0, 0.0]])
    cost = _reach(ilqg.command_squared(weight=1e-2))
    field = arm.divergent_field(100.0, START, TARGET)
    lo, hi = (np.asarray(b, dtype=float) for b in plant.command_bounds)
    mid = np.tile(0.5 * (lo + hi), (50, 1))
    rng = np.random.default_rng(5)
    starts = [mid] + [mid + 1e-12 * (hi - lo) * rng.standard_normal(mid.shape) for _ in range(6)]

    def iterations(gauss_newton_mu: float) -> list[int]:
        settings = ilqg.IlqgSettings(max_iterations=2000, gauss_newton_mu=gauss_newton_mu)
        out = []
        for u_init in starts:
            r = ilqg.solve(
                plant,
                x0,
                cost,
                horizon=0.5,
                dt=0.01,
                force_field=field,
                u_init=u_init,
                settings=settings,
            )
            assert r.converged, (gauss_newton_mu, r.iterations, r.status)
            out.append(r.iterations)
        return out

    with_fallback, without = iterations(100.0), iterations(1e300)
    assert np.median(with_fallback) < 1000  # the median solve stays in iLQR mode
    assert np.median(with_fallback) < np.median(without), (with_fallback, without)


def _field_reach(settings: ilqg.IlqgSettings) -> ilqg.IlqgResult:
    """The benchmark's human arm field reach (bench/arm_reach.hpp: 100 N/m, T = 50)."""
    plant = plants.HumanArm()
    x0 = np.concatenate([arm.inverse_kinematics(plant, START), [0.0, 0.0]])
    return ilqg.solve(
        plant,
        x0,
        _reach(ilqg.command_squared(weight=1e-2)),
        horizon=0.5,
        dt=0.01,
        force_field=arm.divergent_field(100.0, START, TARGET),
        settings=settings,
    )


def test_extension_shortens_the_field_reach_tail() -> None:
    """The divergent field's negative curvature, which iLQR's model lacks, makes every full
    step fall short: without the longer steps the solve ends in a linear tail (about 0.75
    per iteration). With them it reaches the same optimum in far fewer iterations, and a
    longer step never follows a longer step (the full step between corrects the overshoot)."""
    default = _field_reach(ilqg.IlqgSettings(max_iterations=400))
    plain = _field_reach(ilqg.IlqgSettings(max_iterations=400, max_extension=1.0))
    assert default.converged and plain.converged
    assert default.second_order is False and plain.second_order is False
    assert default.cost == pytest.approx(plain.cost, rel=1e-8)
    assert default.iterations < 0.8 * plain.iterations, (default.iterations, plain.iterations)
    a = default.history.alpha
    longer = a > 1.0
    assert longer.sum() >= 5
    assert np.all(a <= 8.0)
    assert not np.any(longer[1:] & longer[:-1])
    assert np.all(plain.history.alpha <= 1.0)
    ceiling = _field_reach(ilqg.IlqgSettings(max_iterations=400, max_extension=2.0))
    assert ceiling.converged and np.all(ceiling.history.alpha <= 2.0)
    assert ceiling.cost == pytest.approx(plain.cost, rel=1e-8)


def test_ddp_mode_takes_no_longer_step() -> None:
    """DDP's model carries the curvature that iLQR's lacks: its line search stays at alpha <= 1."""
    r = _field_reach(ilqg.IlqgSettings(max_iterations=400, second_order=True))
    assert r.converged and r.second_order is True
    assert np.all(r.history.alpha <= 1.0)


@pytest.mark.parametrize("value", [0.5, 0.0, -2.0, float("nan"), float("inf")])
def test_max_extension_out_of_range_names_it(value: float) -> None:
    with pytest.raises(ValueError, match="max_extension"):
        _field_reach(ilqg.IlqgSettings(max_extension=value))
