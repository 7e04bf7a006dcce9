"""The default job runs on built-in defaults and writes real library output."""

from __future__ import annotations

import json

import numpy as np
from impedance_transfer import cli
from impedance_transfer.cli import main
from impedance_transfer.plants import REGISTRY


def test_default_job_writes_ranges_and_figure(tmp_path, capsys) -> None:
    assert main(["ranges", "--out", str(tmp_path), "--grid", "11"]) == 0
    report = json.loads((tmp_path / "ranges.json").read_text())
    assert set(report) == set(REGISTRY)
    for name, cls in REGISTRY.items():
        r = cls().ranges()
        np.testing.assert_allclose(report[name]["k_max"], r.k_max)
    png = (tmp_path / "ranges.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert "maccepa" in capsys.readouterr().out


def test_no_command_runs_the_table1_study(monkeypatch, tmp_path) -> None:
    """`impedance-transfer` alone dispatches to the main job, reproduce table1."""
    seen = {}

    def fake(args):
        seen["study"], seen["out"] = args.study, args.out
        return 0

    monkeypatch.setitem(cli.REPRODUCE_STUDIES, "table1", ("stub for dispatch", fake))
    assert cli.main([]) == 0
    assert seen["study"] == "table1"
