"""The fuzz campaign: 10^5 randomised calls through the public API in subprocesses, so that
hard crashes and hangs are caught too (``tools/fuzz_campaign.py``; figures in
docs/reliability.md).

Deselected by default; run with ``pytest -m fuzz`` (under 3 minutes with two workers). A short
run of the same driver is part of the default suite.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DRIVER = ROOT / "tools" / "fuzz_campaign.py"
sys.path.insert(0, str(ROOT / "tools"))
import fuzz_cases as fc  # noqa: E402


def run_campaign(tmp_path: Path, calls: int, block: int) -> dict:
    out = tmp_path / "fuzz.json"
    subprocess.run(
        [
            sys.executable,
            str(DRIVER),
            "--calls",
            str(calls),
            "--block",
            str(block),
            "--jobs",
            "2",
            "--call-timeout",
            "20",
            "--json",
            str(out),
        ],
        check=True,
        capture_output=True,
        text=True,
        timeout=7200,
    )
    return json.loads(out.read_text())


def assert_no_defects(summary: dict) -> None:
    bad = {o: n for o, n in summary["outcomes"].items() if o in fc.DEFECTS and n}
    examples = {o: summary["examples"].get(o, [])[:3] for o in bad}
    assert not bad, f"contract broken: {bad}; examples {examples}"
    assert summary["outcomes"].get("generator_error", 0) == 0


def test_short_campaign_in_subprocesses(tmp_path):
    summary = run_campaign(tmp_path, calls=600, block=300)
    assert summary["calls"] == 600
    assert_no_defects(summary)


@pytest.mark.fuzz
def test_campaign_of_10_5_calls(tmp_path):
    summary = run_campaign(tmp_path, calls=100_000, block=2000)
    assert summary["calls"] == 100_000
    assert_no_defects(summary)
