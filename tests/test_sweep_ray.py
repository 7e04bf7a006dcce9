"""The Ray backend on a real local cluster: a head node and a second node process on 127.0.0.1,
started and stopped by the fixture. Same results as serial; a sweep killed midway and started
again runs only the rest; a worker killed during a task is retried and nothing is lost or
counted twice."""

from __future__ import annotations

import os
import secrets
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import impedance_transfer
import pytest

ray = pytest.importorskip(
    "ray", reason="ray is not installed (pip install 'impedance-transfer[ray]')"
)

from impedance_transfer.sweep import (  # noqa: E402
    RayBackend,
    SerialBackend,
    load_spec,
    run_sweep,
    spec_from_dict,
)

HERE = Path(__file__).resolve().parent
# The folder the tests import impedance_transfer from (the installed wheel, or python/ of an
# in-place build): worker processes must import the same package.
PACKAGE_ROOT = str(Path(impedance_transfer.__file__).resolve().parent.parent)
ROOT = HERE.parent
OBJECT_STORE = str(80 * 1024 * 1024)  # bytes per node: the tasks pass only small dicts


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


#: The cluster's token (Ray's token authentication, on by default): a file of the fixture's.
TOKEN_ENV = "RAY_AUTH_TOKEN_PATH"


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        p for p in (str(HERE), PACKAGE_ROOT, env.get("PYTHONPATH", "")) if p
    )
    env["RAY_USAGE_STATS_ENABLED"] = "0"
    env.pop("RAY_ADDRESS", None)
    return env


