"""plotting: never selects a matplotlib backend, returns the Figure and saves it only when given
a path; axes carry units, one angle unit (rad) throughout, reference lines in legends, shared
y-scales in Fig. 5, no negative activations in Fig. 9."""

from __future__ import annotations

import re
import subprocess
import sys
from types import SimpleNamespace

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest
from impedance_transfer import plotting

UNIT = re.compile(r"\[[^\]]+\]")  # "[rad]", "[N m/rad]", "[-]"


def _trajectory(scale=1.0, n=18, dt=0.01):
    t = np.arange(n + 1) * dt
    q = scale * np.sin(6 * t) - 0.2
    return SimpleNamespace(
        t=t,
        q=q,
        qdot=np.gradient(q, t),
        q0=np.linspace(-1, 1, n),
        k=np.linspace(0.5, 1.5, n),
        torque=np.linspace(-2, 2, n),
        controls=np.column_stack([np.linspace(0, 1, n)] * 2),
        cost=-0.1,
    )


def _labels(fig):
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            continue
        yield ax


def test_importing_never_switches_the_backend():
    code = (
        "import matplotlib; matplotlib.use('svg'); "
        "import impedance_transfer.plotting, impedance_transfer.cli, "
        "impedance_transfer.studies.ranges; "
        "from types import SimpleNamespace as N; import numpy as np; "
        "m = {'name': 'p', 'u1': np.arange(3.0), 'u2': np.arange(3.0), "
        "'q0': np.eye(3), 'k': np.eye(3), 'labels': ('a [rad]', 'b [rad]')}; "
        "impedance_transfer.plotting.plot_command_maps([m]); "
        "print(matplotlib.get_backend())"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "svg"


def test_returns_the_figure_and_saves_only_when_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cols = [("a", _trajectory()), ("b", _trajectory(2.0))]
    fig = plotting.plot_fig5(cols, 0.5)
    assert isinstance(fig, matplotlib.figure.Figure)
    assert list(tmp_path.iterdir()) == []  # nothing written
    assert plt.fignum_exists(fig.number)  # open in pyplot, e.g. for a notebook
    plt.close(fig)
    path = tmp_path / "sub" / "fig5.png"
    fig = plotting.plot_fig5(cols, 0.5, path=path)
    assert isinstance(fig, matplotlib.figure.Figure)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not plt.fignum_exists(fig.number)  # saved figures are closed in pyplot


def test_fig5_units_shared_rows_limits_and_legend():
    cols = [
        ("expert", _trajectory(), (-1.8, 1.8)),
        ("robot", _trajectory(3.0), (-1.0, 1.0)),
        ("far", _trajectory(40.0), (-1.0, 1.0)),
    ]
    fig = plotting.plot_fig5(cols, 0.5)
    axes = np.array(fig.axes).reshape(4, 3)
    for r in range(4):
        assert UNIT.search(axes[r, 0].get_ylabel()), axes[r, 0].get_ylabel()
        lims = {axes[r, c].get_ylim() for c in range(3)}
        assert len(lims) == 1, (r, lims)  # one y-scale per row
    assert "[rad]" in axes[0, 0].get_ylabel() and "[rad/s]" in axes[3, 0].get_ylabel()
    assert all("[s]" in a.get_xlabel() for a in axes[3])
    text = " ".join(t.get_text() for t in fig.legends[0].get_texts())
    assert "target" in text and "range" in text  # reference lines named
    # limits only where the joint leaves them: column 1 (|q| <= 1.2 > 1) and 2, not 0
    dashed = [[ln for ln in a.get_lines() if ln.get_linestyle() == "-."] for a in axes[0]]
    assert [len(d) for d in dashed] == [0, 2, 2]
    # the far trajectory runs off the shared axis, with its extreme written
    assert any("off scale" in t.get_text() for t in axes[0, 2].texts)
    assert axes[0, 0].get_ylim()[1] < 10
    plt.close(fig)


def test_fig6_spans_the_command_box():
    tr = _trajectory()
    fig = plotting.plot_fig6([("x", tr, ("$u_1$ [rad]", "$u_2$ [rad]"), ([-2, 0], [2, 1.5]))])
    a0, a1 = fig.axes
    assert a0.get_ylim()[0] < -2 < 2 < a0.get_ylim()[1]
    assert a1.get_ylim()[0] < 0 and 1.5 < a1.get_ylim()[1]
    assert all(UNIT.search(a.get_ylabel()) for a in fig.axes)
    plt.close(fig)


def _fig9(tmp_path=None):
    tau = np.linspace(-0.2, 0.0, 101)
    ring = np.column_stack(
        [np.where(tau < -0.1, 1.0, -0.05 * np.cos(80 * tau)), np.where(tau < -0.1, -0.04, 1.0)]
    )  # ringing below 0
    q = np.linspace(-0.5, 0.6, tau.size)
    human = {
        "trials": [{"tau": tau, "q": q, "qdot": np.gradient(q, tau), "u": ring}],
        "mean_t": tau,
        "mean_q": q,
        "mean_qdot": np.gradient(q, tau),
    }
    t = np.linspace(0, 0.5, 21)
    robot = {
        "direct": {
            "t": t,
            "q": np.linspace(0, 2.0, 21),
            "qdot": np.full(21, 4.0),
            "u": np.ones((20, 2)),
            "crossing_time": 0.2,
            "crossing_velocity": 4.0,
        },
        "inverse_optimal": {
            "t": t,
            "q": np.linspace(0, 0.6, 21),
            "qdot": np.ones(21),
            "u": np.zeros((20, 2)),
            "crossing_time": None,
            "crossing_velocity": None,
        },
    }
    return plotting.plot_fig9(
        human, robot, 0.6, 0.0, command_bounds=([0, 0], [3.1, 3.1]), q0_range=(-1.0, 1.0)
    )


def test_fig9_activations_not_negative_and_units():
    fig = _fig9()
    ax = np.array(fig.axes).reshape(2, 3)
    for line in ax[0, 0].get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        if y.size and line.get_linestyle() != "--":
            assert y.min() >= 0.0
    assert ax[0, 0].get_ylim()[0] >= 0.0
    assert "clipped at 0" in ax[0, 0].get_title()
    for a in ax.flat:
        assert UNIT.search(a.get_ylabel()) and UNIT.search(a.get_xlabel()), a.get_title()
    # one angle unit in the figure
    labels = " ".join(a.get_ylabel() + a.get_title() for a in ax.flat)
    assert "deg]" not in labels and "[rad]" in labels
    legend = " ".join(t.get_text() for t in ax[1, 1].get_legend().get_texts())
    assert "$q^*$" in legend and "range" in legend  # the ball, and the robot's q0 range left
    assert "command box" in " ".join(t.get_text() for t in ax[1, 0].get_legend().get_texts())
    plt.close(fig)


@pytest.mark.parametrize("grid", [3])
def test_command_maps_units(grid):
    from impedance_transfer.studies import ranges

    _, maps = ranges.run(grid)
    fig = plotting.plot_command_maps(maps)
    for a in _labels(fig):
        assert UNIT.search(a.get_xlabel()) and UNIT.search(a.get_ylabel())
    bars = [a for a in fig.axes if a.get_label() == "<colorbar>"]
    assert {b.get_ylabel() for b in bars} == {"$q_0$ [rad]", "$k$ [N m/rad]"}
    plt.close(fig)
    with pytest.raises(ValueError, match="grid"):
        ranges.run(1)
