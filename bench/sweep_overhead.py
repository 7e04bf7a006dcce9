"""Per-task overhead and throughput of the sweep backends, against the serial backend in the
same run.

    PYTHONPATH=python python bench/sweep_overhead.py [--json] [--quick] [--no-ray]

Every figure goes through ``impedance_transfer.sweep.run_sweep`` (hashing, the store's atomic
writes, the results table), as a user's sweep does:

- overhead: N tasks that do nothing; wall time per task after the backend is up, minus the
  serial backend's (which is the store's and the table's own cost);
- throughput: M tasks of a fixed amount of CPU work each (a busy loop of W ms of process time);
  tasks per second and the speedup over serial;
- startup: the time to make the backend (a process pool spawns lazily, on the first tasks;
  a local Ray cluster starts in ``ray.init``; the two-node cluster is started with
  ``ray start`` before, and only the connection is timed).

Backends: serial; process with 1 and 2 workers; Ray with a local cluster of 1 and 2 CPUs; Ray on
two nodes (a head and a second node process on 127.0.0.1, one CPU each).
"""

from __future__ import annotations

import argparse
import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent


def work(x: int, ms: float, salt: str = "") -> dict[str, Any]:
    """Busy-loop for ``ms`` milliseconds of this process's CPU time; return x (``salt`` makes
    each run's configurations new to the store)."""
    end = time.process_time() + ms / 1000.0
    n = 0
    while time.process_time() < end:
        n += 1
    return {"x": x}


def _spec(n: int, ms: float) -> Any:
    from impedance_transfer.sweep import spec_from_dict

    return spec_from_dict(
        {
            "study": "sweep_overhead:work",
            "base": {"ms": ms, "salt": secrets.token_hex(4)},
            "grid": {"x": list(range(n))},
        }
    )


def _timed(backend: Any, n: int, ms: float, out: Path) -> float:
    from impedance_transfer.sweep import run_sweep

    t0 = time.perf_counter()
    res = run_sweep(_spec(n, ms), out, backend, progress=False)
    assert res.failed == 0 and res.executed == n
    return time.perf_counter() - t0


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        p for p in (str(HERE), str(HERE.parent / "python"), env.get("PYTHONPATH", "")) if p
    )
    env["RAY_USAGE_STATS_ENABLED"] = "0"
    return env


class TwoNodes:
    """A head and a second node on 127.0.0.1 (1 CPU each), started and stopped here."""

    def __init__(self, temp: Path) -> None:
        ray_exe = str(Path(sys.executable).with_name("ray"))
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = int(s.getsockname()[1])
        self.address = f"127.0.0.1:{self.port}"
        common = [
            "--node-ip-address",
            "127.0.0.1",
            "--num-cpus",
            "1",
            "--object-store-memory",
            str(80 * 1024 * 1024),
            "--disable-usage-stats",
            "--block",
        ]
        self.procs = [
            subprocess.Popen(
                [
                    ray_exe,
                    "start",
                    "--head",
                    "--port",
                    str(self.port),
                    "--include-dashboard=false",
                    "--temp-dir",
                    str(temp),
                    *common,
                ],
                env=_env(),
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
        ]
        deadline = time.monotonic() + 90
        while True:
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=1):
                    break
            except OSError:
                if time.monotonic() > deadline:
                    raise RuntimeError("ray head did not start") from None
                time.sleep(0.3)
        self.procs.append(
            subprocess.Popen(
                [ray_exe, "start", "--address", self.address, *common],
                env=_env(),
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
        )

    def wait_nodes(self) -> None:
        import ray

        deadline = time.monotonic() + 90
        while sum(1 for n in ray.nodes() if n["Alive"]) < 2:
            if time.monotonic() > deadline:
                raise RuntimeError("the second node did not join")
            time.sleep(0.3)

    def stop(self) -> None:
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    pass
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="JSON instead of a table")
    ap.add_argument("--quick", action="store_true", help="fewer tasks")
    ap.add_argument("--no-ray", action="store_true", help="serial and process only")
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    os.environ["PYTHONPATH"] = _env()["PYTHONPATH"]
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    from impedance_transfer.sweep import ProcessBackend, RayBackend, SerialBackend

    n_noop, n_work, ms = (40, 12, 50.0) if a.quick else (200, 40, 50.0)
    tmp = Path(tempfile.mkdtemp(prefix="sweep-bench-", dir="/tmp"))
    token = tmp / "auth_token"
    token.write_text(secrets.token_hex(32))
    token.chmod(0o600)
    os.environ["RAY_AUTH_TOKEN_PATH"] = str(token)  # Ray's token authentication, our token
    rows: list[dict[str, Any]] = []

    def measure(name: str, make: Any, cleanup: Any = None) -> None:
        t0 = time.perf_counter()
        backend = make()
        startup = time.perf_counter() - t0
        try:
            _timed(backend, 2 * max(1, backend.workers), 0.0, tmp / f"{name}-warm")  # workers up
            noop = _timed(backend, n_noop, 0.0, tmp / f"{name}-noop")
            busy = _timed(backend, n_work, ms, tmp / f"{name}-work")
        finally:
            backend.close()
            if cleanup is not None:
                cleanup()
        rows.append(
            {
                "backend": name,
                "workers": backend.workers,
                "startup_s": startup,
                "per_task_ms": 1e3 * noop / n_noop,
                "throughput_per_s": n_work / busy,
                "work_s": busy,
            }
        )

    measure("serial", SerialBackend)
    measure("process, 1 worker", lambda: ProcessBackend(1))
    measure("process, 2 workers", lambda: ProcessBackend(2))
    if not a.no_ray:
        measure(
            "ray local, 1 CPU",
            lambda: RayBackend(workers=1, init_kwargs={"object_store_memory": 80 * 1024 * 1024}),
        )
        measure(
            "ray local, 2 CPUs",
            lambda: RayBackend(workers=2, init_kwargs={"object_store_memory": 80 * 1024 * 1024}),
        )
        nodes = TwoNodes(tmp / "ray")
        try:

            def connect() -> Any:
                b = RayBackend(address=nodes.address)
                nodes.wait_nodes()
                b.workers = 2
                return b

            measure("ray, 2 nodes x 1 CPU", connect)
        finally:
            nodes.stop()
    base = rows[0]
    for r in rows:
        r["overhead_ms_vs_serial"] = r["per_task_ms"] - base["per_task_ms"]
        r["speedup_vs_serial"] = r["throughput_per_s"] / base["throughput_per_s"]
    meta = {
        "tasks_noop": n_noop,
        "tasks_work": n_work,
        "work_ms": ms,
        "cpus": os.cpu_count(),
        "load_average_1min": os.getloadavg()[0],
    }
    if a.json:
        print(json.dumps({"meta": meta, "rows": rows}, indent=1))
        return 0
    print(
        f"{n_noop} empty tasks; {n_work} tasks of {ms:g} ms CPU; {meta['cpus']} CPUs, "
        f"load {meta['load_average_1min']:.2f}"
    )
    print()
    print(
        "| backend | startup [s] | per task [ms] | overhead vs serial [ms/task] | "
        "throughput [tasks/s] | speedup vs serial |"
    )
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['backend']} | {r['startup_s']:.2f} | {r['per_task_ms']:.2f} | "
            f"{r['overhead_ms_vs_serial']:.2f} | {r['throughput_per_s']:.1f} | "
            f"{r['speedup_vs_serial']:.2f}x |"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
