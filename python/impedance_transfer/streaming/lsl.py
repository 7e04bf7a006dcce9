"""Lab Streaming Layer (pylsl) transport for the online chain of :mod:`.online`.

- :class:`EmgInlet` resolves an EMG stream by ``source_id`` (and/or name), reads its rate and
  channel labels, and pulls chunks as (samples (n, C), timestamps (n,)) NumPy arrays.
- :class:`ImpedanceOutlet` publishes, per EMG sample, the activations, the robot's target
  features (q0, k) and, when a tracker runs, the robot commands u, stamped with the EMG sample's
  timestamp.
- :func:`run_online` pulls until a number of samples or a duration is reached, or the stream
  stalls (no sample for ``stall_timeout`` s), and returns every output with a status.
- :class:`ReplayOutlet` plays a recording as an LSL stream (tests, demos); it can drop samples,
  inject NaN and stop early to exercise the fault paths.

pylsl is an optional dependency (``pip install impedance-transfer[lsl]``): importing this
module needs it, the rest of the package does not.
To keep streams on one machine, give liblsl a config with ``[multicast] ResolveScope = machine``
(``pylsl.set_config_content`` before the first LSL call, or the LSLAPICFG variable).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

try:
    import pylsl
except ImportError as e:  # pylsl is the optional extra [lsl]; only this module needs it
    raise ImportError(
        "impedance_transfer.streaming.lsl needs pylsl: pip install 'impedance-transfer[lsl]'"
    ) from e

from .. import _checks
from ..emg.io import EmgRecording
from .online import ChunkInfo, OnlinePipeline, StreamStatus

__all__ = [
    "PULL_TIMEOUT",
    "EmgInlet",
    "ImpedanceOutlet",
    "OnlineRun",
    "ReplayOutlet",
    "emg_stream_info",
    "run_online",
]


#: Default longest wait [s] of a pull for its first sample: it bounds how long the loop of
#: :func:`run_online` waits on an idle stream before it checks the stall timeout and the
#: duration again, and adds no latency (a pull returns as soon as a sample arrives).
PULL_TIMEOUT = 0.02

#: The bound on a run's samples (``run_online``'s ``max_samples``, and ``duration`` times the
#: stream's rate): every sample and output is kept, about 0.2 kB per sample for 8 channels
#: with the features and commands of a six-command robot, so 2 GB at the bound.
MAX_RUN_SAMPLES = 10**7

#: The bound on :class:`EmgInlet`'s ``max_buflen`` [s].
MAX_BUFLEN_S = 3600


def _stream_info(name: str, stype: str, labels: Sequence[str], fs: float, source_id: str) -> Any:
    info = pylsl.StreamInfo(name, stype, len(labels), float(fs), pylsl.cf_double64, source_id)
    chans = info.desc().append_child("channels")
    for lab in labels:
        chans.append_child("channel").append_child_value("label", str(lab))
    return info


def emg_stream_info(name: str, channels: Sequence[str], fs: float, source_id: str) -> Any:
    """StreamInfo for an EMG stream (type 'EMG', double precision, labelled channels).

    Parameters
    ----------
    name : str
        The stream's name.
    channels : sequence of str
        Channel labels (``desc/channels/channel/label``).
    fs : float
        Nominal rate [Hz].
    source_id : str
        The stream's source id (what :class:`EmgInlet` resolves).

    Returns
    -------
    pylsl.StreamInfo
    """
    return _stream_info(name, "EMG", channels, fs, source_id)


class EmgInlet:
    """An inlet on the EMG stream with ``source_id`` (and ``name``, when given).

    Parameters
    ----------
    source_id : str, optional
        The stream's source id.
    name : str, optional
        The stream's name (one of the two is required).
    resolve_timeout : float, optional
        Longest wait [s] for the stream to be found and opened.
    max_buflen : int, optional
        Inlet buffer [s], in [1, 3600] (liblsl holds that many seconds of samples).

    Raises
    ------
    ValueError
        If neither ``source_id`` nor ``name`` is given, or the stream has no regular rate.
    LookupError
        If no stream matches within ``resolve_timeout`` s (the message names the query).

    Attributes
    ----------
    query : str
        The resolve predicate.
    fs : float
        The stream's nominal rate [Hz].
    n_channels : int
        Its number of channels.
    channels : tuple of str
        Its channel labels (ch1, ch2, ... without them).
    """

    def __init__(
        self,
        *,
        source_id: str | None = None,
        name: str | None = None,
        resolve_timeout: float = 5.0,
        max_buflen: int = 60,
    ) -> None:
        max_buflen = _checks.integer("max_buflen", max_buflen, lo=1, hi=MAX_BUFLEN_S)
        terms = []
        if source_id is not None:
            terms.append(f"source_id='{source_id}'")
        if name is not None:
            terms.append(f"name='{name}'")
        if not terms:
            raise ValueError("EmgInlet needs a source_id or a name to resolve the stream")
        self.query = " and ".join(terms)
        found = pylsl.resolve_bypred(self.query, 1, float(resolve_timeout))
        if not found:
            raise LookupError(f"no LSL stream matches {self.query!r} within {resolve_timeout} s")
        self._inlet = pylsl.StreamInlet(found[0], max_buflen=max_buflen, recover=False)
        full = self._inlet.info(timeout=float(resolve_timeout))
        self.fs = float(full.nominal_srate())
        if not self.fs > 0:
            raise ValueError(
                f"stream {self.query!r} has no regular rate (nominal_srate "
                f"{self.fs}); the EMG filter needs one"
            )
        self.n_channels = int(full.channel_count())
        labels: list[str] = []
        ch = full.desc().child("channels").child("channel")
        while not ch.empty() and len(labels) < self.n_channels:
            labels.append(ch.child_value("label"))
            ch = ch.next_sibling()
        if len(labels) != self.n_channels:
            labels = [f"ch{i + 1}" for i in range(self.n_channels)]
        self.channels = tuple(labels)
        self._inlet.open_stream(timeout=float(resolve_timeout))
        self._buf = np.empty((4096, self.n_channels))

    def pull(
        self, timeout: float = PULL_TIMEOUT
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The samples that have arrived, as soon as there is at least one.

        Waits for the first sample up to ``timeout`` s and returns as soon as it arrives,
        with every further sample already waiting (at most 4096). The timeout therefore only
        bounds the wait on an idle stream; it adds no latency. (A single
        ``pull_chunk(timeout)`` would wait the whole timeout to fill its buffer: 10 ms median
        latency at a 20 ms timeout, bench/lsl_latency.py.)

        Parameters
        ----------
        timeout : float, optional
            Longest wait for the first sample [s]; 0 returns only what is waiting.

        Returns
        -------
        samples : numpy.ndarray
            Shape ``(n, C)``.
        timestamps : numpy.ndarray
            The sender's stamps [s], shape ``(n,)``; n = 0 when nothing arrived within
            ``timeout``.
        """
        _, ts = self._inlet.pull_chunk(timeout=float(timeout), max_samples=1, dest_obj=self._buf)
        n = len(ts)
        if n == 0:
            return self._buf[:0].copy(), np.zeros(0)
        _, more = self._inlet.pull_chunk(
            timeout=0.0, max_samples=self._buf.shape[0] - 1, dest_obj=self._buf[1:]
        )
        n += len(more)
        return self._buf[:n].copy(), np.concatenate(
            [np.asarray(ts, dtype=float), np.asarray(more, dtype=float)]
        )

    def close(self) -> None:
        """Close the stream."""
        self._inlet.close_stream()


