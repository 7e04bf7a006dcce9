"""The installed C++ package (CMake configuration, impedance_transfer::core), the target
profiles the Python side writes for it, and the controller example built against it."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from impedance_transfer import CoupledVsaArm, HumanArm, HumanWrist, Maccepa, cpp_package
from impedance_transfer.profiles import (
    read_profile,
    sweep_profile,
    transferred_profile,
    write_profile,
)

ROOT = Path(__file__).resolve().parents[1]
VERSION = re.search(r'^version = "([^"]+)"', (ROOT / "pyproject.toml").read_text(), re.M)[1]


# -- profiles ---------------------------------------------------------------------------------
def test_profile_round_trip_is_exact(tmp_path: Path) -> None:
    robot = CoupledVsaArm()
    phi = sweep_profile(robot, 0.05, 1e-3)
    path = write_profile(tmp_path / "p.csv", robot, phi, dt=1e-3)
    prof = read_profile(path)
    assert prof.plant == "coupled_vsa_arm"
    assert prof.names == robot.feature_names
    np.testing.assert_array_equal(prof.phi, phi)
    np.testing.assert_array_equal(prof.t, 1e-3 * np.arange(phi.shape[0]))


def test_sweep_profile_stays_inside_the_ranges() -> None:
    robot = Maccepa()
    r = robot.ranges()
    phi = sweep_profile(robot, 2.0, 1e-3)
    assert phi.shape == (2001, 2)
    lo, hi = r.lower + 0.1 * r.span - 1e-12, r.upper - 0.1 * r.span + 1e-12
    assert np.all(phi >= lo) and np.all(phi <= hi)
    assert np.all(np.ptp(phi, axis=0) > 1.5 * 0.8 * 0.5 * r.span)  # it sweeps


def test_transferred_profile_is_the_same_fraction_of_each_range() -> None:
    robot, human = Maccepa(), HumanWrist()
    u = np.c_[np.linspace(0, 1, 50), np.linspace(1, 0, 50)]
    phi = transferred_profile(robot, human, u)
    np.testing.assert_allclose(
        robot.ranges().normalise(phi), human.ranges().normalise(human.features(u)), atol=1e-12
    )
    with pytest.raises(ValueError, match="same number of joints"):
        transferred_profile(robot, HumanArm(), np.zeros((3, 6)))


@pytest.mark.parametrize(
    ("phi", "kw", "match"),
    [
        (np.zeros((5, 3)), {"dt": 1e-3}, r"phi must have shape \(N >= 2, 2\)"),
        (np.zeros((1, 2)), {"dt": 1e-3}, "N >= 2"),
        (np.array([[0.0, 1.0], [np.nan, 1.0]]), {"dt": 1e-3}, r"phi\[1, 0\] \(q0\) must be finite"),
        (np.zeros((3, 2)), {}, "exactly one of dt"),
        (np.zeros((3, 2)), {"dt": -1.0}, "dt must be"),
        (np.zeros((3, 2)), {"t": [0.0, 0.2, 0.1]}, r"t\[2\] = 0.1 <= t\[1\]"),
        (np.zeros((3, 2)), {"t": [-1.0, 0.2, 0.3]}, r"t\[0\] must be >= 0"),
    ],
)
def test_write_profile_rejects_bad_input(tmp_path: Path, phi, kw, match) -> None:
    with pytest.raises(ValueError, match=match):
        write_profile(tmp_path / "p.csv", Maccepa(), phi, **kw)
    assert not (tmp_path / "p.csv").exists()


def test_read_profile_names_the_bad_line(tmp_path: Path) -> None:
    path = write_profile(tmp_path / "p.csv", Maccepa(), np.zeros((3, 2)), dt=0.1)
    lines = path.read_text().splitlines()
    lines[4] = "0.1,abc,0"
    path.write_text("\n".join(lines))
    with pytest.raises(ValueError, match=r"p.csv:5: not a number"):
        read_profile(path)
    path.write_text("t,q0,k\n0,0,0\n")
    with pytest.raises(ValueError, match="not a target profile"):
        read_profile(path)


# -- the package's location -------------------------------------------------------------------
def test_python_m_cmake_dir() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "impedance_transfer", "--cmake-dir"], capture_output=True, text=True
    )
    package = Path(cpp_package.__file__).parent
    if (package / "share").is_dir():  # an installed wheel
        assert out.returncode == 0, out.stderr
        folder = Path(out.stdout.strip())
        assert folder == Path(cpp_package.cmake_dir())
        assert (folder / "impedance_transferConfig.cmake").is_file()
        assert (folder / "impedance_transferConfigVersion.cmake").is_file()
        assert (Path(cpp_package.include_dir()) / "impedance_transfer" / "tracker.hpp").is_file()
    else:  # a source tree on PYTHONPATH: one line, exit 2
        assert out.returncode == 2
        assert out.stdout == ""
        assert len(out.stderr.strip().splitlines()) == 1
        assert "not an installed wheel" in out.stderr
        with pytest.raises(FileNotFoundError, match="pip install"):
            cpp_package.cmake_dir()


# -- a plain CMake install --------------------------------------------------------------------
def _cmake() -> str:
    exe = shutil.which("cmake")
    if exe is None:
        pytest.skip("cmake is not installed (pip install cmake)")
    return exe


def _eigen_prefix() -> str:
    for p in sys.path:
        prefix = Path(p) / "cmeel.prefix"
        if (prefix / "share" / "eigen3" / "cmake" / "Eigen3Config.cmake").is_file():
            return str(prefix)
    pytest.skip("no Eigen3 CMake package (pip install cmeel-eigen)")


@pytest.fixture(scope="module")
def prefix(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The repository installed with a plain `cmake --install` (no extension)."""
    cmake = _cmake()
    _eigen_prefix()  # the configuration needs Eigen
    base = tmp_path_factory.mktemp("install")
    build, prefix = base / "build", base / "prefix"
    subprocess.run(
        [cmake, "-S", str(ROOT), "-B", str(build), "-DIT_BUILD_PYTHON=OFF",
         f"-DPython_EXECUTABLE={sys.executable}"],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    subprocess.run(
        [cmake, "--install", str(build), "--prefix", str(prefix)],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    return prefix


def _consumer(tmp: Path, body: str, *args: str) -> subprocess.CompletedProcess[str]:
    (tmp / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.18)\nproject(consumer LANGUAGES NONE)\n" + body
    )
    return subprocess.run(
        [_cmake(), "-S", str(tmp), "-B", str(tmp / "build"), *args],
        capture_output=True, text=True,
    )  # fmt: skip


def test_install_layout(prefix: Path) -> None:
    headers = {p.relative_to(prefix / "include").as_posix() for p in prefix.rglob("*.hpp")}
    source = {
        p.relative_to(ROOT / "cpp" / "include").as_posix()
        for p in (ROOT / "cpp" / "include").rglob("*.hpp")
    }
    assert headers == source
    cmake_dir = prefix / "share" / "cmake" / "impedance_transfer"
    names = {p.name for p in cmake_dir.iterdir()}
    assert {"impedance_transferConfig.cmake", "impedance_transferConfigVersion.cmake"} <= names
    assert (
        f'set(PACKAGE_VERSION "{VERSION}")'
        in (cmake_dir / "impedance_transferConfigVersion.cmake").read_text()
    )


def test_consumer_gets_the_target(prefix: Path, tmp_path: Path) -> None:
    out = _consumer(
        tmp_path,
        "find_package(impedance_transfer CONFIG REQUIRED)\n"
        "foreach(p INTERFACE_INCLUDE_DIRECTORIES INTERFACE_LINK_LIBRARIES INTERFACE_COMPILE_FEATURES)\n"
        '  get_target_property(v impedance_transfer::core ${p})\n  message(STATUS "${p}=${v}")\n'
        "endforeach()\n"
        'message(STATUS "VERSION=${impedance_transfer_VERSION}")\n',
        f"-DCMAKE_PREFIX_PATH={prefix};{_eigen_prefix()}",
    )
    assert out.returncode == 0, out.stderr
    props = dict(re.findall(r"-- (\w+)=(.*)", out.stdout))
    assert Path(props["INTERFACE_INCLUDE_DIRECTORIES"]) == prefix / "include"
    assert props["INTERFACE_LINK_LIBRARIES"] == "Eigen3::Eigen"
    assert props["INTERFACE_COMPILE_FEATURES"] == "cxx_std_17"
    assert props["VERSION"] == VERSION


@pytest.mark.parametrize(
    ("request_version", "found"), [("0.1", True), ("0.2", False), ("1.0", False)]
)
def test_version_compatibility(
    prefix: Path, tmp_path: Path, request_version: str, found: bool
) -> None:
    out = _consumer(
        tmp_path,
        f"find_package(impedance_transfer {request_version} CONFIG QUIET)\n"
        'message(STATUS "FOUND=${impedance_transfer_FOUND}")\n',
        f"-DCMAKE_PREFIX_PATH={prefix};{_eigen_prefix()}",
    )
    assert out.returncode == 0, out.stderr
    assert f"FOUND={'1' if found else '0'}" in out.stdout


def test_missing_eigen_is_named(prefix: Path, tmp_path: Path) -> None:
    out = _consumer(
        tmp_path,
        "find_package(impedance_transfer CONFIG REQUIRED)\n",
        f"-DCMAKE_PREFIX_PATH={prefix}",
        "-DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON",
    )
    assert out.returncode != 0
    assert "impedance_transfer needs Eigen 3.4" in out.stderr
    assert "cmeel-eigen" in out.stderr


@pytest.mark.slow
def test_controller_example_runs(prefix: Path, tmp_path: Path) -> None:
    """Builds examples/cpp_controller against the plain install and runs it for 1 s."""
    build = tmp_path / "controller"
    subprocess.run(
        [_cmake(), "-S", str(ROOT / "examples" / "cpp_controller"), "-B", str(build),
         f"-DCMAKE_PREFIX_PATH={prefix};{_eigen_prefix()}"],
        check=True, capture_output=True, text=True,
    )  # fmt: skip
    subprocess.run([_cmake(), "--build", str(build)], check=True, capture_output=True, text=True)
    t = 1e-3 * np.arange(2001)
    for robot, human in ((Maccepa(), HumanWrist()), (CoupledVsaArm(), HumanArm())):
        pairs = human.S // 2
        u = np.column_stack(
            [
                0.5 + s * 0.3 * np.sin(2 * np.pi * (0.5 + 0.2 * j) * t)
                for j in range(pairs)
                for s in (1, -1)
            ]
        )
        write_profile(
            tmp_path / f"{robot.name}.csv", robot, transferred_profile(robot, human, u), dt=1e-3
        )
    exe = str(build / "cpp_controller")
    report = tmp_path / "loop.json"
    out = subprocess.run(
        [exe, "--maccepa", str(tmp_path / "maccepa.csv"), "--arm",
         str(tmp_path / "coupled_vsa_arm.csv"), "--duration", "1", "--json", str(report)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    loop = json.loads(report.read_text())
    assert loop["cycles"] == 1000
    assert [c["plant"] for c in loop["controllers"]] == ["maccepa", "coupled_vsa_arm"]
    for c in loop["controllers"]:
        assert c["allocations"] == 0 and c["errors"] == 0
        assert c["updates"] == 1000
        assert 0 < c["step_ns"]["median"] <= c["update_ns"]["median"]
        # the transferred targets lie inside the robots' ranges: tracked to a few per cent
        assert max(c["feature_rmse_normalised"].values()) < 0.05
    # a profile for another plant is refused with the file and line
    bad = subprocess.run(
        [exe, "--maccepa", str(tmp_path / "coupled_vsa_arm.csv")], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert "coupled_vsa_arm.csv:2: the profile is for 'coupled_vsa_arm'" in bad.stderr
    lines = (tmp_path / "maccepa.csv").read_text().splitlines()
    lines[10] = lines[10].split(",")[0] + ",nan,1.0"
    (tmp_path / "bad.csv").write_text("\n".join(lines) + "\n")
    bad = subprocess.run(
        [exe, "--maccepa", str(tmp_path / "bad.csv")], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert "bad.csv:11: not a finite number: 'nan'" in bad.stderr


# -- the CI gate ------------------------------------------------------------------------------
def _gate(
    tmp_path: Path,
    loop_ns: float,
    bench_ns: float,
    allocations: int = 0,
    newton: float = 1.0,
    paced: bool = True,
) -> int:
    loop = {
        "cycles": 5000,
        "rate_hz": 1000.0,
        "spin_us": 900.0,
        "scheduler": "SCHED_OTHER",
        "controllers": [
            {
                "plant": "maccepa",
                "step_ns": {"median": loop_ns},
                "mean_newton_iterations": newton,
                "allocations": allocations,
                "errors": 0,
            }
        ],
    }
    row: dict[str, object] = {"plant": "maccepa", "step": {"median": 0.9 * bench_ns}}
    bench: dict[str, object] = {"plants": [row]}
    if paced:
        row["paced"] = {"step": {"median": bench_ns}, "mean_newton_iterations": 1.0}
        bench["paced"] = {"rate_hz": 1000.0, "spin_us": 900.0, "scheduler": "SCHED_OTHER"}
    (tmp_path / "loop.json").write_text(json.dumps(loop))
    (tmp_path / "bench.json").write_text(json.dumps(bench))
    script = ROOT / "examples" / "cpp_controller" / "compare_bench.py"
    return subprocess.run(
        [sys.executable, str(script), str(tmp_path / "loop.json"), str(tmp_path / "bench.json")],
        capture_output=True, text=True,
    ).returncode  # fmt: skip


def test_compare_bench_gate(tmp_path: Path) -> None:
    assert _gate(tmp_path, 300.0, 281.0) == 0  # 6.8 % slower
    assert _gate(tmp_path, 320.0, 281.0) == 1  # 13.9 % slower
    assert _gate(tmp_path, 240.0, 281.0) == 1  # 14.6 % faster: not the same work
    assert _gate(tmp_path, 281.0, 281.0, allocations=1) == 1
    assert _gate(tmp_path, 281.0, 281.0, newton=1.5) == 1  # different work per step
    assert _gate(tmp_path, 281.0, 281.0, paced=False) == 1  # no figure measured as the loop's
