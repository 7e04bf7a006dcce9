"""Metrics of the teleoperation study (Sec. IV-B): tracking error normalised by the robot's
ranges, lag by cross-correlation, the error with the lag taken out, distance of the targets to
the robot's reachable (q0, k) set, and co-contraction vs stiffness spikes."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.signal
from scipy.spatial import cKDTree

from ... import plants

__all__ = [
    "aligned_rmse",
    "command_grid",
    "reachable_distance",
    "spike_match",
    "tracking_lag",
    "tracking_rmse",
]


def tracking_rmse(
    t: np.ndarray,
    target: np.ndarray,
    realised: np.ndarray,
    ranges: plants.FeatureRanges,
    skip: float,
) -> np.ndarray:
    """RMSE per feature of (realised - target), both normalised to [0, 1] by ``ranges``, over
    t >= t[0] + skip."""
    keep = t >= t[0] + skip
    if not keep.any():
        raise ValueError(f"skip = {skip} s leaves no samples of a {t[-1] - t[0]:.3g} s run")
    e = ranges.normalise(realised[keep]) - ranges.normalise(target[keep])
    return np.sqrt(np.mean(e**2, axis=0))


def tracking_lag(
    t: np.ndarray, target: np.ndarray, realised: np.ndarray, skip: float, max_lag: float
) -> np.ndarray:
    """Delay [s] of ``realised`` behind ``target`` per column: the argmax of their normalised
    cross-correlation (means removed) over lags in [-max_lag, max_lag], after ``skip`` s.
    NaN for a column without variation."""
    keep = t >= t[0] + skip
    dt = float(np.median(np.diff(t)))
    L = int(round(max_lag / dt))
    out = []
    for j in range(target.shape[1]):
        a = target[keep, j] - target[keep, j].mean()
        b = realised[keep, j] - realised[keep, j].mean()
        if np.std(a) < 1e-12 or np.std(b) < 1e-12:
            out.append(float("nan"))
            continue
        c = scipy.signal.correlate(b, a, mode="full", method="fft")
        lags = np.arange(-len(a) + 1, len(a))
        win = np.abs(lags) <= L
        out.append(float(lags[win][np.argmax(c[win])] * dt))
    return np.array(out)


def aligned_rmse(
    t: np.ndarray,
    target: np.ndarray,
    realised: np.ndarray,
    ranges: plants.FeatureRanges,
    skip: float,
    lag: np.ndarray,
) -> np.ndarray:
    """:func:`tracking_rmse` after shifting each realised column back by its lag [s] (the error
    that remains once the delay is taken out); NaN lags count as zero."""
    dt = float(np.median(np.diff(t)))
    out = []
    for j in range(target.shape[1]):
        n = 0 if not np.isfinite(lag[j]) else max(0, int(round(lag[j] / dt)))
        tt, a, b = t[: t.size - n], target[: t.size - n], realised[n:]
        out.append(tracking_rmse(tt, a, b, ranges, skip)[j])
    return np.array(out)


def command_grid(lower: np.ndarray, upper: np.ndarray, points: int) -> np.ndarray:
    """All (points^S, S) commands of a regular grid over the box [lower, upper]."""
    axes = [np.linspace(a, b, int(points)) for a, b in zip(lower, upper, strict=True)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))


def reachable_distance(
    robot: plants.Plant, ranges: plants.FeatureRanges, target: np.ndarray, points: int
) -> tuple[np.ndarray, np.ndarray]:
    """Normalised distance (T,) of each target (T, NF) to the robot's reachable feature set,
    and the nearest reachable features (T, NF) in robot units; the set is sampled at the
    features of a ``points``-per-command grid over the command box (the grid spacing bounds
    the resolution: distances below about 1 / points are sampling noise)."""
    lo, hi = robot.command_bounds
    phi = robot.features(command_grid(lo, hi, points))
    d, i = cKDTree(ranges.normalise(phi)).query(ranges.normalise(target))
    return np.asarray(d), phi[i]


def spike_match(
    t: np.ndarray,
    drive: np.ndarray,
    response: np.ndarray,
    window: tuple[float, float],
    height: float,
    tolerance: float = 0.3,
) -> dict[str, Any]:
    """Peaks of ``drive`` (above ``height`` of its range) and of ``response`` inside ``window``;
    each drive peak is matched when a response peak lies within ``tolerance`` s."""
    m = (t >= window[0]) & (t < window[1])
    if m.sum() < 3:
        return {"drive_peaks": [], "response_peaks": [], "matched": 0}
    dt = float(np.median(np.diff(t)))

    def peaks(x: np.ndarray) -> np.ndarray:
        x = x[m]
        lo, hi = float(x.min()), float(x.max())
        if hi - lo < 1e-12:
            return np.zeros(0)
        idx, _ = scipy.signal.find_peaks(
            x,
            height=lo + height * (hi - lo),
            prominence=0.3 * (hi - lo),
            distance=max(1, int(0.2 / dt)),
        )
        return t[m][idx]

    pd, pr = peaks(drive), peaks(response)
    matched = sum(bool(np.any(np.abs(pr - p) <= tolerance)) for p in pd)
    return {"drive_peaks": pd.tolist(), "response_peaks": pr.tolist(), "matched": int(matched)}
