"""The Sec. IV-A study in --quick mode: outputs, ordering of Table I, determinism, CLI."""

from __future__ import annotations

import json
import logging

import numpy as np
import pytest
from impedance_transfer.cli import main as cli_main
from impedance_transfer.studies import table1


class _Records(logging.Handler):
    def __init__(self) -> None:
        super().__init__()
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(record.getMessage())


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("table1")
    status = _Records()
    logger = logging.getLogger("impedance_transfer.cli")
    logger.addHandler(status)
    try:
        argv = ["reproduce", "table1", "--quick", "--expert", "printed", "--out", str(out)]
        assert cli_main([*argv, "--no-progress"]) == 0  # the printed regime alone
    finally:
        logger.removeHandler(status)
    return out, json.loads((out / "table1.json").read_text()), status.messages


@pytest.fixture(scope="module")
def quick(quick_run):
    return quick_run[:2]


def test_cli_says_where_it_writes(quick_run):
    out, _, status = quick_run
    wrote = [m for m in status if m.startswith("wrote")]
    assert len(wrote) == 1 and wrote[0].endswith(f"(output folder: {out.resolve()})")
    for f in ("table1.json", "table1.md", "fig5.png", "fig6.png"):
        assert str(out / f) in wrote[0]


def test_outputs(quick):
    out, doc = quick
    for f in ("table1.json", "table1.md", "fig5.png", "fig6.png"):
        assert (out / f).stat().st_size > 0
    assert {"expert", "edinburgh_sea", "maccepa", "weights", "settings", "seconds"} <= set(doc)
    assert set(doc["edinburgh_sea"]) == {"direct", "feature", "inverse_optimal"}
    assert set(doc["maccepa"]) == {"feature", "inverse_optimal"}
    n = doc["settings"]["n_evaluation"]
    for robot in ("edinburgh_sea", "maccepa"):
        for r in doc[robot].values():
            assert r["n"] == n and np.isfinite(r["mean"]) and r["sd"] >= 0
    assert set(doc["weights"]) >= {"true", "learned", "angle_deg"}
    assert {"demos", "mwal", "transfer", "evaluation"} <= set(doc["seconds"])
    md = (out / "table1.md").read_text()
    assert "-0.027" in md  # the paper's numbers beside ours
    assert "docs/models.md" in md and "MODELS" not in md  # the models page, not the old note


def test_ordering_of_table1_holds(quick):
    """Table I's ordering: inverse optimal beats feature-based and direct on both robots, and on
    the MACCEPA it beats the expert. The SEA's inverse-optimal trajectories reach q*; the
    MACCEPA's, with the learned (not the true) weights, trade a few degrees of accuracy for
    impact speed (with the true weights they reach q*: test_transfer)."""
    _, doc = quick
    for robot in ("edinburgh_sea", "maccepa"):
        o = doc["ordering"][robot]
        assert o["inverse_optimal_beats_feature"], doc[robot]
        assert doc[robot]["inverse_optimal"]["solver_ok_fraction"] >= 0.9
    assert doc["ordering"]["edinburgh_sea"]["inverse_optimal_beats_direct"]
    assert doc["ordering"]["maccepa"]["inverse_optimal_beats_expert"]
    assert doc["edinburgh_sea"]["inverse_optimal"]["reached_fraction"] == 1.0
    assert doc["maccepa"]["inverse_optimal"]["terminal_error_deg_mean"] < 5.0


@pytest.mark.xfail(
    strict=True,
    reason=(
        "feature-based imitation does not reach q* with the printed parameters: SEA q0 range +-1 "
        "rad vs the wrist's +-1.857 rad; MACCEPA torque collapses at the expert's ~180 deg "
        "deflections (README, Simulation study); it does in the paper-cost regime (below)"
    ),
)
def test_feature_route_reaches_the_target(quick):
    _, doc = quick
    for robot in ("edinburgh_sea", "maccepa"):
        assert doc["ordering"][robot]["feature_reaches_target"], doc[robot]["feature"]


@pytest.fixture(scope="module")
def quick_paper_cost(tmp_path_factory):
    out = tmp_path_factory.mktemp("table1_paper_cost")
    assert (
        cli_main(
            [
                "reproduce",
                "table1",
                "--quick",
                "--expert",
                "paper-cost",
                "--out",
                str(out),
                "--no-progress",
            ]
        )
        == 0
    )
    return out, json.loads((out / "table1.json").read_text())


