"""Command line interface: ``impedance-transfer [COMMAND] ...``.

Each subcommand lives in its own ``add_*`` function below and calls into the library; running
``impedance-transfer`` with no command runs the default job on built-in defaults.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .studies import human_hitting, ranges, table1, teleoperation


def add_ranges(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "ranges",
        help="print each plant's admissible q0/k ranges and draw q0 and k over the command box",
    )
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out)")
    p.add_argument("--grid", type=int, default=61, help="grid points per command axis in plots")
    p.set_defaults(func=run_ranges)


def run_ranges(args: argparse.Namespace) -> int:
    ranges.main(out=args.out, grid=args.grid)
    return 0


def add_teleop(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "teleop",
        help="teleoperation study (Sec. IV-B, Fig. 7): EMG -> human q0, k -> tracked by the "
        "simulated MACCEPA and Edinburgh SEA",
    )
    p.add_argument("--emg", type=Path, default=None,
                   help="EMG recording (.csv, .npz, or BioPatRec .mat); default: the built-in "
                   "synthetic 25 s protocol")
    p.add_argument("--channels", default=None,
                   help="comma-separated (flexor, extensor) channel names in the recording "
                   "(default: flexor,extensor; BioPatRec: ch3,ch1)")
    p.add_argument("--duration", type=float, default=None,
                   help="use only the first DURATION seconds of the EMG")
    p.add_argument("--seed", type=int, default=0, help="seed of the synthetic EMG")
    p.add_argument("--no-servo", action="store_true", help="simulate without servo lag")
    p.add_argument("--servo-alpha", type=float, default=25.0,
                   help="servo bandwidth alpha [1/s] (default 25: lag about 2/alpha = 80 ms)")
    p.add_argument("--rate-limit", type=float, default=2 * 3.141592653589793,
                   help="largest commanded servo speed [rad/s] (default 2 pi; 0 = unlimited)")
    p.add_argument("--kappa-p", type=float, default=50.0,
                   help="tracking gain of eq. 18 [1/s] (default 50)")
    p.add_argument("--robots", default="maccepa,edinburgh_sea",
                   help="comma-separated robots to track (default: maccepa,edinburgh_sea)")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out)")
    p.set_defaults(func=run_teleop)


def run_teleop(args: argparse.Namespace) -> int:
    settings = teleoperation.TeleopSettings(
        servo=not args.no_servo,
        servo_alpha=args.servo_alpha,
        rate_limit=None if args.rate_limit == 0 else args.rate_limit,
        kappa_p=args.kappa_p,
        robots=tuple(r.strip() for r in args.robots.split(",")),
    )
    channels = args.channels.split(",") if args.channels else None
    teleoperation.main(emg_path=args.emg, out=args.out, channels=channels, settings=settings,
                       seed=args.seed, duration=args.duration)
    return 0



def reproduce_teleop(args: argparse.Namespace) -> int:
    teleoperation.main(out=args.out, seed=args.seed, duration=5.0 if args.quick else None)
    return 0

def reproduce_table1(args: argparse.Namespace) -> int:
    res = table1.main(out=args.out, quick=args.quick, seed=args.seed,
                      progress=not args.no_progress, expert=args.expert.replace("-", "_"))
    sec = ", ".join(f"{k} {v:.2f} s" for k, v in res.seconds.items())
    print((Path(args.out) / "table1.md").read_text())
    print(f"wrote {args.out}/table1.json, table1.md, fig5.png, fig6.png ({sec})")
    return 0


def reproduce_human_hitting(args: argparse.Namespace) -> int:
    r = human_hitting.main(out=args.out, recordings=args.recordings, quick=args.quick,
                           seed=args.seed, progress=not args.no_progress)
    sec = ", ".join(f"{k} {v:.2f} s" for k, v in r.seconds.items())
    print(f"wrote {args.out}/human_hitting.json, fig9_human_hitting.png ({sec})")
    return 0


#: Studies of ``impedance-transfer reproduce NAME``: name -> (help, runner(args) -> exit code).
#: Add a study by adding one entry.
REPRODUCE_STUDIES: dict = {
    "table1": ("Sec. IV-A simulation study: Table I, Figs. 5-6", reproduce_table1),
    "human-hitting": (
        "Sec. IV-C: learning from recorded human hitting, transfer to the Edinburgh SEA, Fig. 9",
        reproduce_human_hitting,
    ),
    "teleop": ("Sec. IV-B teleoperation study: Fig. 7", reproduce_teleop),
}


def add_reproduce(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "reproduce",
        help="reproduce a study of the paper: "
        + "; ".join(f"{k} ({v[0]})" for k, v in REPRODUCE_STUDIES.items()),
    )
    p.add_argument("study", choices=sorted(REPRODUCE_STUDIES), help="which study")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out)")
    p.add_argument("--quick", action="store_true", help="reduced study for CI")
    p.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--recordings", type=Path, default=None,
                   help="human-hitting: folder of .csv/.npz recordings (default: synthetic)")
    p.add_argument("--expert", choices=("printed", "paper-cost"), default="printed",
                   help="table1: the expert wrist, with the paper's printed parameters "
                   "(default) or with g_r fitted to the paper's expert cost -0.026")
    p.set_defaults(func=lambda a: REPRODUCE_STUDIES[a.study][1](a))


# Registered subcommands, in help order.
SUBCOMMANDS = [add_ranges, add_reproduce, add_teleop]
DEFAULT_COMMAND = ["reproduce", "table1"]  # the paper's central study on defaults


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="impedance-transfer",
        description="Transfer human impedance behaviour to variable impedance actuators "
        "(Howard et al., IEEE T-RO 2013). Without a command, runs the default job.",
    )
    sub = parser.add_subparsers(dest="command")
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv or DEFAULT_COMMAND)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    return int(args.func(args) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
