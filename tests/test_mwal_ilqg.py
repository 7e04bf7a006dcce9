"""MWAL over ILQG on the wrist (the study's setting): known weights are learned back."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("impedance_transfer.ilqg", reason="needs the ILQG module")

from impedance_transfer import HumanWrist
from impedance_transfer.experiments.table1 import ilqg_forward, start_states
from impedance_transfer.mwal import Demonstrations, MWALSettings, mwal, weight_error
from impedance_transfer.transfer import HittingTask, hitting_values, solve_hitting


@pytest.mark.parametrize("w_true", [(0.9970, 0.0025, 0.0005), (0.9900, 0.0080, 0.0020)])
def test_mwal_recovers_weights_with_ilqg(w_true):
    task = HittingTask(weights=w_true)
    expert = HumanWrist()
    X0 = start_states(np.random.default_rng(1), 8, (-20.0, 0.0))
    demo = solve_hitting(expert, X0, w_true, task)
    D = Demonstrations(demo["states"], demo["controls"])
    r = mwal(D, lambda X, U: hitting_values(expert, X, U, task), ilqg_forward(expert, task),
             MWALSettings(alpha=-300.0, iterations=100), w_true=w_true)
    angle, _ = weight_error(r.weights, np.array(w_true))
    assert angle < 1.0
    a = r.history.angle_deg[:, 0]
    assert np.median(a[-10:]) < 0.5 * np.median(a[1:11])
