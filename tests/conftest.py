"""Shared fixtures: seeded random admissible points for every plant of the registry."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from impedance_transfer.plants import REGISTRY, Plant


def shared_data_dir() -> Path | None:
    """../shared/data of a developer checkout (or $IT_SHARED_DATA); None in a user's clone."""
    env = os.environ.get("IT_SHARED_DATA")
    candidates = [Path(env)] if env else []
    here = Path(__file__).resolve()
    candidates += [p / "shared" / "data" for p in here.parents[1:4]]
    for c in candidates:
        if c.is_dir():
            return c
    return None


@pytest.fixture(params=sorted(REGISTRY), ids=sorted(REGISTRY))
def plant(request: pytest.FixtureRequest) -> Plant:
    return REGISTRY[request.param]()


def random_commands(plant: Plant, n: int, seed: int, margin: float = 0.02) -> np.ndarray:
    """Uniform commands inside the box, a small margin away from its faces."""
    rng = np.random.default_rng(seed)
    lo, hi = plant.command_bounds
    w = hi - lo
    return lo + margin * w + (1 - 2 * margin) * w * rng.random((n, plant.S))


def random_points(plant: Plant, n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, qdot, u) rows: u admissible, q within +-0.4 rad of the equilibrium, qdot in +-3 rad/s."""
    rng = np.random.default_rng(seed + 1000)
    u = random_commands(plant, n, seed)
    q0 = np.asarray(plant.equilibrium(u)).reshape(n, plant.P)
    q = q0 + rng.uniform(-0.4, 0.4, (n, plant.P))
    qdot = rng.uniform(-3, 3, (n, plant.P))
    return q, qdot, u
