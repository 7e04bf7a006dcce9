"""Loopback latency of a live EMG stream into the library's LSL inlet.

    python bench/lsl_latency.py [--samples 2000] [--rate 1000] [--chunk 1]
                                [--timeouts 0.02,0.002] [--json]

Per run, an outlet in a child process and an inlet in this one, on 127.0.0.1 only (liblsl
resolves on this machine, in a session id unique to this run): the child pushes ``--samples``
samples at ``--rate`` Hz, ``--chunk`` per push, each stamped with ``pylsl.local_clock()`` as it
is pushed; this process pulls and records, per sample, ``local_clock()`` when the pull returns
it minus its stamp (one clock: the same machine). Modes, each at every ``--timeouts`` value:

- ``pull_chunk``: one ``pull_chunk(timeout, 4096)`` call per pull, what ``EmgInlet.pull`` did
  before: liblsl waits the whole timeout to fill the buffer;
- ``EmgInlet.pull``: the library's pull, which waits for the first sample only and then returns
  what is waiting.

Prints a table, or JSON with ``--json``: latency percentiles [ms] and the samples received.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import time
import uuid

import numpy as np


def _config(session: str) -> str:
    return (
        f"[multicast]\nResolveScope = machine\n[lab]\nSessionID = {session}\n"
        "[ports]\nIPv6 = disable\n"
    )


def _push(session: str, source_id: str, n: int, rate: float, chunk: int) -> None:
    """Child process: an EMG outlet that pushes n stamped samples at ``rate`` Hz."""
    import pylsl

    pylsl.set_config_content(_config(session))
    from impedance_transfer.streaming.lsl import emg_stream_info

    outlet = pylsl.StreamOutlet(
        emg_stream_info("bench-emg", ("flexor", "extensor"), rate, source_id), chunk_size=0
    )
    if not outlet.wait_for_consumers(10.0):
        return
    time.sleep(0.2)  # the inlet is open; let it settle before the first sample
    rng = np.random.default_rng(0)
    w0 = time.monotonic()
    for a in range(0, n, chunk):
        k = min(chunk, n - a)
        rows = rng.normal(size=(k, 2))
        now = pylsl.local_clock()
        outlet.push_chunk(rows, [now] * k, pushthrough=True)
        delay = w0 + (a + k) / rate - time.monotonic()
        if delay > 0:
            time.sleep(delay)
    time.sleep(0.5)  # keep the outlet up until the inlet has drained


def measure(mode: str, timeout: float, n: int, rate: float, chunk: int) -> dict:
    import pylsl
    from impedance_transfer.streaming.lsl import EmgInlet

    sid = f"bench-{uuid.uuid4().hex}"
    child = mp.get_context("spawn").Process(target=_push, args=(SESSION, sid, n, rate, chunk))
    child.start()
    try:
        inlet = EmgInlet(source_id=sid, resolve_timeout=10.0)
        buf = np.empty((4096, inlet.n_channels))
        lat: list[np.ndarray] = []
        got = 0
        end = time.monotonic() + n / rate + 10.0
        while got < n and time.monotonic() < end:
            if mode == "pull_chunk":
                _, ts = inlet._inlet.pull_chunk(
                    timeout=timeout, max_samples=buf.shape[0], dest_obj=buf
                )
            else:
                _, ts = inlet.pull(timeout)
            now = pylsl.local_clock()
            if len(ts):
                lat.append(now - np.asarray(ts, dtype=float))
                got += len(ts)
        inlet.close()
    finally:
        child.join(15.0)
    ms = 1e3 * (np.concatenate(lat) if lat else np.zeros(0))
    q = (lambda p: float(np.percentile(ms, p))) if ms.size else (lambda p: float("nan"))
    return {
        "mode": mode,
        "timeout_s": timeout,
        "received": int(ms.size),
        "sent": n,
        "median_ms": q(50),
        "p95_ms": q(95),
        "p99_ms": q(99),
        "max_ms": float(ms.max()) if ms.size else float("nan"),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=2000, help="samples per run (default 2000)")
    ap.add_argument("--rate", type=float, default=1000.0, help="stream rate [Hz] (default 1000)")
    ap.add_argument("--chunk", type=int, default=1, help="samples per push (default 1)")
    ap.add_argument(
        "--timeouts",
        default="0.02,0.002",
        help="pull timeouts [s], comma-separated (default 0.02,0.002; 0.02 is "
        "run_online's default)",
    )
    ap.add_argument("--json", action="store_true", help="JSON only")
    a = ap.parse_args(argv)
    if a.samples < 1 or a.chunk < 1 or not a.rate > 0:
        ap.error("--samples and --chunk must be >= 1, --rate > 0")
    rows = [
        measure(mode, float(t), a.samples, a.rate, a.chunk)
        for t in a.timeouts.split(",")
        for mode in ("pull_chunk", "EmgInlet.pull")
    ]
    doc = {
        "samples": a.samples,
        "rate_hz": a.rate,
        "chunk": a.chunk,
        "host_cpus": os.cpu_count(),
        "load_avg_1min": os.getloadavg()[0],
        "runs": rows,
    }
    print(json.dumps(doc, indent=2))
    if not a.json:
        print(
            f"\nloopback latency, {a.samples} samples at {a.rate:g} Hz, {a.chunk} per push "
            f"(load average {doc['load_avg_1min']:.2f}):"
        )
        print("| pull | timeout [ms] | median [ms] | p95 [ms] | p99 [ms] | max [ms] | received |")
        print("|---|---|---|---|---|---|---|")
        for r in rows:
            print(
                f"| {r['mode']} | {1e3 * r['timeout_s']:g} | {r['median_ms']:.2f} | "
                f"{r['p95_ms']:.2f} | {r['p99_ms']:.2f} | {r['max_ms']:.2f} | "
                f"{r['received']}/{r['sent']} |"
            )
    return 0


SESSION = f"it-lsl-latency-{os.getpid()}-{uuid.uuid4().hex[:8]}"

if __name__ == "__main__":
    import pylsl

    pylsl.set_config_content(_config(SESSION))
    raise SystemExit(main())
