"""Shared fixtures: seeded random admissible points for every plant of the registry."""

from __future__ import annotations

import os
import shutil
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


ROOT = Path(__file__).resolve().parents[1]


def cpp_binary(name: str) -> str:
    """Path of a C++ test or benchmark binary (impedance-transfer-cpp-*, impedance-transfer-bench-*).

    Looked up in $IMPEDANCE_TRANSFER_CPP_BUILD (a CMake build folder configured with
    -DIT_BUILD_TESTS=ON -DIT_BUILD_BENCH=ON), then build/dev and build/* of the checkout, then
    PATH. The wheel does not contain them: without a build the test is skipped, except where
    IMPEDANCE_TRANSFER_REQUIRE_CPP=1 (as .ci/run sets it), where a missing binary fails.
    """
    folders = (
        [Path(os.environ["IMPEDANCE_TRANSFER_CPP_BUILD"])]
        if os.environ.get("IMPEDANCE_TRANSFER_CPP_BUILD")
        else []
    )
    folders += [ROOT / "build" / "dev", *sorted(ROOT.glob("build/*"))]
    for folder in folders:
        exe = folder / name
        if exe.is_file() and os.access(exe, os.X_OK):
            return str(exe)
    found = shutil.which(name)
    if found:
        return found
    reason = (
        f"C++ binary {name} not built: cmake -S . -B build/dev -DIT_BUILD_TESTS=ON "
        "-DIT_BUILD_BENCH=ON && cmake --build build/dev (or set IMPEDANCE_TRANSFER_CPP_BUILD)"
    )
    if os.environ.get("IMPEDANCE_TRANSFER_REQUIRE_CPP") == "1":
        pytest.fail(reason)
    pytest.skip(reason)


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
