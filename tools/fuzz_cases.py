"""Randomised calls through the public Python API and the contract they are judged by.

Each *target* builds one call from a :class:`Source` of random choices: a plant method with
one argument corrupted (NaN, inf, 1e300, a wrong shape, a complex or string array, a command
outside the box), a settings struct with one bad field, a corrupted recording file, a live
stream chunk with bad samples or stamps. :func:`classify` runs the call and sorts its outcome:

- ``finite``: a result whose every number is finite;
- ``flagged``: a non-finite number inside a result whose status says the call failed;
- ``named_error``: ValueError / TypeError (or a subclass) whose message names the corrupted
  argument (the contract);
- ``unnamed_error``: ValueError / TypeError that does not name it;
- ``other_exception``: any other exception type escaping the API;
- ``nonfinite``: a non-finite number, not flagged, for finite input;
- ``accepted_invalid``: invalid input (non-finite, misshapen, outside the box) silently
  accepted, or a live stream that raised on stream data;
- ``memory``: MemoryError.

Crashes and hangs are classified by the campaign driver (``tools/fuzz_campaign.py``), which
runs the calls in subprocesses. The same targets drive the Hypothesis tests
(``tests/test_fuzz.py``) through :class:`HypothesisSource`.
"""

from __future__ import annotations

import atexit
import dataclasses
import io
import math
import os
import shutil
import tempfile
import warnings
import zipfile
from collections.abc import Callable, Sequence
from contextlib import redirect_stdout
from pathlib import Path
from typing import Any

import impedance_transfer as it
import numpy as np
from impedance_transfer import ilqg
from impedance_transfer.plants import REGISTRY, NewtonSettings
from impedance_transfer.studies.bounds import SIZE_BOUNDS

OUTCOMES = (
    "finite",
    "flagged",
    "named_error",
    "unnamed_error",
    "other_exception",
    "nonfinite",
    "accepted_invalid",
    "memory",
    "crash",
    "hang",
)
#: Outcomes that break the contract.
DEFECTS = (
    "unnamed_error",
    "other_exception",
    "nonfinite",
    "accepted_invalid",
    "memory",
    "crash",
    "hang",
)


# -- sources of random choices -----------------------------------------------------------------
class Source:
    """Random choices from a NumPy generator (the campaign)."""

    def __init__(self, seed: Sequence[int] | int) -> None:
        self.rng = np.random.default_rng(seed)

    def pick(self, seq: Sequence[Any]) -> Any:
        return seq[int(self.rng.integers(len(seq)))]

    def unit(self) -> float:
        return float(self.rng.random())

    def int(self, lo: int, hi: int) -> int:
        return int(self.rng.integers(lo, hi + 1))

    def coin(self, p: float = 0.5) -> bool:
        return bool(self.rng.random() < p)


class HypothesisSource(Source):
    """Random choices drawn by Hypothesis (``st.data()``), so failures shrink."""

    def __init__(self, data: Any) -> None:
        from hypothesis import strategies as st

        self.data, self.st = data, st

    def pick(self, seq: Sequence[Any]) -> Any:
        return seq[self.data.draw(self.st.integers(0, len(seq) - 1))]

    def unit(self) -> float:
        return float(self.data.draw(self.st.floats(0.0, 1.0)))

    def int(self, lo: int, hi: int) -> int:
        return int(self.data.draw(self.st.integers(lo, hi)))

    def coin(self, p: float = 0.5) -> bool:
        return bool(self.data.draw(self.st.booleans()))


@dataclasses.dataclass
class Call:
    """One call: ``fn()`` and what was done to its arguments.

    ``names``: the corrupted arguments (a named error mentions one of them; empty for a valid
    call). ``invalid``: the input is invalid (must raise). ``stream``: live stream data, which
    must never raise.
    """

    target: str
    fn: Callable[[], Any]
    names: tuple[str, ...] = ()
    invalid: bool = False
    stream: bool = False
    what: str = ""


# -- values ------------------------------------------------------------------------------------
NONFINITE = (math.nan, math.inf, -math.inf)
HUGE = (1e300, -1e300, 1e30, -1e30, 1e6, -1e6)
TINY = (5e-324, -5e-324, 1e-300)
BAD_TYPES: tuple[Any, ...] = ("x", None, [1.0], [[1.0, 2.0]], 1 + 1j, object(), {"a": 1})
BIG_INTS = (10**30, -(10**30), 2**63, 2**31)


def bad_scalar(src: Source) -> tuple[Any, bool]:
    """A scalar meant to break a float parameter: (value, finite float?)."""
    kind = src.int(0, 4)
    if kind == 0:
        return src.pick(NONFINITE), False
    if kind == 1:
        return src.pick(HUGE), True
    if kind == 2:
        return src.pick(TINY + (0.0, -1.0, -0.5)), True
    if kind == 3:
        return src.pick(BAD_TYPES), False
    return src.pick(BIG_INTS), True


def bad_int(src: Source) -> tuple[Any, bool]:
    """A value meant to break an integer parameter: (value, an int?)."""
    kind = src.int(0, 3)
    if kind == 0:
        return src.pick((-1, 0, -(10**9), 10**9, 2**31, 2**63, 10**30)), True
    if kind == 1:
        return src.pick((1.5, math.nan, math.inf, -math.inf, 1e300)), False
    if kind == 2:
        return src.pick(("3", None, [1], 1j, True)), False
    return src.pick((1, 2, 3, 5, 10)), True


