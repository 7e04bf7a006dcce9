"""The command line: the default job, per-study options, one-line input errors (exit status 2)
with --debug tracebacks, --version, stdout for results and stderr for status."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from impedance_transfer import cli
from impedance_transfer.cli import main
from impedance_transfer.plants import REGISTRY


def run_cli(*argv: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """``python -m impedance_transfer ARGV`` in a subprocess."""
    env = dict(os.environ)
    # the subprocess imports the same impedance_transfer as this process (installed or python/)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return subprocess.run(
        [sys.executable, "-m", "impedance_transfer", *argv],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def assert_one_line_error(proc: subprocess.CompletedProcess, *names: str) -> str:
    """Exit status 2, no traceback, one stderr line that names each of ``names``."""
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for n in names:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def main_in_process(argv: list[str], capsys) -> subprocess.CompletedProcess:
    """``main(argv)`` in this process, as a CompletedProcess (argparse's exit included)."""
    try:
        code = main(argv)
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return subprocess.CompletedProcess(argv, code, out, err)


def test_default_job_writes_ranges_and_figure(tmp_path, capsys) -> None:
    assert main(["ranges", "--out", str(tmp_path), "--grid", "11"]) == 0
    report = json.loads((tmp_path / "ranges.json").read_text())
    assert set(report) == set(REGISTRY)
    for name, cls in REGISTRY.items():
        r = cls().ranges()
        np.testing.assert_allclose(report[name]["k_max"], r.k_max)
    png = (tmp_path / "ranges.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    out, err = capsys.readouterr()
    assert "maccepa" in out and "wrote" not in out  # the table on stdout
    assert "wrote" in err and str(tmp_path.resolve()) in err  # status on stderr


def test_no_command_runs_the_table1_study(monkeypatch, tmp_path) -> None:
    """`impedance-transfer` alone dispatches to the main job, reproduce table1."""
    seen = {}

    def fake(args):
        seen["study"], seen["out"], seen["level"] = args.study, args.out, args.log_level
        return 0

    monkeypatch.setitem(
        cli.REPRODUCE_STUDIES, "table1", cli.Study("stub for dispatch", cli.add_table1, fake)
    )
    assert cli.main([]) == 0
    assert seen == {"study": "table1", "out": Path("out"), "level": logging.INFO}
    assert cli.main(["-v"]) == 0  # global options alone still run the default job
    assert seen["level"] == logging.DEBUG


def test_verbosity_options_set_the_log_level(capsys) -> None:
    p = cli.build_parser()
    assert p.parse_args(["ranges"]).log_level == logging.INFO
    assert p.parse_args(["-q", "ranges"]).log_level == logging.WARNING
    assert p.parse_args(["ranges", "--quiet"]).log_level == logging.WARNING  # after, too
    assert p.parse_args(["-v", "ranges"]).log_level == logging.DEBUG
    args = p.parse_args(["-q", "reproduce", "table1"])
    assert not cli._progress(args)  # no progress bar either
    log = logging.getLogger("impedance_transfer.studies.ranges")
    cli.configure_logging(logging.WARNING)
    log.info("status")
    log.warning("a warning")
    assert capsys.readouterr().err == "a warning\n"
    cli.configure_logging(logging.INFO)
    log.info("status")
    assert capsys.readouterr() == ("", "status\n")  # status on stderr, never stdout


def test_version_from_package_metadata() -> None:
    import impedance_transfer

    proc = run_cli("--version")
    assert proc.returncode == 0
    assert proc.stdout.strip() == f"impedance-transfer {impedance_transfer.__version__}"
    from importlib.metadata import PackageNotFoundError, version

    try:
        expected = version("impedance-transfer")
    except PackageNotFoundError:  # a source tree on PYTHONPATH, not installed
        expected = "0+unknown"
    assert impedance_transfer.__version__ == expected


# -- each study has its own options; teleop is one command under two names -----------------


def test_studies_have_their_own_options() -> None:
    p = cli.build_parser()
    with pytest.raises(SystemExit) as e:
        p.parse_args(["reproduce", "table1", "--recordings", "x"])
    assert e.value.code == 2
    args = p.parse_args(["reproduce", "human-hitting", "--recordings", "."])
    assert args.recordings == Path(".")
    with pytest.raises(SystemExit):
        p.parse_args(["reproduce", "human-hitting", "--expert", "printed"])
    with pytest.raises(SystemExit):
        p.parse_args(["ranges", "--quick"])


def test_table1_rejects_recordings_naming_the_option() -> None:
    line = assert_one_line_error(
        run_cli("reproduce", "table1", "--recordings", "somewhere"),
        "reproduce table1",
        "--recordings",
    )
    assert "unrecognized" in line


def test_teleop_is_reproduce_teleop() -> None:
    p = cli.build_parser()
    top = p._subparsers._group_actions[0].choices
    reproduce = top["reproduce"]._subparsers._group_actions[0].choices
    assert top["teleop"] is reproduce["teleop"]  # one parser under both names
    a = p.parse_args(["teleop", "--duration", "2", "--robots", "maccepa", "--quick"])
    b = p.parse_args(["reproduce", "teleop", "--duration", "2", "--robots", "maccepa", "--quick"])
    assert {k: v for k, v in vars(a).items() if k != "command"} == {
        k: v for k, v in vars(b).items() if k != "command"
    }


# -- errors in the user's input: one line, exit status 2 -------------------------------------


@pytest.fixture
def bad_files(tmp_path):
    good = tmp_path / "emg.csv"
    t = np.arange(400) / 500.0
    rows = "\n".join(f"{a:.6f},{np.sin(40 * a):.6f},{np.cos(40 * a):.6f}" for a in t)
    good.write_text("time,flexor,extensor\n" + rows + "\n")
    corrupt = tmp_path / "corrupt.npz"
    corrupt.write_bytes(b"PK\x03\x04 definitely not a zip archive")
    latin1 = tmp_path / "latin1.csv"
    latin1.write_bytes("time,fléxor\n0,1\n".encode("latin-1"))
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    return {"good": good, "corrupt": corrupt, "latin1": latin1, "file": a_file, "dir": tmp_path}


@pytest.mark.parametrize(
    "argv, names",
    [
        (["ranges", "--grid", "0"], ["ranges", "--grid"]),
        (["ranges", "--grid", "many"], ["--grid"]),
        (["teleop", "--duration", "-1"], ["--duration"]),
        (["teleop", "--duration", "inf"], ["--duration"]),
        (["teleop", "--servo-alpha", "0"], ["--servo-alpha"]),
        (["teleop", "--rate-limit", "-2"], ["--rate-limit"]),
        (["teleop", "--robots", "maccepa,r2d2"], ["--robots", "r2d2"]),
        (["teleop", "--channels", "flexor"], ["--channels"]),
        (["teleop", "--emg", "{dir}/missing.csv"], ["--emg", "missing.csv"]),
        (["teleop", "--emg", "{corrupt}"], ["--emg", "corrupt.npz"]),
        (["teleop", "--emg", "{latin1}"], ["--emg", "latin1.csv", "UTF-8"]),
        (["teleop", "--emg", "{good}", "--channels", "flexor,biceps"], ["--channels", "biceps"]),
        (["teleop", "--out", "{file}/out"], ["--out", "a_file"]),
        (["reproduce", "table1", "--out", "{file}"], ["--out", "a_file"]),
        (["reproduce", "table1", "--expert", "novice"], ["--expert", "novice"]),
        (["reproduce", "human-hitting", "--recordings", "{dir}/none"], ["--recordings", "none"]),
        (["reproduce", "human-hitting", "--recordings", "{file}"], ["--recordings", "a_file"]),
        (["reproduce", "nonsense"], ["nonsense"]),
        (["reproduce"], ["STUDY"]),
    ],
)
def test_input_errors_are_one_line(bad_files, argv, names, capsys) -> None:
    argv = [a.format(**bad_files) for a in argv]
    assert_one_line_error(main_in_process(argv, capsys), *names)


@pytest.mark.skipif(sys.platform != "linux", reason="needs /proc, where no folder can be made")
def test_an_output_folder_that_cannot_be_made_fails_before_the_study(capsys) -> None:
    # /proc passes a permission check for root, but mkdir fails there: the folder is tried
    line = assert_one_line_error(
        main_in_process(["reproduce", "arm", "--quick", "--out", "/proc/it-no-such"], capsys),
        "--out",
    )
    assert "cannot write to /proc/it-no-such" in line


def test_output_dir_leaves_no_folder_behind(tmp_path) -> None:
    from impedance_transfer.cli import output_dir

    assert output_dir(str(tmp_path / "new" / "a")) == tmp_path / "new" / "a"
    assert not (tmp_path / "new").exists()  # the study creates it when it writes


def test_grid_zero_fails_before_writing(tmp_path) -> None:
    """In a subprocess: the real exit status and stderr of the installed entry point."""
    assert_one_line_error(run_cli("ranges", "--grid", "0", "--out", str(tmp_path / "o")), "--grid")
    assert not (tmp_path / "o").exists()


def test_corrupt_recordings_folder_names_the_file(tmp_path, capsys) -> None:
    rec = tmp_path / "rec"
    rec.mkdir()
    (rec / "trial1.csv").write_text("time,angle\n0,0\n")  # no EMG columns
    line = assert_one_line_error(
        main_in_process(
            [
                "reproduce",
                "human-hitting",
                "--quick",
                "--recordings",
                str(rec),
                "--out",
                str(tmp_path / "o"),
            ],
            capsys,
        ),
        "--recordings",
        "trial1.csv",
    )
    assert "EMG" in line


def test_corrupt_file_is_one_line(bad_files, capsys) -> None:
    line = assert_one_line_error(
        main_in_process(["teleop", "--emg", str(bad_files["corrupt"])], capsys),
        "--emg",
        "corrupt.npz",
    )
    assert line.startswith("impedance-transfer reproduce teleop: error: argument --emg:")


def test_debug_shows_the_traceback(bad_files) -> None:
    proc = run_cli("teleop", "--emg", str(bad_files["corrupt"]), "--debug")
    assert proc.returncode != 0
    assert "Traceback" in proc.stderr and "RecordingError" in proc.stderr


def test_debug_before_the_command(bad_files, capsys) -> None:
    with pytest.raises(ValueError, match="corrupt.npz"):
        main(["--debug", "teleop", "--emg", str(bad_files["corrupt"])])


def test_teleop_on_a_recording_writes_its_outputs(bad_files, tmp_path, capsys) -> None:
    out = tmp_path / "tele"
    assert (
        main(
            [
                "teleop",
                "--emg",
                str(bad_files["good"]),
                "--robots",
                "maccepa",
                "--no-progress",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    stdout, stderr = capsys.readouterr()
    assert "maccepa" in stdout and "emg.csv" in stdout
    assert "output folder" in stderr
    assert (out / "teleop.json").is_file() and (out / "teleop_maccepa.png").is_file()
