"""Every settings, task and parameter dataclass of the package refuses a field of the wrong
type with a TypeError that names ``Class.field`` (``_checks.field_types``), when it is built or,
for the settings that a study validates when it runs, in ``validate()``. A bool is no number.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil

import impedance_transfer as it
import numpy as np
import pytest

#: Records the package returns rather than takes, and ``ilqg.Noise``, whose fields are
#: array-likes that a solve checks (tests/test_ilqg.py).
NOT_INPUTS = {"ChunkInfo", "Noise"}


def _input_dataclasses() -> list[type]:
    found: dict[str, type] = {}
    for m in pkgutil.walk_packages(it.__path__, "impedance_transfer."):
        if "._" in m.name or m.name.endswith("__main__"):
            continue
        try:
            mod = importlib.import_module(m.name)
        except ImportError:  # an optional extra (mujoco, pylsl, ray) that is not installed
            continue
        for name, obj in vars(mod).items():
            if (
                inspect.isclass(obj)
                and dataclasses.is_dataclass(obj)
                and obj.__module__ == mod.__name__
                and not name.startswith("_")
                and name not in NOT_INPUTS
            ):
                try:
                    obj()
                except TypeError:  # needs arguments: not a settings record
                    continue
                found[f"{obj.__module__}.{name}"] = obj
    return [found[k] for k in sorted(found)]


def _number_fields(cls: type) -> list[str]:
    d = cls()
    return [
        f.name
        for f in dataclasses.fields(cls)
        if f.init
        and isinstance(getattr(d, f.name), (int, float))
        and not isinstance(getattr(d, f.name), bool)
    ]


CLASSES = [c for c in _input_dataclasses() if _number_fields(c)]


def _build(cls: type, **kw: object) -> None:
    obj = cls(**kw)
    if hasattr(obj, "validate"):
        obj.validate()


def test_the_walk_finds_the_settings():
    names = {c.__name__ for c in CLASSES}
    assert {"Table1Settings", "ArmStudySettings", "FieldReachingTask", "MWALSettings"} <= names


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
@pytest.mark.parametrize(
    "value", [True, np.True_, "x", 1j], ids=["bool", "np_bool", "str", "complex"]
)
def test_a_number_field_refuses_another_type(cls, value):
    for name in _number_fields(cls):
        with pytest.raises(TypeError, match=rf"\b({cls.__name__}\.)?{name}( \[[^]]*\])? must be"):
            _build(cls, **{name: value})


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_the_defaults_and_numpy_numbers_pass(cls):
    _build(cls)
    d = cls()
    for name in _number_fields(cls):
        v = getattr(d, name)
        _build(cls, **{name: np.int64(v) if isinstance(v, int) else np.float64(v)})
