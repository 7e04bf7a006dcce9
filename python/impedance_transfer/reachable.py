"""The reachable set of impedance features phi = (q0, vech K) of a plant, sampled.

For one joint with two commands the features' ranges are a box test enough; with two joints
the features couple (every command moves q0 and K together: the coupled arm cannot reach the
corner "largest q0 of both joints at the largest stiffness" although each feature alone is in
range), so a target inside the per-feature box (``Plant.ranges``) may be unreachable. This
module samples the command box (its vertices and uniform samples, seeded), keeps the feature
cloud, and answers the distance of a target to the cloud and its projection (the nearest
sample in the range-normalised metric), with the command that realises it: a start for the
eq. (18) tracker (``Tracker.track``) and the unreachable part of a target, which the routes
report.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .plants import FeatureRanges, Plant

__all__ = ["Projection", "ReachableFeatures", "reachable_features"]


@dataclass(frozen=True)
class Projection:
    """The nearest reachable features of a batch of targets.

    Parameters
    ----------
    phi : numpy.ndarray
        The nearest sampled features, shape ``(N, NF)``, in plant units.
    u : numpy.ndarray
        The commands that realise them, shape ``(N, S)``.
    distance : numpy.ndarray
        The normalised distance of each target to the cloud, shape ``(N,)``: the RMS over the
        selected features of the difference divided by each feature's range width.
    """

    phi: NDArray[np.float64]
    u: NDArray[np.float64]
    distance: NDArray[np.float64]


@dataclass(frozen=True)
class ReachableFeatures:
    """A sampled reachable set: commands ``u`` (M, S) and their features ``phi`` (M, NF).

    Parameters
    ----------
    u : numpy.ndarray
        Sampled commands, shape ``(M, S)``.
    phi : numpy.ndarray
        Their features (q0, vech K) at the equilibrium, shape ``(M, NF)``.
    ranges : FeatureRanges
        The ranges that normalise the distance (default the plant's own).
    names : tuple of str
        The feature names.
    """

    u: NDArray[np.float64]
    phi: NDArray[np.float64]
    ranges: FeatureRanges
    names: tuple[str, ...]

    def _mask(self, features: tuple[str, ...] | None) -> NDArray[np.bool_]:
        if features is None:
            return np.ones(len(self.names), dtype=bool)
        unknown = [f for f in features if f not in self.names]
        if unknown or not features:
            raise ValueError(f"features must be a non-empty subset of {self.names}, got {features}")
        return np.array([n in features for n in self.names])

    def _width(self) -> NDArray[np.float64]:
        w = self.ranges.upper - self.ranges.lower
        return np.where(w > 1e-12, w, 1.0)  # a degenerate feature (e.g. K_01 = 0) in its unit

    def project(self, target: ArrayLike, features: tuple[str, ...] | None = None) -> Projection:
        """The nearest sampled features to each target, in the normalised metric.

        Parameters
        ----------
        target : array_like
            Target features in plant units, shape ``(NF,)`` or ``(N, NF)``.
        features : tuple of str, optional
            The features the distance counts (e.g. without ``"K_01"`` for a diagonal arm);
            default all.

        Returns
        -------
        Projection
            With a leading batch axis of size 1 for one target.

        Raises
        ------
        ValueError
            If ``target`` is not finite or has the wrong width, or ``features`` names an
            unknown feature.
        """
        t = np.atleast_2d(np.asarray(target, dtype=np.float64))
        if t.shape[1] != self.phi.shape[1] or not np.all(np.isfinite(t)):
            raise ValueError(
                f"target must be finite with {self.phi.shape[1]} features, got shape {t.shape}"
            )
        m = self._mask(features)
        w = self._width()[m]
        d2 = np.sum(((self.phi[None, :, m] - t[:, None, m]) / w) ** 2, axis=2)  # (N, M)
        i = np.argmin(d2, axis=1)
        return Projection(
            phi=self.phi[i].copy(),
            u=self.u[i].copy(),
            distance=np.sqrt(d2[np.arange(len(i)), i] / m.sum()),
        )

    def distance(
        self, target: ArrayLike, features: tuple[str, ...] | None = None
    ) -> NDArray[np.float64]:
        """The normalised distance of each target to the cloud (:meth:`project`), shape (N,).

        Parameters
        ----------
        target : array_like
            Target features in plant units, shape ``(NF,)`` or ``(N, NF)``.
        features : tuple of str, optional
            The features counted; default all.

        Returns
        -------
        numpy.ndarray
        """
        return self.project(target, features).distance


def reachable_features(
    plant: Plant, n: int = 4096, seed: int = 0, ranges: FeatureRanges | None = None
) -> ReachableFeatures:
    """Sample the reachable features of ``plant``: the command box's vertices and ``n``
    uniform samples.

    Parameters
    ----------
    plant : Plant
        Any plant of the registry.
    n : int, optional
        Uniform samples of the command box (>= 1; 4096 by default).
    seed : int, optional
        Seed of the samples.
    ranges : FeatureRanges, optional
        Normalisation of the distance; default ``plant.ranges()``.

    Returns
    -------
    ReachableFeatures

    Raises
    ------
    ValueError
        If ``n`` is not a positive integer.
    TypeError
        If ``plant`` is not a Plant.
    """
    if not isinstance(plant, Plant):
        raise TypeError(f"plant must be an impedance_transfer.plants.Plant, got {plant!r}")
    if int(n) != n or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    lo, hi = plant.command_bounds
    V = np.array(list(itertools.product(*zip(lo, hi))), dtype=np.float64)
    U = np.concatenate(
        [V, lo + np.random.default_rng(seed).uniform(0, 1, (int(n), plant.S)) * (hi - lo)]
    )
    phi = np.atleast_2d(plant.features(U))
    return ReachableFeatures(
        u=U,
        phi=phi,
        ranges=plant.ranges() if ranges is None else ranges,
        names=tuple(plant.feature_names),
    )