class ImpedanceOutlet:
    """Outlet 'impedance' stream: activations, robot targets (q0, k) and commands u per sample.

    Parameters
    ----------
    name, source_id : str
        The stream's name and source id.
    fs : float
        Nominal rate [Hz] (the EMG stream's).
    activation_labels : sequence of str
        The EMG channels; their columns are labelled ``a_<channel>``.
    feature_labels : sequence of str, optional
        Labels of the target feature columns.
    command_labels : sequence of str, optional
        Labels of the command columns (empty without a tracker).

    Attributes
    ----------
    labels : tuple of str
        All column labels, in order.
    """

    def __init__(
        self,
        *,
        name: str,
        source_id: str,
        fs: float,
        activation_labels: Sequence[str],
        feature_labels: Sequence[str] = ("q0_target", "k_target"),
        command_labels: Sequence[str] = (),
    ) -> None:
        self.labels = (*(f"a_{a}" for a in activation_labels), *feature_labels, *command_labels)
        self._outlet = pylsl.StreamOutlet(
            _stream_info(name, "Impedance", self.labels, fs, source_id)
        )

    def push(self, rows: ArrayLike, timestamps: Iterable[float]) -> None:
        """Publish rows, one per EMG sample, with the EMG samples' stamps.

        Parameters
        ----------
        rows : array_like
            Shape ``(n, len(labels))``.
        timestamps : iterable of float
            One stamp [s] per row.

        Raises
        ------
        ValueError
            If ``rows`` has the wrong shape.
        """
        rows = np.asarray(rows, dtype=float)
        if rows.ndim != 2 or rows.shape[1] != len(self.labels):
            raise ValueError(f"rows must be (n, {len(self.labels)}), got {rows.shape}")
        if rows.shape[0]:
            self._outlet.push_chunk(rows, [float(t) for t in timestamps], pushthrough=True)


