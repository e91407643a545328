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
from smdt.agents.rsu.cluster import Clusters

Array = NDArray[np.float64]

CLOSENESS_FLOOR = 0.01  # d0 of the criterion (m): points on an edge count alike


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


def _closeness(
    pts: Array, cid: NDArray[np.int64], starts: NDArray[np.int64], angles: Array
) -> Array:
    """Criterion per (cluster, angle); `angles` is (k,) shared or (n_points, k) per point."""
    cos, sin = np.cos(angles), np.sin(angles)
    px, py = pts[:, :1], pts[:, 1:]
    c1 = px * cos + py * sin
    c2 = py * cos - px * sin
    d1 = np.minimum(
        np.maximum.reduceat(c1, starts, axis=0)[cid] - c1,
        c1 - np.minimum.reduceat(c1, starts, axis=0)[cid],
    )
    d2 = np.minimum(
        np.maximum.reduceat(c2, starts, axis=0)[cid] - c2,
        c2 - np.minimum.reduceat(c2, starts, axis=0)[cid],
    )
    return np.add.reduceat(1.0 / np.maximum(np.minimum(d1, d2), CLOSENESS_FLOOR), starts, axis=0)


def fit_footprints(
    x: Array,
    y: Array,
    clusters: Clusters,
    *,
    coarse_step_deg: float = 3.0,
    fine_step_deg: float = 0.5,
    search_points: int = 64,
) -> Footprints:
    """Fit one oriented rectangle to each cluster's points (ground positions x, y).

    The angle search uses at most `search_points` evenly strided points per cluster; the
    final extents use every point.
    """
    n = len(clusters)
    if n == 0:
        e = np.empty(0)
        return Footprints(e, e, e, e, e)
    cid = clusters.member_cluster
    pts = np.column_stack((x[clusters.order], y[clusters.order]))
    # Centre each cluster so projections stay small numbers.
    mean = np.column_stack([np.bincount(cid, pts[:, k], n) for k in (0, 1)])
    mean /= clusters.counts[:, None]
    pts = pts - mean[cid]

    rank = np.arange(pts.shape[0]) - clusters.starts[cid]
    stride = -(-clusters.counts // search_points)
    pick = rank % stride[cid] == 0
    sub, sub_cid = pts[pick], cid[pick]
    sub_starts = _starts(np.bincount(sub_cid, minlength=n))

    coarse = np.arange(0.0, 90.0, coarse_step_deg)
    best = np.radians(
        coarse[np.argmax(_closeness(sub, sub_cid, sub_starts, np.radians(coarse)), 1)]
    )
    half = coarse_step_deg / 2
    offsets = np.radians(np.arange(-half, half + 1e-9, fine_step_deg))
    fine = best[:, None] + offsets[None, :]
    score = _closeness(sub, sub_cid, sub_starts, fine[sub_cid])
    theta = fine[np.arange(n), np.argmax(score, axis=1)]

    cos, sin = np.cos(theta)[cid], np.sin(theta)[cid]
    c1 = pts[:, 0] * cos + pts[:, 1] * sin
    c2 = pts[:, 1] * cos - pts[:, 0] * sin
    starts = clusters.starts
    lo1, hi1 = np.minimum.reduceat(c1, starts), np.maximum.reduceat(c1, starts)
    lo2, hi2 = np.minimum.reduceat(c2, starts), np.maximum.reduceat(c2, starts)
    m1, m2 = (lo1 + hi1) / 2, (lo2 + hi2) / 2
    cos, sin = np.cos(theta), np.sin(theta)
    cx = mean[:, 0] + m1 * cos - m2 * sin
    cy = mean[:, 1] + m1 * sin + m2 * cos
    ext1, ext2 = hi1 - lo1, hi2 - lo2
    long_first = ext1 >= ext2
    yaw = np.where(long_first, theta, theta + math.pi / 2)
    yaw = np.where(yaw > math.pi / 2, yaw - math.pi, yaw)
    return Footprints(
        cx, cy, np.where(long_first, ext1, ext2), np.where(long_first, ext2, ext1), yaw
    )
