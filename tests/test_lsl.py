"""Live LSL chain on loopback: a replay outlet -> EmgInlet -> OnlinePipeline -> outlet.

liblsl is configured (before its first use in this process) to resolve on this machine only,
within a session id unique to this test process, and each stream has a unique source_id, so
nothing leaves the host and parallel test runs do not see each other's streams.
"""

from __future__ import annotations

import os
import time
import uuid

import numpy as np
import pylsl
import pytest
from impedance_transfer import emg, plants
from impedance_transfer.streaming import lsl, online
from impedance_transfer.tracker import Tracker, TrackerSettings

_SESSION = f"impedance-transfer-test-{os.getpid()}-{uuid.uuid4().hex[:8]}"
pylsl.set_config_content(
    f"[multicast]\nResolveScope = machine\n[lab]\nSessionID = {_SESSION}\n[ports]\nIPv6 = disable\n"
)

FS = 500.0


@pytest.fixture(scope="module")
def chain():
    s = emg.synthetic_teleop_emg(fs=FS, seed=11)
    f = emg.EmgFilter(FS)
    norm = emg.Normaliser.from_calibration(f.offline(s.rest.data), f.offline(s.mvc.data))
    mapping = emg.ActivationToImpedance(plants.Maccepa())
    # 1.2 s of the protocol around the first left-right movement, replayed ~8x real time
    rec = emg.EmgRecording(s.recording.data[:600], FS, s.recording.channels, source="synthetic")
    return rec, f, norm, mapping


def _replay_and_run(rec, f, norm, mapping, *, max_samples=None, stall_timeout=1.0, **replay_kw):
    sid = f"it-test-{uuid.uuid4().hex}"
    name = f"it-emg-{sid[-8:]}"
    rp = lsl.ReplayOutlet(rec, name=name, source_id=sid, speed=8.0, chunk=7, **replay_kw)
    inlet = lsl.EmgInlet(source_id=sid, resolve_timeout=5.0)
    assert inlet.fs == FS and inlet.channels == rec.channels
    pipe = online.OnlinePipeline(f, norm, mapping)
    rp.start()
    try:
        run = lsl.run_online(
            inlet, pipe, max_samples=max_samples, duration=10.0, stall_timeout=stall_timeout
        )
    finally:
        rp.join()
        inlet.close()
    assert rp.error is None, rp.error
    return run, rp