def good_vector(src: Source, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return lo + (hi - lo) * np.array([src.unit() for _ in range(len(lo))])


def corrupt_array(
    src: Source, good: np.ndarray, may_batch: bool = True, optional: bool = False
) -> tuple[Any, bool, str]:
    """``good`` (shape (n,)), perhaps corrupted: (value, valid and finite?, what).

    ``optional``: the argument may be None (its default).
    """
    v, ok, what = _corrupt_array(src, good, may_batch)
    if optional and v is None:
        return v, True, "None (the default)"
    return v, ok, what


def _corrupt_array(src: Source, good: np.ndarray, may_batch: bool) -> tuple[Any, bool, str]:
    n = good.shape[0]
    kind = src.int(0, 11)
    if kind <= 2:  # valid: single row, batch or list
        if may_batch and src.coin():
            return np.tile(good, (src.int(1, 4), 1)), True, "batch"
        return (good.tolist() if src.coin() else good), True, "valid"
    if kind == 3:
        v = good.astype(float).copy()
        v[src.int(0, n - 1)] = src.pick(NONFINITE)
        return v, False, "non-finite"
    if kind == 4:
        v = good.astype(float).copy()
        v[src.int(0, n - 1)] = src.pick(HUGE)
        return v, True, "huge"
    if kind == 5:
        m = src.pick((0, n + 1, n + 3))
        if n == 1 and m > 0:  # (N,) is a batch of N rows when a row has one value
            return np.zeros(m), True, "batch of one-value rows"
        return np.zeros(m), False, "wrong length"
    if kind == 6:
        return np.zeros((2, 2, n)), False, "3-d"
    if kind == 7:
        return good.astype(complex) + 1j, False, "complex"
    if kind == 8:
        return np.array(["a"] * n), False, "strings"
    if kind == 9:
        return np.zeros((0, n)), True, "empty batch"  # an empty result or a named error
    if kind == 10:
        return src.pick((None, "abc", object(), [[1.0], [1.0, 2.0]])), False, "bad type"
    v = good.astype(float).copy()
    v[src.int(0, n - 1)] = src.pick(TINY)
    return v, True, "denormal"


#: Result fields that echo an input as received (documented), not computed values.
ECHOED = ("timestamps", "rate_limit")
#: Bound C++ classes whose numbers are results (not plants, trackers or settings).
RESULT_SUFFIXES = ("Result", "Info", "Derivatives", "History")


def finite_tree(obj: Any, depth: int = 0) -> bool:
    """Whether every number in a result (arrays, floats, containers, bound structs) is finite."""
    if obj is None or isinstance(obj, (str, bytes, bool, enumerate)):
        return True
    if isinstance(obj, (int, np.integer)):
        return True
    if isinstance(obj, (float, np.floating)):
        return math.isfinite(float(obj))
    if isinstance(obj, complex):
        return False
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc":
            return bool(np.all(np.isfinite(obj)))
        if obj.dtype.kind == "O":
            return all(finite_tree(v, depth + 1) for v in obj.ravel()[:1000])
        return True
    if depth > 3:
        return True
    if isinstance(obj, dict):
        return all(finite_tree(v, depth + 1) for v in obj.values())
    if isinstance(obj, (list, tuple)):
        return all(finite_tree(v, depth + 1) for v in obj[:2000])
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return all(
            finite_tree(getattr(obj, f.name), depth + 1)
            for f in dataclasses.fields(obj)
            if f.name not in ECHOED
        )
    cls = type(obj)
    if cls.__module__ == "impedance_transfer._core" and cls.__name__.endswith(RESULT_SUFFIXES):
        # a bound C++ result struct: its data properties
        for name in dir(obj):
            if name.startswith("_"):
                continue
            try:
                v = getattr(obj, name)
            except Exception:  # noqa: BLE001 - a property that needs arguments
                continue
            if callable(v) or isinstance(v, type) or name in ECHOED:
                continue
            if not finite_tree(v, depth + 1):
                return False
    return True


def flagged(obj: Any) -> bool:
    """Whether a result reports a failure in its status (then non-finite values are allowed)."""
    status = getattr(obj, "status", None)
    if status is None and isinstance(obj, tuple) and len(obj) == 2:
        status = getattr(
            obj[1], "status", obj[1] if isinstance(obj[1], (int, np.integer)) else None
        )
    if status is None:
        return False
    name = getattr(status, "name", None)
    if name is not None:
        return name not in ("converged", "ok", "singular")
    if isinstance(status, (int, np.integer)):
        return int(status) != 0
    if isinstance(status, np.ndarray):
        return bool(np.any(status != 0))
    if isinstance(status, list):
        return any(getattr(s, "name", "ok") not in ("converged", "ok", "singular") for s in status)
    return False


def classify(call: Call) -> tuple[str, str]:
    """Run a call: (outcome, detail)."""
    try:  # a call's prints kept off stdout, the campaign's channel to its workers
        with warnings.catch_warnings(), np.errstate(all="ignore"), redirect_stdout(io.StringIO()):
            warnings.simplefilter("ignore")
            result = call.fn()
    except MemoryError as e:
        return "memory", f"MemoryError: {str(e)[:120]}"
    except (ValueError, TypeError) as e:
        msg = str(e)
        detail = f"{type(e).__name__}: {msg[:160]}"
        if call.stream:
            return "accepted_invalid", "raised on stream data: " + detail
        low = msg.lower()
        if "incompatible function arguments" in low or "incompatible constructor" in low:
            return "unnamed_error", detail
        if not call.names or any(n.lower() in low for n in call.names):
            return "named_error", detail
        return "unnamed_error", detail
    except Exception as e:  # noqa: BLE001 - every other type escaping the API is classified
        return "other_exception", f"{type(e).__name__}: {str(e)[:160]}"
    if call.invalid and not call.stream:
        return "accepted_invalid", call.what
    if finite_tree(result):
        return "finite", ""
    if flagged(result):
        return "flagged", ""
    return "nonfinite", call.what


# -- shared objects ----------------------------------------------------------------------------
PLANT_NAMES = sorted(REGISTRY)
_PLANTS: dict[str, Any] = {}
_TRACKERS: dict[str, Any] = {}
_EMG: dict[str, Any] = {}


def plant(name: str) -> Any:
    if name not in _PLANTS:
        _PLANTS[name] = REGISTRY[name]()
    return _PLANTS[name]


def tracker(name: str) -> Any:
    if name not in _TRACKERS:
        _TRACKERS[name] = it.Tracker(plant(name))
    return _TRACKERS[name]


def box(p: Any) -> tuple[np.ndarray, np.ndarray]:
    return p.command_bounds


def command(src: Source, p: Any) -> tuple[Any, bool, str]:
    """A command for p: inside the box, outside it, or corrupted."""
    lo, hi = box(p)
    good = good_vector(src, lo, hi)
    if src.coin(0.15):  # outside the box (finite)
        v = good.copy()
        i = src.int(0, len(v) - 1)
        v[i] = src.pick((hi[i] + 1.0, lo[i] - 1.0, 1e6, -1e6, 1e300))
        return v, False, "outside the box"
    return corrupt_array(src, good)


# -- plants ------------------------------------------------------------------------------------
def t_plant_init(src: Source) -> Call:
    cls = REGISTRY[src.pick(PLANT_NAMES)]
    fields = list(cls.info.params)
    f = src.pick(fields)
    if f.shape:
        default = np.asarray(f.default, dtype=float)
        v, ok, what = corrupt_array(src, default.ravel(), may_batch=False)
        if isinstance(v, np.ndarray) and v.size == default.size and ok:
            v = v.reshape(default.shape)
    else:
        v, ok = bad_scalar(src)
        what = repr(v)
    return Call("plant.__init__", lambda: cls(**{f.name: v}), (f.name,), what=str(what))


def t_plant_method(src: Source) -> Call:
    name = src.pick(PLANT_NAMES)
    p = plant(name)
    P = p.P
    method = src.pick(
        (
            "torque",
            "torque_derivatives",
            "stiffness",
            "equilibrium",
            "impedance",
            "features",
            "impedance_at_state",
            "state_derivative",
            "step",
            "simulate",
            "closed_form",
        )
    )
    q_good = np.array([src.unit() * 2 - 1 for _ in range(P)])
    qd_good = np.array([src.unit() * 10 - 5 for _ in range(P)])
    which = src.int(0, 3)  # the argument to corrupt (0: the command)
    if method in ("impedance", "features", "closed_form") or (method, which) == ("equilibrium", 2):
        which = 0  # these take the command alone
    u, u_ok, u_what = command(src, p)
    if which != 0:
        lo, hi = box(p)
        u, u_ok, u_what = good_vector(src, lo, hi), True, ""
    opt_q = method in ("stiffness", "equilibrium")  # q (q_init) may be None there
    q, q_ok, q_what = (
        corrupt_array(src, q_good, optional=opt_q) if which == 1 else (q_good, True, "")
    )
    qd, qd_ok, qd_what = (
        corrupt_array(src, qd_good, optional=method == "stiffness")
        if which == 2
        else (qd_good, True, "")
    )
    ok = u_ok and q_ok and qd_ok
    what = f"{method}: {u_what or q_what or qd_what}"
    arg = {0: "u", 1: "q", 2: "qdot", 3: "u"}[which]
    if method == "torque":
        fn: Callable[[], Any] = lambda: p.torque(q, qd, u)
    elif method == "torque_derivatives":
        fn = lambda: p.torque_derivatives(q, qd, u)
    elif method == "stiffness":
        if qd is None:
            ok = q_ok and u_ok  # qdot None: the default, 0
        fn = lambda: p.stiffness(q, u, qd)
    elif method == "equilibrium":
        te = None
        if which == 3:
            te, ok, w = corrupt_array(src, np.zeros(P), may_batch=False, optional=True)
            arg, what = "tau_ext", f"{method}: tau_ext {w}"
        fn = lambda: p.equilibrium(u, tau_ext=te)
        if which == 1:
            arg = "q_init"
            fn = lambda: p.equilibrium(u, q_init=q)
    elif method == "impedance":
        fn = lambda: p.impedance(u)
    elif method == "features":
        fn = lambda: p.features(u)
    elif method == "impedance_at_state":
        x = np.concatenate([q_good, qd_good])
        if which in (1, 2):
            x, ok, w = corrupt_array(src, x)
            arg, what = "x", f"{method}: x {w}"
        fn = lambda: p.impedance_at_state(x, u)
    elif method in ("state_derivative", "step"):
        x = np.concatenate([q_good, qd_good])
        if which in (1, 2):
            x, ok, w = corrupt_array(src, x)
            arg, what = "x", f"{method}: x {w}"
        if method == "state_derivative":
            fn = lambda: p.state_derivative(x, u)
        else:
            dt: Any = 1e-3
            if which == 3:
                dt, ok = bad_scalar(src)
                ok = ok and isinstance(dt, float) and 0 < dt <= 1.0
                arg, what = "dt", f"step: dt = {dt!r}"
            fn = lambda: p.step(x, u, dt)
    elif method == "simulate":
        x0 = np.concatenate([q_good, qd_good])
        T = src.int(0, 20)
        lo, hi = box(p)
        U: Any = np.array([good_vector(src, lo, hi) for _ in range(T)]).reshape(T, p.S)
        dt = 1e-3
        kw: dict[str, Any] = {}
        if which == 0 and T > 0:
            U = np.tile(u, (T, 1)) if isinstance(u, np.ndarray) and u.shape == (p.S,) else u
            arg = "U"
        elif which == 0:
            ok, what = True, "simulate: no steps"  # T = 0: the valid empty command sequence
        elif which == 1:
            x0, ok, w = corrupt_array(src, x0, may_batch=False)
            arg, what = "x0", f"simulate: x0 {w}"
        elif which == 2:
            dt, ok = bad_scalar(src)
            ok = ok and isinstance(dt, float) and 0 < dt <= 1.0
            arg, what = "dt", f"simulate: dt = {dt!r}"
        elif p.has_servo:
            a, ok = bad_scalar(src)
            kw = {"servo": True, "servo_alpha": a}
            x0 = np.concatenate([x0, np.zeros(2 * p.S)])  # with the servo states
            ok = ok and isinstance(a, float) and 0 < a <= 1e4
            arg, what = "servo_alpha", f"simulate: servo_alpha = {a!r}"
        fn = lambda: p.simulate(x0, U, dt, **kw)
    else:
        if not p.has_closed_form:
            fn = lambda: p.features(u)
        else:
            fn = lambda: (p.closed_form_equilibrium(u), p.closed_form_stiffness(u))
    return Call(f"plant.{method}", fn, (arg,), invalid=not ok, what=what)


def t_ranges(src: Source) -> Call:
    p = plant(src.pick(PLANT_NAMES))
    g = src.pick((-5, -1, 0, 1, 2, 3, 4, 1000, 10**9, 2.5, math.nan, "10", None))
    ok = isinstance(g, int) and not isinstance(g, bool) and 2 <= g and g**p.S <= 10**6
    return Call("plant.ranges", lambda: p.ranges(g), ("grid_points",), invalid=not (ok or g == 0))


def t_newton_settings(src: Source) -> Call:
    p = plant(src.pick(PLANT_NAMES))
    fields = list(NewtonSettings().as_dict())
    f = src.pick(fields)
    v, _ = bad_int(src) if isinstance(NewtonSettings().as_dict()[f], int) else bad_scalar(src)
    lo, hi = box(p)
    u = 0.5 * (lo + hi)
    return Call(
        "plant.NewtonSettings", lambda: p.equilibrium(u, settings=NewtonSettings(**{f: v})), (f,)
    )


# -- tracker -----------------------------------------------------------------------------------
def t_tracker_settings(src: Source) -> Call:
    name = src.pick(PLANT_NAMES)
    d = it.TrackerSettings().as_dict()
    f = src.pick(list(d))
    if isinstance(d[f], int) and not isinstance(d[f], bool):
        v, _ = bad_int(src)
    elif isinstance(d[f], list):
        v = src.pick(([1.0], [math.nan], [1.0, 2.0, 3.0, 4.0, 5.0], "q0", [1], 1e300, -1.0, ["zz"]))
    else:
        v, _ = bad_scalar(src)
    return Call(
        "tracker.__init__",
        lambda: it.Tracker(plant(name), it.TrackerSettings(**{f: v})),
        (f,),
    )


def target_features(src: Source, name: str) -> tuple[np.ndarray, bool, str]:
    r = plant(name).ranges()
    good = r.lower + (r.upper - r.lower) * np.array([src.unit() for _ in r.lower])
    v, ok, what = corrupt_array(src, good, may_batch=False)
    return v, ok, what


def t_tracker_step(src: Source) -> Call:
    name = src.pick(PLANT_NAMES)
    tr = tracker(name)
    tgt, ok, what = target_features(src, name)
    if src.coin(0.3):
        u_bad, u_ok, u_what = command(src, plant(name))
        return Call(
            "tracker.step",
            lambda: tr.step(u_bad, tgt),
            ("u", "phi_target"),
            invalid=not (ok and u_ok),
            what=f"{u_what}, {what}",
        )
    lo, hi = box(plant(name))
    u = good_vector(src, lo, hi)
    return Call("tracker.step", lambda: tr.step(u, tgt), ("phi_target",), not ok, what=what)


def t_tracker_track(src: Source) -> Call:
    name = src.pick(PLANT_NAMES)
    p, tr = plant(name), tracker(name)
    lo, hi = box(p)
    T = src.int(0, 30)
    tgt_row, ok, what = target_features(src, name)
    r = p.ranges()
    tgt: Any = np.tile(0.5 * (r.lower + r.upper), (T, 1))
    if T and isinstance(tgt_row, np.ndarray) and tgt_row.shape == (tgt.shape[1],):
        tgt = tgt.astype(tgt_row.dtype)
        tgt[src.int(0, T - 1)] = tgt_row
    elif T:
        tgt = tgt_row
    else:
        ok = True
    u0 = good_vector(src, lo, hi)
    kind = src.int(0, 3)
    if kind == 0:
        return Call("tracker.track", lambda: tr.track(tgt, u0), ("phi_target",), not ok, what=what)
    valid = np.tile(0.5 * (r.lower + r.upper), (3, 1))
    if kind == 1:
        u, ok, what = command(src, p)
        return Call("tracker.track", lambda: tr.track(valid, u), ("u_init",), not ok, what=what)
    if kind == 2:
        a, ok = bad_scalar(src)
        servo = p.has_servo
        ok = ok and isinstance(a, float) and 0 < a <= 1e4
        t2 = np.tile(0.5 * (r.lower + r.upper), (5, 1))
        return Call(
            "tracker.track",
            lambda: tr.track(t2, u0, simulate=True, servo=servo, servo_alpha=a),
            ("servo_alpha",),
            invalid=not ok,
        )
    x0 = np.zeros(2 * p.P + (2 * p.S if False else 0))
    x0v, ok, what = corrupt_array(src, x0, may_batch=False, optional=True)
    t2 = np.tile(0.5 * (r.lower + r.upper), (5, 1))
    return Call(
        "tracker.track", lambda: tr.track(t2, u0, simulate=True, x0=x0v), ("x0",), not ok, what=what
    )


def t_command_for(src: Source) -> Call:
    name = src.pick(PLANT_NAMES)
    tr = tracker(name)
    tgt, ok, what = target_features(src, name)
    if src.coin(0.5):
        return Call(
            "tracker.command_for",
            lambda: tr.command_for(tgt, refine_steps=10),
            ("phi_target",),
            not ok,
            what=what,
        )
    r = plant(name).ranges()
    mid = 0.5 * (r.lower + r.upper)
    g = src.pick((-3, -1, 1, 2, 3, 10, 10**4, 10**9, 2.5, math.nan, "5", None))
    steps = src.pick((0, 10, -1, 10**12, 1.5, None))
    arg = src.pick(("grid", "refine_steps"))
    if arg == "grid":
        ok = isinstance(g, int) and not isinstance(g, bool) and 2 <= g <= 100
        return Call(
            "tracker.command_for",
            lambda: tr.command_for(mid, grid=g, refine_steps=10),
            ("grid",),
            invalid=not ok,
        )
    ok = isinstance(steps, int) and 0 <= steps <= 10**6
    return Call(
        "tracker.command_for",
        lambda: tr.command_for(mid, grid=5, refine_steps=steps),
        ("refine_steps",),
        invalid=not ok,
    )


# -- ILQG --------------------------------------------------------------------------------------
ILQG_PLANTS = ("human_wrist", "maccepa", "edinburgh_sea")


def t_ilqg(src: Source) -> Call:
    name = src.pick([n for n in ILQG_PLANTS if n in REGISTRY] or PLANT_NAMES[:1])
    p = plant(name)
    P = p.P
    x0 = np.zeros(2 * P)
    x0[0] = -0.17
    bases = [ilqg.terminal_position_error(0.0, weight=1.0), ilqg.torque_squared(weight=1e-3)]
    kw: dict[str, Any] = {"horizon": 0.05, "dt": 0.01}
    names: tuple[str, ...] = ()
    ok = True
    kind = src.int(0, 6)
    settings = ilqg.IlqgSettings(max_iterations=30)
    first_basis: Callable[[], ilqg.Basis] | None = None
    if kind == 0:
        x0, ok, what = corrupt_array(src, x0, may_batch=False)
        names = ("x0",)
    elif kind == 1:
        f = src.pick(list(ilqg.IlqgSettings().as_dict()))
        d = ilqg.IlqgSettings().as_dict()[f]
        v = (
            bad_int(src)[0]
            if isinstance(d, int) and not isinstance(d, bool)
            else bad_scalar(src)[0]
        )
        if f == "max_iterations" and isinstance(v, int) and v > 50:
            v = src.pick((10**9, 10**30, 2**31))  # huge budgets must be refused, not run
        names = (f,)

        def fn() -> Any:
            s = ilqg.IlqgSettings(**{f: v})
            return ilqg.solve(p, x0, ilqg.Cost(tuple(bases)), settings=s, **kw)

        return Call("ilqg.settings", fn, names)
    elif kind == 2:
        w, _ = bad_scalar(src)
        t, _ = bad_scalar(src)
        which = src.pick(("weight", "target"))
        kindname = src.pick(
            ("torque_squared", "terminal_squared_error", "command_squared", "running_squared_error")
        )
        index = 0 if kindname != "torque_squared" else -1
        extra = {"weight": w} if which == "weight" else {"target": t}

        def make() -> ilqg.Basis:  # built in the call: a Basis checks its types when built
            return ilqg.Basis(kindname, index=index, **extra)

        first_basis = make
        names = (which,)
        v = w if which == "weight" else t
        ok = (
            isinstance(v, (int, float))
            and not isinstance(v, bool)
            and math.isfinite(v)
            and (which == "target" or v >= 0)
        )
        if which == "target" and isinstance(v, float) and abs(v) > 1e150:
            ok = False  # squares overflow
    elif kind == 3:
        dt, dok = bad_scalar(src)
        kw = {"horizon": 0.05 if src.coin() else dt, "dt": dt}
        names = ("dt", "horizon")
        ok = dok and isinstance(dt, float) and 0 < dt <= 10.0
        if ok and kw["horizon"] != dt:  # 0.05 s must be a whole number of at most 10^6 steps
            n = 0.05 / dt
            ok = n <= 1e6 and abs(round(n) * dt - 0.05) <= 1e-9 * 0.05
    elif kind == 4:
        m, mok = bad_scalar(src)
        kw["noise"] = ilqg.Noise(multiplicative=m)
        names = ("noise", "multiplicative")
        if isinstance(m, list) and len(m) == 1:  # one value as a list
            m, mok = m[0], True
        ok = mok and isinstance(m, (int, float)) and not isinstance(m, bool) and 0 <= m <= 100
    elif kind == 5:
        lo, hi = box(p)
        U, ok, what = corrupt_array(src, 0.5 * (lo + hi), may_batch=False, optional=True)
        names = ("u_init",)
        kw["u_init"] = U
    else:
        h = src.pick((0.05, 1e9, -1.0, 0.0, math.nan, 1e300, 0.051))
        kw["horizon"] = h
        names = ("horizon",)
        ok = h in (0.05,)

    def solve() -> Any:
        first = [first_basis()] if first_basis is not None else []
        return ilqg.solve(p, x0, ilqg.Cost((*first, *bases)), settings=settings, **kw)

    return Call("ilqg.solve", solve, names, invalid=not ok)


# -- MWAL --------------------------------------------------------------------------------------
def _toy_forward(w: np.ndarray, x0: np.ndarray, warm: Any) -> Any:
    from impedance_transfer.mwal import ForwardResult

    w = np.asarray(w, dtype=float)
    psi = 1.0 / (1.0 + np.abs(w)) + 0.01 * np.abs(x0[:, :1])
    return ForwardResult(psi=psi)


def _toy_bases(X: np.ndarray, U: np.ndarray) -> np.ndarray:
    return np.stack([np.mean(X[:, :, 0] ** 2, axis=1), np.mean(U[:, :, 0] ** 2, axis=1)], axis=1)


def t_mwal(src: Source) -> Call:
    from impedance_transfer.mwal import Demonstrations, MWALSettings, mwal

    J, T = src.int(1, 3), src.int(1, 4)
    X = np.ones((J, T + 1, 2)) * 0.1
    U = np.ones((J, T, 1)) * 0.2
    kind = src.int(0, 2)
    if kind == 0:
        X2, ok, what = corrupt_array(src, X.ravel(), may_batch=False)
        if ok and isinstance(X2, np.ndarray) and X2.size == X.size:
            X2 = X2.reshape(X.shape)

        def fn() -> Any:
            return mwal(Demonstrations(X2, U), _toy_bases, _toy_forward, MWALSettings(iterations=3))

        try:
            shape_ok = np.ndim(X2) == 3 and np.shape(X2)[:2] == X.shape[:2]  # any NX is valid
        except ValueError:  # ragged
            shape_ok = False
        if what == "3-d":  # zeros of another NX: valid demonstrations when J and T fit
            ok = True
        return Call("mwal", fn, ("states", "bases"), invalid=not (ok and shape_ok))
    f = src.pick(["alpha", "iterations", "tol", "w_init"])
    if f == "iterations":
        v, _ = bad_int(src)
        if isinstance(v, int) and v > 100:
            v = src.pick((10**9, 10**30))
    elif f == "w_init":
        v = src.pick(((1.0, -1.0), (math.nan, 1.0), (1.0,), (0.0, 0.0), (1e300, 1e300), "ab"))
    else:
        v, _ = bad_scalar(src)

    def fn2() -> Any:
        s = MWALSettings(**{f: v})
        return mwal(Demonstrations(X, U), _toy_bases, _toy_forward, s)

    return Call("mwal", fn2, (f,))


# -- EMG ---------------------------------------------------------------------------------------
def t_emg_filter(src: Source) -> Call:
    from impedance_transfer.emg import EmgFilter, FilterSettings

    d = dataclasses.asdict(FilterSettings())
    kind = src.int(0, 2)
    if kind == 0:
        f = src.pick(list(d))
        if f in ("band_order", "envelope_order"):
            v, _ = bad_int(src)
            if isinstance(v, int) and v > 20:
                v = src.pick((10**9, 10**6, 1e9))
        elif f == "band":
            v = src.pick(
                ((20.0,), (math.nan, 100.0), (100.0, 20.0), (-1.0, 10.0), "ab", (1e300, 1e301))
            )
        else:
            v, _ = bad_scalar(src)

        def fn() -> Any:
            return EmgFilter(1000.0, FilterSettings(**{f: v})).causal(np.ones((50, 2)))

        return Call("emg.FilterSettings", fn, (f, "settings"))
    if kind == 1:
        fs, ok = bad_scalar(src)
        if src.coin(0.3):
            fs = src.pick((1e300, 1e30, 1e12, 5e-324))
        return Call("emg.EmgFilter", lambda: EmgFilter(fs).causal(np.ones((50, 2))), ("fs",))
    filt = _EMG.setdefault("filter", EmgFilter(1000.0))
    x, ok, what = corrupt_array(src, np.ones(2) * 0.3, may_batch=False)
    if what == "wrong length" and np.size(x) > 0:
        ok = True  # another number of channels: the filters take any
    method = src.pick(("offline", "causal"))
    data: Any = np.tile(x, (40, 1)) if isinstance(x, np.ndarray) and x.ndim == 1 else x
    return Call(f"emg.{method}", lambda: getattr(filt, method)(data), ("x",), not ok, what=what)


def t_mapping(src: Source) -> Call:
    from impedance_transfer.emg.mapping import ActivationToImpedance

    m = _EMG.setdefault("mapping", ActivationToImpedance(plant("maccepa")))
    a, ok, what = corrupt_array(src, np.array([src.unit(), src.unit()]))
    if src.coin(0.2):
        a, ok, what = src.pick((0.5, [0.5], np.array([0.5]))), False, "one activation"
    if outside_unit(a):
        ok = False
    return Call("emg.robot_targets", lambda: m.robot_targets(a), ("activation",), not ok, what=what)


def outside_unit(a: Any) -> bool:
    """Whether a real array has values outside [0, 1] (the wrist's command box)."""
    if not isinstance(a, np.ndarray) or a.dtype.kind not in "fiu" or a.size == 0:
        return False
    return bool(np.any((a < -1e-9) | (a > 1 + 1e-9)))  # the box tolerance of check_commands


def _pipeline() -> Any:
    from impedance_transfer.emg import EmgFilter, Normaliser
    from impedance_transfer.emg.mapping import ActivationToImpedance
    from impedance_transfer.streaming import OnlinePipeline

    if "pipeline" not in _EMG:
        fs = 500.0
        robot = plant("maccepa")
        tr = it.Tracker(robot, it.TrackerSettings(dt=1.0 / fs))
        lo, hi = box(robot)
        _EMG["pipeline"] = OnlinePipeline(
            EmgFilter(fs),
            Normaliser(rest=np.zeros(2), mvc=np.ones(2)),
            ActivationToImpedance(robot),
            tracker=tr,
            u_init=0.5 * (lo + hi),
        )
    return _EMG["pipeline"]


def t_online(src: Source) -> Call:
    pipe = _pipeline()
    n = src.int(0, 12)
    x = np.abs(np.array([[src.unit(), src.unit()] for _ in range(n)])).reshape(n, 2)
    t0 = pipe.samples / 500.0 + 100.0
    ts: Any = t0 + np.arange(n) / 500.0
    kind = src.int(0, 6)
    if kind == 0 and n:
        x[src.int(0, n - 1), src.int(0, 1)] = src.pick(NONFINITE + HUGE)
    elif kind == 1 and n:
        ts = ts.copy()
        ts[src.int(0, n - 1)] = src.pick(NONFINITE + HUGE + (-1.0, 0.0))
    elif kind == 2 and n:
        ts = ts[::-1].copy()
    elif kind == 3 and n:
        ts = ts + src.pick((1.0, 1e6, 1e300, -1e300))
    elif kind == 4:
        ts = None
    elif kind == 5:
        bad = src.pick(("2d", "short", "complex", "strings"))
        if bad == "2d":
            tsb: Any = np.tile(ts, (2, 1))
        elif bad == "short":
            tsb = ts[: max(0, n - 1)] if n else np.zeros(1)
        elif bad == "complex":
            tsb = ts.astype(complex)
        else:
            tsb = np.array(["a"] * n)
        return Call(
            "online.process",
            lambda: pipe.process(x, tsb),
            ("timestamps",),
            invalid=n > 0 or bad in ("2d", "short", "complex"),  # 0 string stamps are 0 floats
        )
    else:
        bad_x = src.pick((np.zeros((n, 3)), np.zeros((n, 2, 1)), x.astype(complex), "abc"))
        return Call("online.process", lambda: pipe.process(bad_x, ts), ("samples",), invalid=True)
    return Call("online.process", lambda: pipe.process(x, ts), (), stream=True)


# -- readers -----------------------------------------------------------------------------------
def _tmpdir() -> Path:
    if "tmp" not in _EMG:
        _EMG["tmp"] = Path(tempfile.mkdtemp(prefix="it-fuzz-"))
        atexit.register(shutil.rmtree, _EMG["tmp"], ignore_errors=True)
    return Path(_EMG["tmp"])


def _valid_file(kind: str, path: Path, src: Source) -> None:
    from impedance_transfer.emg.io import EmgRecording, write_csv, write_npz

    n = src.int(1, 30)
    rec = EmgRecording(np.ones((n, 2)) * 0.1, 1000.0, ("flexor", "extensor"))
    if kind == "csv":
        write_csv(rec, path)
    elif kind == "npz":
        write_npz(rec, path)
    else:
        import scipy.io

        sess = {
            "sF": src.pick((1000.0, 1e300, -5.0, 0.0, math.nan, 2000.0, "abc", np.zeros(0))),
            "tdata": src.pick((np.ones((n, 2, 1)), np.zeros((0, 2, 1)), np.ones((n, 2, 1)))),
            "mov": np.array(["rest"], dtype=object),
            "nR": src.pick((1.0, -5.0, 2.5, 3.0, math.nan)),
            "cT": src.pick((1.0, -1.0, 2.0)),
            "rT": 0.0,
        }
        scipy.io.savemat(path, {"recSession": sess}, do_compression=src.coin())


def t_reader(src: Source) -> Call:
    from impedance_transfer.emg.io import read_emg

    kind = src.pick(("csv", "npz", "mat"))
    path = _tmpdir() / f"rec{os.getpid()}_{src.int(0, 10**6)}.{kind}"
    _valid_file(kind, path, src)
    raw = bytearray(path.read_bytes())
    mutation = src.int(0, 6)
    if mutation == 1 and raw:  # byte flips
        for _ in range(src.int(1, 8)):
            i = src.int(0, len(raw) - 1)
            raw[i] ^= 1 << src.int(0, 7)
    elif mutation == 2:  # truncated
        raw = raw[: src.int(0, max(0, len(raw) - 1))]
    elif mutation == 3:  # non-UTF-8 / garbage
        raw = bytearray(b"\xff\xfe\x00garbage\x80\x81") + raw[:20]
    elif mutation == 4:  # another format renamed
        buf = io.BytesIO()
        np.save(buf, np.ones((4, 2)))
        raw = bytearray(buf.getvalue())
    elif mutation == 5 and kind == "npz":  # a member flipped inside the zip (CRC)
        z = io.BytesIO()
        with zipfile.ZipFile(z, "w") as zf:
            zf.writestr("emg.npy", b"\x93NUMPY" + bytes(src.int(0, 60)))
            zf.writestr("fs.npy", b"junk")
        raw = bytearray(z.getvalue())
    elif mutation == 6:
        raw = bytearray()
    path.write_bytes(bytes(raw))

    def fn() -> Any:
        try:
            return read_emg(path, fs=1000.0) if kind == "csv" else read_emg(path)
        finally:
            path.unlink(missing_ok=True)

    return Call("io.read_emg", fn, (path.name, str(path)))


def t_trial_reader(src: Source) -> Call:
    from impedance_transfer.emg.io import TrialRecording, read_trial, write_trial

    kind = src.pick(("csv", "npz"))
    path = _tmpdir() / f"trial{os.getpid()}_{src.int(0, 10**6)}.{kind}"
    n = src.int(2, 40)
    t = np.arange(n) / 500.0
    rec = TrialRecording(
        t, 0.1 * t, np.full((n, 2), 0.2), start_position_deg=-10.0, impact_time=t[-1]
    )
    write_trial(rec, path)
    raw = bytearray(path.read_bytes())
    mutation = src.int(0, 5)
    if mutation == 1 and kind == "csv":  # impossible metadata
        key = src.pick(("sample_rate", "impact_time", "start_position_deg", "angle_unit"))
        value = src.pick(("1e300", "-5", "nan", "abc", "inf", "", "1e-300"))
        raw = bytearray(f"# {key}: {value}\n".encode()) + raw
    elif mutation == 2 and raw:
        for _ in range(src.int(1, 8)):
            i = src.int(0, len(raw) - 1)
            raw[i] ^= 1 << src.int(0, 7)
    elif mutation == 3:
        raw = raw[: src.int(0, max(0, len(raw) - 1))]
    elif mutation == 4:
        raw = bytearray(b"\xff\xfe\x00\x81") + raw
    elif mutation == 5:
        raw = bytearray()
    path.write_bytes(bytes(raw))

    def fn() -> Any:
        try:
            return read_trial(path, expected_rate=500.0 if src.coin() else None)
        finally:
            path.unlink(missing_ok=True)

    return Call("io.read_trial", fn, (path.name, str(path)))


# -- hitting, calibration, metrics -------------------------------------------------------------
def t_misc(src: Source) -> Call:
    from impedance_transfer.hitting import impact_metrics

    kind = src.int(0, 3)
    if kind == 0:
        n = src.pick((0, 1, 2, 5, 20))
        t = np.arange(n) * 0.01
        X: Any = np.column_stack([np.linspace(-0.2, 0.1, n), np.ones(n)]) if n else np.zeros((0, 2))
        if src.coin(0.3):
            X = src.pick((np.zeros(5), np.zeros((5, 1)), X.astype(complex) if n else "x"))
        qt = src.pick((0.0, math.nan, 1e300))
        return Call(
            "hitting.impact_metrics",
            lambda: impact_metrics(t, X, qt),
            ("X", "t", "q_target", "trajectory"),
            invalid=math.isnan(qt),
        )
    if kind == 1:
        from impedance_transfer.studies.table1.calibration import capability_targets

        e = src.pick(("wrist", None, 3, plant("maccepa"), plant("human_wrist")))
        return Call("calibration.capability_targets", lambda: capability_targets(e), ("expert",))
    if kind == 2:
        from impedance_transfer.studies.teleoperation.metrics import command_grid

        pts = src.pick((2, 3, 0, -1, 10**6, 10**9, 2.5, "3"))
        return Call(
            "metrics.command_grid", lambda: command_grid([0.0, 0.0], [1.0, 1.0], pts), ("points",)
        )
    try:  # the command-mapping route (pipeline.routes; transfer in older trees)
        from impedance_transfer.pipeline.routes import map_commands
    except ImportError:
        from impedance_transfer.transfer import map_commands  # type: ignore[no-redef]

    u, ok, what = corrupt_array(src, np.array([src.unit(), src.unit()]))
    return Call(
        "transfer.map_commands",
        lambda: map_commands(plant("human_wrist"), plant("maccepa"), u),
        ("u_expert",),
        invalid=not ok or outside_unit(u),
        what=what,
    )


# -- the classes of the independent campaign: sizes, exception types, overflow, names, the
# bound C++ tracker, values inside files, the command line -----------------------------------
#: Documented bounds (docs/reliability.md) that the size generators probe at and past.
SWEEP_MAX_VALUES = 10**5
SWEEP_MAX_CONFIGURATIONS = 10**5
REACHABLE_MAX_SAMPLES = 10**5
REACHABLE_MAX_PAIRS = 3 * 10**7
ELLIPSE_MAX_POINTS = 10**4
BIOPATREC_MAX_REPETITIONS = 10**4


def _sizes_around(bound: int) -> tuple[Any, ...]:
    """Sizes at and past a bound, small ones, and values of the wrong type."""
    return (1, 2, 10, bound, bound + 1, 10 * bound, 10**12, 10**30, 0, -1)


def _toml_count(gen: str, n: int) -> Any:
    if gen == "range":
        return {"range": [0, n]}
    if gen == "range_step":
        return {"range": [0, 7 * n, 7]}
    if gen == "range_down":
        return {"range": [n, 0, -1]}
    if gen == "linspace":
        return {"linspace": [0.1, 0.5, n]}
    return {"geomspace": [0.1, 10.0, n]}


def t_sizes(src: Source) -> Call:
    """Every size argument at and past its bound (and of the wrong type)."""
    from impedance_transfer import endpoint, reachable
    from impedance_transfer.sweep import config as sweep_config

    kind = src.int(0, 5)
    if kind == 0:  # one value list of a sweep
        gen = src.pick(("range", "range_step", "range_down", "linspace", "geomspace"))
        n = src.pick(_sizes_around(SWEEP_MAX_VALUES)[:-2] + (1, 3))
        key = "seed"
        spec = _toml_count(gen, n)
        return Call(
            "sizes.sweep_values",
            lambda: len(sweep_config.expand_values(key, spec)),
            (key,),
            invalid=n > SWEEP_MAX_VALUES,
            what=f"{gen} of {n} values",
        )
    if kind == 1:  # combinations
        m, k = src.pick(((5, 2), (30, 15), (40, 20), (17, 8), (100, 50), (20, 10)))
        count = math.comb(m, k)
        spec = {"combinations": [list(range(m)), k]}
        return Call(
            "sizes.sweep_values",
            lambda: len(sweep_config.expand_values("pair", spec)),
            ("pair",),
            invalid=count > SWEEP_MAX_VALUES,
            what=f"combinations of {count}",
        )
    if kind == 2:  # a grid's configurations
        sizes = [src.pick((1, 3, 10, 316, 1000, 10**5, 10**5 + 1)) for _ in range(src.int(1, 3))]
        configs = [{"x": i} for i in range(src.pick((1, 2, 10)))]
        total = math.prod(sizes) * len(configs)
        doc = {
            "study": "pkg.mod:fn",
            "configs": configs,
            "grid": {f"k{i}": {"range": [0, s]} for i, s in enumerate(sizes)},
        }
        if src.coin(0.3):  # several parts
            doc = {"study": "pkg.mod:fn", "part": [{"grid": dict(doc["grid"])}] * src.int(1, 3)}
            total = math.prod(sizes) * len(doc["part"])

        def configurations() -> Any:
            return len(sweep_config.spec_from_dict(doc).configurations())

        return Call(
            "sizes.sweep_configurations",
            configurations,
            ("configurations", "values per list"),
            invalid=total > SWEEP_MAX_CONFIGURATIONS or max(sizes) > SWEEP_MAX_VALUES,
            what=f"{total} configurations",
        )
    if kind == 3:
        p = plant(src.pick(PLANT_NAMES))
        n = src.pick((1, 16, 4096, REACHABLE_MAX_SAMPLES, REACHABLE_MAX_SAMPLES + 1, 10**9))
        return Call(
            "sizes.reachable_features",
            lambda: reachable.reachable_features(p, n).phi.shape,
            ("n",),
            invalid=n > REACHABLE_MAX_SAMPLES,
            what=f"n = {n}",
        )
    if kind == 4:  # batch sizes of distance / project
        name = src.pick(PLANT_NAMES)
        rf = _reachable(name)
        M = rf.phi.shape[0]
        at = REACHABLE_MAX_PAIRS // M
        N = src.pick((0, 1, 100, at, at + 1, 2 * 10**6))
        target = np.tile(0.5 * (rf.ranges.lower + rf.ranges.upper), (N, 1))
        method = src.pick(("distance", "project"))
        return Call(
            f"sizes.reachable_{method}",
            lambda: getattr(rf, method)(target),
            ("target",),
            invalid=N > at,
            what=f"{N} targets x {M} samples",
        )
    K = np.array([[300.0, 20.0], [20.0, 100.0]])
    n = src.pick(_sizes_around(ELLIPSE_MAX_POINTS))
    return Call(
        "sizes.ellipse_points",
        lambda: endpoint.ellipse_points(K, 1e-3, n),
        ("n",),
        invalid=not 2 <= n <= ELLIPSE_MAX_POINTS,
        what=f"n = {n}",
    )


#: The studies' size bounds (impedance_transfer.studies.bounds.SIZE_BOUNDS) and the bounds of
#: the other size arguments outside the library's core, as documented.
STUDY_SIZE_BOUNDS: dict[str, tuple[int, int]] = {
    **SIZE_BOUNDS,
    "start_grid": (3, 316),
    "substeps": (1, 1000),
    "settle_periods": (0, 10**6),
    "reseed_refine": (0, 10**6),
    "probe_steps": (1, 10**6),
    "max_samples": (1, 10**7),
    "max_buflen": (1, 3600),
}


def _study_size(src: Source, bound: str, cheap: bool) -> tuple[Any, bool]:
    """A size for the setting with ``bound``: (value, invalid?). ``cheap``: a valid value may be
    drawn (the call does no work with it); otherwise only values that must raise at once."""
    lo, hi = STUDY_SIZE_BOUNDS[bound]
    past = (hi + 1, 10 * hi, 10**12, 10**30, lo - 1, -1, 2.5, math.inf, math.nan, "5", None)
    v = src.pick(((lo, hi, (lo + hi) // 2, float(hi)) + past) if cheap else past)
    ok = isinstance(v, (int, float)) and not isinstance(v, bool) and float(v).is_integer()
    return v, not (ok and lo <= v <= hi)


def t_study_sizes(src: Source) -> Call:
    """The size settings of the studies and of the functions outside the core (MuJoCo's probe,
    the LSL reader, the routes' settings): at their bound (where a valid call does no work)
    and past it, with floats, infinities and non-numbers."""
    from impedance_transfer.pipeline.routes import FeatureSettings
    from impedance_transfer.studies import ranges
    from impedance_transfer.studies.arm.study import ArmStudySettings
    from impedance_transfer.studies.arm.tasks import FieldReachingTask
    from impedance_transfer.studies.human_hitting.identification import IdentificationSettings
    from impedance_transfer.studies.human_hitting.study import HumanHittingSettings
    from impedance_transfer.studies.human_hitting.subject import SyntheticSettings
    from impedance_transfer.studies.sweeps import codesign, ioc, parameter_off, robustness
    from impedance_transfer.studies.table1 import Table1Settings
    from impedance_transfer.studies.table1 import calibration as cal
    from impedance_transfer.studies.table1.expert import start_grid
    from impedance_transfer.studies.teleoperation.study import TeleopSettings

    kind = src.int(0, 7)
    if kind == 0:  # the settings classes: a valid value at the bound is cheap (no study runs)
        cls, names = src.pick(
            (
                (Table1Settings, ("n_demonstrations", "n_evaluation", "mwal_iterations")),
                (
                    ArmStudySettings,
                    (
                        "n_demonstrations",
                        "n_evaluation",
                        "mwal_iterations",
                        "demo_iterations",
                        "warm_iterations",
                        "reachable_samples",
                    ),
                ),
                (HumanHittingSettings, ("mwal_iterations",)),
                (SyntheticSettings, ("trials_per_start",)),
                (IdentificationSettings, ("max_nfev",)),
            )
        )
        name = src.pick(names)
        v, invalid = _study_size(src, name, cheap=True)

        def settings() -> Any:
            obj = cls(**{name: v})
            obj.validate()
            return getattr(obj, name)

        return Call(f"study_sizes.{cls.__name__}", settings, (name,), invalid, what=f"{v!r}")
    if kind == 1:  # settings checked on construction
        cls, name, bound = src.pick(
            (
                (TeleopSettings, "reach_grid", "reach_grid"),
                (FieldReachingTask, "rollouts", "rollouts"),
                (cal.SEAFitSettings, "max_evaluations", "max_evaluations"),
                (FeatureSettings, "start_grid", "start_grid"),
                (FeatureSettings, "substeps", "substeps"),
                (FeatureSettings, "settle_periods", "settle_periods"),
                (FeatureSettings, "reseed_refine", "reseed_refine"),
            )
        )
        v, invalid = _study_size(src, bound, cheap=True)
        return Call(
            f"study_sizes.{cls.__name__}",
            lambda: getattr(cls(**{name: v}), name),
            (name,),
            invalid,
            what=f"{v!r}",
        )
    if kind == 2:  # SEAFitSettings.grids: each grid
        v, invalid = _study_size(src, "fit_grid", cheap=True)
        return Call(
            "study_sizes.SEAFitSettings",
            lambda: cal.SEAFitSettings(grids=(7, v)).grids,
            ("grids",),
            invalid,
            what=f"{v!r}",
        )
    if kind == 3:  # grids of functions: a valid call runs the work, so only invalid values
        which = src.pick(("run", "command_map", "main", "calibrate_maccepa", "start_grid"))
        bound = {"calibrate_maccepa": "calibration_grid", "start_grid": "n_starts"}.get(
            which, "grid"
        )
        v, invalid = _study_size(src, bound, cheap=which == "start_grid")
        fns: dict[str, Callable[[], Any]] = {
            "run": lambda: ranges.run(v),
            "command_map": lambda: ranges.command_map(plant("maccepa"), v),
            "main": lambda: ranges.main(_tmpdir() / "ranges", v),  # raises before writing
            "calibrate_maccepa": lambda: cal.calibrate_maccepa(grid=v),
            "start_grid": lambda: start_grid((-20.0, 0.0), v).shape,
        }
        names = ("n",) if which == "start_grid" else ("grid",)
        return Call(f"study_sizes.{which}", fns[which], names, invalid, what=f"{v!r}")
    if kind == 4:  # the sweeps' study functions (only invalid values: a valid one runs a study)
        which = src.pick(
            (
                ("ioc", ("n_demonstrations", "demo_iterations", "mwal_iterations")),
                ("ioc", ("warm_iterations",)),
                ("robustness", ("n_demonstrations", "n_evaluation", "mwal_iterations")),
                ("codesign_expert", ("n_demonstrations", "n_evaluation", "mwal_iterations")),
                ("codesign_design", ("n_demonstrations", "n_evaluation", "mwal_iterations")),
                ("behaviour", ("n_starts",)),
                ("fit_single", ("n_scan", "n_starts")),
                ("fit_pair", ("n_first", "n_scan", "n_starts")),
                ("parameter_off_task", ("n_starts", "n_scan", "n_first")),
            )
        )
        fn_name, names = which
        name = src.pick(names)
        v, invalid = _study_size(src, name, cheap=False)
        if v is None and fn_name == "robustness":  # None is its default: the whole study
            v = "5"
        kw = {name: v}
        fns = {
            "ioc": lambda: ioc.identification_task(**kw),
            "robustness": lambda: robustness.table1_task(**kw),
            "codesign_expert": lambda: codesign.expert_setup(**kw),
            "codesign_design": lambda: codesign.design_task(robot="maccepa", **kw),
            "behaviour": lambda: parameter_off.behaviour({}, **kw),
            "fit_single": lambda: parameter_off.fit_single("T", **kw),
            "fit_pair": lambda: parameter_off.fit_pair(("T", "dt"), **kw),
            "parameter_off_task": lambda: parameter_off.parameter_off_task(
                "scan", parameter="T", factor=1.0, **kw
            ),
        }
        return Call(f"study_sizes.{fn_name}", fns[fn_name], (name,), invalid, what=f"{v!r}")
    if kind == 5:  # MuJoCo's probe commands (valid sizes: a seeded array, cheap up to 10^6)
        from impedance_transfer.mujoco.compare import probe_commands

        v, invalid = _study_size(src, "probe_steps", cheap=True)
        p = plant(src.pick(("maccepa", "coupled_vsa_arm")))
        return Call(
            "study_sizes.probe_commands",
            lambda: probe_commands(p, v, 1e-3).shape,
            ("steps",),
            invalid,
            what=f"{v!r}",
        )
    try:
        from impedance_transfer.streaming import lsl
    except ImportError:  # pylsl missing: the reader's bound is not reachable
        v, invalid = _study_size(src, "n_starts", cheap=True)
        return Call("study_sizes.start_grid", lambda: start_grid((-20.0, 0.0), v).shape, ("n",),
                    invalid, what=f"{v!r}")  # fmt: skip
    if kind == 6:  # run_online: max_samples and duration, checked before the stream is read
        inlet = _StubInlet()
        if src.coin(0.5):
            v, invalid = _study_size(src, "max_samples", cheap=False)
            return Call(
                "study_sizes.run_online",
                lambda: lsl.run_online(inlet, None, max_samples=v),  # type: ignore[arg-type]
                ("max_samples",),
                True,
                what=f"max_samples = {v!r}",
            )
        d = src.pick((1e7 / inlet.fs + 1.0, 1e12, math.inf, math.nan, -1.0, 0.0, "5", None))
        return Call(
            "study_sizes.run_online",
            lambda: lsl.run_online(inlet, None, duration=d),  # type: ignore[arg-type]
            ("duration", "max_samples"),
            True,
            what=f"duration = {d!r}",
        )
    # EmgInlet's buffer and ReplayOutlet's chunk and stop_after, checked before LSL is touched
    which = src.pick(("max_buflen", "chunk", "stop_after"))
    if which == "max_buflen":
        v, _ = _study_size(src, "max_buflen", cheap=False)
        return Call(
            "study_sizes.EmgInlet",
            lambda: lsl.EmgInlet(source_id="fuzz-none", max_buflen=v, resolve_timeout=0.01),
            ("max_buflen",),
            True,
            what=f"{v!r}",
        )
    rec = _emg_recording()
    n = rec.n_samples
    v = src.pick(
        (n + 1, 10 * n, 10**12, -1, 2.5, math.inf, "5") + ((0,) if which == "chunk" else ())
    )
    return Call(
        "study_sizes.ReplayOutlet",
        lambda: lsl.ReplayOutlet(rec, name="fuzz", source_id="fuzz", **{which: v}),
        (which,),
        True,
        what=f"{which} = {v!r}",
    )


#: The documented bound of every thread count (``_checks.MAX_THREADS``; the sweep backends'
#: ``workers`` in [1, 1024]).
MAX_THREADS = 1024
#: Values of a thread count: in the bound, past it, and of the wrong type.
THREAD_VALUES: tuple[Any, ...] = (
    0, 1, 2, 7, 1024, np.int64(3),
    1025, 10**4, 2**31, 10**12, 10**30, -1, 2.5, 2.0, math.inf, math.nan, "2", None, True,
)  # fmt: skip


def _thread_count(src: Source, lo: int = 0) -> tuple[Any, bool]:
    """A thread count: (value, invalid?)."""
    v = src.pick(THREAD_VALUES)
    ok = isinstance(v, (int, np.integer)) and not isinstance(v, bool)
    return v, not (ok and lo <= int(v) <= MAX_THREADS)


def t_threads(src: Source) -> Call:
    """Every thread-count argument of the public API (ILQG's solves, the hitting and pipeline
    tasks' solves, the open-loop plans, the sweep backends' workers) at and past its bound.
    A valid count runs a small problem (the wrist's 18-step hitting task), so a call at the
    bound is cheap: the solvers start at most one thread per share of work."""
    from impedance_transfer import hitting, open_loop
    from impedance_transfer.pipeline.task import solve_by_weights
    from impedance_transfer.sweep import backends

    which = src.pick(
        ("ilqg.solve", "ilqg.solve_batch", "solve_hitting", "HittingTask.solve",
         "solve_by_weights", "open_loop.solve", "open_loop.cost_and_gradient",
         "open_loop.solve_task", "make_backend", "ProcessBackend")
    )  # fmt: skip
    if which in ("make_backend", "ProcessBackend"):
        v, invalid = _thread_count(src, lo=1)
        if v is None:  # None is the workers' default (the CPU count)
            v = "2"

        def backend() -> Any:
            with (
                backends.make_backend("process", v)
                if which == "make_backend"
                else backends.ProcessBackend(workers=v)
            ) as b:  # no task is submitted: no process starts
                return b.workers

        return Call(f"threads.{which}", backend, ("workers",), invalid, what=f"workers = {v!r}")
    v, invalid = _thread_count(src)
    p = plant("human_wrist")
    task = hitting.HittingTask()
    cost = ilqg.hitting_cost(q_target=task.q_target)
    x0 = np.array([-0.17, 0.0])  # (q, qdot)
    settings = ilqg.IlqgSettings(max_iterations=5)
    fns: dict[str, Callable[[], Any]] = {
        "ilqg.solve": lambda: ilqg.solve(
            p, x0, cost, task.horizon, task.dt, settings=settings, threads=v
        ),
        "ilqg.solve_batch": lambda: ilqg.solve_batch(
            p, np.tile(x0, (3, 1)), cost, task.horizon, task.dt, settings=settings, threads=v
        ),
        "solve_hitting": lambda: hitting.solve_hitting(
            p, np.tile(x0, (2, 1)), [[1e4, 1.0, 1e-3], [2e4, 1.0, 1e-3]], task,
            settings=settings, threads=v,
        ).psi,
        "HittingTask.solve": lambda: task.solve(
            p, np.tile(x0, (2, 1)), [1e4, 1.0, 1e-3], settings=settings, threads=v
        ),
        "solve_by_weights": lambda: solve_by_weights(
            np.array([[1.0], [2.0], [1.0]]), lambda rows, w, th: [float(w[0])] * len(rows), v
        ),
        "open_loop.solve": lambda: open_loop.solve(
            p, x0, cost, task.horizon, task.dt, samples=4, max_iterations=2, threads=v
        ),
        "open_loop.cost_and_gradient": lambda: open_loop.cost_and_gradient(
            p, x0, np.full((task.steps, p.S), 0.5), cost, task.horizon, task.dt,
            eps=open_loop.draws(4, task.steps, p.S), threads=v,
        )[:2],
        "open_loop.solve_task": lambda: open_loop.solve_task(
            task, p, x0, samples=4, max_iterations=2, threads=v
        ),
    }  # fmt: skip
    return Call(f"threads.{which}", fns[which], ("threads",), invalid, what=f"threads = {v!r}")


#: The synthetic recordings' bound (emg.synthetic.MAX_SYNTHETIC_SAMPLES): (protocol duration +
#: 2 calibration_time) x fs samples.
SYNTHETIC_MAX_SAMPLES = 10**7


def t_synthetic_emg(src: Source) -> Call:
    """``emg.synthetic_teleop_emg(fs, calibration_time)`` and ``TeleopProtocol.spikes`` at and
    past their bounds. A call at the sample bound itself takes seconds and 0.7 GB, so the valid
    calls drawn are cheap ones (at most 5 x 10^4 samples, any spike count up to the bound)
    and the sizes past the bound start just past it: they must raise before any sample is
    drawn."""
    from impedance_transfer.emg import synthetic

    kind = src.int(0, 2)
    duration = synthetic.TeleopProtocol().duration
    if kind == 0:  # fs, with the default calibrations
        cal = 2.0
        at = SYNTHETIC_MAX_SAMPLES / (duration + 2 * cal)
        fs = src.pick(
            (50.0, 500.0, 1000.0, at * (1 + 1e-9), at * 1.5, 10 * at, 1e12, 1e300, math.inf,
             -math.inf, math.nan, 0.0, -500.0, 5e-324, "500", None, [500.0], 1j)
        )  # fmt: skip
        ok = isinstance(fs, float) and 50.0 <= fs <= 1000.0  # 5e-324: no carrier band
        names: tuple[str, ...] = ("fs",)
        what = f"fs = {fs!r}"
    elif kind == 1:  # calibration_time at fs = 500 Hz
        fs = 500.0
        at = (SYNTHETIC_MAX_SAMPLES / fs - duration) / 2
        cal = src.pick(
            (0.5, 2.0, 10.0, at * (1 + 1e-9), 2 * at, 1e12, 1e300, math.inf, math.nan, 0.0,
             -1.0, "2", None, (2.0,))
        )  # fmt: skip
        ok = isinstance(cal, float) and 0 < cal <= 10.0
        names, what = ("calibration_time",), f"calibration_time = {cal!r}"
    else:  # the protocol's spike count (and a protocol whose duration breaks the bound)
        fs, cal = 50.0, 0.5
        spikes = src.pick(
            (1, 3, 1000, 500, 1001, 10**4, 10**12, 10**30, 0, -1, 2.5, 3.0, math.inf,
             math.nan, "3", None, True)
        )  # fmt: skip
        long_protocol = src.coin(0.2)
        ok = isinstance(spikes, int) and not isinstance(spikes, bool) and 1 <= spikes <= 1000
        names = ("spikes",)
        what = f"spikes = {spikes!r}"
        if long_protocol and ok:  # a valid protocol of 10^6 s at 50 Hz: past the bound
            ok, names, what = False, ("samples", "fs"), f"duration = 1e6 s, {what}"

        def protocol_call() -> Any:
            p = synthetic.TeleopProtocol(
                spikes=spikes, **({"duration": 1e6, "t1": 8.0, "t2": 16.0} if long_protocol else {})
            )
            return synthetic.synthetic_teleop_emg(fs, calibration_time=cal, protocol=p).activation

        return Call("synthetic_emg.TeleopProtocol", protocol_call, names, not ok, what=what)

    def call() -> Any:
        s = synthetic.synthetic_teleop_emg(fs, calibration_time=cal)
        return s.recording.data.shape, s.rest.data.shape

    target = "fs" if kind == 0 else "calibration_time"
    if not ok and isinstance(fs if kind == 0 else cal, float):
        names = names + ("samples",)  # past the sample bound: the message names the samples
    return Call(f"synthetic_emg.{target}", call, names, not ok, what=what)


def t_helper_sizes(src: Source) -> Call:
    """The size arguments of the studies' helpers: start states of the arm and Table I tasks,
    the arm's noisy rollouts, the parameter scans, the smoothing filter's order, the active-set
    iterations of the inverse KKT, the teleoperation lag search. Valid values are drawn where
    the call is cheap (a few start states, rollouts, scan points); past the bound everywhere."""
    from impedance_transfer.inverse_kkt import KktSystem, solve_kkt
    from impedance_transfer.studies.arm import scoring
    from impedance_transfer.studies.arm import tasks as arm_tasks
    from impedance_transfer.studies.human_hitting.preprocessing import butter_smooth
    from impedance_transfer.studies.sweeps.parameter_off import PARAMETERS
    from impedance_transfer.studies.table1.study import start_states as table1_starts
    from impedance_transfer.studies.teleoperation.metrics import tracking_lag

    past = (10**7, 10**12, 10**30, -1, 2.5, math.inf, math.nan, "5", None)
    which = src.pick(
        ("arm.start_states", "table1.start_states", "noisy_rollouts", "WristParameter.scan",
         "butter_smooth", "solve_kkt", "tracking_lag")
    )  # fmt: skip
    rng = np.random.default_rng(0)
    if which in ("arm.start_states", "table1.start_states"):
        v = src.pick((0, 1, 16) + past)
        arm = plant("human_arm")
        task = arm_tasks.FieldReachingTask()
        fn: Callable[[], Any] = (
            (lambda: task.start_states(arm, rng, v))
            if which == "arm.start_states"
            else (lambda: table1_starts(rng, v, (-20.0, 0.0)))
        )
        ok = isinstance(v, int) and 0 <= v <= 10**6
        return Call(f"helper_sizes.{which}", fn, ("n",), not ok, what=f"n = {v!r}")
    if which == "noisy_rollouts":
        v = src.pick((1, 4, 0, 10**4 + 1) + past)
        arm = plant("human_arm")
        task = arm_tasks.FieldReachingTask(horizon=0.06)
        x0 = np.r_[arm_tasks.start_states(arm, task, rng, 1)[0][0]]
        U = np.tile(0.5 * (arm.command_bounds[0] + arm.command_bounds[1]), (task.steps, 1))
        ok = isinstance(v, int) and 1 <= v <= 10**4
        return Call(
            "helper_sizes.noisy_rollouts",
            lambda: scoring.noisy_rollouts(arm, task, x0, U, rng, v).success,
            ("n",),
            not ok,
            what=f"n = {v!r}",
        )
    if which == "WristParameter.scan":
        v = src.pick((2, 5, 1000, 1, 0, 1001) + past)
        param = src.pick(tuple(PARAMETERS.values()))
        ok = isinstance(v, int) and 2 <= v <= 1000
        return Call(
            "helper_sizes.WristParameter.scan", lambda: param.scan(v), ("n",), not ok,
            what=f"{param.name}: n = {v!r}",
        )  # fmt: skip
    if which == "butter_smooth":
        v = src.pick((1, 4, 10, 0, 11, 10**6) + past)
        ok = isinstance(v, int) and 1 <= v <= 10
        x = np.sin(np.linspace(0.0, 6.0, 200))
        return Call(
            "helper_sizes.butter_smooth", lambda: butter_smooth(x, 5.0, 100.0, order=v),
            ("order",), not ok, what=f"order = {v!r}",
        )  # fmt: skip
    if which == "solve_kkt":
        v = src.pick((1, 50, 10**4, 0, 10**4 + 1) + past)
        ok = isinstance(v, int) and 1 <= v <= 10**4
        system = KktSystem(
            matrix=np.array([[1.0, -1.0, 0.5], [0.2, 0.3, -1.0]]),
            sign=np.array([0, 1]),
            psi=np.zeros((1, 3)),
        )
        return Call(
            "helper_sizes.solve_kkt", lambda: solve_kkt(system, max_active_set_iterations=v)[0],
            ("max_active_set_iterations",), not ok, what=f"{v!r}",
        )  # fmt: skip
    v = src.pick((0.0, 0.5, 1e3, 1e300, math.inf, math.nan, -1.0, "0.5", None))
    ok = isinstance(v, float) and math.isfinite(v) and v >= 0
    t = np.arange(100) * 0.01
    a = np.sin(t)[:, None]
    return Call(
        "helper_sizes.tracking_lag", lambda: tracking_lag(t, a, np.roll(a, 3), 0.0, v),
        ("max_lag",), not ok, what=f"max_lag = {v!r}",
    )  # fmt: skip


def t_burdet_sizes(src: Source) -> Call:
    """The Burdet study's size arguments: the open-loop draws' product samples x steps x
    commands, the delay's substeps, the stiffness points of the field-strength argument and
    the study settings' reachable samples. Valid values where the call is cheap; past the
    bound everywhere (a product past its bound must raise before any draw)."""
    from impedance_transfer import delay, open_loop
    from impedance_transfer.studies.burdet import BurdetSettings, task
    from impedance_transfer.studies.burdet.task import BurdetTask, lateral_stiffness_range

    # The documented bounds (docs/reliability.md); getattr: a tree before them still runs.
    max_draws = getattr(open_loop, "MAX_DRAW_VALUES", 10**8)
    max_points = getattr(task, "MAX_STIFFNESS_POINTS", 10_000)

    past = (10**12, -1, 2.5, math.inf, math.nan, "5", None)
    which = src.pick(("draws", "force_draws", "delay_steps", "stiffness_points", "settings"))
    if which in ("draws", "force_draws"):
        shape = src.pick(
            ((4, 25, 6), (1, 1, 1), (10**5, 10**6, 2), (10**5, 1001, 1000), (10**4, 10**4, 2))
        )
        K, N, S = shape
        ok = K * N * S <= max_draws
        fn: Callable[[], Any] = (
            (lambda: open_loop.draws(K, N, S).shape)
            if which == "draws"
            else (lambda: open_loop.force_draws(K, N).shape)
        )
        if which == "force_draws":
            ok = K * N * 2 <= max_draws
        return Call(
            f"burdet_sizes.{which}", fn, ("samples", "steps", "draws"), not ok,
            what=f"shape = {shape}",
        )  # fmt: skip
    if which == "delay_steps":
        v = src.pick((1, 10, 1000, 0, 1001) + past)
        ok = isinstance(v, int) and 1 <= v <= 1000
        return Call(
            "burdet_sizes.delay_steps", lambda: delay.delay_steps(0.0, 0.02, v), ("substeps",),
            not ok, what=f"substeps = {v!r}",
        )  # fmt: skip
    if which == "stiffness_points":
        v = src.pick((1, 3, 0, max_points + 1) + past)
        ok = isinstance(v, int) and 1 <= v <= max_points
        return Call(
            "burdet_sizes.lateral_stiffness_range",
            lambda: lateral_stiffness_range(plant("human_arm"), BurdetTask(), v)["y"].shape,
            ("points",), not ok, what=f"points = {v!r}",
        )  # fmt: skip
    v = src.pick((0, 10**5 + 1) + past)
    return Call(
        "burdet_sizes.BurdetSettings", lambda: BurdetSettings(reachable_samples=v).validate(),
        ("reachable_samples",), True, what=f"reachable_samples = {v!r}",
    )  # fmt: skip


class _StubInlet:
    """What run_online reads of an inlet before its first pull (the bounds are checked first)."""

    fs = 2000.0
    n_channels = 2
    query = "fuzz"


def _emg_recording() -> Any:
    from impedance_transfer.emg.io import EmgRecording

    key = "study_sizes:emg"
    if key not in _EMG:
        _EMG[key] = EmgRecording(data=np.zeros((200, 2)), fs=2000.0, channels=("f", "e"))
    return _EMG[key]


def _reachable(name: str) -> Any:
    from impedance_transfer.reachable import reachable_features

    key = f"reachable:{name}"
    if key not in _EMG:
        _EMG[key] = reachable_features(plant(name), n=512)
    return _EMG[key]


#: Values of the wrong type for a count, a real number or a path.
NON_NUMBERS: tuple[Any, ...] = ("5", None, [1], 1j, object(), {"a": 1}, b"x")


def t_exception_types(src: Source) -> Call:
    """Arguments that must raise a named error, not OverflowError, FileNotFoundError or
    IsADirectoryError."""
    from impedance_transfer import endpoint, reachable
    from impedance_transfer.emg import io as emg_io
    from impedance_transfer.sweep import config as sweep_config

    kind = src.int(0, 4)
    if kind == 0:
        p = plant(src.pick(PLANT_NAMES))
        n = src.pick((math.inf, -math.inf, math.nan, 1e300, 2.5, True, *NON_NUMBERS))
        return Call(
            "types.reachable_features", lambda: reachable.reachable_features(p, n), ("n",), True
        )
    if kind == 1:
        K = np.array([[300.0, 20.0], [20.0, 100.0]])
        arg = src.pick(("n", "scale"))
        v = src.pick((math.inf, -math.inf, math.nan, 1e300 if arg == "n" else 1e307, *NON_NUMBERS))
        kw = {arg: v}
        return Call("types.ellipse_points", lambda: endpoint.ellipse_points(K, **kw), (arg,), True)
    tmp = _tmpdir()
    where = src.pick(("missing", "folder", "binary", "empty", "not_utf8"))
    path: Any
    if where == "missing":
        path = tmp / f"missing{src.int(0, 10**6)}"
    elif where == "folder":
        path = tmp / f"folder{os.getpid()}"
        path.mkdir(exist_ok=True)
    else:
        path = tmp / f"file{os.getpid()}_{src.int(0, 10**6)}"
        path.write_bytes(
            {"binary": bytes(range(256)), "empty": b"", "not_utf8": b"study = '\xff\xfe'"}[where]
        )
    if src.coin(0.15):
        path = src.pick((None, 3, 1.5, b"\x00", ["a"]))
    if kind == 2:
        fn: Callable[[], Any] = lambda: sweep_config.load_spec(path)
        target = "types.load_spec"
    else:
        reader = src.pick(
            ("read_emg", "read_csv", "read_npz", "read_biopatrec", "read_trial", "read_trials")
        )
        suffix = {"read_csv": ".csv", "read_npz": ".npz", "read_biopatrec": ".mat"}.get(
            reader, src.pick((".csv", ".npz", ".mat"))
        )
        if isinstance(path, Path) and where != "folder":
            path = path.with_suffix(suffix)
            if where != "missing":
                path.write_bytes(b"\xff\xfe\x00garbage")
        fn = lambda: getattr(emg_io, reader)(path)
        target = f"types.{reader}"
    names = (path.name, str(path), "path") if isinstance(path, Path) else ("path",)
    invalid = not (where == "folder" and target == "types.read_trials")
    return Call(target, fn, names, invalid=invalid, what=f"{where}: {path!r}")


def _feature_ranges(src: Source, nf: int) -> Any:
    from impedance_transfer.plants import FeatureRanges

    lo = np.array([src.pick((-1.0, 0.0, -1e300, -1e200, 1e-300)) for _ in range(nf)])
    width = np.array([src.pick((0.0, 1.0, 1e-300, 1e300, 2.0)) for _ in range(nf)])
    return FeatureRanges(lo, lo + width, 1)


def t_overflow(src: Source) -> Call:
    """Finite input whose result would overflow: huge values and degenerate ranges."""
    from impedance_transfer import endpoint
    from impedance_transfer.hitting import HittingTask, hitting_values

    kind = src.int(0, 4)
    if kind == 0:  # map_from between plants, features huge or the ranges degenerate
        a, b = src.pick((("maccepa", "human_wrist"), ("human_wrist", "edinburgh_sea")))
        ra, rb = plant(a).ranges(), plant(b).ranges()
        if src.coin(0.4):
            ra, rb = _feature_ranges(src, 2), _feature_ranges(src, 2)
        phi, ok, what = corrupt_array(src, 0.5 * (rb.lower + rb.upper))
        if src.coin(0.2):
            phi, ok, what = None, False, "None"
        return Call(
            "overflow.map_from",
            lambda: ra.map_from(rb, phi),
            ("phi", "other"),
            invalid=not ok,
            what=what,
        )
    if kind == 1:
        name = src.pick(PLANT_NAMES)
        rf = _reachable(name)
        t = 0.5 * (rf.ranges.lower + rf.ranges.upper)
        t[src.int(0, len(t) - 1)] = src.pick((1e300, -1e300, 1e308, 1e155, 1e200, -1e160))
        method = src.pick(("distance", "project"))
        return Call(f"overflow.reachable_{method}", lambda: getattr(rf, method)(t), ("target",))
    if kind == 2:
        p = plant("human_wrist")
        task = HittingTask(horizon=0.05)
        X = np.zeros((task.steps + 1, 2))
        U = np.full((task.steps, 2), 0.5)
        i, j = src.int(0, task.steps), src.int(0, 1)
        X[i, j] = src.pick((1e300, -1e300, 1e200, 1e160, 1e155, 1e100))
        return Call("overflow.hitting_values", lambda: hitting_values(p, X, U, task), ("states",))
    if kind == 3:
        s = src.pick((1e300, 1e200, 1e160, 1e155, 1e-300, 1e-160))
        K = np.array([[3.0, 0.2], [0.2, 1.0]]) * s
        method = src.pick(("ellipse", "ellipse_points", "affine_invariant_distance"))
        if method == "ellipse":
            fn: Callable[[], Any] = lambda: endpoint.ellipse(K)
        elif method == "ellipse_points":
            fn = lambda: endpoint.ellipse_points(K, src_scale)
        else:
            fn = lambda: endpoint.affine_invariant_distance(np.eye(2), K)
        src_scale = src.pick((1.0, 1e-3, 1e300))
        return Call(f"overflow.{method}", fn, ("K_x", "K2", "scale"))
    a = src.pick((1e300, -1e300, 1e308, 1e-300, 5e-324))
    b = src.pick((1e300, -1e308, 0.0, 90.0))
    return Call(
        "overflow.orientation_difference",
        lambda: endpoint.orientation_difference(a, b),
        ("a_deg", "b_deg"),
    )


#: Values that no real-number, array or count argument accepts.
WRONG_VALUES: tuple[Any, ...] = (
    "abc",
    None,
    object(),
    {"a": 1},
    1 + 2j,
    [[1.0], [1.0, 2.0]],
    np.array(["a", "b"]),
    np.array([1 + 1j, 2.0]),
)


def _named_entries() -> list[tuple[str, Callable[[], dict[str, Any]], Callable[..., Any], dict]]:
    """(target, good keyword arguments, function, {argument: extra bad values}) of the public
    functions whose every argument must be named in an error."""
    from impedance_transfer import endpoint, hitting, reachable
    from impedance_transfer.emg import io as emg_io
    from impedance_transfer.sweep import config as sweep_config

    K = [[300.0, 20.0], [20.0, 100.0]]
    wrist = plant("human_wrist")
    mac = plant("maccepa")
    task = hitting.HittingTask(horizon=0.05)
    X = np.zeros((task.steps + 1, 2))
    U = np.full((task.steps, 2), 0.5)
    nan_inf = (math.nan, math.inf, -math.inf)
    shapes = (np.ones((3, 3)), np.ones((2, 2, 2)), np.ones(5), np.zeros(0))
    rf = _reachable("maccepa")
    r = mac.ranges()

    def csv_path() -> str:
        p = _tmpdir() / f"named{os.getpid()}.csv"
        if not p.exists():
            rec = emg_io.EmgRecording(np.ones((20, 2)) * 0.1, 1000.0, ("flexor", "extensor"))
            emg_io.write_csv(rec, p)
        return str(p)

    def trial_path() -> str:
        p = _tmpdir() / f"named_trial{os.getpid()}.npz"
        if not p.exists():
            t = np.arange(20) / 500.0
            emg_io.write_trial(
                emg_io.TrialRecording(t, 0.1 * t, np.full((20, 2), 0.2), impact_time=t[-1]), p
            )
        return str(p)

    return [
        (
            "plant.check_commands",
            lambda: {"u": [0.5, 0.5]},
            lambda **kw: mac.check_commands(**kw),
            {"u": shapes + nan_inf},
        ),
        (
            "endpoint.orientation_difference",
            lambda: {"a_deg": 10.0, "b_deg": 30.0},
            endpoint.orientation_difference,
            {"a_deg": nan_inf, "b_deg": nan_inf},
        ),
        ("endpoint.ellipse", lambda: {"K_x": K}, endpoint.ellipse, {"K_x": shapes + nan_inf}),
        (
            "endpoint.affine_invariant_distance",
            lambda: {"K1": K, "K2": K},
            endpoint.affine_invariant_distance,
            {"K1": shapes, "K2": shapes},
        ),
        (
            "endpoint.ellipse_points",
            lambda: {"K_x": K, "scale": 1e-3, "n": 10},
            endpoint.ellipse_points,
            {"K_x": shapes, "scale": nan_inf + (0.0, -1.0), "n": (1, 0, 1.5, 10**5)},
        ),
        (
            "hitting.HittingTask",
            lambda: {},
            hitting.HittingTask,
            {
                "weights": ((1.0, 2.0), (1.0, math.nan, 0.0), "abc"),
                "q_target": nan_inf + (1e300,),
                "horizon": nan_inf + (0.0, -1.0, 0.055, 1e300),
                "dt": nan_inf + (0.0, -1.0, 5e-324),
                "method": (3, "midpoint"),
            },
        ),
        (
            "hitting.hitting_values",
            lambda: {"plant": wrist, "states": X, "controls": U, "task": task},
            hitting.hitting_values,
            {
                "plant": (3, "wrist"),
                "states": shapes + (np.full_like(X, math.nan),),
                "controls": shapes + (np.full_like(U, math.nan),),
                "task": (3, "task"),
            },
        ),
        (
            "plants.FeatureRanges.map_from",
            lambda: {"other": plant("human_wrist").ranges(), "phi": [0.0, 1.0]},
            lambda **kw: r.map_from(**kw),
            {"other": (3, "ranges", r.lower), "phi": shapes + nan_inf},
        ),
        (
            "reachable.reachable_features",
            lambda: {"plant": mac, "n": 16, "seed": 0},
            reachable.reachable_features,
            {
                "plant": (3, "maccepa"),
                "n": (0, -1, 1.5),
                "seed": (-1, 1.5),
                "ranges": (3, "r"),
                "_optional": ("ranges",),
            },
        ),
        (
            "reachable.ReachableFeatures.project",
            lambda: {"target": 0.5 * (r.lower + r.upper)},
            lambda **kw: rf.project(**kw),
            {
                "target": shapes + nan_inf,
                "features": ("q0", 3, ("nope",), [1]),
                "_optional": ("features",),
            },
        ),
        (
            "tracker.Tracker.reset",
            lambda: {"u": [0.5, 0.5]},
            lambda **kw: tracker("maccepa").reset(**kw),
            {"u": shapes + nan_inf},
        ),
        (
            "tracker.Tracker.track",
            lambda: {
                "phi_target": np.tile(0.5 * (r.lower + r.upper), (3, 1)),
                "u_init": [0.5, 0.5],
            },
            lambda **kw: tracker("maccepa").track(**kw),
            {
                "phi_target": (np.ones((3, 3)), np.ones((2, 2, 2))),
                "u_init": shapes,
                "simulate": ("yes", 2, [1]),
                "servo": ("yes", 2),
                "method": (3, "midpoint"),
            },
        ),
        (
            "sweep.expand_values",
            lambda: {"key": "seed", "spec": {"range": [0, 3]}},
            sweep_config.expand_values,
            {
                "spec": (
                    {"range": "x"},
                    {"range": [0, 1.5]},
                    {"linspace": [0.0, 1.0, 1.5]},
                    {"linspace": [math.nan, 1.0, 3]},
                    {"linspace": [0.0, math.inf, 3]},
                    {"geomspace": [1e-300, math.inf, 3]},
                    {"nosuch": [1]},
                    {"range": [0, 3], "linspace": [0, 1, 2]},
                    {"combinations": [[1, 2], 3]},
                    3,
                ),
            },
        ),
        (
            "sweep.spec_from_dict",
            lambda: {"doc": {"study": "pkg.mod:fn", "grid": {"seed": [1, 2]}}},
            sweep_config.spec_from_dict,
            {
                "doc": (
                    {"study": 3},
                    {"study": "pkg.mod:fn", "grid": 3},
                    {"study": "pkg.mod:fn", "options": {"max_retries": 10**30}},
                    {"study": "pkg.mod:fn", "options": {"max_retries": -1}},
                    {"study": "pkg.mod:fn", "base": {"x": math.nan}},
                    {"study": "pkg.mod:fn", "part": []},
                    {"study": "pkg.mod:fn", "zip": {"a": [1, 2], "b": [1]}},
                    "study",
                    None,
                ),
            },
        ),
        (
            "emg.read_csv",
            lambda: {"path": csv_path(), "fs": 1000.0},
            emg_io.read_csv,
            {"fs": nan_inf + (-1.0, 0.0, 1e300), "time_column": (3, None), "_optional": ("fs",)},
        ),
        (
            "emg.EmgRecording",
            lambda: {"data": np.ones((5, 2)), "fs": 1000.0, "channels": ("a", "b")},
            emg_io.EmgRecording,
            {
                "data": (np.ones((2, 2, 2)), np.ones((5, 3))),
                "fs": nan_inf + (-1.0, 1e300),
                "channels": (3, ("a",), ("a", "a")),
            },
        ),
        (
            "emg.read_trial",
            lambda: {"path": trial_path(), "min_samples": 2},
            emg_io.read_trial,
            {
                "expected_rate": nan_inf + (-1.0,),
                "rate_tolerance": nan_inf + (-1.0,),
                "min_samples": (-1, 1.5, 10**30),
                "expected_channels": (3, "flexor"),
                "_optional": ("expected_rate", "expected_channels"),
            },
        ),
    ]


def t_named(src: Source) -> Call:
    """One argument of a public function replaced by a value it cannot take."""
    entries = _EMG.get("named_entries")
    if entries is None:
        entries = _EMG["named_entries"] = _named_entries()
    target, good, fn, extra = src.pick(entries)
    kw = good()
    optional = extra.get("_optional", ())  # None is their default
    args = sorted((set(kw) | set(extra)) - {"_optional", "key", "path"})
    arg = src.pick(args)
    bad = list(extra.get(arg, ()))
    if arg not in ("method", "doc", "spec", "features", "channels", "time_column"):
        bad += [w for w in WRONG_VALUES if not (w is None and arg in optional)]
    v = src.pick(bad)
    kw[arg] = v
    # a specification's errors name its source ("spec: ...") and the key inside it
    names = (arg, "spec") if arg == "doc" else (arg, kw["key"]) if arg == "spec" else (arg,)
    return Call(f"named.{target}", lambda: fn(**kw), names, invalid=True, what=repr(v)[:60])


def t_core(src: Source) -> Call:
    """The bound C++ tracker (``Tracker.core``, unchecked): wrong types and shapes."""
    name = src.pick(PLANT_NAMES)
    p, tr = plant(name), tracker(name)
    core = tr.core
    lo, hi = box(p)
    r = p.ranges()
    mid = 0.5 * (r.lower + r.upper)
    u0 = 0.5 * (lo + hi)
    method = src.pick(("step", "step_status", "step_checked", "reset", "track", "__init__"))
    bad_arrays = (
        "u_shape",
        "strings",
        "complex",
        None,
        "abc",
        object(),
        "ragged",
        "3-d",
        "long",
        "empty",
        "valid_list",
        "valid_int",
        "nan",
    )

    def array(good: np.ndarray, kind: Any) -> tuple[Any, bool]:
        """(value, valid for the unchecked path)."""
        n = good.shape[0]
        if kind == "u_shape":
            return np.tile(good, (3, 1)), False
        if kind == "strings":
            return np.array(["a"] * n), False
        if kind == "complex":
            return good.astype(complex), False
        if kind == "ragged":
            return [[1.0], [1.0, 2.0]], False
        if kind == "3-d":
            return np.zeros((2, 2, n)), False
        if kind == "long":
            return np.zeros(n + 1), False
        if kind == "empty":
            return np.zeros(0), False
        if kind == "valid_list":
            return good.tolist(), True
        if kind == "valid_int":
            return np.round(good).astype(int), True
        if kind == "nan":
            v = good.copy()
            v[0] = math.nan
            return v, True  # unchecked: flagged in the status
        return kind, False

    if method in ("step", "step_status", "step_checked"):
        arg = src.pick(("u", "phi_target"))
        kind = src.pick(bad_arrays)
        v, ok = array(u0 if arg == "u" else mid, kind)
        if method == "step_checked" and isinstance(v, np.ndarray) and v.dtype.kind == "f":
            ok = ok and bool(np.all(np.isfinite(v)))
        if method == "step_checked" and arg == "u" and isinstance(v, np.ndarray) and ok:
            ok = bool(np.all((v >= lo) & (v <= hi)))
        args = {"u": u0, "phi_target": mid, arg: v}
        fn: Callable[[], Any] = lambda: getattr(core, method)(args["u"], args["phi_target"])
        return Call(f"core.{method}", fn, (arg,), invalid=not ok, what=str(kind))
    if method == "reset":  # unchecked: a NaN command is the caller's (the next step flags it)
        kind = src.pick(bad_arrays)
        v, ok = array(u0, kind)
        return Call("core.reset", lambda: core.reset(v), ("u",), invalid=not ok, what=str(kind))
    if method == "track":
        kw: dict[str, Any] = {"phi_target": np.tile(mid, (3, 1)), "u_init": u0}
        arg = src.pick(("phi_target", "u_init", "simulate", "servo", "x0", "servo_alpha", "method"))
        if arg == "phi_target":
            v, ok = array(mid, src.pick(bad_arrays))
            if isinstance(v, np.ndarray) and v.ndim == 1 and v.shape[0] == mid.shape[0]:
                ok = ok  # one row: a valid reference of one period
            elif arg == "phi_target" and isinstance(v, list) and ok:
                ok = True
            if isinstance(v, np.ndarray) and v.ndim == 2 and v.shape[1] == mid.shape[0]:
                ok = True  # (3, NF) rows: valid
        elif arg == "u_init":
            v, ok = array(u0, src.pick(bad_arrays))
            ok = ok and not (isinstance(v, np.ndarray) and np.any(~np.isfinite(v)))
        elif arg == "x0":  # None: at rest at the equilibrium of u_init
            v, ok = array(np.zeros(2 * p.P), src.pick(bad_arrays))
            ok = (ok or v is None) and not (isinstance(v, np.ndarray) and np.any(~np.isfinite(v)))
            kw["simulate"] = True
        elif arg == "servo_alpha":
            v = src.pick((None, "x", [1.0], 1j, object()))
            ok = False
        elif arg == "method":
            v = src.pick((None, "rk4", 3, object()))
            ok = False
        else:
            v = src.pick((None, "yes", [1], 1j, object()))
            ok = False
        kw[arg] = v
        return Call("core.track", lambda: core.track(**kw), (arg,), invalid=not ok)
    cls = type(core)
    arg = src.pick(("plant", "ranges_lower", "ranges_upper", "settings"))
    kw = {"plant": p.core, "ranges_lower": r.lower, "ranges_upper": r.upper}
    if arg == "plant":
        v = src.pick((None, "maccepa", 3, p, object()))
    elif arg == "settings":
        v = src.pick(("x", {"dt": 0.01}, 3, p.core))
    else:
        v, _ = array(mid, src.pick(bad_arrays[:-3]))
    kw[arg] = v
    return Call("core.__init__", lambda: cls(**kw), (arg,), invalid=True)


def _npz_bytes(**arrays: Any) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def t_reader_values(src: Source) -> Call:
    """A valid file with one value inside it wrong: the readers must name the file."""
    from impedance_transfer.emg import io as emg_io

    kind = src.pick(("emg_npz", "biopatrec", "trial_npz", "trial_csv", "emg_csv"))
    n = src.int(12, 30)
    path = _tmpdir() / f"values{os.getpid()}_{src.int(0, 10**6)}"
    emg = np.full((n, 2), 0.1)
    valid = False
    if kind == "emg_npz":
        field = src.pick(("emg", "fs", "channels", "valid"))
        arrays: dict[str, Any] = {"emg": emg, "fs": np.array(1000.0), "channels": ["a", "b"]}
        arrays[field] = {
            "emg": src.pick((emg + 1j, emg.astype(str), np.ones((n, 2, 2)))),
            "fs": src.pick((np.array([1000.0, 2000.0]), np.full((2, 2), 1000.0), np.array(1000j))),
            "channels": src.pick((np.array([["a", "b"]] * 2), np.array(["a"]))),
            "valid": 0,
        }[field]
        valid = field == "valid"
        arrays.pop("valid", None)
        path = path.with_suffix(".npz")
        path.write_bytes(_npz_bytes(**arrays))
        fn: Callable[[], Any] = lambda: emg_io.read_npz(path)
    elif kind == "emg_csv":
        value = src.pick(("1+2j", "nan", "inf", "1e400", "abc", "0.5"))
        valid = value == "0.5"
        lines = ["time,a,b"] + [f"{i / 1000.0!r},0.1,0.2" for i in range(n)]
        lines[src.int(1, n)] = f"{0.0005 + 0.001 * (src.int(1, n - 1))!r},{value},0.2"
        path = path.with_suffix(".csv")
        if valid:
            lines = ["time,a,b"] + [f"{i / 1000.0!r},{value},0.2" for i in range(n)]
        path.write_text("\n".join(lines) + "\n")
        fn = lambda: emg_io.read_csv(path)
    elif kind == "biopatrec":
        import scipy.io

        field = src.pick(("sF", "tdata", "nR", "cT", "rT", "mov", "valid"))
        sess: dict[str, Any] = {
            "sF": 1000.0,
            "tdata": np.ones((n, 2, 1)),
            "mov": np.array(["rest"], dtype=object),
            "nR": 2.0,
            "cT": 0.005,
            "rT": 0.005,
        }
        if field != "valid":
            sess[field] = {
                "sF": src.pick((np.array([1000.0, 2000.0]), np.full((2, 2), 1000.0), 1000j)),
                "tdata": src.pick((np.ones((n, 2, 1)) + 1j, np.ones((n, 2, 1, 2)))),
                "nR": src.pick((1e9, 1e300, 10**4 + 1.0, np.array([2.0, 3.0]), 2j)),
                "cT": src.pick((1e-9, 1e300, np.array([1.0, 2.0]), 1j)),
                "rT": src.pick((1e300, np.array([1.0, 2.0]), 1j)),
                "mov": np.array(["rest", "open"], dtype=object),
            }[field]
        valid = field == "valid"
        path = path.with_suffix(".mat")
        scipy.io.savemat(path, {"recSession": sess})
        fn = lambda: emg_io.read_biopatrec(path).concatenate(["rest"])
    elif kind == "trial_npz":
        t = np.arange(n) / 500.0
        arrays = {
            "time": t,
            "angle": 0.1 * t,
            "emg": np.full((n, 2), 0.2),
            "channels": np.array(["flexor", "extensor"]),
            "format": np.array(emg_io.TRIAL_FORMAT),
            "sample_rate": np.array(500.0),
        }
        field = src.pick(("time", "angle", "emg", "sample_rate", "impact_time", "valid"))
        if field != "valid":
            arrays[field] = {
                "time": src.pick((t.astype(str), t + 1j, np.tile(t, (2, 1)))),
                "angle": src.pick((np.array(["a"] * n), t + 1j, np.tile(t, (2, 1)))),
                "emg": src.pick((np.full((n, 2), 0.2) + 1j, np.full((n, 2), "x"))),
                "sample_rate": src.pick((np.full((2, 2), 500.0), np.array([500.0, 500.0]))),
                "impact_time": src.pick((np.array([0.01, 0.02]), np.array(1e300))),
            }[field]
        valid = field == "valid"
        path = path.with_suffix(".npz")
        path.write_bytes(_npz_bytes(**arrays))
        fn = lambda: emg_io.read_trial(path, min_samples=2)
    else:
        t = np.arange(n) / 500.0
        rec = emg_io.TrialRecording(t, 0.1 * t, np.full((n, 2), 0.2), impact_time=t[-1])
        path = path.with_suffix(".csv")
        emg_io.write_trial(rec, path)
        lines = path.read_text().splitlines()
        body = [i for i, ln in enumerate(lines) if ln and not ln.startswith("#")][1:]
        row = src.pick(body)
        cells = lines[row].split(",")
        cells[src.int(0, len(cells) - 1)] = src.pick(("1+2j", "nan", "inf", "1e400", "abc", ""))
        lines[row] = ",".join(cells)
        path.write_text("\n".join(lines) + "\n")
        fn = lambda: emg_io.read_trial(path, min_samples=2)

    def read() -> Any:
        try:
            return fn()
        finally:
            path.unlink(missing_ok=True)

    return Call(f"values.{kind}", read, (path.name,), invalid=not valid)


class CliOutput(Exception):
    """The command line printed more than one line for a user's mistake, or exited with
    another status than 2."""


#: (command line without the bad option, option, bad values): every option of every command.
CLI_CASES: tuple[tuple[tuple[str, ...], str, tuple[str, ...]], ...] = (
    (
        ("teleop", "--quick"),
        "--duration",
        ("1e-4", "1e-6", "5e-324", "0.5", "0", "-1", "nan", "inf", "x", ""),
    ),
    (("teleop", "--quick"), "--servo-alpha", ("0", "-1", "nan", "inf", "1e300", "1e5", "x")),
    (("teleop", "--quick"), "--rate-limit", ("-1", "nan", "inf", "1e300", "x")),
    (("teleop", "--quick"), "--kappa-p", ("0", "-1", "nan", "inf", "1e300", "1e7", "x")),
    (("teleop", "--quick"), "--robots", ("", ",", "nosuch", "maccepa,nosuch")),
    (("teleop", "--quick"), "--channels", ("a", "a,b,c", "a,a", ",", "")),
    (("teleop", "--quick"), "--emg", ("@missing", "@folder", "@garbage.npz", "@garbage.mat")),
    (("teleop", "--quick"), "--seed", ("x", "1.5", "-1", "1e9", str(2**64), "")),
    (("teleop", "--quick"), "--out", ("@file",)),
    (("reproduce", "table1", "--quick"), "--seed", ("x", "-1", str(2**64))),
    (("reproduce", "table1", "--quick"), "--expert", ("nosuch", "")),
    (("reproduce", "table1", "--quick"), "--out", ("@file", "@file/below")),
    (("reproduce", "human-hitting", "--quick"), "--recordings", ("@missing", "@file", "@empty")),
    (("reproduce", "human-hitting", "--quick"), "--seed", ("x", "-1")),
    (("reproduce", "arm", "--quick"), "--seed", ("x", "-1", str(2**64))),
    (("ranges",), "--grid", ("1", "0", "-1", "x", "1.5", "1e9", str(10**9))),
    (("ranges",), "--out", ("@file",)),
    (("sweep", "@spec"), "--workers", ("0", "-1", "x", "1025", "2.5", "nan", str(10**9))),
    (("sweep", "@spec"), "--max-retries", ("-1", "x", str(10**9))),
    (("sweep", "@spec"), "--backend", ("nosuch",)),
    (("sweep", "@spec"), "--address", ("localhost:1",)),
    (("sweep",), "CONFIG", ("@missing", "@folder", "@garbage.toml", "@huge.toml")),
    ((), "COMMAND", ("nosuch", "--nosuch")),
)


def _cli_path(token: str) -> str:
    """A path for a ``@name`` token: missing, a folder, a file, garbage or a huge sweep."""
    tmp = _tmpdir() / f"cli{os.getpid()}"
    tmp.mkdir(exist_ok=True)
    name = token[1:]
    if name == "missing":
        return str(tmp / "no_such_file.csv")
    if name in ("folder", "empty"):
        (tmp / name).mkdir(exist_ok=True)
        return str(tmp / name)
    if name == "file/below":
        (tmp / "file").write_text("x")
        return str(tmp / "file" / "below")
    p = tmp / name
    if name == "spec":
        p = tmp / "spec.toml"
        p.write_text('study = "pkg.mod:fn"\n[grid]\nseed = [1, 2]\n')
    elif name == "huge.toml":
        p.write_text(
            'study = "pkg.mod:fn"\n[grid]\na = {range = [0, 100000]}\nb = {range = [0, 100000]}\n'
        )
    else:
        p.write_bytes(b"\xff\xfe\x00garbage[[[")
    return str(p)


def t_cli(src: Source) -> Call:
    """Every option of the command line with a bad value: one line on stderr, exit 2."""
    import contextlib

    from impedance_transfer import cli

    base, option, values = src.pick(CLI_CASES)
    value = src.pick(values)
    out = str(_tmpdir() / f"cli_out{os.getpid()}")
    argv = [(_cli_path(a) if a.startswith("@") else a) for a in base]
    v = _cli_path(value) if value.startswith("@") else value
    if option in ("CONFIG", "COMMAND"):
        argv += [v]
    else:
        argv += [f"{option}={v}"]
    if option != "--out" and base and base[0] != "ranges":
        argv += ["--out", out] if "--out" not in argv else []
    if base and base[0] == "ranges" and option != "--out":
        argv += ["--out", out]
    if option == "--address":
        argv += ["--backend", "process"]
    if option == "CONFIG":
        argv += ["--out", out]

    def run() -> Any:
        err, std = io.StringIO(), io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(std):
            try:
                rc: Any = cli.main(argv)
            except SystemExit as e:
                rc = e.code
        lines = [ln for ln in err.getvalue().splitlines() if ln.strip()]
        if rc == 0:
            return 0
        if rc != 2 or len(lines) != 1:
            raise CliOutput(f"exit {rc}, {len(lines)} lines on stderr: {err.getvalue()[-300:]}")
        raise ValueError(lines[0])

    name = option.lstrip("-")
    names = (
        (option, name, v) if option not in ("CONFIG", "COMMAND") else (v, "config", option.lower())
    )
    if option == "--emg":
        names = (option, v)
    return Call(f"cli.{(base or ('-',))[0]}", run, names, invalid=True, what=" ".join(argv))


#: (name, weight, generator): a call's target is drawn by weight.
TARGETS: tuple[tuple[str, float, Callable[[Source], Call]], ...] = (
    ("plant_init", 10, t_plant_init),
    ("plant_method", 30, t_plant_method),
    ("ranges", 0.3, t_ranges),
    ("newton_settings", 5, t_newton_settings),
    ("tracker_settings", 4, t_tracker_settings),
    ("tracker_step", 12, t_tracker_step),
    ("tracker_track", 4, t_tracker_track),
    ("command_for", 0.3, t_command_for),
    ("ilqg", 1.5, t_ilqg),
    ("mwal", 2, t_mwal),
    ("emg_filter", 4, t_emg_filter),
    ("mapping", 3, t_mapping),
    ("online", 5, t_online),
    ("reader", 2, t_reader),
    ("trial_reader", 1.5, t_trial_reader),
    ("misc", 3, t_misc),
    ("sizes", 3, t_sizes),
    ("exception_types", 2, t_exception_types),
    ("overflow", 3, t_overflow),
    ("named", 6, t_named),
    ("core", 5, t_core),
    ("reader_values", 3, t_reader_values),
    ("cli", 0.6, t_cli),
    ("study_sizes", 1.5, t_study_sizes),
    ("threads", 1.5, t_threads),
    ("synthetic_emg", 0.5, t_synthetic_emg),
    ("helper_sizes", 1.0, t_helper_sizes),
    ("burdet_sizes", 0.5, t_burdet_sizes),
)


def draw_call(src: Source) -> Call:
    """One call, its target drawn by the weights of :data:`TARGETS` (only the generators named
    in the environment's ``IT_FUZZ_ONLY``, comma-separated, where it is set)."""
    only = {n for n in os.environ.get("IT_FUZZ_ONLY", "").split(",") if n}
    targets = [t for t in TARGETS if not only or t[0] in only]
    if not targets:
        raise ValueError(f"IT_FUZZ_ONLY names no generator: {sorted(only)}")
    w = np.array([t[1] for t in targets])
    u = src.unit() * w.sum()
    i = int(np.searchsorted(np.cumsum(w), u, side="right"))
    return targets[min(i, len(targets) - 1)][2](src)
