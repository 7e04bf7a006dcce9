"""The generated plant classes: module attributes, presets and closed forms on every plant."""

from __future__ import annotations

import impedance_transfer
import numpy as np
import pytest
from conftest import random_commands
from impedance_transfer import _core, plants
from impedance_transfer.plants import REGISTRY, Plant


def test_classes_are_attributes_of_plants_and_the_package() -> None:
    for cls in REGISTRY.values():
        assert getattr(plants, cls.__name__) is cls
        assert getattr(impedance_transfer, cls.__name__) is cls
        assert cls.__name__ in dir(plants) and cls.__name__ in dir(impedance_transfer)
        assert cls.__name__ in plants.__all__ and cls.__name__ in impedance_transfer.__all__
    with pytest.raises(AttributeError, match="no attribute 'NotAPlant'"):
        plants.NotAPlant  # noqa: B018
    with pytest.raises(AttributeError, match="no attribute 'NotAPlant'"):
        impedance_transfer.NotAPlant  # noqa: B018


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_presets_are_class_methods_and_preset(name: str) -> None:
    cls = REGISTRY[name]
    for preset in cls.info.presets:
        by_method = getattr(cls, preset)()
        by_name = cls.preset(preset)
        assert type(by_name) is cls and by_name.params == by_method.params
        field = cls.info.params[0].name
        value = by_name.params[field]
        assert cls.preset(preset, **{field: value}).params == by_name.params
    with pytest.raises(ValueError, match="no preset 'not_a_preset'"):
        cls.preset("not_a_preset")


def test_preset_needs_a_plant_class() -> None:
    with pytest.raises(TypeError, match="plant class"):
        Plant.preset("hardware")


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_closed_forms_where_the_plant_has_them(name: str) -> None:
    plant = REGISTRY[name]()
    core = getattr(_core, plant.info.class_name)
    assert plant.has_closed_form == hasattr(core, "closed_form_equilibrium")
    u = random_commands(plant, 20, seed=40)
    if plant.has_closed_form:
        np.testing.assert_allclose(
            np.asarray(plant.closed_form_equilibrium(u)).reshape(20, -1),
            np.asarray(plant.equilibrium(u)).reshape(20, -1),
            atol=1e-10,
        )
        np.testing.assert_allclose(
            np.asarray(plant.closed_form_stiffness(u)).reshape(-1),
            np.asarray(plant.stiffness(u=u)).reshape(-1),
            rtol=1e-10,
        )
    else:
        with pytest.raises(NotImplementedError, match="no closed-form equilibrium"):
            plant.closed_form_equilibrium(u)
        with pytest.raises(NotImplementedError, match="no closed-form stiffness"):
            plant.closed_form_stiffness(u)


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_a_scalar_parameter_refuses_a_bool_or_a_string(name: str) -> None:
    cls = REGISTRY[name]
    scalars = [p for p in cls.info.params if not p.shape]
    assert scalars
    for p in scalars:
        for v in (True, np.True_, "1.0"):
            with pytest.raises(TypeError, match=rf"\b{p.name} must be a float, got"):
                cls(**{p.name: v})
        cls(**{p.name: np.float32(p.default)})  # NumPy's floats are floats


def _torque_at_midpoint(p: Plant) -> np.ndarray:
    lo, hi = p.command_bounds
    return p.torque(np.zeros(p.P), np.zeros(p.P), 0.5 * (lo + hi))


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_a_plant_pickles_and_copies_with_its_parameters(name: str) -> None:
    import copy
    import pickle

    cls = REGISTRY[name]
    first = next(p for p in cls.info.params if not p.shape)
    p = cls(**{first.name: first.default * (1 + 1e-3)})  # not the defaults
    for q in (pickle.loads(pickle.dumps(p)), copy.deepcopy(p), copy.copy(p)):
        assert type(q) is cls and q.params == p.params
        np.testing.assert_array_equal(_torque_at_midpoint(q), _torque_at_midpoint(p))


def test_a_plant_goes_to_a_process_pool() -> None:
    from concurrent.futures import ProcessPoolExecutor

    p = plants.Maccepa(B=0.03)
    with ProcessPoolExecutor(max_workers=1) as pool:
        (tau,) = pool.map(_torque_at_midpoint, [p])
    np.testing.assert_array_equal(tau, _torque_at_midpoint(p))
