"""MWAL over ILQG on the wrist (the study's setting): known weights are learned back.

Findings these tests pin down (README, "Simulation study"):
- with the printed wrist the impact velocity (~46 rad/s) dominates the footnote-11 normalised
  value vectors, so the paper's alpha = -300 hardly moves the weights in P = 150 iterations;
  alpha = -1e4 converges (the study's setting, chosen by the final value gap);
- weights are learned back exactly where the demonstrations depend on them, e.g.
  w = (0.6, 0.1, 0.3); the study's w = (0.997, 0.0025, 0.0005) gives near bang-bang optima
  whose values change by < 0.1 % over a wide range of weights (weakly identifiable), and MWAL
  approaches them slowly (about 5 deg after 150 iterations, from 55).
"""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import HumanWrist
from impedance_transfer.hitting import HittingTask, hitting_values, solve_hitting
from impedance_transfer.mwal import Demonstrations, MWALSettings, mwal, weight_error
from impedance_transfer.studies.table1 import ilqg_forward, start_states


def _run(w_true, alpha, iterations=150, n=8):
    task = HittingTask(weights=w_true)
    expert = HumanWrist()
    X0 = start_states(np.random.default_rng(1), n, (-20.0, 0.0))
    demo = solve_hitting(expert, X0, w_true, task)
    assert demo.ok.sum() >= n - 2  # ILQG from the box midpoint: converged (a few stall)
    D = Demonstrations(demo.states, demo.controls)
    return mwal(
        D,
        lambda X, U: hitting_values(expert, X, U, task),
        ilqg_forward(expert, task),
        MWALSettings(alpha=alpha, iterations=iterations),
        w_true=w_true,
    )


@pytest.mark.parametrize("w_true", [(0.6, 0.1, 0.3), (0.7, 0.1, 0.2)])
def test_mwal_recovers_identifiable_weights_with_ilqg(w_true):
    r = _run(w_true, -1e4)
    angle, _ = weight_error(r.weights, np.array(w_true))
    assert angle < 1.0
    a = r.history.angle_deg[:, 0]
    assert np.median(a[-10:]) < 0.1 * np.median(a[1:11])
    assert r.history.value_gap[-1, 0] < 1e-5
    # the forward solver converged on nearly every row (the rest: ILQG 'stalled' at a warm start)
    assert r.history.forward_failures.sum() < 0.2 * r.history.forward_failures.size * 8


@pytest.fixture(scope="module")
def study_weights():
    w_true = (0.9970, 0.0025, 0.0005)
    return _run(w_true, -1e4), _run(w_true, -300.0)


def test_mwal_on_the_study_weights_converges_slowly_but_steadily(study_weights):
    r, _ = study_weights
    a = r.history.angle_deg[:, 0]
    assert a[0] > 50.0 and a[-1] < 6.0  # 55 -> ~4.7 deg
    assert np.all(np.diff(a[10:]) < 1e-6)  # monotone after the first iterations
    assert r.history.value_gap[-1, 0] < 1e-5


def test_paper_alpha_is_too_slow_here(study_weights):
    """alpha = -300 (Sec. IV-A) leaves the weights ~50 deg off, with a larger value gap."""
    fast, slow = study_weights
    assert slow.history.angle_deg[-1, 0] > 40.0
    assert fast.history.angle_deg[-1, 0] < 0.2 * slow.history.angle_deg[-1, 0]
    assert fast.history.value_gap[-1, 0] < 0.1 * slow.history.value_gap[-1, 0]
