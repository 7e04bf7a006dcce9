"""The shipped _core.pyi stub is in sync with the compiled extension."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest
from impedance_transfer import _core

STUB = Path(_core.__file__).with_name("_core.pyi")


def test_stub_declares_every_public_name() -> None:
    text = STUB.read_text()
    declared = set(re.findall(r"^class (\w+)", text, flags=re.MULTILINE))
    public = {
        n for n in dir(_core) if not n.startswith("_") and isinstance(getattr(_core, n), type)
    }
    assert public <= declared, f"missing from _core.pyi: {sorted(public - declared)}"
    for cls in public:
        for meth in (m for m in vars(getattr(_core, cls)) if not m.startswith("_")):
            assert re.search(rf"\b{meth}\b", text), f"{cls}.{meth} missing from _core.pyi"


@pytest.mark.skipif(
    importlib.util.find_spec("pybind11_stubgen") is None, reason="pybind11-stubgen not installed"
)
def test_stub_matches_generated() -> None:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    from generate_stubs import generate  # pybind11-stubgen and the one fix-up the stub needs

    assert generate() == STUB.read_text(), "run tools/generate_stubs.py and commit _core.pyi"