def test_paper_cost_regime_reproduces_table1(quick_paper_cost):
    """With g_r fitted to the paper's expert cost (-0.026) the qualitative result of Table I
    holds: inverse optimal beats feature-based and direct on both robots and the expert on the
    MACCEPA, and every route on every robot reproduces the task (reaches q* within the study's
    2 deg) on at least one start state. Except, in the quick study's 12 starts, feature-based
    on the SEA: its mapped targets lie partly outside the SEA's reachable feature set and it
    ends 3-5 deg short on every start (cost still about the expert's); in the full study one
    start in 50 is within 2 deg (test_full_study_paper_cost)."""
    out, doc = quick_paper_cost
    ex = doc["settings"]["robots"]["expert"]
    assert ex["regime"] == "paper_cost" and abs(ex["mean_cost"] - ex["target"]) < 1e-6
    assert 0.005 < ex["g_r"] < 0.05
    assert doc["settings"]["mwal"]["alpha"] == -300.0  # the paper's rate works in this regime
    assert doc["settings"]["maccepa_calibration"] == "torque"
    assert doc["weights"]["angle_deg"] < 5.0
    for robot in ("edinburgh_sea", "maccepa"):
        o = doc["ordering"][robot]
        assert o["inverse_optimal_beats_feature"], doc[robot]
        for route, r in doc[robot].items():
            if (robot, route) == ("edinburgh_sea", "feature"):
                assert r["terminal_error_deg_mean"] < 6.0 and r["mean"] < 0.0, r
            else:
                assert r["reached_fraction"] > 0, (robot, route, r)
    assert doc["ordering"]["edinburgh_sea"]["inverse_optimal_beats_direct"]
    assert doc["ordering"]["maccepa"]["inverse_optimal_beats_expert"]
    assert doc["ordering"]["maccepa"]["feature_reaches_target"]
    assert "paper_cost" in (out / "table1.md").read_text()


def test_mwal_learns_the_expert_weights(quick):
    _, doc = quick
    h = doc["weights"]["angle_deg_history_every_10"]
    assert h[-1] < 0.25 * h[0]  # 55 deg -> ~5 deg in the quick study
    assert doc["settings"]["mwal"]["alpha"] == -1.0e4
    assert doc["settings"]["mwal"]["alpha_paper"] == -300.0


def test_same_seed_same_json(quick, tmp_path):
    _, doc = quick
    res = table1.run(table1.Table1Settings.quick(seed=0))
    again = json.loads(json.dumps(res.summary, sort_keys=True))
    first = {k: v for k, v in doc.items() if k != "seconds"}
    assert again == first


def test_bad_settings():
    with pytest.raises(ValueError, match="n_demonstrations"):
        table1.run(table1.Table1Settings(n_demonstrations=0))
    with pytest.raises(ValueError, match="start_deg"):
        table1.run(table1.Table1Settings(start_deg=(0.0, -20.0)))
    with pytest.raises(ValueError, match="expert"):
        table1.run(table1.Table1Settings(expert="average"))
    with pytest.raises(ValueError, match="maccepa_calibration"):
        table1.run(table1.Table1Settings(maccepa_calibration="length"))
    with pytest.raises(ValueError, match="alpha"):
        table1.run(table1.Table1Settings(alpha=300.0))
    with pytest.raises(ValueError, match="sea_q0_target"):
        table1.run(table1.Table1Settings(sea_q0_target=float("nan")))


@pytest.mark.slow
def test_full_study(tmp_path):
    """The full Sec. IV-A study (20 demonstrations, 50 evaluation starts, P = 150)."""
    res = table1.main(tmp_path, quick=False, progress=False)
    doc = res.summary
    assert doc["settings"]["n_evaluation"] == 50 and doc["settings"]["n_demonstrations"] == 20
    for robot in ("edinburgh_sea", "maccepa"):
        assert doc["ordering"][robot]["inverse_optimal_beats_feature"]
    assert doc["ordering"]["edinburgh_sea"]["inverse_optimal_beats_direct"]
    assert doc["ordering"]["maccepa"]["inverse_optimal_beats_expert"]
    assert doc["weights"]["angle_deg"] < 6.0
    assert {"demos", "mwal", "transfer", "evaluation"} <= set(res.seconds)


@pytest.mark.slow
def test_full_study_paper_cost(tmp_path):
    res = table1.main(tmp_path, quick=False, progress=False, expert="paper_cost")
    doc = res.summary
    for robot in ("edinburgh_sea", "maccepa"):
        assert doc["ordering"][robot]["inverse_optimal_beats_feature"]
        for route, r in doc[robot].items():
            assert r["reached_fraction"] > 0, (robot, route)
    assert doc["ordering"]["edinburgh_sea"]["inverse_optimal_beats_direct"]
    assert doc["ordering"]["maccepa"]["inverse_optimal_beats_expert"]
    assert doc["weights"]["angle_deg"] < 3.0
