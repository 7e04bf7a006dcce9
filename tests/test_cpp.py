"""Run the C++ unit tests (cpp/tests/*.cpp), which pip install puts on PATH as
impedance-transfer-cpp-<name>; a developer build has them under build/*/."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NAMES = sorted(p.stem for p in (ROOT / "cpp" / "tests").glob("*.cpp"))


def find_binary(name: str) -> str | None:
    exe = shutil.which(f"impedance-transfer-cpp-{name}")
    if exe:
        return exe
    hits = sorted(ROOT.glob(f"build/*/impedance-transfer-cpp-{name}"))
    return str(hits[-1]) if hits else None


@pytest.mark.parametrize("name", NAMES)
def test_cpp_unit(name: str) -> None:
    exe = find_binary(name)
    if exe is None:
        pytest.skip(f"C++ test binary for {name} not built (pip install . builds it)")
    r = subprocess.run([exe], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
