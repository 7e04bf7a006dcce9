"""OnlinePipeline on bad stream data: non-finite, disordered, repeated and jumping timestamps
and NaN/inf samples are reported in the chunk's info and processing goes on; a malformed call
(2-D timestamps) raises at once; a tracker at another rate than the stream is rejected."""

from __future__ import annotations

import numpy as np
import pytest
from impedance_transfer import emg, plants
from impedance_transfer.streaming import online
from impedance_transfer.tracker import Tracker, TrackerSettings

FS = 500.0
P = 1.0 / FS
S = online.StreamStatus


@pytest.fixture(scope="module")
def parts():
    s = emg.synthetic_teleop_emg(fs=FS, seed=5)
    f = emg.EmgFilter(FS)
    norm = emg.Normaliser.from_calibration(f.offline(s.rest.data), f.offline(s.mvc.data))
    mapping = emg.ActivationToImpedance(plants.Maccepa())
    return s.recording.data[:600], f, norm, mapping


@pytest.fixture
def pipe(parts):
    _, f, norm, mapping = parts
    return online.OnlinePipeline(f, norm, mapping)


def _finite(out):
    return all(np.all(np.isfinite(a)) for a in (out.activation, out.phi_human, out.phi_target))


@pytest.mark.parametrize("bad", [np.inf, -np.inf, np.nan])
def test_non_finite_timestamp_is_reported_not_raised(parts, pipe, bad):
    x = parts[0]
    ts = 10.0 + np.arange(20) * P
    ts[7] = bad
    out = pipe.process(x[:20], ts)
    assert out.info.bad_timestamps == 1
    assert out.info.status == [S.bad_timestamps]  # no gap, no disorder from the bad stamp
    assert _finite(out)
    nxt = pipe.process(x[20:30], 10.0 + np.arange(20, 30) * P)  # the clock goes on
    assert nxt.info.status == [S.ok]


def test_first_stamp_inf_and_a_chunk_of_nan_stamps(parts, pipe):
    x = parts[0]
    ts = np.arange(30) * P
    ts[0] = np.inf
    assert pipe.process(x[:10], ts[:10]).info.status == [S.bad_timestamps]
    out = pipe.process(x[10:15], np.full(5, np.nan))
    assert out.info.bad_timestamps == 5 and out.info.dropped_samples == 0
    out = pipe.process(x[15:30], ts[15:30])  # 9 -> 15: five samples came, unstamped
    assert out.info.status == [S.ok], out.info


def test_unstamped_samples_do_not_count_as_dropped(parts, pipe):
    x = parts[0]
    ts = np.array([0, 1, np.nan, 3, 6, 7]) * P  # sample 2 came with a NaN stamp; 4, 5 lost
    out = pipe.process(x[:6], ts)
    assert out.info.bad_timestamps == 1
    assert out.info.dropped_samples == 2 and out.info.gaps == [(4, 2)]


def test_disordered_repeated_and_jumping_stamps(parts, pipe):
    x = parts[0]
    out = pipe.process(x[:5], np.array([0, 1, 2, 1.5, 3]) * P)
    assert out.info.disordered == 1
    out = pipe.process(x[5:8], np.array([3, 3, 4]) * P)  # repeated across and within chunks
    assert out.info.disordered == 2
    out = pipe.process(x[8:10], [5 * P, 1e300])  # a clock jump: a gap, not an OverflowError
    assert out.info.dropped_samples > 10**15 and S.dropped_samples in out.info.status
    assert _finite(out)


def test_nan_and_inf_samples_are_held(parts, pipe):
    x = parts[0][:40].copy()
    x[3, 0] = np.nan
    x[4] = np.inf
    x[5, 1] = -np.inf
    out = pipe.process(x, np.arange(40) * P)
    assert out.info.nan_samples == 3 and out.info.status == [S.nan_samples]
    assert _finite(out)


def test_outputs_do_not_depend_on_bad_stamps(parts):
    x, f, norm, mapping = parts
    ref = online.causal_reference(x, f, norm, mapping)
    rng = np.random.default_rng(0)
    ts = np.arange(x.shape[0]) * P
    bad = ts.copy()
    bad[rng.choice(x.shape[0], 60, replace=False)] = rng.choice(
        [np.nan, np.inf, -np.inf, -5.0, 0.0, 1e12], 60
    )
    pipe = online.OnlinePipeline(f, norm, mapping)
    cuts = np.sort(rng.choice(np.arange(1, x.shape[0]), 40, replace=False))
    outs = [pipe.process(x[a:b], bad[a:b]) for a, b in zip(np.r_[0, cuts], np.r_[cuts, x.shape[0]])]
    np.testing.assert_allclose(
        np.concatenate([o.activation for o in outs]), ref["activation"], atol=1e-12
    )
    total = online.ChunkInfo()
    for o in outs:
        total.merge(o.info)
    assert total.n_samples == x.shape[0]
    assert total.bad_timestamps == int(np.sum(~np.isfinite(bad)))
    assert total.disordered > 0


def test_malformed_calls_raise_at_once(parts, pipe):
    x = parts[0]
    with pytest.raises(ValueError, match="one-dimensional"):
        pipe.process(x[:4], (np.arange(4) * P)[:, None])
    with pytest.raises(ValueError, match="one-dimensional"):
        pipe.process(x[:4], np.zeros((2, 2)))
    with pytest.raises(ValueError, match="timestamps has 3 entries"):
        pipe.process(x[:4], np.arange(3) * P)
    assert pipe.samples == 0  # nothing consumed


def test_tracker_at_another_rate_is_rejected(parts):
    _, f, norm, mapping = parts
    robot = mapping.robot
    lo, hi = robot.command_bounds
    with pytest.raises(ValueError, match=r"tracker dt = 0.001 s .* 1 / 500 Hz = 0.002 s"):
        online.OnlinePipeline(
            f,
            norm,
            mapping,
            tracker=Tracker(robot, TrackerSettings(dt=1e-3)),
            u_init=0.5 * (lo + hi),
        )
    ok = online.OnlinePipeline(
        f, norm, mapping, tracker=Tracker(robot, TrackerSettings(dt=P)), u_init=0.5 * (lo + hi)
    )
    x = parts[0][:30].copy()
    x[10] = np.nan
    ts = np.arange(30) * P
    ts[12] = np.inf
    out = ok.process(x, ts)
    assert np.all(np.isfinite(out.u)) and set(out.info.status) == {S.nan_samples, S.bad_timestamps}