@dataclass
class OnlineRun:
    """Everything :func:`run_online` consumed and produced, in arrival order.

    Parameters
    ----------
    status : StreamStatus
        Why the run ended: completed, duration or stalled.
    samples : numpy.ndarray
        The raw EMG consumed, shape ``(N, C)``.
    timestamps : numpy.ndarray
        Their stamps [s], shape ``(N,)``.
    activation : numpy.ndarray
        Shape ``(N, C)``.
    phi_target : numpy.ndarray or None
        Robot targets, shape ``(N, NF)``; None without a robot.
    u : numpy.ndarray or None
        Commands, shape ``(N, S)``; None without a tracker.
    info : ChunkInfo
        Stream faults seen over the whole run (NaN samples, dropped samples and gaps,
        disordered timestamps).
    chunks : int, optional
        Chunks processed.
    wall_time : float, optional
        Duration of the run [s].
    faults : list of StreamStatus, optional
        The faults of ``info.status`` (without ok).
    """

    status: StreamStatus
    samples: NDArray[np.float64]
    timestamps: NDArray[np.float64]
    activation: NDArray[np.float64]
    phi_target: NDArray[np.float64] | None
    u: NDArray[np.float64] | None
    info: ChunkInfo
    chunks: int = 0
    wall_time: float = 0.0
    faults: list[StreamStatus] = field(default_factory=list)


