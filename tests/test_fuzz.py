"""Property-based tests of the public API's contract (Hypothesis).

The contract: every public function returns a finite, documented result, or raises ValueError /
TypeError (or a documented subclass) whose message names the offending argument; a result with
a non-finite number inside must say so in its status; a live stream never raises on stream
data. The randomised calls are those of the fuzz campaign (``tools/fuzz_cases.py``), drawn here
by Hypothesis so that a failure shrinks to a small example; the long campaign in subprocesses
is ``tests/test_fuzz_campaign.py`` (``pytest -m fuzz``).

The settings are bounded and derandomised (reproducible, about a minute in all).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import impedance_transfer as it
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from impedance_transfer import ilqg
from impedance_transfer.plants import REGISTRY, NewtonSettings

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import fuzz_cases as fc  # noqa: E402

FAST = settings(
    max_examples=300,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SLOW = settings(FAST, max_examples=60)
HEAVY = settings(FAST, max_examples=20)  # calls at a size bound take about a second each

TARGETS = {name: gen for name, _, gen in fc.TARGETS}
SLOW_TARGETS = {"ranges", "command_for", "ilqg", "tracker_track", "reader", "cli"}
HEAVY_TARGETS = {"sizes"}


def _check(call: fc.Call) -> None:
    outcome, detail = fc.classify(call)
    assert outcome not in fc.DEFECTS, (
        f"{call.target} ({call.what or 'valid'}), arguments {call.names}: {outcome}: {detail}"
    )


@pytest.mark.parametrize("target", sorted(set(TARGETS) - SLOW_TARGETS - HEAVY_TARGETS))
@FAST
@given(data=st.data())
def test_contract(target, data):
    _check(TARGETS[target](fc.HypothesisSource(data)))


@pytest.mark.parametrize("target", sorted(SLOW_TARGETS))
@SLOW
@given(data=st.data())
def test_contract_slow_targets(target, data):
    _check(TARGETS[target](fc.HypothesisSource(data)))


@pytest.mark.parametrize("target", sorted(HEAVY_TARGETS))
@HEAVY
@given(data=st.data())
def test_contract_heavy_targets(target, data):
    _check(TARGETS[target](fc.HypothesisSource(data)))


# -- the rules, one per method, on every registered plant ----------------------------------------
OUTSIDE = st.sampled_from([1.0, -1.0, 1e6, -1e6, 1e300, 1e-6])


@pytest.mark.parametrize("name", sorted(REGISTRY))
@FAST
@given(delta=OUTSIDE, index=st.integers(0, 7), data=st.data())
def test_commands_outside_the_box_raise(name, delta, index, data):
    p = fc.plant(name)
    lo, hi = p.command_bounds
    u = 0.5 * (lo + hi)
    i = index % p.S
    u[i] = (hi[i] if delta > 0 else lo[i]) + delta
    q, qd = np.zeros(p.P), np.zeros(p.P)
    x = np.zeros(2 * p.P)
    calls = {
        "torque": lambda: p.torque(q, qd, u),
        "torque_derivatives": lambda: p.torque_derivatives(q, qd, u),
        "stiffness": lambda: p.stiffness(q, u),
        "equilibrium": lambda: p.equilibrium(u),
        "impedance": lambda: p.impedance(u),
        "impedance_at_state": lambda: p.impedance_at_state(x, u),
        "features": lambda: p.features(u),
        "state_derivative": lambda: p.state_derivative(x, u),
        "step": lambda: p.step(x, u, 1e-3),
        "simulate": lambda: p.simulate(x, np.tile(u, (3, 1)), 1e-3),
    }
    if p.has_closed_form:
        calls["closed_form_equilibrium"] = lambda: p.closed_form_equilibrium(u)
        calls["closed_form_stiffness"] = lambda: p.closed_form_stiffness(u)
    method = data.draw(st.sampled_from(sorted(calls)))
    with pytest.raises(ValueError, match=r"\bu|U\b") as e:
        calls[method]()
    assert "box" in str(e.value) or "outside" in str(e.value), (method, str(e.value))


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_commands_on_the_box_are_accepted(name):
    p = fc.plant(name)
    lo, hi = p.command_bounds
    for u in (lo, hi, 0.5 * (lo + hi)):
        q0 = np.atleast_1d(p.equilibrium(u))
        assert np.all(np.isfinite(p.torque(q0, np.zeros(p.P), u)))
        x0 = np.concatenate([q0, np.zeros(p.P)])  # at rest at the command's equilibrium
        assert np.all(np.isfinite(p.simulate(x0, np.tile(u, (20, 1)), 1e-3)))


@pytest.mark.parametrize("name", sorted(REGISTRY))
@FAST
@given(scale=st.sampled_from([1e150, 1e300, -1e300, 1e200]))
def test_huge_states_never_return_non_finite(name, scale):
    p = fc.plant(name)
    lo, hi = p.command_bounds
    u = 0.5 * (lo + hi)
    x = np.full(2 * p.P, scale)
    for f in (
        lambda: p.state_derivative(x, u),
        lambda: p.step(x, u, 1e-3),
        lambda: p.simulate(x, np.tile(u, (2, 1)), 1e-3),
        lambda: p.torque(x[: p.P], x[p.P :], u),
    ):
        try:
            out = f()
        except ValueError as e:
            assert "finite" in str(e) or "range" in str(e), str(e)
        else:
            assert np.all(np.isfinite(out))


# -- the tracker never reports ok with a non-finite quantity ---------------------------------------
@pytest.mark.parametrize("name", sorted(REGISTRY))
@FAST
@given(
    value=st.one_of(
        st.sampled_from([1e300, -1e300, 1e308, -1e308, 1e30, 5e-324]),
        st.floats(allow_nan=False, allow_infinity=False),
    ),
    index=st.integers(0, 20),
)
def test_tracker_step_is_finite_or_flagged(name, value, index):
    tr = fc.tracker(name)
    r = fc.plant(name).ranges()
    target = 0.5 * (r.lower + r.upper)
    target[index % target.shape[0]] = value
    lo, hi = fc.plant(name).command_bounds
    u_next, info = tr.step(0.5 * (lo + hi), target)
    finite = fc.finite_tree(u_next) and fc.finite_tree(info)
    assert finite or info.status != 0
    assert np.all(np.isfinite(u_next))
    assert np.all(u_next >= lo - 1e-12) and np.all(u_next <= hi + 1e-12)
    if abs(value) > 1e12 * (1 + np.max(np.abs(r.upper - r.lower))):
        assert info.status & it.tracker.TrackerStatus.target_saturated


def test_tracker_huge_target_is_flagged_not_ok():
    tr = fc.tracker("maccepa")
    lo, hi = fc.plant("maccepa").command_bounds
    u_next, info = tr.step(0.5 * (lo + hi), [1e300, 1e300])
    status = it.tracker.TrackerStatus(info.status)
    assert status & it.tracker.TrackerStatus.target_saturated
    assert math.isfinite(info.damping) and np.all(np.isfinite(info.u_dot))
    assert np.all(np.isfinite(info.error)) and np.max(np.abs(info.error)) <= 1e3


def test_track_flags_a_diverging_simulation():
    robot = fc.plant("maccepa")
    tr = fc.tracker("maccepa")
    r = robot.ranges()
    target = np.tile(0.5 * (r.lower + r.upper), (20, 1))
    res = tr.track(target, [0.0, 1.0], simulate=True, x0=[0.0, 1e308])
    bad = ~np.all(np.isfinite(res.x[1:]), axis=1)
    assert bad.any()
    assert np.all(res.flagged(int(it.tracker.TrackerStatus.non_finite_state))[bad])


# -- settings and parameter classes name the field ---------------------------------------------------
SETTINGS = [NewtonSettings, it.TrackerSettings, ilqg.IlqgSettings]
WRONG = [[1], "x", None, 1 + 1j, 10**30, 1.5, object()]


@pytest.mark.parametrize("cls", SETTINGS, ids=lambda c: c.__name__)
@FAST
@given(data=st.data())
def test_settings_errors_name_the_field(cls, data):
    fields = cls().as_dict()
    name = data.draw(st.sampled_from(sorted(fields)))
    value = data.draw(st.sampled_from(WRONG))
    default = fields[name]
    try:
        s = cls(**{name: value})
    except (TypeError, ValueError) as e:
        assert name in str(e), str(e)
        assert "incompatible" not in str(e)
    else:  # an accepted value has the field's type
        got = getattr(s, name)
        # a tri-state setting (default None, e.g. IlqgSettings.second_order) takes a bool
        tri_state = default is None and (got is None or isinstance(got, bool))
        assert type(got) is type(default) or isinstance(default, list) or tri_state, (
            name,
            value,
            got,
        )
    with pytest.raises(TypeError, match="unknown setting 'no_such_field'"):
        cls(no_such_field=1)


@pytest.mark.parametrize("cls", SETTINGS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("flag", [True, np.True_], ids=["bool", "numpy_bool"])
def test_a_bool_is_no_number_of_a_setting(cls, flag):
    numeric = [
        n
        for n, d in cls().as_dict().items()
        if isinstance(d, (int, float)) and not isinstance(d, bool)
    ]
    assert numeric
    for name in numeric:
        with pytest.raises(TypeError, match=f"{cls.__name__}.{name} must be an? (int|float)"):
            cls(**{name: flag})
        s = cls()
        with pytest.raises(TypeError, match=f"{cls.__name__}.{name} must be"):
            setattr(s, name, flag)
    # NumPy's numbers are numbers
    name = numeric[0]
    d = cls().as_dict()[name]
    s = cls(**{name: np.int64(3) if isinstance(d, int) else np.float32(0.5)})
    assert getattr(s, name) == (3 if isinstance(d, int) else 0.5)


def test_a_numpy_bool_is_a_bool_setting():
    assert ilqg.IlqgSettings(second_order=np.True_).second_order is True
    s = ilqg.IlqgSettings()
    s.minimise_expected_cost = np.True_
    assert s.minimise_expected_cost is True


def test_settings_signature_documents_defaults():
    doc = ilqg.IlqgSettings.__init__.__doc__
    assert "max_iterations: typing.SupportsInt" in doc and "= 200" in doc, doc


@pytest.mark.parametrize(
    "kw, field",
    [
        ({"kind": 3}, "kind"),
        ({"kind": "torque_squared", "index": True}, "index"),
        ({"kind": "torque_squared", "index": 1.5}, "index"),
        ({"kind": "torque_squared", "weight": "a"}, "weight"),
        ({"kind": "torque_squared", "weight": np.True_}, "weight"),
        ({"kind": "terminal_squared_error", "target": None}, "target"),
        ({"kind": "terminal_squared_error", "target": 1 + 1j}, "target"),
    ],
)
def test_basis_types_are_checked_when_built(kw, field):
    with pytest.raises(TypeError, match=f"Basis.{field} must be"):
        ilqg.Basis(**kw)


def test_basis_constructors_check_types():
    with pytest.raises(TypeError, match="Basis.weight must be a real number, got 'a'"):
        ilqg.torque_squared(weight="a")
    with pytest.raises(TypeError, match="Basis.index must be an int"):
        ilqg.torque_squared(joint="0")
    b = ilqg.Basis("torque_squared", np.int64(-1), np.float32(0.0), np.float64(2.0))
    assert b.core().weight == 2.0


@pytest.mark.parametrize("name", sorted(REGISTRY))
@FAST
@given(data=st.data())
def test_plant_parameter_errors_name_the_parameter(name, data):
    cls = REGISTRY[name]
    field = data.draw(st.sampled_from(list(cls.info.params)))
    value = data.draw(st.sampled_from([[1.0], "x", None, 1 + 1j, math.nan, -1e300, [[1, 2], [3]]]))
    try:
        cls(**{field.name: value})
    except (TypeError, ValueError) as e:
        assert "incompatible" not in str(e)
        assert field.name in str(e) or "command" in str(e) or "inertia" in str(e), str(e)


# -- cost weights that make a basis unbounded ----------------------------------------------------------
@pytest.mark.parametrize(
    "kind",
    [
        "torque_squared",
        "terminal_squared_error",
        "running_squared_error",
        "command_squared",
        "command_rate_squared",
    ],
)
def test_negative_weight_of_a_squared_basis_is_rejected(kind):
    basis = ilqg.Basis(kind, index=-1 if kind in ("torque_squared", "command_squared") else 0)
    cost = ilqg.Cost(
        (ilqg.terminal_position_error(0.5), ilqg.Basis(basis.kind, basis.index, 0.0, -1.0))
    )
    with pytest.raises(ValueError, match="weight must be >= 0"):
        ilqg.solve(
            fc.plant("human_wrist"),
            [-0.17, 0.0],
            cost,
            horizon=0.05,
            u_previous=[0.5, 0.5] if kind == "command_rate_squared" else None,
        )


def test_huge_cost_target_is_rejected():
    cost = ilqg.Cost((ilqg.terminal_position_error(1e300),))
    with pytest.raises(ValueError, match="target"):
        ilqg.solve(fc.plant("human_wrist"), [-0.17, 0.0], cost, horizon=0.05)


@pytest.mark.parametrize(
    ("kw", "name"),
    [
        ({"dt": 5e-324}, "horizon"),
        ({"horizon": 1e9}, "horizon"),
        ({"settings": ilqg.IlqgSettings(max_iterations=10**9)}, "max_iterations"),
    ],
)
def test_ilqg_budgets_are_bounded(kw, name):
    cost = ilqg.Cost((ilqg.terminal_position_error(0.5),))
    with pytest.raises(ValueError, match=name):
        ilqg.solve(fc.plant("human_wrist"), [-0.17, 0.0], cost, **kw)


# -- unbounded work ---------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(REGISTRY))
@pytest.mark.parametrize("grid", [1, -1, 2.5, 10**4, None])
def test_ranges_grid_is_bounded(name, grid):
    with pytest.raises((ValueError, TypeError), match="grid_points"):
        fc.plant(name).ranges(grid)


def test_command_for_and_filter_orders_are_bounded():
    from impedance_transfer.emg import FilterSettings

    tr = fc.tracker("maccepa")
    with pytest.raises(ValueError, match="grid"):
        tr.command_for([0.0, 1.0], grid=10**4)
    with pytest.raises(ValueError, match="envelope_order"):
        FilterSettings(envelope_order=10**9)
    with pytest.raises(TypeError, match="envelope_order"):
        FilterSettings(envelope_order=1e9)


# -- live streams ---------------------------------------------------------------------------------------
@FAST
@given(
    stamps=st.lists(
        st.one_of(st.floats(), st.sampled_from([math.inf, -math.inf, math.nan, 1e300])),
        min_size=1,
        max_size=12,
    ),
    bad_sample=st.sampled_from([math.nan, math.inf, -math.inf, 1e300, 0.5]),
)
def test_online_pipeline_reports_bad_stream_data(stamps, bad_sample):
    pipe = fc._pipeline()
    n = len(stamps)
    x = np.full((n, 2), 0.3)
    x[0, 0] = bad_sample
    before = pipe.samples
    out = pipe.process(x, np.array(stamps))
    assert pipe.samples == before + n
    assert out.u is not None and np.all(np.isfinite(out.u))
    assert np.all(np.isfinite(out.activation)) and np.all(np.isfinite(out.phi_target))
    info = out.info
    assert info.bad_timestamps == int(np.sum(~np.isfinite(stamps)))
    if not math.isfinite(bad_sample):
        assert info.nan_samples >= 1


def test_online_pipeline_rejects_malformed_calls():
    pipe = fc._pipeline()
    x = np.full((3, 2), 0.3)
    with pytest.raises(ValueError, match="timestamps"):
        pipe.process(x, np.zeros((2, 3)))
    with pytest.raises(TypeError, match="timestamps"):
        pipe.process(x, np.zeros(3, dtype=complex))
    with pytest.raises(TypeError, match="samples"):
        pipe.process("abc")


# -- readers ---------------------------------------------------------------------------------------
def test_mat_with_an_unknown_data_type_is_rejected_before_scipy_parses_it(tmp_path):
    """A one-bit flip that turns a data tag's type into 1033: scipy.io.loadmat reads out of
    bounds on such a file (a segmentation fault); the structure check rejects it first."""
    import scipy.io
    from impedance_transfer.emg.io import RecordingError, read_biopatrec

    path = tmp_path / "flipped.mat"
    session = {"sF": 1000.0, "tdata": np.ones((15, 2, 1)), "mov": np.array(["rest"], dtype=object)}
    scipy.io.savemat(path, {"recSession": session}, do_compression=False)
    raw = path.read_bytes()
    tag = b"\x09\x00\x00\x00\xf0\x00\x00\x00"  # miDOUBLE, 240 bytes: tdata's 30 values
    assert raw.count(tag) == 1
    path.write_bytes(raw.replace(tag, b"\x09\x04\x00\x00\xf0\x00\x00\x00"))
    with pytest.raises(RecordingError, match=r"flipped\.mat: .*type 1033"):
        read_biopatrec(path)
    path.write_bytes(raw)  # the intact file still reads
    assert read_biopatrec(path).fs == 1000.0
