"""Command line interface: ``impedance-transfer [-v | -q] [--debug] [COMMAND ...]``.

Commands::

    ranges                      each plant's q0/k ranges, Fig. 3-style command maps
    reproduce table1            Sec. IV-A simulation study: Table I, Figs. 5-6
    reproduce human-hitting     Sec. IV-C: learning from human hitting, Fig. 9
    reproduce teleop            Sec. IV-B teleoperation study: Fig. 7
    reproduce arm               two-link arms: hitting and a divergent field, three robot arms
    reproduce burdet            Burdet's divergent field: robust open-loop co-contraction, delays, robots
    teleop                      the same command (the same parser) as ``reproduce teleop``
    sweep CONFIG                a study over a grid of configurations (serial, processes, Ray)

Without a command, ``reproduce table1`` runs on its defaults.

Results (the tables the studies print) go to stdout and into the output folder; status and
progress go to stderr (``logging``, tqdm), more with ``-v``, only warnings with ``-q``.
An error in the user's input (a missing or corrupt file, a bad channel name, an option out of
range, an unwritable output folder) prints one line naming the argument or file and exits with
status 2; ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import argparse
import logging
import math
import sys
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from . import __version__

log = logging.getLogger(__name__)

#: Exit status for errors in the user's input (argparse's own).
EXIT_USAGE = 2
DEFAULT_COMMAND = ["reproduce", "table1"]  # the paper's central study on defaults
QUICK_TELEOP_S = 5.0
MAX_SEED = 2**31 - 1  # fits every seed argument down to a C++ int
MAX_GRID = 1000  # `ranges --grid`: at most 10^6 points per map
MAX_WORKERS = 1024
MAX_RETRIES = 100
#: `teleop --duration`: the EMG samples a crop must hold after the study's start-up skip
#: (the tracking metrics are computed over them).
MIN_TELEOP_SAMPLES = 16  # `reproduce teleop --quick`: the first 5 s of the protocol


class InputError(ValueError):
    """Bad user input found after parsing; the message names the argument or the file."""


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line on stderr (exit status 2), not the usage."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {_one_line(message)}\n")


def _one_line(message: Any) -> str:
    return " ".join(str(message).split())


# -- argument types: each raises ArgumentTypeError, which argparse reports as
# "argument --NAME: <message>" ------------------------------------------------------------------


def int_at_least(minimum: int) -> Callable[[str], int]:
    """An argparse type: an integer >= ``minimum``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {value}")
        return value

    parse.__name__ = f"integer >= {minimum}"
    return parse