def run_online(
    inlet: EmgInlet,
    pipeline: OnlinePipeline,
    outlet: ImpedanceOutlet | None = None,
    *,
    max_samples: int | None = None,
    duration: float | None = None,
    stall_timeout: float = 1.0,
    pull_timeout: float = PULL_TIMEOUT,
) -> OnlineRun:
    """Pull EMG through ``pipeline`` (and publish on ``outlet``) until one of:
    ``max_samples`` consumed (status completed), ``duration`` s elapsed (duration), or no
    sample for ``stall_timeout`` s (stalled). Never raises on stream faults.

    Each sample is processed as soon as it arrives (:meth:`EmgInlet.pull`).

    Parameters
    ----------
    inlet : EmgInlet
        The EMG stream.
    pipeline : OnlinePipeline
        Its filter's rate must be the stream's, and so its tracker's dt the stream's period.
    outlet : ImpedanceOutlet, optional
        Where the outputs are published.
    max_samples : int, optional
        Samples to consume, in [1, :data:`MAX_RUN_SAMPLES`]: the run keeps every sample and
        output in memory.
    duration : float, optional
        Wall-clock limit [s]; at most :data:`MAX_RUN_SAMPLES` samples of the stream.
    stall_timeout : float, optional
        A stream silent this long [s] ends the run (status stalled).
    pull_timeout : float, optional
        Longest wait of one pull for its first sample [s] (see :data:`PULL_TIMEOUT`).

    Returns
    -------
    OnlineRun

    Raises
    ------
    ValueError
        If neither ``max_samples`` nor ``duration`` is given, a timeout is not positive, or
        the pipeline's channels or rate (filter fs, tracker dt) do not match the stream.
    """
    if max_samples is None and duration is None:
        raise ValueError("give max_samples or duration, or the run could not end but by a stall")
    if max_samples is not None:
        max_samples = _checks.integer("max_samples", max_samples, lo=1, hi=MAX_RUN_SAMPLES)
    if duration is not None:
        d = _checks.real("duration", duration)
        if not (d > 0 and d * inlet.fs <= MAX_RUN_SAMPLES):
            raise ValueError(
                f"duration must be > 0 and at most {MAX_RUN_SAMPLES} samples of the stream "
                f"({MAX_RUN_SAMPLES / inlet.fs:g} s at {inlet.fs:g} Hz), got {duration!r}"
            )
        duration = d
    if not float(stall_timeout) > 0:
        raise ValueError(f"stall_timeout must be positive, got {stall_timeout!r}")
    if pipeline.channels != inlet.n_channels:
        raise ValueError(
            f"pipeline expects {pipeline.channels} channels, stream "
            f"{inlet.query!r} has {inlet.n_channels}"
        )
    if not float(pull_timeout) >= 0:
        raise ValueError(f"pull_timeout must be >= 0 [s], got {pull_timeout!r}")
    if abs(pipeline.filter.fs - inlet.fs) > 1e-9 * inlet.fs:
        dt = getattr(getattr(pipeline.tracker, "settings", None), "dt", None)
        tracker = "" if dt is None else f" (its tracker steps dt = {float(dt):g} s)"
        raise ValueError(
            f"pipeline runs at {pipeline.filter.fs:g} Hz{tracker}, the stream "
            f"{inlet.query!r} at {inlet.fs:g} Hz: build the filter at the stream's rate and "
            f"the tracker with dt = 1 / {inlet.fs:g} s; the chain does not resample"
        )
    total = ChunkInfo()
    keep: dict[str, list[NDArray[np.float64]]] = {k: [] for k in ("x", "t", "a", "phi", "u")}
    t_start = time.monotonic()
    last_data = t_start
    chunks = 0
    status = StreamStatus.completed
    while True:
        now = time.monotonic()
        if duration is not None and now - t_start >= duration:
            status = StreamStatus.duration
            break
        if max_samples is not None and total.n_samples >= max_samples:
            status = StreamStatus.completed
            break
        x, ts = inlet.pull(pull_timeout)
        if x.shape[0] == 0:
            if time.monotonic() - last_data >= stall_timeout:
                status = StreamStatus.stalled
                break
            continue
        if max_samples is not None and total.n_samples + x.shape[0] > max_samples:
            # unlikely: more samples than asked for; keep the rest out of this run
            n = max_samples - total.n_samples
            x, ts = x[:n], ts[:n]
        last_data = time.monotonic()
        out = pipeline.process(x, ts)
        chunks += 1
        total.merge(out.info)
        keep["x"].append(x)
        keep["t"].append(ts)
        keep["a"].append(out.activation)
        if out.phi_target is not None:
            keep["phi"].append(out.phi_target)
        if out.u is not None:
            keep["u"].append(out.u)
        if outlet is not None:
            cols = [out.activation]
            if out.phi_target is not None:
                cols.append(out.phi_target)
            if out.u is not None:
                cols.append(out.u)
            outlet.push(np.hstack(cols), ts)
    C = pipeline.channels

    def cat(k: str, width: int) -> NDArray[np.float64]:
        return np.concatenate(keep[k]) if keep[k] else np.zeros((0, width))

    nf = pipeline.mapping.human_ranges.lower.shape[0]
    s = 0 if pipeline.u is None else pipeline.u.shape[0]
    return OnlineRun(
        status=status,
        samples=cat("x", C),
        timestamps=np.concatenate(keep["t"]) if keep["t"] else np.zeros(0),
        activation=cat("a", C),
        phi_target=cat("phi", nf) if pipeline.mapping.robot is not None else None,
        u=cat("u", s) if pipeline.tracker is not None else None,
        info=total,
        chunks=chunks,
        wall_time=time.monotonic() - t_start,
        faults=[f for f in total.status if f is not StreamStatus.ok],
    )


