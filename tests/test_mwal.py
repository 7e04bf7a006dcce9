"""MWAL (Algorithm 1): update logic on an exactly solvable problem, sign convention, inputs.

The forward solver here is the exact minimiser of a linear-quadratic stand-in for the hitting
task (tests/lq_problem.py), so these tests check MWAL itself, independent of ILQG. The test
with ILQG on the wrist lives in tests/test_mwal_ilqg.py (it needs the ILQG module).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from impedance_transfer.mwal import (
    Demonstrations,
    ForwardResult,
    MWALSettings,
    MWALStatus,
    mwal,
    mwal_beta,
    weight_error,
)
from lq_problem import LQHitting


@pytest.fixture(scope="module")
def lq() -> LQHitting:
    return LQHitting()


def start_states(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.stack([np.deg2rad(rng.uniform(-90, 90, n)), rng.uniform(-3, 3, n)], axis=1)


def demos(lq: LQHitting, w: np.ndarray, n: int = 20, seed: int = 0) -> Demonstrations:
    X, U = lq.demonstrations(w, start_states(n, seed))
    return Demonstrations(X, U)


# -- the update rule --------------------------------------------------------------------------


def test_beta_formula():
    assert mwal_beta(3, 150) == pytest.approx(1.0 / (1.0 + math.sqrt(2.0 * math.log(3) / 150)))
    assert 0 < mwal_beta(3, 150) < 1


def test_one_step_matches_algorithm_1(lq):
    """Step 8-9 by hand: w_i <- w_i beta^(-alpha (e_i - p_i)), then normalise."""
    D = demos(lq, np.array([0.3, 0.2, 0.5]))
    s = MWALSettings(alpha=-30.0, iterations=7)
    r = mwal(D, lq.bases, lq.forward, s)
    h = r.history
    beta = mwal_beta(3, 7)
    e = lq.bases(D.states, D.controls).mean(axis=0)
    e_hat = e / np.linalg.norm(e)
    np.testing.assert_allclose(h.expert_values_hat[0], e_hat, rtol=1e-12)
    for p in range(7):
        w = h.weights[p, 0]
        fw = lq.forward(np.tile(w, (D.J, 1)), D.x0, None)
        pv = fw.psi.mean(axis=0)
        p_hat = pv / np.linalg.norm(pv)
        np.testing.assert_allclose(h.policy_values_hat[p, 0], p_hat, rtol=1e-9, atol=1e-12)
        w_next = w * beta ** (-s.alpha * (e_hat - p_hat))
        np.testing.assert_allclose(h.weights[p + 1, 0], w_next / w_next.sum(), rtol=1e-9)
        assert h.weights[p + 1, 0].sum() == pytest.approx(1.0)
    np.testing.assert_allclose(
        h.delta_w[:, 0], np.linalg.norm(np.diff(h.weights[:, 0], axis=0), axis=1)
    )


def test_cost_basis_where_expert_is_lower_gains_weight(lq):
    """Cost convention: a basis on which the expert scores lower than the policy gains weight."""
    D = demos(lq, np.array([0.3, 0.2, 0.5]))
    r = mwal(D, lq.bases, lq.forward, MWALSettings(alpha=-30.0, iterations=1))
    h = r.history
    diff = h.expert_values_hat[0] - h.policy_values_hat[0, 0]
    ratio = h.weights[1, 0] / h.weights[0, 0]
    # Multiplicative factors are ordered opposite to (e - p): lowest e - p grows most.
    assert np.all(np.argsort(diff) == np.argsort(-ratio))
    assert ratio[np.argmin(diff)] > 1 > ratio[np.argmax(diff)]


def test_reward_convention_is_the_mirror_image(lq):
    """Negating the bases and alpha (reward convention) gives the same iterates."""
    D = demos(lq, np.array([0.6, 0.3, 0.1]))

    def neg_bases(X, U):
        return -lq.bases(X, U)

    def neg_forward(w, x0, warm):
        f = lq.forward(w, x0, warm)
        return ForwardResult(psi=-f.psi, warm_start=f.warm_start)

    a = mwal(D, lq.bases, lq.forward, MWALSettings(alpha=-20.0, iterations=15))
    b = mwal(
        D, neg_bases, neg_forward, MWALSettings(alpha=20.0, iterations=15, convention="reward")
    )
    np.testing.assert_allclose(a.history.weights, b.history.weights, rtol=1e-10)


# -- recovery of known weights -----------------------------------------------------------------


@pytest.mark.parametrize(
    "w_true, alpha, max_angle",
    [
        ((0.3, 0.2, 0.5), -30.0, 1.0),
        ((0.9970, 0.0025, 0.0005), -30.0, 0.5),  # the paper's weights (eq. 33)
    ],
)
def test_recovers_known_weights_pooled(lq, w_true, alpha, max_angle):
    w_true = np.array(w_true)
    D = demos(lq, w_true)
    r = mwal(D, lq.bases, lq.forward, MWALSettings(alpha=alpha, iterations=150), w_true=w_true)
    angle, norm = weight_error(r.weights, w_true)
    assert angle < max_angle
    h = r.history
    assert h.angle_deg.shape == (151, 1)
    # The error decreases over the iterations: the last ten iterates are far closer to the
    # true weights than the start and than the first ten iterates.
    assert np.median(h.angle_deg[-10:, 0]) < 0.5 * np.median(h.angle_deg[1:11, 0])
    assert h.angle_deg[-1, 0] < 0.1 * h.angle_deg[0, 0]
    assert h.norm_error[-1, 0] == pytest.approx(norm)
    # and the policy's normalised values approach the expert's
    assert h.value_gap[-1, 0] < 0.1 * h.value_gap[0, 0]
    assert r.status is MWALStatus.max_iterations and not r.converged and r.iterations == 150


def test_per_demonstration_chains_are_independent_runs(lq):
    """Per demonstration = J separate pooled runs on one demonstration each, in one batch."""
    w_true = np.array([0.3, 0.2, 0.5])
    D = demos(lq, w_true, n=3, seed=4)
    s = MWALSettings(alpha=-30.0, iterations=60, mode="per_demonstration")
    r = mwal(D, lq.bases, lq.forward, s, w_true=w_true)
    assert r.weights.shape == (3, 3)
    assert r.history.weights.shape == (61, 3, 3)
    for j in range(3):
        Dj = Demonstrations(D.states[j : j + 1], D.controls[j : j + 1])
        rj = mwal(Dj, lq.bases, lq.forward, MWALSettings(alpha=-30.0, iterations=60))
        np.testing.assert_allclose(r.weights[j], rj.weights, rtol=1e-9)
    # each chain still moves toward the true weights
    assert np.all(r.history.angle_deg[-1] < r.history.angle_deg[0])


def test_min_gap_selection_and_early_stop(lq):
    w_true = np.array([0.3, 0.2, 0.5])
    D = demos(lq, w_true)
    r = mwal(D, lq.bases, lq.forward, MWALSettings(alpha=-30.0, iterations=150, select="min_gap"))
    p = int(r.selected_iteration[0])
    assert r.history.value_gap[p, 0] == r.history.value_gap[:, 0].min()
    np.testing.assert_array_equal(r.weights, r.history.weights[p, 0])
    r2 = mwal(D, lq.bases, lq.forward, MWALSettings(alpha=-30.0, iterations=150, tol=1e-3))
    assert r2.status is MWALStatus.converged and r2.converged and r2.iterations < 150
    assert r2.history.delta_w[-1, 0] < 1e-3 <= r2.history.delta_w[:-1, 0].min()


def test_callback_and_warm_start_passed_back(lq):
    D = demos(lq, np.array([0.3, 0.2, 0.5]), n=4)
    seen, calls = [], []

    def fwd(w, x0, warm):
        seen.append(warm)
        f = lq.forward(w, x0, warm)
        f.warm_start = len(seen)
        return f

    mwal(D, lq.bases, fwd, MWALSettings(alpha=-30.0, iterations=5), callback=calls.append)
    assert seen == [None, 1, 2, 3, 4]
    assert calls == [1, 2, 3, 4, 5]


# -- bad input -----------------------------------------------------------------------------------


def test_bad_demonstrations():
    X = np.zeros((3, 19, 2))
    U = np.zeros((3, 18, 1))
    Demonstrations(X, U)
    with pytest.raises(ValueError, match="different numbers of demonstrations"):
        Demonstrations(X, U[:2])
    with pytest.raises(ValueError, match="T\\+1"):
        Demonstrations(X[:, :18], U)
    with pytest.raises(ValueError, match="zero length"):
        Demonstrations(X[:, :1], U[:, :0])
    Xn = X.copy()
    Xn[1, 3, 0] = np.nan
    with pytest.raises(ValueError, match="states contains a non-finite value"):
        Demonstrations(Xn, U)
    with pytest.raises(ValueError, match="controls must be a 3-d array"):
        Demonstrations(X, U[0])
    with pytest.raises(ValueError, match="inconsistent shapes"):
        Demonstrations.from_lists([X[0], X[1, :10]], [U[0], U[1]])
    with pytest.raises(ValueError, match="J = 0"):
        Demonstrations(X[:0], U[:0])


def test_bad_settings_and_sizes(lq):
    D = demos(lq, np.array([0.3, 0.2, 0.5]), n=2)
    with pytest.raises(ValueError, match="alpha = 300.0 > 0 with convention='cost'"):
        mwal(D, lq.bases, lq.forward, MWALSettings(alpha=300.0))
    with pytest.raises(ValueError, match="convention='reward'"):
        mwal(D, lq.bases, lq.forward, MWALSettings(alpha=-300.0, convention="reward"))
    with pytest.raises(ValueError, match="iterations"):
        mwal(D, lq.bases, lq.forward, MWALSettings(iterations=0))
    with pytest.raises(ValueError, match="mode"):
        mwal(D, lq.bases, lq.forward, MWALSettings(mode="both"))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="w_true has 2 elements but there are 3 cost bases"):
        mwal(D, lq.bases, lq.forward, MWALSettings(iterations=2), w_true=[0.5, 0.5])
    with pytest.raises(ValueError, match="w_init has 4 elements"):
        mwal(D, lq.bases, lq.forward, MWALSettings(iterations=2, w_init=(0.25,) * 4))
    with pytest.raises(ValueError, match="w_init must be positive"):
        mwal(D, lq.bases, lq.forward, MWALSettings(iterations=2, w_init=(1.0, 0.0, 0.0)))

    def short_forward(w, x0, warm):
        f = lq.forward(w, x0, warm)
        return ForwardResult(psi=f.psi[:, :2])

    with pytest.raises(ValueError, match="psi of shape"):
        mwal(D, lq.bases, short_forward, MWALSettings(iterations=2))

    def nan_forward(w, x0, warm):
        f = lq.forward(w, x0, warm)
        f.psi[0, 1] = np.nan
        return f

    with pytest.raises(ValueError, match="non-finite"):
        mwal(D, lq.bases, nan_forward, MWALSettings(iterations=2))
    with pytest.raises(ValueError, match="bases returned 1 rows for 2 demonstrations"):
        mwal(D, lambda X, U: lq.bases(X, U)[:1], lq.forward, MWALSettings(iterations=2))
    with pytest.raises(TypeError, match="demonstrations must be Demonstrations"):
        mwal((D.states, D.controls), lq.bases, lq.forward)  # type: ignore[arg-type]
