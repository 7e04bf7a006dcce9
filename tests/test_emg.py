"""EMG filtering, normalisation, readers, synthetic protocol and activation -> impedance."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import scipy.io
import scipy.signal
from impedance_transfer import emg, plants
from impedance_transfer.streaming import online

DATA = Path(
    os.environ.get("IT_SHARED_DATA", Path(__file__).resolve().parents[1].parent / "shared" / "data")
)
BIOPATREC = DATA / "biopatrec" / "1.mat"


@pytest.fixture(scope="module")
def session() -> emg.SyntheticEmg:
    return emg.synthetic_teleop_emg(seed=3)


# -- filter ----------------------------------------------------------------------------------
def test_band_clipped_below_nyquist_and_validated():
    assert emg.EmgFilter(500.0).band == (20.0, 0.9 * 250.0)
    assert emg.EmgFilter(2000.0).band == (20.0, 450.0)
    with pytest.raises(ValueError, match="fs"):
        emg.EmgFilter(-1.0)
    with pytest.raises(ValueError, match="envelope_cutoff"):
        emg.EmgFilter(500.0, emg.FilterSettings(envelope_cutoff=300.0))
    with pytest.raises(ValueError, match="band"):
        emg.EmgFilter(30.0)  # upper edge 13.5 Hz < 20 Hz
    with pytest.raises(ValueError, match="band_order"):
        emg.EmgFilter(500.0, emg.FilterSettings(band_order=0))


def test_frequency_response_passes_band_and_rejects_outside():
    f = emg.EmgFilter(2000.0, emg.FilterSettings(powerline=50.0))
    _, h = scipy.signal.sosfreqz(f.pre_sos, worN=[5.0, 50.0, 150.0, 900.0], fs=2000.0)
    g = np.abs(h)
    assert g[2] > 0.95  # 150 Hz: in band
    assert g[0] < 1e-2 and g[3] < 0.1  # 5 Hz (motion artefact), 900 Hz
    assert g[1] < 1e-3  # 50 Hz notch


def test_streaming_equals_offline_causal_sample_for_sample(session):
    f = emg.EmgFilter(500.0, emg.FilterSettings(powerline=50.0))
    x = session.recording.data[:3000]
    ref = f.causal(x)
    rng = np.random.default_rng(0)
    cuts = np.sort(rng.choice(np.arange(1, x.shape[0]), size=60, replace=False))
    stream = f.stream(2)
    parts = [stream.process(c) for c in np.split(x, cuts)]
    parts.insert(5, stream.process(np.zeros((0, 2))))  # empty chunks are harmless
    out = np.concatenate(parts)
    assert out.shape == ref.shape
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-13 * np.abs(ref).max())
    assert stream.samples == x.shape[0]
    stream.reset()
    np.testing.assert_allclose(stream.process(x[:100]), ref[:100], rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match="non-finite"):
        stream.process(np.full((3, 2), np.nan))
    with pytest.raises(ValueError, match="channel"):
        stream.process(np.zeros((3, 3)))


def test_zero_phase_has_no_delay_and_causal_lags(session):
    f = emg.EmgFilter(500.0)
    x = session.recording.data
    truth = session.activation[:, 0] - session.activation[:, 0].mean()

    def lag(env):
        e = env[:, 0] - env[:, 0].mean()
        c = scipy.signal.correlate(e, truth, mode="full")
        return (np.argmax(c) - (len(truth) - 1)) / 500.0

    assert abs(lag(f.offline(x))) <= 0.01
    assert 0.03 < lag(f.causal(x)) < 0.3  # a 3 Hz 2nd-order low-pass delays by ~0.1 s


def test_envelope_tracks_true_activation(session):
    f = emg.EmgFilter(500.0)
    norm = emg.Normaliser.from_calibration(
        f.offline(session.rest.data), f.offline(session.mvc.data)
    )
    a = norm(f.offline(session.recording.data))
    for c in range(2):
        assert np.corrcoef(a[:, c], session.activation[:, c])[0, 1] > 0.95
    assert np.mean(np.abs(a - session.activation)) < 0.06


def test_synthetic_is_seeded(session):
    again = emg.synthetic_teleop_emg(seed=3)
    other = emg.synthetic_teleop_emg(seed=4)
    np.testing.assert_array_equal(again.recording.data, session.recording.data)
    assert not np.allclose(other.recording.data, session.recording.data)
    assert session.recording.data.shape == (12500, 2)
    assert session.recording.channels == emg.WRIST_CHANNELS


def test_synthetic_protocol_phases(session):
    p = session.protocol
    t = session.recording.time
    a = session.activation
    rel = t < p.t1
    co = (t >= p.t1) & (t < p.t2)
    ten = t >= p.t2 + p.ramp
    # relaxed and tensed: alternating muscles; co-contraction: both together
    assert np.corrcoef(a[rel, 0], a[rel, 1])[0, 1] < -0.3
    assert np.corrcoef(a[co, 0], a[co, 1])[0, 1] > 0.99
    assert a[ten].min() >= p.tensed_level - 1e-12 > a[rel].min()
    # three spikes in phase 2
    peaks, _ = scipy.signal.find_peaks(a[co, 0], height=0.5)
    assert len(peaks) == p.spikes
    with pytest.raises(ValueError, match="t1"):
        emg.TeleopProtocol(t1=20.0, t2=10.0)


def test_powerline_and_band_limited_carrier():
    act = np.ones((4000, 1))
    x = emg.synthesise_emg(act, 1000.0, seed=1, powerline_amplitude=0.5, baseline_noise=0.0)
    f, p = scipy.signal.welch(x[:, 0], fs=1000.0, nperseg=1000)
    assert f[np.argmax(p)] == pytest.approx(50.0)
    y = emg.synthesise_emg(act, 1000.0, seed=1, baseline_noise=0.0)
    f, p = scipy.signal.welch(y[:, 0], fs=1000.0, nperseg=1000)
    inband = (f > 20) & (f < 150)
    outside = (f < 5) | (f > 300)
    assert p[inband].sum() / p.sum() > 0.85
    assert p[outside].sum() / p.sum() < 0.01
    assert np.sqrt(np.mean(y**2)) == pytest.approx(1.0, rel=0.05)


# -- normalisation ---------------------------------------------------------------------------
def test_normaliser_maps_calibration_rest_and_mvc_to_0_and_1(session):
    f = emg.EmgFilter(500.0)
    rest_env = f.offline(session.rest.data)
    mvc_env = f.offline(session.mvc.data)
    norm = emg.Normaliser.from_calibration(rest_env, mvc_env, clip=False)
    np.testing.assert_allclose(norm(rest_env).mean(axis=0), 0.0, atol=1e-12)
    np.testing.assert_allclose(norm(mvc_env).mean(axis=0), 1.0, atol=1e-12)
    peak = emg.Normaliser.from_calibration(
        rest_env, mvc_env, rest_stat="median", mvc_stat=99.0, clip=False
    )
    np.testing.assert_allclose(np.median(peak(rest_env), axis=0), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.percentile(peak(mvc_env), 99.0, axis=0), 1.0, atol=1e-12)
    clipped = emg.Normaliser(norm.rest, norm.mvc, clip=True)
    a = clipped(np.vstack([rest_env, 3 * mvc_env]))
    assert a.min() == 0.0 and a.max() == 1.0


def test_normaliser_given_values_and_bad_input():
    n = emg.Normaliser(rest=[0.1, 0.2], mvc=[1.1, 0.7], clip=False)
    np.testing.assert_allclose(
        n([[0.1, 0.2], [1.1, 0.7], [0.6, 0.45]]), [[0, 0], [1, 1], [0.5, 0.5]]
    )
    with pytest.raises(ValueError, match=r"mvc\[1\]"):
        emg.Normaliser(rest=[0.1, 0.8], mvc=[1.0, 0.7])
    with pytest.raises(ValueError, match="rest_stat"):
        emg.Normaliser.from_calibration(np.ones((5, 2)), 2 * np.ones((5, 2)), rest_stat="mode")
    with pytest.raises(ValueError, match="envelope"):
        n(np.ones((4, 3)))


# -- readers ---------------------------------------------------------------------------------
def test_csv_and_npz_round_trip(tmp_path, session):
    rec = emg.EmgRecording(session.recording.data[:500], 500.0, ("flexor", "extensor"))
    back = emg.read_csv(emg.write_csv(rec, tmp_path / "r.csv"))
    np.testing.assert_array_equal(back.data, rec.data)
    assert back.fs == pytest.approx(500.0) and back.channels == rec.channels
    back = emg.read_npz(emg.write_npz(rec, tmp_path / "r.npz"))
    np.testing.assert_array_equal(back.data, rec.data)
    assert back.fs == 500.0 and back.channels == rec.channels
    assert isinstance(emg.read_emg(tmp_path / "r.npz"), emg.EmgRecording)
    assert back.select(["extensor", "flexor"]).data[0, 0] == rec.data[0, 1]


def test_reader_errors_name_file_and_problem(tmp_path):
    missing = tmp_path / "nope.csv"
    with pytest.raises(ValueError, match="nope.csv.*does not exist"):
        emg.read_csv(missing)
    p = tmp_path / "gap.csv"
    p.write_text("time,flexor\n0.0,1\n0.002,2\n0.006,3\n0.008,4\n")
    with pytest.raises(ValueError, match="gap.csv.*not uniformly sampled"):
        emg.read_csv(p)
    p = tmp_path / "ragged.csv"
    p.write_text("time,flexor,extensor\n0.0,1,2\n0.002,2\n")
    with pytest.raises(ValueError, match="ragged.csv: line 3 has 2 fields"):
        emg.read_csv(p)
    p = tmp_path / "text.csv"
    p.write_text("flexor\n1\nabc\n")
    with pytest.raises(ValueError, match="text.csv: line 3 has a non-numeric"):
        emg.read_csv(p, fs=500.0)
    p = tmp_path / "notime.csv"
    p.write_text("flexor\n1\n2\n")
    with pytest.raises(ValueError, match="notime.csv.*pass fs"):
        emg.read_csv(p)
    p = tmp_path / "bad.npz"
    np.savez(p, foo=np.zeros(3))
    with pytest.raises(ValueError, match="bad.npz: no 'emg'"):
        emg.read_npz(p)
    p = tmp_path / "bad.mat"
    p.write_bytes(b"not a mat file at all")
    with pytest.raises(ValueError, match="bad.mat: not a readable MATLAB"):
        emg.read_biopatrec(p)
    p = tmp_path / "other.mat"
    scipy.io.savemat(p, {"x": np.zeros(3)})
    with pytest.raises(ValueError, match="other.mat: no 'recSession'"):
        emg.read_biopatrec(p)
    with pytest.raises(ValueError, match="unknown format"):
        emg.read_emg(tmp_path / "x.wav")


# -- activations -> impedance ----------------------------------------------------------------
def test_activation_to_impedance_uses_wrist_closed_forms_and_maps_ranges():
    robot = plants.Maccepa()
    m = emg.ActivationToImpedance(robot)
    rng = np.random.default_rng(5)
    u = rng.uniform(0, 1, size=(20, 2))
    phi = m.human_features(u)
    np.testing.assert_allclose(phi[:, 0], m.human.closed_form_equilibrium(u), atol=1e-9)
    np.testing.assert_allclose(phi[:, 1], m.human.closed_form_stiffness(u), rtol=1e-9)
    corners = m.robot_targets([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [1.0, 1.0]])
    r = robot.ranges()
    assert corners[0, 0] == pytest.approx(r.q0_max[0])  # flexor alone: max q0
    assert corners[1, 0] == pytest.approx(r.q0_min[0])
    assert corners[2, 1] == pytest.approx(r.k_min[0], abs=1e-9)  # relaxed: min k
    assert corners[3, 1] == pytest.approx(r.k_max[0])  # full co-contraction: max k
    with pytest.raises(ValueError, match="outside the admissible command box"):
        m.human_features([[1.5, 0.0]])


# -- BioPatRec reference recording -------------------------------------------------------------
@pytest.mark.skipif(not BIOPATREC.is_file(), reason=f"BioPatRec data not found at {BIOPATREC}")
def test_biopatrec_flexion_raises_flexor_and_q0():
    s = emg.read_biopatrec(BIOPATREC)
    assert s.fs == 2000.0 and s.tdata.shape == (36000, 4, 10)
    assert s.movements[2] == "Flex Hand" and s.movements[3] == "Extend Hand"
    f = emg.EmgFilter(s.fs)
    ch = list(emg.BIOPATREC_WRIST_CHANNELS)
    rec = s.concatenate(["Extend Hand", "Flex Hand", "Close Hand"]).select(
        ch, rename=emg.WRIST_CHANNELS
    )
    env = f.offline(rec.data)
    rest = rec.segment_mask("rest")
    contraction = rec.segment_mask("contraction")
    norm = emg.Normaliser.from_calibration(
        env[rest], env[contraction], rest_stat="median", mvc_stat=99.0
    )
    a = norm(env)
    m = emg.ActivationToImpedance()
    q0 = m.human_features(a)[:, 0]
    k = m.human_features(a)[:, 1]

    def mean_in(mov, x):
        return x[rec.segment_mask(mov) & contraction].mean(axis=0)

    flex, ext = (mean_in(n, a) for n in ("Flex Hand", "Extend Hand"))
    assert flex[0] > flex[1] + 0.1  # flexion: flexor over extensor
    assert ext[1] > ext[0] + 0.1  # extension: extensor over flexor
    q_rest = np.median(q0[rest])
    assert mean_in("Flex Hand", q0) > q_rest + 0.1  # u1 (flexor) raises q0
    assert mean_in("Extend Hand", q0) < q_rest - 0.1
    assert mean_in("Close Hand", k) > np.median(k[rest])  # co-activation stiffens
    # the streaming causal chain reproduces the offline causal one on the real file
    pipe = online.OnlinePipeline(f, norm, m)
    chunks = np.array_split(rec.data[:8000], 37)
    got = np.concatenate([pipe.process(c).activation for c in chunks])
    ref = online.causal_reference(rec.data[:8000], f, norm, m)["activation"]
    np.testing.assert_allclose(got, ref, atol=1e-12)


def test_online_pipeline_chunking_nan_gap_and_disorder(session):
    f = emg.EmgFilter(500.0)
    norm = emg.Normaliser.from_calibration(
        f.offline(session.rest.data), f.offline(session.mvc.data)
    )
    mapping = emg.ActivationToImpedance(plants.EdinburghSEA())
    x = session.recording.data[:1000]
    ts = np.arange(1000) / 500.0
    ref = online.causal_reference(x, f, norm, mapping)
    pipe = online.OnlinePipeline(f, norm, mapping)
    outs = [pipe.process(x[a:b], ts[a:b]) for a, b in ((0, 1), (1, 333), (333, 334), (334, 1000))]
    np.testing.assert_allclose(
        np.concatenate([o.phi_target for o in outs]), ref["phi_target"], atol=1e-12
    )
    assert all(o.info.status == [online.StreamStatus.ok] for o in outs)
    # NaN in the very first sample is held at 0; a gap of 4 samples
    pipe.reset()
    y = x[:50].copy()
    y[0] = np.nan
    t = ts[:50].copy()
    t[20:] += 4 / 500.0
    out = pipe.process(y, t)
    assert out.info.nan_samples == 1 and out.info.dropped_samples == 4
    assert out.info.gaps == [(20, 4)] and out.info.disordered == 0
    assert set(out.info.status) == {
        online.StreamStatus.nan_samples,
        online.StreamStatus.dropped_samples,
    }
    y[0] = 0.0
    np.testing.assert_allclose(
        out.activation, online.causal_reference(y, f, norm, mapping)["activation"], atol=1e-12
    )
    # a repeated stamp (across a chunk boundary) is reported as disordered
    nxt = pipe.process(x[50:52], [t[-1], t[-1] + 1 / 500.0])
    assert nxt.info.disordered == 1 and nxt.info.status == [online.StreamStatus.disordered]
    with pytest.raises(ValueError, match="timestamps has 3 entries"):
        pipe.process(x[:4], ts[:3])
    with pytest.raises(ValueError, match="u_init"):
        online.OnlinePipeline(f, norm, mapping, tracker=object())
