"""The C++ plants agree with independent NumPy formulas of eqs. (6)-(8), (25)-(29)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import random_points
from impedance_transfer.plants import REGISTRY
from reference_models import TORQUE


@pytest.mark.parametrize("name", sorted(TORQUE))
@pytest.mark.parametrize("variant", ["default", "hardware_or_full"])
def test_cpp_torque_matches_numpy_reference(name: str, variant: str) -> None:
    cls = REGISTRY[name]
    if variant == "default":
        plant = cls()
    elif name == "edinburgh_sea":
        plant = cls.hardware()
    elif name == "human_wrist":
        plant = cls.full_muscle_model()
    else:
        plant = cls(inertia=0.01)
    q, qd, u = random_points(plant, 300, seed=30)
    ref = TORQUE[name](q[:, 0], qd[:, 0], u, plant.params)
    np.testing.assert_allclose(plant.torque(q[:, 0], qd[:, 0], u), ref, rtol=1e-12, atol=1e-14)