def int_in(minimum: int, maximum: int) -> Callable[[str], int]:
    """An argparse type: an integer in [minimum, maximum] (the bound on the work it asks for)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if not minimum <= value <= maximum:
            raise argparse.ArgumentTypeError(f"must be in [{minimum}, {maximum}], got {value}")
        return value

    parse.__name__ = f"integer in [{minimum}, {maximum}]"
    return parse


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


def positive_float(text: str) -> float:
    """An argparse type: a finite number > 0."""
    value = _float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def float_in(low: float, high: float, *, low_open: bool) -> Callable[[str], float]:
    """An argparse type: a finite number in (low, high] (``low_open``) or [low, high]."""

    def parse(text: str) -> float:
        value = _float(text)
        if (value <= low if low_open else value < low) or value > high:
            interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
            raise argparse.ArgumentTypeError(f"must be in {interval}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def nonnegative_float(text: str) -> float:
    """An argparse type: a finite number >= 0."""
    value = _float(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text}")
    return value


def existing_file(text: str) -> Path:
    """An argparse type: the path of an existing regular file."""
    p = Path(text)
    if not p.exists():
        raise argparse.ArgumentTypeError(f"no such file: {text}")
    if not p.is_file():
        raise argparse.ArgumentTypeError(f"not a file: {text}")
    return p


def existing_dir(text: str) -> Path:
    """An argparse type: the path of an existing folder."""
    p = Path(text)
    if not p.exists():
        raise argparse.ArgumentTypeError(f"no such folder: {text}")
    if not p.is_dir():
        raise argparse.ArgumentTypeError(f"not a folder: {text}")
    return p


def output_dir(text: str) -> Path:
    """An argparse type: a folder that exists and is writable, or can be created.

    Tried before any work, so that a study never runs to its end and then fails to save: a
    file is created and removed in it, and a folder that does not exist yet is created and
    removed again (permission bits alone do not say it, e.g. for root or under /proc).
    """
    p = Path(text)
    if p.exists() and not p.is_dir():
        raise argparse.ArgumentTypeError(f"{text} exists and is not a folder")
    parent = p
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise argparse.ArgumentTypeError(f"cannot create {text}: {parent} is not a folder")
    created = [d for d in [p, *p.parents] if not d.exists()]
    try:
        p.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=p):
            pass
    except OSError as e:
        raise argparse.ArgumentTypeError(f"cannot write to {text}: {e.strerror}") from None
    finally:
        for d in created:  # innermost first
            try:
                d.rmdir()
            except OSError:
                pass
    return p


def robot_list(text: str) -> tuple[str, ...]:
    """An argparse type: comma-separated robot names of ``plants.ROBOTS``."""
    from .plants import ROBOTS

    names = tuple(n.strip() for n in text.split(",") if n.strip())
    if not names:
        raise argparse.ArgumentTypeError("name at least one robot")
    unknown = [n for n in names if n not in ROBOTS]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"unknown robot(s) {', '.join(unknown)}; choose from {', '.join(sorted(ROBOTS))}"
        )
    return names


def channel_pair(text: str) -> list[str]:
    """An argparse type: two distinct comma-separated channel names (flexor, extensor)."""
    names = [n.strip() for n in text.split(",")]
    if len(names) != 2 or not all(names) or names[0] == names[1]:
        raise argparse.ArgumentTypeError(
            f"expected two distinct names FLEXOR,EXTENSOR, got {text!r}"
        )
    return names


# -- options shared by every command --------------------------------------------------------


def _global_options(with_defaults: bool) -> argparse.ArgumentParser:
    """-v/-q/--debug, accepted before the command (with defaults) and after it (suppressed
    defaults, so that a value given before is kept)."""
    p = argparse.ArgumentParser(add_help=False)
    d: dict[str, Any] = {} if with_defaults else {"default": argparse.SUPPRESS}
    level = p.add_mutually_exclusive_group()
    level.add_argument(
        "-v",
        "--verbose",
        dest="log_level",
        action="store_const",
        const=logging.DEBUG,
        help="more status on stderr",
        **d,
    )
    level.add_argument(
        "-q",
        "--quiet",
        dest="log_level",
        action="store_const",
        const=logging.WARNING,
        help="only warnings and errors on stderr",
        **d,
    )
    p.add_argument(
        "--debug",
        action="store_true",
        help="show the traceback of an error instead of one line",
        **d,
    )
    if with_defaults:
        p.set_defaults(log_level=logging.INFO, debug=False)
    return p


def _study_options(p: argparse.ArgumentParser, *, seed_help: str = "random seed") -> None:
    p.add_argument(
        "--out", type=output_dir, default=Path("out"), help="output folder (default: out)"
    )
    p.add_argument("--quick", action="store_true", help="reduced study (tests, CI)")
    p.add_argument(
        "--seed",
        type=int_in(0, MAX_SEED),
        default=0,
        help=f"{seed_help}, in [0, 2^31 - 1] (default: 0)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _progress(args: argparse.Namespace) -> bool:
    return not args.no_progress and args.log_level <= logging.INFO


def _wrote(paths: Sequence[Path], out: Path) -> None:
    log.info("wrote %s (output folder: %s)", ", ".join(str(p) for p in paths), Path(out).resolve())


# -- ranges ---------------------------------------------------------------------------------


def add_ranges(sub: argparse._SubParsersAction[Any], common: argparse.ArgumentParser) -> None:
    p = sub.add_parser(
        "ranges",
        parents=[common],
        help="print each plant's admissible q0/k ranges and draw q0 and k over the command box",
    )
    p.add_argument(
        "--out", type=output_dir, default=Path("out"), help="output folder (default: out)"
    )
    p.add_argument(
        "--grid",
        type=int_in(2, MAX_GRID),
        default=61,
        help=f"grid points per command axis in the maps (2 to {MAX_GRID}, default 61)",
    )
    p.set_defaults(func=run_ranges, parser=p)


def run_ranges(args: argparse.Namespace) -> int:
    from .studies import ranges

    report, maps = ranges.run(args.grid)
    print(ranges.table(report))
    _wrote(list(ranges.write(report, maps, args.out).values()), args.out)
    return 0


# -- reproduce STUDY ------------------------------------------------------------------------


def add_table1(p: argparse.ArgumentParser) -> None:
    _study_options(p, seed_help="seed of the start states")
    p.add_argument(
        "--expert",
        choices=("paper-cost", "printed"),
        default="paper-cost",
        help="the expert wrist: g_r fitted to the paper's expert cost -0.026 (default; the "
        "single correction of a printed value that best reproduces Table I, "
        "docs/studies/sweep-parameter-off.md) or the parameters as printed",
    )
    p.add_argument(
        "--no-printed",
        action="store_true",
        help="with --expert paper-cost, skip the printed-parameter table run beside it "
        "(into OUT/printed)",
    )


def reproduce_table1(args: argparse.Namespace) -> int:
    from .studies import table1

    regimes = [args.expert.replace("-", "_")]
    if regimes[0] == "paper_cost" and not args.no_printed:
        regimes.append("printed")  # the parameters as printed, beside the corrected expert
    paths_all: list[Path] = []
    for i, regime in enumerate(regimes):
        s = (
            table1.Table1Settings.quick(args.seed, expert=regime)
            if args.quick
            else table1.Table1Settings(seed=args.seed, expert=regime)
        )
        s.validate()
        res = table1.run(s, progress=_progress(args))
        paths = table1.write(res, args.out if i == 0 else Path(args.out) / regime)
        if i > 0:
            print(f"\n## Beside it: the expert with the parameters as printed ({paths['md']})\n")
        print(paths["md"].read_text())
        log.info(
            "seconds (%s): %s", regime, ", ".join(f"{k} {v:.2f}" for k, v in res.seconds.items())
        )
        paths_all += list(paths.values())
    _wrote(paths_all, args.out)
    return 0


def add_human_hitting(p: argparse.ArgumentParser) -> None:
    _study_options(p, seed_help="seed of the synthetic experiment")
    p.add_argument(
        "--recordings",
        type=existing_dir,
        default=None,
        help="folder of .csv/.npz hitting trials (default: the synthetic experiment)",
    )


def reproduce_human_hitting(args: argparse.Namespace) -> int:
    from .emg.io import RecordingError
    from .studies import human_hitting

    s = (
        human_hitting.HumanHittingSettings.quick(args.seed)
        if args.quick
        else human_hitting.HumanHittingSettings.default(args.seed)
    )
    if args.recordings is not None:
        s = s.with_recordings(args.recordings)
    try:
        r = human_hitting.run(s, progress=_progress(args))
    except RecordingError as e:
        raise InputError(f"argument --recordings: {e}") from e
    paths = human_hitting.write(r, args.out)
    print(human_hitting.table(r))
    log.info("seconds: %s", ", ".join(f"{k} {v:.2f}" for k, v in r.seconds.items()))
    _wrote(list(paths.values()), args.out)
    return 0


def add_teleop(p: argparse.ArgumentParser) -> None:
    _study_options(p, seed_help="seed of the synthetic EMG")
    p.add_argument(
        "--emg",
        type=existing_file,
        default=None,
        help="EMG recording (.csv, .npz, .xdf, or BioPatRec .mat); default: the "
        "built-in synthetic 25 s protocol",
    )
    p.add_argument(
        "--channels",
        type=channel_pair,
        default=None,
        help="FLEXOR,EXTENSOR channel names in the recording (default: "
        "flexor,extensor; BioPatRec: ch3,ch1)",
    )
    p.add_argument(
        "--duration",
        type=positive_float,
        default=None,
        help=f"use only the first DURATION s of the EMG (--quick: {QUICK_TELEOP_S:g})",
    )
    p.add_argument("--no-servo", action="store_true", help="simulate without servo lag")
    p.add_argument(
        "--servo-alpha",
        type=float_in(0.0, 1e4, low_open=True),
        default=25.0,
        help="servo bandwidth alpha [1/s], in (0, 10^4] (default 25: lag about 2/alpha = 80 ms)",
    )
    p.add_argument(
        "--rate-limit",
        type=float_in(0.0, 1e6, low_open=False),
        default=2 * math.pi,
        help="largest commanded servo speed [rad/s], in [0, 10^6] (default 2 pi; 0 = unlimited)",
    )
    p.add_argument(
        "--kappa-p",
        type=float_in(0.0, 1e6, low_open=True),
        default=50.0,
        help="tracking gain of eq. 18 [1/s], in (0, 10^6] (default 50)",
    )
    p.add_argument(
        "--robots",
        type=robot_list,
        default=("maccepa", "edinburgh_sea"),
        help="comma-separated robots to track (default: maccepa,edinburgh_sea)",
    )


def reproduce_teleop(args: argparse.Namespace) -> int:
    from . import emg
    from .studies import teleoperation

    settings = teleoperation.TeleopSettings(
        servo=not args.no_servo,
        servo_alpha=args.servo_alpha,
        rate_limit=None if args.rate_limit == 0 else args.rate_limit,
        kappa_p=args.kappa_p,
        robots=tuple(args.robots),
    )
    if args.emg is None:
        inp = teleoperation.synthetic_input(seed=args.seed, settings=settings.filter)
    else:
        try:
            src = emg.read_emg(args.emg)
        except emg.RecordingError as e:
            raise InputError(f"argument --emg: {e}") from e
        if args.channels is not None:
            missing = [c for c in args.channels if c not in src.channels]
            if missing:
                raise InputError(
                    f"argument --channels: {', '.join(missing)} not in {args.emg}, whose "
                    f"channels are {', '.join(src.channels)}"
                )
        inp = teleoperation.load_emg_input(src, args.channels, settings.filter)
    duration = (
        args.duration if args.duration is not None else (QUICK_TELEOP_S if args.quick else None)
    )
    if duration is not None:
        # the metrics start after the start-up skip; they need samples after it
        shortest = settings.skip + MIN_TELEOP_SAMPLES / inp.recording.fs
        if duration < shortest:
            raise InputError(
                f"argument --duration: {duration:g} s is shorter than the study's start-up "
                f"skip ({settings.skip:g} s) and {MIN_TELEOP_SAMPLES} EMG samples after it at "
                f"{inp.recording.fs:g} Hz: at least {shortest:g} s"
            )
        inp = inp.cropped(duration)
    res = teleoperation.run(inp, settings, progress=_progress(args))
    paths = teleoperation.write(res, args.out)
    print(teleoperation.table(res))
    _wrote(list(paths.values()), args.out)
    return 0


def add_arm(p: argparse.ArgumentParser) -> None:
    _study_options(p, seed_help="seed of the start states and the rollout noise")
    p.add_argument(
        "--learner",
        choices=("kkt", "mwal"),
        default="kkt",
        help="whose weights the inverse-optimal route uses: inverse KKT (default) or MWAL; "
        "the other's are in the table beside them (docs/ioc.md)",
    )
    p.add_argument(
        "--mujoco",
        action="store_true",
        help="add the MuJoCo column: each route's hit against a real ball (needs the "
        "[mujoco] extra; docs/mujoco.md)",
    )


def reproduce_arm(args: argparse.Namespace) -> int:
    from .studies import arm

    if args.mujoco:
        from .mujoco.engines import require_mujoco

        require_mujoco()  # before the study's minutes, not after them

    s = (
        arm.ArmStudySettings.quick(args.seed, learner=args.learner, mujoco=args.mujoco)
        if args.quick
        else arm.ArmStudySettings(seed=args.seed, learner=args.learner, mujoco=args.mujoco)
    )
    s.validate()
    res = arm.run(s, progress=_progress(args))
    paths = arm.write(res, args.out)
    print(paths["md"].read_text())
    log.info("seconds: %s", ", ".join(f"{k} {v:.2f}" for k, v in res.seconds.items()))
    _wrote(list(paths.values()), args.out)
    return 0


def add_burdet(p: argparse.ArgumentParser) -> None:
    _study_options(p, seed_help="seed of the planners' draws and of the rollout noise")


def reproduce_burdet(args: argparse.Namespace) -> int:
    from .studies import burdet

    s = (
        burdet.BurdetSettings.quick(args.seed)
        if args.quick
        else burdet.BurdetSettings(seed=args.seed)
    )
    s.validate()
    res = burdet.run(s)
    paths = burdet.write(res, args.out)
    print(paths["md"].read_text())
    _wrote(list(paths.values()), args.out)
    return 0


class Study(NamedTuple):
    """One ``reproduce`` study: its help line, its options, its runner (args -> exit code)."""

    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


#: Studies of ``impedance-transfer reproduce NAME``. Add a study by adding one entry.
REPRODUCE_STUDIES: dict[str, Study] = {
    "table1": Study("Sec. IV-A simulation study: Table I, Figs. 5-6", add_table1, reproduce_table1),
    "human-hitting": Study(
        "Sec. IV-C: learning from recorded human hitting, transfer to the Edinburgh SEA, Fig. 9",
        add_human_hitting,
        reproduce_human_hitting,
    ),
    "teleop": Study(
        "Sec. IV-B teleoperation study: EMG -> human q0, k -> tracked by the "
        "simulated MACCEPA and Edinburgh SEA, Fig. 7",
        add_teleop,
        reproduce_teleop,
    ),
    "arm": Study(
        "two-link arms: hitting in the plane and reaching through a divergent field, human arm "
        "-> coupled VSA, MACCEPA and qbmove arms by the three routes",
        add_arm,
        reproduce_arm,
    ),
    "burdet": Study(
        "Burdet et al. (2001): selective co-contraction in a divergent field from the robust "
        "open-loop plan, scored with delayed feedback, transferred to the robot arms",
        add_burdet,
        reproduce_burdet,
    ),
}
#: Top-level commands that are ``reproduce`` studies under another name (same parser).
ALIASES = {"teleop": "teleop"}


def _dispatch(args: argparse.Namespace) -> int:
    return REPRODUCE_STUDIES[args.study].run(args)


def add_reproduce(sub: argparse._SubParsersAction[Any], common: argparse.ArgumentParser) -> None:
    p = sub.add_parser(
        "reproduce",
        parents=[common],
        help="reproduce a study of the paper",
        description="Reproduce a study of the paper; each has its own options "
        "(impedance-transfer reproduce STUDY --help).",
    )
    studies = p.add_subparsers(dest="study", metavar="STUDY", required=True)
    for name, study in REPRODUCE_STUDIES.items():
        sp = studies.add_parser(name, parents=[common], help=study.help, description=study.help)
        study.add_arguments(sp)
        sp.set_defaults(func=_dispatch, study=name, parser=sp)
    for alias, name in ALIASES.items():
        sub.add_parser(alias, help=f"the same command as `reproduce {name}`")
        sub.choices[alias] = studies.choices[name]  # one parser under both names


# -- sweep CONFIG ---------------------------------------------------------------------------


def add_sweep(sub: argparse._SubParsersAction[Any], common: argparse.ArgumentParser) -> None:
    from .sweep.config import shipped_names

    p = sub.add_parser(
        "sweep",
        parents=[common],
        help="run a study over a list or grid of configurations (resumable; serial, local "
        "processes or Ray)",
        description="Run the study of a sweep specification over its configurations. Each "
        "finished configuration is stored under OUT/records by its content hash, so a sweep "
        "that is stopped and started again runs only the rest. Results: OUT/results.json, "
        ".csv (and .parquet with pyarrow), and the study's report. Exit status 1 if a "
        "configuration failed (its error is in the results).",
    )
    p.add_argument(
        "config",
        metavar="CONFIG",
        help="sweep specification (.toml), or a shipped one by name: " + ", ".join(shipped_names()),
    )
    p.add_argument(
        "--backend",
        choices=("serial", "process", "ray"),
        default="process",
        help="where the configurations run (default: process)",
    )
    p.add_argument(
        "--address",
        default=None,
        help="Ray cluster to connect to (HOST:PORT, ray://HOST:PORT or auto; --backend ray); "
        "default: start a local cluster",
    )
    p.add_argument(
        "--workers",
        type=int_in(1, MAX_WORKERS),
        default=None,
        help=f"worker processes, or CPUs of a local Ray cluster (1 to {MAX_WORKERS}; default: "
        "the CPU count)",
    )
    p.add_argument("--out", type=output_dir, required=True, help="output folder (the store)")
    p.add_argument("--quick", action="store_true", help="the specification's reduced sweep")
    p.add_argument(
        "--retry-failed", action="store_true", help="run stored failed configurations again"
    )
    p.add_argument(
        "--max-retries",
        type=int_in(0, MAX_RETRIES),
        default=None,
        help=f"retries of a configuration whose worker process died (0 to {MAX_RETRIES}; "
        "default: the spec's, 2)",
    )
    p.add_argument("--no-report", action="store_true", help="write the results table only")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run_sweep_command, parser=p)


def run_sweep_command(args: argparse.Namespace) -> int:
    from .sweep import load_spec, make_backend, run_sweep
    from .sweep.registry import resolve_report

    spec = load_spec(args.config, quick=args.quick)
    retries = spec.max_retries if args.max_retries is None else args.max_retries
    if args.address is not None and args.backend != "ray":
        raise InputError("argument --address: only with --backend ray")
    with make_backend(args.backend, args.workers, args.address, retries) as backend:
        res = run_sweep(
            spec, args.out, backend, progress=_progress(args), retry_failed=args.retry_failed
        )
    paths = [p for k, p in res.paths.items() if k != "manifest"]
    report = None if args.no_report else resolve_report(spec.study)
    if report is not None and res.ok:
        made = report(res.records, args.out)
        paths += list(made.values())
        md = made.get("md")
        if md is not None:
            print(md.read_text())
    print(
        f"{spec.label}: {len(res.records)} configurations, {res.executed} run, {res.resumed} "
        f"resumed, {res.failed} failed ({res.seconds:.1f} s)"
    )
    _wrote(paths, args.out)
    return 1 if res.failed else 0


# Registered subcommands, in help order.
SUBCOMMANDS = [add_ranges, add_reproduce, add_sweep]


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``impedance-transfer``."""
    parser = Parser(
        prog="impedance-transfer",
        description="Transfer human impedance behaviour to variable impedance actuators "
        "(Howard et al., IEEE T-RO 2013). Without a command, runs `reproduce table1`.",
        parents=[_global_options(with_defaults=True)],
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    common = _global_options(with_defaults=False)
    for add in SUBCOMMANDS:
        add(sub, common)
    return parser


def configure_logging(level: int) -> None:
    """Status of the package's loggers to stderr at ``level`` (replaces earlier handlers)."""
    handler = logging.StreamHandler(sys.stderr)
    fmt = "%(levelname)s %(name)s: %(message)s" if level <= logging.DEBUG else "%(message)s"
    handler.setFormatter(logging.Formatter(fmt))
    pkg = logging.getLogger("impedance_transfer")
    pkg.handlers[:] = [handler]
    pkg.setLevel(level)
    pkg.propagate = False


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv`` (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0 on success, 2 for an error in the user's input (one line on
        stderr naming the argument or file; with ``--debug`` the exception propagates).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args, rest = parser.parse_known_args(argv)
    if args.command is None:
        args, rest = parser.parse_known_args(argv + DEFAULT_COMMAND)
    if rest:  # named by the (sub)command that was given them
        args.parser.error(f"unrecognized arguments: {' '.join(rest)}")
    configure_logging(args.log_level)
    import matplotlib

    matplotlib.use("Agg")  # files only; chosen here, before anything imports pyplot
    if args.debug:
        return int(args.func(args) or 0)
    try:
        return int(args.func(args) or 0)
    except (InputError, ValueError, TypeError, OSError, ImportError) as e:
        # bad input (a ValueError such as RecordingError names the file), an unwritable
        # path, a missing optional dependency (pyxdf for .xdf)
        print(
            f"{args.parser.prog}: error: {_one_line(e)} (--debug shows the traceback)",
            file=sys.stderr,
        )
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{args.parser.prog}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
