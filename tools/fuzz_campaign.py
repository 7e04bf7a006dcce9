"""Fuzz campaign: many randomised calls through the public API, in subprocesses.

Each worker process runs a contiguous block of call numbers; call k draws its target and
arguments from the seed (seed, k) (``tools/fuzz_cases.py``), so a campaign is reproducible and
any call can be replayed alone (``--replay K``). The parent reads one line per call from the
worker and classifies what the worker cannot report itself:

- ``crash``: the worker died during a call (a signal or abort; the worker is restarted after
  that call);
- ``hang``: a call ran past ``--call-timeout`` seconds (the worker is killed and restarted);
- ``memory``: MemoryError, with the worker's address space capped at ``--memory-mb``.

Usage::

    python tools/fuzz_campaign.py --calls 100000 --jobs 2 --json out/fuzz.json

prints a table of outcomes by class (and by target with ``--by-target``) and writes the JSON
summary with the first examples of each defect class.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import select
import subprocess
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent


def worker(seed: int, start: int, stop: int, memory_mb: int) -> None:
    """Run calls start..stop-1, one JSON line each (a 'begin' line first, for crash/hang)."""
    if memory_mb > 0:
        lim = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (lim, lim))
    sys.path.insert(0, str(HERE))
    import fuzz_cases as fc

    out = sys.stdout
    for k in range(start, stop):
        out.write(json.dumps({"begin": k}) + "\n")
        out.flush()
        src = fc.Source([seed, k])
        try:
            call = fc.draw_call(src)
        except Exception as e:  # noqa: BLE001 - a fault of the generator, not of the API
            out.write(
                json.dumps(
                    {
                        "k": k,
                        "target": "generator",
                        "outcome": "generator_error",
                        "detail": f"{type(e).__name__}: {e}"[:200],
                    }
                )
                + "\n"
            )
            continue
        outcome, detail = fc.classify(call)
        rec = {"k": k, "target": call.target, "outcome": outcome, "detail": detail[:200]}
        out.write(json.dumps(rec) + "\n")
    out.flush()


class _Lines:
    """Lines from a pipe, read unbuffered so that select() sees every pending byte."""

    def __init__(self, fd: int) -> None:
        self.fd, self.buf, self.eof = fd, b"", False

    def next(self, timeout: float) -> str | None:
        """The next line, "" at end of file, None if none came within ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        while b"\n" not in self.buf:
            if self.eof:
                return ""
            left = deadline - time.monotonic()
            ready, _, _ = select.select([self.fd], [], [], max(0.0, left))
            if not ready:
                return None
            chunk = os.read(self.fd, 65536)
            if not chunk:
                self.eof = True
                if not self.buf:
                    return ""
                self.buf += b"\n"
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line.decode()


def run_block(seed: int, start: int, stop: int, args: argparse.Namespace) -> list[dict[str, Any]]:
    """Run a block in workers, restarting after a crash or hang."""
    records: list[dict[str, Any]] = []
    k = start
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", PYTHONHASHSEED="0")
    while k < stop:
        cmd = [sys.executable, __file__, "--worker", "--seed", str(seed), "--start", str(k)]
        cmd += ["--stop", str(stop), "--memory-mb", str(args.memory_mb)]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
        assert proc.stdout is not None
        lines = _Lines(proc.stdout.fileno())
        current: int | None = None
        done: set[int] = set()
        startup = True
        while True:
            line = lines.next(args.call_timeout + (60.0 if startup else 0.0))
            if line is None:  # no line within the limit: a hang
                proc.kill()
                proc.wait()
                kk = current if current is not None else k
                records.append(
                    {
                        "k": kk,
                        "target": "?",
                        "outcome": "hang",
                        "detail": f"no answer within {args.call_timeout:g} s",
                    }
                )
                k = kk + 1
                break
            if line == "":  # the worker exited: after the block, or it died during a call
                rc = proc.wait()
                if current is None or current in done:
                    k = stop if current is None or current >= stop - 1 else current + 1
                    break
                records.append(
                    {
                        "k": current,
                        "target": "?",
                        "outcome": "crash",
                        "detail": f"worker exit status {rc}",
                    }
                )
                k = current + 1
                break
            msg = json.loads(line)
            if "begin" in msg:
                current = msg["begin"]
                startup = False
                continue
            records.append(msg)
            done.add(msg["k"])
            if msg["k"] == stop - 1:
                proc.wait()
                k = stop
                break
        proc.stdout.close()
    return records


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--calls", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--jobs", type=int, default=2, help="worker processes at a time")
    ap.add_argument("--block", type=int, default=2000, help="calls per worker process")
    ap.add_argument("--call-timeout", type=float, default=20.0, help="seconds before a hang")
    ap.add_argument("--memory-mb", type=int, default=4096, help="address-space cap per worker")
    ap.add_argument("--json", type=Path, help="write the summary here")
    ap.add_argument("--by-target", action="store_true", help="also print outcomes per target")
    ap.add_argument("--replay", type=int, help="run call K alone, in this process, and print it")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--start", type=int, default=0, help=argparse.SUPPRESS)
    ap.add_argument("--stop", type=int, default=0, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        worker(args.seed, args.start, args.stop, args.memory_mb)
        return 0
    sys.path.insert(0, str(HERE))
    if args.replay is not None:
        import fuzz_cases as fc

        call = fc.draw_call(fc.Source([args.seed, args.replay]))
        print(call.target, call.names, call.what, fc.classify(call))
        return 0
    from concurrent.futures import ThreadPoolExecutor

    t0 = time.monotonic()
    first, last = args.start, args.start + args.calls
    blocks = [(s, min(s + args.block, last)) for s in range(first, last, args.block)]
    records: list[dict[str, Any]] = []
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        for recs in ex.map(lambda b: run_block(args.seed, b[0], b[1], args), blocks):
            records.extend(recs)
            print(f"{len(records)} calls, {time.monotonic() - t0:.0f} s", file=sys.stderr)
    wall = time.monotonic() - t0
    totals = Counter(r["outcome"] for r in records)
    by_target: dict[str, Counter[str]] = defaultdict(Counter)
    examples: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in records:
        by_target[r["target"]][r["outcome"]] += 1
        if (
            r["outcome"] not in ("finite", "flagged", "named_error")
            and len(examples[r["outcome"]]) < 40
        ):
            examples[r["outcome"]].append(r)
    import fuzz_cases as fc

    print(f"{len(records)} calls in {wall:.0f} s (seed {args.seed})")
    for o in (*fc.OUTCOMES, "generator_error"):
        print(f"  {o:18s} {totals.get(o, 0):8d}")
    if args.by_target:
        for t in sorted(by_target):
            c = by_target[t]
            bad = {o: n for o, n in c.items() if o in fc.DEFECTS}
            print(f"  {t:32s} {sum(c.values()):7d}  defects {bad}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(
            json.dumps(
                {
                    "calls": len(records),
                    "seed": args.seed,
                    "wall_s": wall,
                    "outcomes": dict(totals),
                    "by_target": {t: dict(c) for t, c in by_target.items()},
                    "examples": examples,
                },
                indent=1,
            )
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
