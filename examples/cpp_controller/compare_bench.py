"""Compare the control loop's tracker step with the tracker benchmark's, from one run of each.

    python examples/cpp_controller/compare_bench.py LOOP.json BENCH.json [--tolerance 0.10]

LOOP.json is ``cpp_controller --json``'s report, BENCH.json ``impedance-transfer-bench-tracker
--json --paced HZ``'s. For each plant of the loop: its step median against the benchmark's
paced median (one step per period at the loop's rate and spin, timed by the same clock reads:
the same measurement) and against the tight loop's (100,000 steps back to back, warm caches).
Exits 1 where update() allocated or failed, where the two did different work (their mean
Newton steps per update differ), or where the loop's median is further than the tolerance from
the paced one.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("loop", type=Path, help="cpp_controller --json report")
    parser.add_argument("bench", type=Path, help="impedance-transfer-bench-tracker --json output")
    parser.add_argument("--tolerance", type=float, default=0.10, help="largest |ratio - 1|")
    args = parser.parse_args()
    loop = json.loads(args.loop.read_text())
    report = json.loads(args.bench.read_text())
    bench = {p["plant"]: p for p in report["plants"]}
    paced = report.get("paced")
    failed = []
    if paced is None:
        failed.append("the benchmark ran without --paced: no step measured as the loop's")
    elif (
        abs(paced["rate_hz"] - loop["rate_hz"]) > 1e-9 * loop["rate_hz"]
        or abs(paced["spin_us"] - loop["spin_us"]) > 0.5
    ):
        failed.append(
            f"the benchmark paced at {paced['rate_hz']:g} Hz, spin {paced['spin_us']:g} us; "
            f"the loop ran at {loop['rate_hz']:g} Hz, spin {loop['spin_us']:g} us"
        )
    print(
        f"control loop: {loop['cycles']} cycles at {loop['rate_hz']:.0f} Hz, spin "
        f"{loop['spin_us']:.0f} us, {loop['scheduler']}; benchmark paced: "
        f"{paced['scheduler'] if paced else '-'}"
    )
    print(
        f"{'plant':<16} {'loop':>8} {'paced':>8} {'ratio':>6} {'tight':>8} {'ratio':>6} "
        f"{'newton loop / bench':>20} {'alloc':>6}"
    )
    for c in loop["controllers"]:
        name = c["plant"]
        if name not in bench or "paced" not in bench[name]:
            failed.append(f"{name}: no paced figure in the benchmark's output")
            continue
        b = bench[name]
        mine, theirs, tight = (
            c["step_ns"]["median"],
            b["paced"]["step"]["median"],
            b["step"]["median"],
        )
        ratio = mine / theirs
        nl, nb = c["mean_newton_iterations"], b["paced"]["mean_newton_iterations"]
        print(
            f"{name:<16} {mine:>8.0f} {theirs:>8.0f} {ratio:>6.3f} {tight:>8.0f} "
            f"{mine / tight:>6.3f} {nl:>9.3f} / {nb:<9.3f} {c['allocations']:>6}"
        )
        if abs(nl - nb) > 0.01:
            failed.append(f"{name}: {nl:.3f} Newton steps per update against {nb:.3f}")
        if abs(ratio - 1.0) > args.tolerance:
            failed.append(f"{name}: step median ratio {ratio:.3f} outside 1 +- {args.tolerance}")
        if c["allocations"] or c["errors"]:
            failed.append(f"{name}: {c['allocations']} allocations, {c['errors']} errors")
    for f in failed:
        print(f"compare_bench: {f}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
