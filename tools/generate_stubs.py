"""Regenerate python/impedance_transfer/_core.pyi from the built extension.

    PYTHONPATH=python python tools/generate_stubs.py        # after building _core in place

tests/test_stubs.py fails when the committed stub and the extension disagree.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = ROOT / "python" / "impedance_transfer" / "_core.pyi"


def generate() -> str:
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            [sys.executable, "-m", "pybind11_stubgen", "impedance_transfer._core", "-o", tmp],
            check=True,
            capture_output=True,
        )
        text = (Path(tmp) / "impedance_transfer" / "_core.pyi").read_text()
    # the settings' fallback keyword constructors (def_settings) take values of any type
    return text.replace("(self, **kwargs) ->", "(self, **kwargs: typing.Any) ->")


if __name__ == "__main__":
    TARGET.write_text(generate())
    print(f"wrote {TARGET}")
