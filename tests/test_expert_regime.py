"""The study's expert regimes (studies/table1/expert.py): the printed wrist, and g_r fitted to the
paper's expert cost."""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer.hitting import HittingTask
from impedance_transfer.plants import HumanWrist
from impedance_transfer.studies.table1.expert import (
    PAPER_EXPERT_COST,
    expert_for,
    fit_wrist_to_cost,
    mean_optimal_cost,
    start_grid,
)

TASK = HittingTask()


def test_printed_regime_is_the_default_wrist():
    w, rec = expert_for("printed")
    assert rec == {"regime": "printed", "g_r": [0.05, 0.05]}
    assert w.params == HumanWrist().params
    # with the printed parameters the expert's optimum is far below the paper's -0.026
    assert mean_optimal_cost(w, start_grid(n=5), TASK) < -0.1


def test_fit_meets_the_target_cost_and_is_independently_checked():
    X0 = start_grid(n=7)
    fit = fit_wrist_to_cost(PAPER_EXPERT_COST, X0, TASK)
    assert fit.target == PAPER_EXPERT_COST and fit.evaluations < 40
    assert 0.008 < fit.g_r < 0.02
    # re-evaluated from scratch, not taken from the fit's record
    again = mean_optimal_cost(HumanWrist(g_r=[fit.g_r, fit.g_r]), X0, TASK)
    assert again == pytest.approx(PAPER_EXPERT_COST, abs=1e-6)
    # monotone: a smaller g_r is a weaker expert with a higher (worse) cost
    assert mean_optimal_cost(HumanWrist(g_r=[0.9 * fit.g_r] * 2), X0, TASK) > again


def test_paper_cost_regime_record():
    w, rec = expert_for("paper_cost", (-20.0, 0.0))
    assert rec["regime"] == "paper_cost"
    assert w.params["g_r"] == [rec["g_r"], rec["g_r"]]
    assert rec["mean_cost"] == pytest.approx(PAPER_EXPERT_COST, abs=1e-6)


def test_bad_input():
    with pytest.raises(ValueError, match="regime"):
        expert_for("strong")
    with pytest.raises(ValueError, match="does not cross"):
        fit_wrist_to_cost(-5.0, start_grid(n=3), TASK)
    with pytest.raises(ValueError, match="bracket"):
        fit_wrist_to_cost(-0.026, start_grid(n=3), TASK, bracket=(0.05, 0.01))
    with pytest.raises(ValueError, match="target"):
        fit_wrist_to_cost(float("nan"), start_grid(n=3), TASK)
    np.testing.assert_allclose(start_grid((-20, 0), 3)[:, 0], np.deg2rad([-20, -10, 0]))