def _stop(proc: subprocess.Popen[bytes]) -> None:
    """SIGTERM the `ray start --block` process (it stops its node), then SIGKILL its process
    group (the node's processes, started in that session) if anything is left."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(timeout=10)


@pytest.fixture(scope="module")
def cluster() -> Iterator[str]:
    """A two-node Ray cluster on 127.0.0.1 (1 CPU each); yields its address."""
    ray_exe = str(Path(sys.executable).with_name("ray"))
    if not os.access(ray_exe, os.X_OK):
        pytest.skip(f"the ray command line is not next to {sys.executable}")
    port = _free_port()
    address = f"127.0.0.1:{port}"
    temp = tempfile.mkdtemp(prefix="rt-", dir="/tmp")  # short: Ray's socket paths are limited
    common = [
        "--node-ip-address",
        "127.0.0.1",
        "--num-cpus",
        "1",
        "--object-store-memory",
        OBJECT_STORE,
        "--disable-usage-stats",
        "--block",
    ]
    logs = Path(temp) / "start-logs"
    logs.mkdir()
    token = Path(temp) / "auth_token"
    token.write_text(secrets.token_hex(32))
    token.chmod(0o600)
    saved = {k: os.environ.get(k) for k in (TOKEN_ENV, "PYTHONPATH")}
    os.environ[TOKEN_ENV] = str(token)
    procs: list[subprocess.Popen[bytes]] = []
    try:
        head = subprocess.Popen(
            [
                ray_exe,
                "start",
                "--head",
                "--port",
                str(port),
                "--include-dashboard=false",
                "--temp-dir",
                temp,
                *common,
            ],
            env=_env(),
            stdout=open(logs / "head.log", "wb"),  # noqa: SIM115 - owned by the process
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        procs.append(head)
        deadline = time.monotonic() + 60
        while True:  # the second node needs the head's GCS up
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=1):
                    break
            except OSError:
                if head.poll() is not None or time.monotonic() > deadline:
                    pytest.fail(f"ray head did not start: {(logs / 'head.log').read_text()}")
                time.sleep(0.3)
        node = subprocess.Popen(
            [ray_exe, "start", "--address", address, *common],
            env=_env(),
            stdout=open(logs / "node.log", "wb"),  # noqa: SIM115
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        procs.append(node)
        os.environ["PYTHONPATH"] = _env()["PYTHONPATH"]
        ray.init(address=address, log_to_driver=False)
        while sum(1 for n in ray.nodes() if n["Alive"]) < 2:
            if node.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"second ray node did not join: {(logs / 'node.log').read_text()}")
            time.sleep(0.3)
        yield address
    finally:
        if ray.is_initialized():
            ray.shutdown()
        for p in reversed(procs):
            _stop(p)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _results(res) -> list:
    return [(r["hash"], r["status"], r["result"], r["error"]) for r in res.records]


def test_same_results_as_serial_on_two_nodes(cluster: str, tmp_path: Path) -> None:
    real = spec_from_dict(
        {
            "study": "parameter-off",
            "base": {"kind": "scan", "table1": "none", "n_starts": 5},
            "grid": {"parameter": ["I", "g_r"], "factor": [0.5, 2.0]},
        }
    )
    toy = spec_from_dict(
        {"study": "sweep_tasks:square", "grid": {"x": [0, 1, 2]}, "configs": [{}, {"fail": True}]}
    )
    for s in (real, toy):
        serial = run_sweep(s, tmp_path / f"serial-{s.study}", SerialBackend(), progress=False)
        with RayBackend(address=cluster) as backend:
            assert backend.workers == 2
            on_ray = run_sweep(s, tmp_path / f"ray-{s.study}", backend, progress=False)
        assert _results(on_ray) == _results(serial)
    assert on_ray.failed == 3 and "asked to fail" in on_ray.records[-1]["error"]
    assert all(str(os.getpid()) not in r["worker"] for r in on_ray.records)  # on the cluster
    assert sum(1 for n in ray.nodes() if n["Alive"]) == 2


def test_resume_after_the_sweep_process_is_killed(cluster: str, tmp_path: Path) -> None:
    log = tmp_path / "started.log"
    spec = tmp_path / "spec.toml"
    spec.write_text(
        'study = "sweep_tasks:logged"\n'
        f'[base]\nlog = "{log}"\nsleep = 0.4\n[grid]\nx = {{range = [0, 12]}}\n'
    )
    out = tmp_path / "out"
    argv = [
        sys.executable,
        "-m",
        "impedance_transfer",
        "sweep",
        str(spec),
        "--backend",
        "ray",
        "--address",
        cluster,
        "--out",
        str(out),
        "--no-progress",
    ]
    first = subprocess.Popen(argv, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while len(list((out / "records").glob("*.json"))) < 4:
        assert first.poll() is None, first.communicate()
        assert time.monotonic() < deadline, "the first sweep stored nothing in 60 s"
        time.sleep(0.05)
    first.send_signal(signal.SIGKILL)
    first.wait()
    stored = {p.stem for p in (out / "records").glob("*.json")}
    assert 4 <= len(stored) < 12
    with open(log, "a") as f:
        f.write("--restart--\n")
    second = subprocess.run(argv, env=_env(), capture_output=True, text=True, timeout=120)
    assert second.returncode == 0, second.stderr
    assert f"12 configurations, {12 - len(stored)} run, {len(stored)} resumed, 0 failed" in (
        second.stdout
    )
    import json

    records = json.loads((out / "results.json").read_text())
    assert [r["result"]["y"] for r in records] == list(range(1, 13))
    assert len({r["hash"] for r in records}) == 12
    assert len(list((out / "records").glob("*.json"))) == 12
    first_run = {r["hash"] for r in records if r["hash"] in stored}
    assert len({r["run"] for r in records if r["hash"] in first_run}) == 1  # kept, not rerun
    after = log.read_text().split("--restart--\n")[1].split()
    restarted = {int(x) for x in after[::2]}
    stored_x = {r["config"]["x"] for r in records if r["hash"] in stored}
    assert not (restarted & stored_x)  # nothing stored was started again
    assert restarted | stored_x == set(range(12))


def test_a_worker_killed_during_a_task_is_retried(cluster: str, tmp_path: Path) -> None:
    folder = tmp_path / "pids"
    folder.mkdir()
    spec = spec_from_dict(
        {
            "study": "sweep_tasks:pid_file",
            "base": {"folder": str(folder), "sleep": 1.0},
            "grid": {"x": list(range(6))},
        }
    )
    out = tmp_path / "out"
    box: dict = {}

    def sweep() -> None:
        with RayBackend(address=cluster, max_retries=2) as backend:
            box["res"] = run_sweep(spec, out, backend, progress=False)

    t = threading.Thread(target=sweep)
    t.start()
    deadline = time.monotonic() + 60
    victim = None
    while victim is None:
        assert time.monotonic() < deadline, "task 2 never started"
        started = list(folder.glob("2.*"))
        if started:
            victim = int(started[0].suffix[1:])
        time.sleep(0.02)
    os.kill(victim, signal.SIGKILL)  # a Ray worker process of the fixture's cluster
    t.join(timeout=120)
    assert not t.is_alive()
    res = box["res"]
    assert res.failed == 0 and [r["result"]["y"] for r in res.records] == [0, 10, 20, 30, 40, 50]
    attempts = sorted(p.suffix[1:] for p in folder.glob("2.*"))
    assert len(attempts) == 2 and str(victim) in attempts  # killed once, retried once
    assert len(list(folder.glob("[013-5].*"))) == 5  # the others ran once
    assert len(list((out / "records").glob("*.json"))) == 6
    assert res.records[2]["worker"].split(":")[1] != str(victim)


@pytest.mark.slow
def test_a_local_cluster_is_started_and_stopped(tmp_path: Path) -> None:
    """`--backend ray` without --address starts a local cluster for the sweep."""
    out = tmp_path / "out"
    spec = load_spec("parameter-off", quick=True)
    assert spec.configurations()
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "impedance_transfer",
            "sweep",
            "parameter-off",
            "--quick",
            "--backend",
            "ray",
            "--workers",
            "1",
            "--out",
            str(out),
            "--no-progress",
            "--no-report",
        ],
        env=_env(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    assert "0 failed" in res.stdout
