"""Oriented footprint rectangles for all clusters at once, by L-shape fitting.

The search-based closeness criterion of Zhang et al. ("Efficient L-shape fitting for vehicle
detection using laser scanners", 2017): for candidate angles, each point's distance to the
nearer edge of the rectangle aligned with that angle is scored by sum(1 / max(d, d0)); the
best angle hugs the visible sides, where a minimum-area rectangle is pulled off by the
missing far sides. Coarse then fine angle grids, every cluster in one array operation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.detector.cluster import Clusters

Array = NDArray[np.float64]

CLOSENESS_FLOOR = 0.01  # d0 of the criterion (m): points on an edge count alike
MIN_PREFERRED = 8  # fewer preferred points than this and a cluster searches with all


@dataclass(frozen=True, slots=True)
class Footprints:
    """Per cluster: rectangle centre (m), long and short side (m), yaw of the long side
    (rad, folded into (-pi/2, pi/2])."""

    x: Array
    y: Array
    length: Array
    width: Array
    yaw: Array


def _starts(counts: NDArray[np.int64]) -> NDArray[np.int64]:
    return np.cumsum(counts) - counts


def _closeness(px: Array, py: Array, counts: NDArray[np.int64], cos: Array, sin: Array) -> Array:
    """Criterion (k, clusters) for points px, py sorted by cluster with `counts` each, at
    angles given as cos, sin of shape (k, 1) (shared) or (k, n_points) (per point)."""
    starts = _starts(counts)
    c1 = cos * px + sin * py
    c2 = cos * py - sin * px

    def to_edge(c: Array) -> Array:
        hi = np.repeat(np.maximum.reduceat(c, starts, axis=1), counts, axis=1)
        lo = np.repeat(np.minimum.reduceat(c, starts, axis=1), counts, axis=1)
        return np.minimum(hi - c, c - lo)

    d = np.maximum(np.minimum(to_edge(c1), to_edge(c2)), np.float32(CLOSENESS_FLOOR))
    return np.add.reduceat(np.float32(1.0) / d, starts, axis=1)


def _search_points(px: Array, py: Array, clusters: Clusters, prefer: NDArray[np.bool_] | None,
                   search_points: int) -> tuple[NDArray[np.float32], NDArray[np.float32],
                                                NDArray[np.int64]]:
    """The points the angle search scores, in float32, and how many each cluster keeps."""
    counts, starts = clusters.counts, clusters.starts
    usable = np.ones(px.shape[0], bool)
    if prefer is not None:
        liked = prefer[clusters.order]
        enough = np.add.reduceat(liked.astype(np.int64), starts) >= MIN_PREFERRED
        usable = liked | ~np.repeat(enough, counts)
    # Number the usable points within each cluster and keep every stride-th.
    used = np.add.reduceat(usable.astype(np.int64), starts)
    stride = np.maximum(-(-used // search_points), 1)
    rank = np.cumsum(usable) - 1 - np.repeat(np.cumsum(used) - used, counts)
    pick = usable & (rank % np.repeat(stride, counts) == 0)
    # The search runs in float32: centred coordinates need no more, and the (angles x
    # points) arrays then stay in cache.
    return px[pick].astype(np.float32), py[pick].astype(np.float32), -(-used // stride)


def _best_angles(sx: NDArray[np.float32], sy: NDArray[np.float32], counts: NDArray[np.int64],
                 coarse_step_deg: float, fine_step_deg: float) -> Array:
    """Per cluster, the angle in [0, 90) degrees that scores best: a coarse grid, then a fine
    grid around each cluster's coarse winner."""
    coarse = np.radians(np.arange(0.0, 90.0, coarse_step_deg))[:, None]
    c32, s32 = np.cos(coarse).astype(np.float32), np.sin(coarse).astype(np.float32)
    best = coarse[np.argmax(_closeness(sx, sy, counts, c32, s32), axis=0), 0]
    half = coarse_step_deg / 2
    offsets = np.radians(np.arange(-half, half + 1e-9, fine_step_deg))
    fine = offsets[:, None] + best[None, :]  # (k, clusters)
    per_point = np.repeat(fine.astype(np.float32), counts, axis=1)
    score = _closeness(sx, sy, counts, np.cos(per_point), np.sin(per_point))
    return fine[np.argmax(score, axis=0), np.arange(len(counts))]


def _rectangles(px: Array, py: Array, centres: tuple[Array, Array], theta: Array,
                clusters: Clusters) -> Footprints:
    """The rectangle of each cluster's (centred) points along its angle `theta`."""
    counts, starts = clusters.counts, clusters.starts
    mx, my = centres
    cos, sin = np.cos(theta), np.sin(theta)
    pc, ps = np.repeat(cos, counts), np.repeat(sin, counts)
    c1 = px * pc + py * ps
    c2 = py * pc - px * ps
    lo1, hi1 = np.minimum.reduceat(c1, starts), np.maximum.reduceat(c1, starts)
    lo2, hi2 = np.minimum.reduceat(c2, starts), np.maximum.reduceat(c2, starts)
    m1, m2 = (lo1 + hi1) / 2, (lo2 + hi2) / 2
    cx = mx + m1 * cos - m2 * sin
    cy = my + m1 * sin + m2 * cos
    ext1, ext2 = hi1 - lo1, hi2 - lo2
    long_first = ext1 >= ext2
    yaw = np.where(long_first, theta, theta + math.pi / 2)
    yaw = np.where(yaw > math.pi / 2, yaw - math.pi, yaw)
    return Footprints(
        cx, cy, np.where(long_first, ext1, ext2), np.where(long_first, ext2, ext1), yaw
    )


def fit_footprints(
    x: Array,
    y: Array,
    clusters: Clusters,
    *,
    prefer: NDArray[np.bool_] | None = None,
    coarse_step_deg: float = 3.0,
    fine_step_deg: float = 0.5,
    search_points: int = 64,
) -> Footprints:
    """Fit one oriented rectangle to each cluster's points (ground positions x, y).

    The angle search uses at most `search_points` evenly strided points per cluster, taken
    among the `prefer`red points (per input point) of clusters with at least
    MIN_PREFERRED of them; the final extents use every point.
    """
    if len(clusters) == 0:
        e = np.empty(0)
        return Footprints(e, e, e, e, e)
    counts, starts = clusters.counts, clusters.starts
    px, py = x[clusters.order], y[clusters.order]
    # Centre each cluster so projections stay small numbers.
    mx = np.add.reduceat(px, starts) / counts
    my = np.add.reduceat(py, starts) / counts
    px = px - np.repeat(mx, counts)
    py = py - np.repeat(my, counts)
    sx, sy, sub_counts = _search_points(px, py, clusters, prefer, search_points)
    theta = _best_angles(sx, sy, sub_counts, coarse_step_deg, fine_step_deg)
    return _rectangles(px, py, (mx, my), theta, clusters)
