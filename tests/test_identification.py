"""Wrist model identification on synthetic recordings with known parameters (Sec. IV-C).

Tolerances (stated): on the default noisy synthetic recordings, inertia and both rest-length
gains within 8 % and the damping sum 2 b0 + g_b within 10 % of the hidden subject. b0 and g_b
separately are not identifiable from hitting data (one muscle is on and the other off most of
the time, so only 2 b0 + g_b (u1 + u2 ~ 1) matters); the test checks that the fit reports
this as a strong b0/g_b correlation or a bound. On noise-free data under the exact recorded
commands inertia and gains are recovered within 1 %, b0 and g_b within 5 %.
"""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer.studies.human_hitting.identification import (
    IdentificationSettings,
    Segment,
    identify_wrist,
)
from impedance_transfer.studies.human_hitting.preprocessing import align_trials
from impedance_transfer.studies.human_hitting.subject import (
    SubjectParams,
    SyntheticSettings,
    generate_recordings,
)

SUBJECT = SubjectParams()
TRUE = {
    "inertia": SUBJECT.inertia,
    "g_r1": SUBJECT.g_r[0],
    "g_r2": SUBJECT.g_r[1],
    "b0": SUBJECT.b0,
    "g_b": SUBJECT.g_b,
}
STARTS = (0.0, -20.0)


@pytest.fixture(scope="module")
def noisy():
    # the paper's design: 3 trials from each of 5 start positions (with 2 starts the
    # inertia / gain / damping scale direction is poorly determined)
    return generate_recordings(SyntheticSettings(seed=0))


@pytest.fixture(scope="module")
def clean():
    return generate_recordings(
        SyntheticSettings(
            start_positions_deg=STARTS,
            sigma_motor=0.0,
            sigma_emg_mult=0.0,
            sigma_emg_add=0.0,
            sigma_angle_deg=0.0,
            start_jitter_deg=0.0,
            trials_per_start=1,
            seed=0,
        )
    )


def test_noise_free_recovers_all_parameters(clean):
    segs = []
    for rec in clean.recordings:
        k = int(np.searchsorted(rec.time, rec.impact_time))
        q = rec.angle[k - 100 : k + 1]
        qd = np.gradient(q, rec.dt, edge_order=2)
        X = np.column_stack([q, qd])
        segs.append(Segment(X[0], rec.emg[k - 100 : k], X, rec.dt, rec.source))
    r = identify_wrist(segs)
    for k, v in TRUE.items():
        tol = 0.05 if k in ("b0", "g_b") else 0.01
        assert abs(r.params[k] - v) / v < tol, (k, r.params[k], v)
    assert r.nmse < 1e-3 * r.nmse_initial
    assert r.success


def test_noisy_recordings_within_tolerance(noisy):
    al = align_trials(noisy.recordings)
    r = identify_wrist([Segment(*a.segment(), source=a.source) for a in al])
    for k in ("inertia", "g_r1", "g_r2"):
        assert abs(r.params[k] - TRUE[k]) / TRUE[k] < 0.08, (k, r.params[k], TRUE[k])
    true_sum = 2 * TRUE["b0"] + TRUE["g_b"]
    assert abs(r.damping_sum - true_sum) / true_sum < 0.10, r.damping_sum
    assert r.nmse < r.nmse_initial
    assert np.all(np.isfinite([r.stderr[k] for k in ("inertia", "g_r1", "g_r2")]))
    assert r.stderr["inertia"] > 0
    i, j = r.free.index("b0"), r.free.index("g_b")
    assert r.correlation[i, j] < -0.9 or {"b0", "g_b"} & set(r.at_bound)
    d = r.as_dict()
    assert set(d["params"]) == set(TRUE) and d["units"]["inertia"].startswith("link inertia")


def test_settings_are_validated():
    seg = Segment(np.zeros(2), np.zeros((3, 2)), np.zeros((4, 2)), 0.002)
    with pytest.raises(ValueError, match="free parameter 'mass' is unknown"):
        identify_wrist([seg], settings=IdentificationSettings(free=("mass",)))
    with pytest.raises(ValueError, match="segments is empty"):
        identify_wrist([])
    with pytest.raises(ValueError, match="X must be"):
        Segment(np.zeros(2), np.zeros((3, 2)), np.zeros((3, 2)), 0.002, "s1")