class ReplayOutlet:
    """Replay a recording on LSL in a background thread, sample timestamps t0 + i / fs.

    Call :meth:`start` after the inlet is open, :meth:`join` at the end.

    Parameters
    ----------
    rec : impedance_transfer.emg.EmgRecording
        The recording.
    name, source_id : str
        The stream's name and source id.
    speed : float, optional
        Playback speed; > 1 plays faster than real time (the stamps keep the nominal
        spacing).
    chunk : int, optional
        Samples per push.
    drop : sequence of int, optional
        Sample indices never sent (a timestamp gap downstream).
    nan_at : sequence of int, optional
        Sample indices sent as NaN.
    stop_after : int, optional
        End the replay after this many samples (a stalled stream); default: all.
    wait_for_consumer : float, optional
        Longest wait [s] for an inlet to connect before the replay fails.

    Raises
    ------
    ValueError
        If ``speed`` is not positive.

    Attributes
    ----------
    sent : list of int
        Indices of the samples sent so far.
    error : BaseException or None
        What ended the replay thread early, if anything (e.g. no consumer connected).
    """

    def __init__(
        self,
        rec: EmgRecording,
        *,
        name: str,
        source_id: str,
        speed: float = 1.0,
        chunk: int = 10,
        drop: Sequence[int] = (),
        nan_at: Sequence[int] = (),
        stop_after: int | None = None,
        wait_for_consumer: float = 5.0,
    ) -> None:
        self.rec = rec
        self.speed = _checks.real("speed", speed, lo=0.0, lo_open=True)
        self.chunk = _checks.integer("chunk", chunk, lo=1, hi=max(1, rec.n_samples))
        self.drop = {int(i) for i in drop}
        self.nan_at = {int(i) for i in nan_at}
        self.stop_after = (
            rec.n_samples
            if stop_after is None
            else _checks.integer("stop_after", stop_after, lo=0, hi=rec.n_samples)
        )
        self.wait_for_consumer = _checks.real("wait_for_consumer [s]", wait_for_consumer, lo=0.0)
        self._outlet = pylsl.StreamOutlet(
            emg_stream_info(name, rec.channels, rec.fs, source_id),
            chunk_size=0,
            max_buffered=max(60, int(np.ceil(rec.duration)) + 5),
        )
        self._clock = pylsl.local_clock
        self._thread: threading.Thread | None = None
        self.sent: list[int] = []
        self.error: BaseException | None = None

    def start(self) -> None:
        """Start the replay thread."""
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def join(self, timeout: float = 10.0) -> None:
        """Wait for the replay thread to end.

        Parameters
        ----------
        timeout : float, optional
            Longest wait [s].
        """
        if self._thread is not None:
            self._thread.join(timeout)

    def _run(self) -> None:
        try:
            if not self._outlet.wait_for_consumers(self.wait_for_consumer):
                raise TimeoutError("no consumer connected to the replay stream")
            fs = self.rec.fs
            t0 = self._clock()
            w0 = time.monotonic()
            n = min(self.stop_after, self.rec.n_samples)
            for a in range(0, n, self.chunk):
                idx = [i for i in range(a, min(a + self.chunk, n)) if i not in self.drop]
                if idx:
                    rows = self.rec.data[idx].copy()
                    for j, i in enumerate(idx):
                        if i in self.nan_at:
                            rows[j] = np.nan
                    self._outlet.push_chunk(rows, [t0 + i / fs for i in idx], pushthrough=True)
                    self.sent += idx
                delay = w0 + min(a + self.chunk, n) / fs / self.speed - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
        except Exception as e:  # noqa: BLE001 - a thread reports any failure through .error
            self.error = e
