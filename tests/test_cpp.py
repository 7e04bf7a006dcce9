"""Run the C++ unit tests (cpp/tests/*.cpp) built by CMake with -DIT_BUILD_TESTS=ON; see
conftest.cpp_binary for where they are found (a missing binary fails under CI)."""

from __future__ import annotations

import subprocess

import pytest
from conftest import ROOT, cpp_binary

NAMES = sorted(p.stem for p in (ROOT / "cpp" / "tests").glob("*.cpp"))


@pytest.mark.parametrize("name", NAMES)
def test_cpp_unit(name: str) -> None:
    exe = cpp_binary(f"impedance-transfer-cpp-{name}")
    r = subprocess.run([exe], capture_output=True, text=True, timeout=300, check=False)
    assert r.returncode == 0, r.stdout + r.stderr
