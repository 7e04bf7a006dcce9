"""Run a sweep: expand the specification, skip what the store already holds, run the rest on a
backend, store each record as it arrives, and write the results table.

Progress (tqdm, stderr) shows done / failed / remaining, counting the configurations found in
the store; ``logging`` reports what was resumed and what failed.
"""

from __future__ import annotations

import datetime
import logging
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tqdm import tqdm

from .backends import Backend, SerialBackend, Task
from .config import SweepSpec
from .hashing import config_hash
from .registry import resolve
from .store import ResultStore
from .table import write_tables

__all__ = ["SweepResult", "run_sweep"]

log = logging.getLogger(__name__)


@dataclass
class SweepResult:
    """What a sweep did.

    Parameters
    ----------
    records : list of dict
        One record per configuration, in configuration order.
    resumed : int
        Configurations found in the store (not run).
    executed : int
        Configurations run by this call.
    failed : int
        Configurations whose record is "failed" (stored or new).
    seconds : float
        Wall time of this call [s].
    paths : dict
        The tables written (:func:`.table.write_tables`) and "manifest".
    run_id : str
        The id stamped on the records this call stored.
    """

    records: list[dict[str, Any]]
    resumed: int
    executed: int
    failed: int
    seconds: float
    paths: dict[str, Path] = field(default_factory=dict)
    run_id: str = ""

    @property
    def ok(self) -> list[dict[str, Any]]:
        """The successful records."""
        return [r for r in self.records if r["status"] == "ok"]


def run_sweep(
    spec: SweepSpec,
    out: str | Path,
    backend: Backend | None = None,
    progress: bool = True,
    retry_failed: bool = False,
) -> SweepResult:
    """Run every configuration of ``spec`` that ``out`` does not hold yet.

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    out : str or Path
        The output folder (the store and the tables; created).
    backend : Backend, optional
        Where the tasks run (default: serial). Not closed here.
    progress : bool, optional
        A progress bar on stderr.
    retry_failed : bool, optional
        Run stored failed configurations again (default: they count as done).

    Returns
    -------
    SweepResult

    Raises
    ------
    ValueError
        If the study cannot be resolved or a configuration is not JSON-ready.
    StoreLockedError
        If another sweep is writing to ``out``.
    OSError
        If the folder cannot be written.
    """
    t0 = time.perf_counter()
    resolve(spec.study)  # fail now, in the driver, on an unknown study
    backend = SerialBackend() if backend is None else backend
    configs = spec.configurations()
    keys = [config_hash(spec.study, c) for c in configs]
    run_id = (
        datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        + "-"
        + uuid.uuid4().hex[:6]
    )
    store = ResultStore(out)
    with store:
        stored = store.load_many(keys)
        if retry_failed:
            stored = {k: r for k, r in stored.items() if r.get("status") == "ok"}
        paths = {
            "manifest": store.write_manifest(
                {
                    "study": spec.study,
                    "name": spec.label,
                    "description": spec.description,
                    "configurations": [{"hash": k, "config": c} for k, c in zip(keys, configs)],
                }
            )
        }
        todo = [Task(spec.study, k, c) for k, c in zip(keys, configs) if k not in stored]
        n_failed = sum(1 for r in stored.values() if r.get("status") != "ok")
        log.info(
            "%s: %d configurations, %d in the store (%d failed), %d to run on %s (%d worker(s))",
            spec.label,
            len(keys),
            len(stored),
            n_failed,
            len(todo),
            backend.name,
            backend.workers,
        )
        records = dict(stored)
        bar = (
            tqdm(total=len(keys), initial=len(stored), desc=spec.label, unit="cfg")
            if progress
            else None
        )
        counts = {"failed": n_failed, "executed": 0}

        def postfix() -> None:
            if bar is not None:
                done = len(records)
                bar.set_postfix(
                    done=done - counts["failed"],
                    failed=counts["failed"],
                    remaining=len(keys) - done,
                    refresh=False,
                )

        postfix()

        def done(rec: dict[str, Any]) -> None:
            rec["run"] = run_id
            rec["finished"] = datetime.datetime.now(datetime.timezone.utc).isoformat()
            store.save(rec)
            first = rec["hash"] not in records
            records[rec["hash"]] = rec
            counts["executed"] += 1
            if rec["status"] != "ok":
                counts["failed"] += 1
                log.warning(
                    "%s failed: %s (config %s)", rec["hash"][:12], rec["error"], rec["config"]
                )
            if bar is not None:
                if first:
                    bar.update(1)
                postfix()

        try:
            backend.run(todo, done)
        finally:
            if bar is not None:
                bar.close()
        ordered = [records[k] for k in keys]
        paths.update(write_tables(ordered, store.root))
    res = SweepResult(
        records=ordered,
        resumed=len(stored),
        executed=counts["executed"],
        failed=sum(1 for r in ordered if r["status"] != "ok"),
        seconds=time.perf_counter() - t0,
        paths=paths,
        run_id=run_id,
    )
    log.info(
        "%s: ran %d, resumed %d, failed %d, in %.1f s; results in %s",
        spec.label,
        res.executed,
        res.resumed,
        res.failed,
        res.seconds,
        paths["csv"],
    )
    return res