def test_every_sample_in_order_and_output_matches_offline_causal(chain):
    rec, f, norm, mapping = chain
    run, _ = _replay_and_run(rec, f, norm, mapping, max_samples=rec.n_samples)
    assert run.status is online.StreamStatus.completed
    assert run.faults == [] and run.info.dropped_samples == 0
    assert run.samples.shape == rec.data.shape
    np.testing.assert_array_equal(run.samples, rec.data)  # all consumed, in order, bit-exact
    dt = np.diff(run.timestamps)
    np.testing.assert_allclose(dt, 1 / FS, rtol=1e-6)
    assert run.chunks > 1  # it really arrived in pieces
    ref = online.causal_reference(rec.data, f, norm, mapping)
    np.testing.assert_allclose(run.activation, ref["activation"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.phi_target, ref["phi_target"], rtol=0, atol=1e-12)


def test_dropped_samples_reported_and_nan_samples_held(chain):
    rec, f, norm, mapping = chain
    drop = list(range(200, 215))
    nan_at = [100, 101, 350]
    run, _ = _replay_and_run(
        rec, f, norm, mapping, max_samples=rec.n_samples - len(drop), drop=drop, nan_at=nan_at
    )
    assert run.status is online.StreamStatus.completed
    assert online.StreamStatus.dropped_samples in run.faults
    assert online.StreamStatus.nan_samples in run.faults
    assert run.info.dropped_samples == len(drop)
    assert run.info.gaps == [(200, len(drop))]  # at the 200th received sample, 15 missing
    assert run.info.nan_samples == len(nan_at)
    assert np.all(np.isfinite(run.activation)) and np.all(np.isfinite(run.phi_target))
    # reference: the received samples with each NaN replaced by the previous sample
    kept = np.array([i for i in range(rec.n_samples) if i not in set(drop)])
    x = rec.data[kept].copy()
    for i in nan_at:
        j = int(np.flatnonzero(kept == i)[0])
        x[j] = x[j - 1]
    ref = online.causal_reference(x, f, norm, mapping)
    np.testing.assert_allclose(run.activation, ref["activation"], atol=1e-12)


def test_stalled_stream_ends_with_stalled_status(chain):
    rec, f, norm, mapping = chain
    run, _ = _replay_and_run(
        rec, f, norm, mapping, max_samples=rec.n_samples, stop_after=140, stall_timeout=0.3
    )
    assert run.status is online.StreamStatus.stalled
    assert run.samples.shape[0] == 140
    np.testing.assert_array_equal(run.samples, rec.data[:140])


def test_outlet_publishes_targets_on_loopback(chain):
    rec, f, norm, mapping = chain
    sid = f"it-test-out-{uuid.uuid4().hex}"
    out = lsl.ImpedanceOutlet(
        name="it-impedance", source_id=sid, fs=FS, activation_labels=emg.WRIST_CHANNELS
    )
    found = pylsl.resolve_bypred(f"source_id='{sid}'", 1, 5.0)
    assert found
    inlet = pylsl.StreamInlet(found[0], recover=False)
    inlet.open_stream(timeout=5.0)
    ref = online.causal_reference(rec.data[:50], f, norm, mapping)
    rows = np.hstack([ref["activation"], ref["phi_target"]])
    ts = 100.0 + np.arange(50) / FS
    assert out._outlet.wait_for_consumers(5.0)
    out.push(rows, ts)
    got, got_t = [], []
    for _ in range(50):
        x, t = inlet.pull_chunk(timeout=0.2)
        got += x
        got_t += t
        if len(got) >= 50:
            break
    inlet.close_stream()
    np.testing.assert_array_equal(np.array(got), rows)
    np.testing.assert_allclose(got_t, ts)
    with pytest.raises(ValueError, match="rows must be"):
        out.push(np.zeros((2, 3)), ts[:2])


def test_inlet_not_found_and_bad_arguments():
    with pytest.raises(LookupError, match="no LSL stream"):
        lsl.EmgInlet(source_id=f"absent-{uuid.uuid4().hex}", resolve_timeout=0.2)
    with pytest.raises(ValueError, match="source_id or a name"):
        lsl.EmgInlet()


def test_live_chain_with_tracker_matches_offline_track(chain):
    rec, f, norm, mapping = chain
    robot = mapping.robot
    lo, hi = robot.command_bounds
    u0 = 0.5 * (lo + hi)
    tracker = Tracker(robot, TrackerSettings(kappa_p=50.0, dt=1 / FS))
    sid = f"it-test-{uuid.uuid4().hex}"
    rp = lsl.ReplayOutlet(rec, name="it-emg-tracker", source_id=sid, speed=8.0, chunk=9)
    inlet = lsl.EmgInlet(source_id=sid, resolve_timeout=5.0)
    pipe = online.OnlinePipeline(f, norm, mapping, tracker=tracker, u_init=u0)
    rp.start()
    try:
        run = lsl.run_online(inlet, pipe, max_samples=rec.n_samples, duration=10.0)
    finally:
        rp.join()
        inlet.close()
    assert run.status is online.StreamStatus.completed
    ref = online.causal_reference(rec.data, f, norm, mapping)
    offline = tracker.track(ref["phi_target"], u0)
    # run.u[i] is the command sent after sample i (offline.u[t] is the one held over period
    # t, offline.u[0] = u0): the live commands are u_after = offline.u[1:] then u_next
    np.testing.assert_allclose(run.u, np.asarray(offline.u_after), rtol=0, atol=1e-10)
    assert np.ptp(run.u[:, 1]) > 0.1 * (hi[1] - lo[1])  # the commands really moved
    assert np.all(run.u >= lo - 1e-12) and np.all(run.u <= hi + 1e-12)


def _outlet(rec, sid):
    return pylsl.StreamOutlet(
        lsl.emg_stream_info("it-emg-direct", rec.channels, rec.fs, sid), chunk_size=0
    )


def test_pull_returns_as_soon_as_a_sample_arrives(chain):
    """The timeout bounds the wait on an idle stream; a sample ends it at once (a single
    pull_chunk(timeout) would wait the whole timeout to fill its buffer)."""
    rec = chain[0]
    sid = f"it-test-pull-{uuid.uuid4().hex}"
    out = _outlet(rec, sid)
    inlet = lsl.EmgInlet(source_id=sid, resolve_timeout=5.0)
    try:
        assert out.wait_for_consumers(5.0)
        t0 = time.monotonic()
        x, ts = inlet.pull(0.05)  # idle: empty after the timeout
        assert x.shape == (0, 2) and ts.shape == (0,) and time.monotonic() - t0 >= 0.04
        out.push_chunk(rec.data[:3], [1.0, 1.002, 1.004], pushthrough=True)
        t0 = time.monotonic()
        got, got_t = inlet.pull(2.0)
        while got.shape[0] < 3:  # the three may arrive in two pieces
            more, more_t = inlet.pull(2.0)
            got, got_t = np.vstack([got, more]), np.concatenate([got_t, more_t])
        assert time.monotonic() - t0 < 1.0  # not the 2 s timeout
        np.testing.assert_array_equal(got, rec.data[:3])
        np.testing.assert_allclose(got_t, [1.0, 1.002, 1.004])
    finally:
        inlet.close()


def test_pipeline_at_another_rate_than_the_stream_is_rejected(chain):
    rec, _, norm, mapping = chain
    sid = f"it-test-rate-{uuid.uuid4().hex}"
    out = _outlet(rec, sid)  # a 500 Hz stream
    inlet = lsl.EmgInlet(source_id=sid, resolve_timeout=5.0)
    try:
        f1k = emg.EmgFilter(1000.0)
        lo, hi = mapping.robot.command_bounds
        tracker = Tracker(mapping.robot, TrackerSettings(dt=1e-3))
        pipe = online.OnlinePipeline(f1k, norm, mapping, tracker=tracker, u_init=0.5 * (lo + hi))
        with pytest.raises(
            ValueError,
            match=r"1000 Hz \(its tracker steps dt = 0.001 s\).*"
            r"500 Hz",
        ):
            lsl.run_online(inlet, pipe, max_samples=10)
    finally:
        inlet.close()
        del out


def test_the_replay_checks_its_numbers_before_it_opens_a_stream(chain):
    rec = chain[0]
    for kw, exc, name in (
        ({"speed": True}, TypeError, "speed"),
        ({"speed": 0.0}, ValueError, "speed"),
        ({"wait_for_consumer": "5"}, TypeError, r"wait_for_consumer \[s\]"),
    ):
        with pytest.raises(exc, match=rf"{name} must be"):
            lsl.ReplayOutlet(rec, name="it-bad", source_id=f"it-bad-{uuid.uuid4().hex}", **kw)
