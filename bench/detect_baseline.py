"""The baseline the detector is measured against: the classic Euclidean-cluster pipeline.

Ground by a fixed height threshold under the configured pose, a voxel-grid filter, Euclidean
clustering (cKDTree pairs within a tolerance, connected components, as Autoware's
euclidean_cluster with use_height false), axis-aligned boxes, the same shape classes.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from smdt.agents.rsu.detector.classify import classify
from smdt.agents.rsu.detector.detections import Detections
from smdt.agents.rsu.detector.frame import PointFrame
from smdt.agents.rsu.detector.pose import SensorPose

VOXEL = 0.2  # m, the voxel-grid filter's leaf
TOLERANCE = 0.7  # m, the Euclidean cluster tolerance
MIN_POINTS = 4
GROUND_HEIGHT = 0.2  # m above map z = 0
MAX_HEIGHT = 4.0


def detect_baseline(frame: PointFrame, pose: SensorPose, max_range: float = 120.0) -> Detections:
    """Axis-aligned boxes (map frame) of Euclidean clusters in one frame."""
    d2 = frame.x**2 + frame.y**2 + frame.z**2
    keep = (d2 >= 1.0) & (d2 <= max_range**2)
    mx, my, mz = pose.columns_to_map(frame.x[keep], frame.y[keep], frame.z[keep])
    t = frame.t[keep]
    high = (mz >= GROUND_HEIGHT) & (mz <= MAX_HEIGHT)
    mx, my, mz, t = mx[high], my[high], mz[high], t[high]
    ix, iy, iz = (np.floor(c / VOXEL).astype(np.int64) for c in (mx, my, mz))
    ix, iy, iz = ix - ix.min(initial=0), iy - iy.min(initial=0), iz - iz.min(initial=0)
    key = (ix * (int(iy.max(initial=0)) + 1) + iy) * (int(iz.max(initial=0)) + 1) + iz
    _, first = np.unique(key, return_index=True)
    mx, my, mz, t = mx[first], my[first], mz[first], t[first]
    if mx.shape[0] == 0:
        return Detections.empty()
    pairs = cKDTree(np.column_stack((mx, my))).query_pairs(TOLERANCE, output_type="ndarray")
    n = mx.shape[0]
    graph = coo_matrix((np.ones(pairs.shape[0], np.int8), (pairs[:, 0], pairs[:, 1])), (n, n))
    n_labels, labels = connected_components(graph, directed=False)
    counts = np.bincount(labels, minlength=n_labels)
    order = np.argsort(labels, kind="stable")
    starts = np.cumsum(counts) - counts
    lo_x, hi_x = np.minimum.reduceat(mx[order], starts), np.maximum.reduceat(mx[order], starts)
    lo_y, hi_y = np.minimum.reduceat(my[order], starts), np.maximum.reduceat(my[order], starts)
    top = np.maximum.reduceat(mz[order], starts)
    seen = np.add.reduceat(t[order], starts) / counts
    ex, ey = hi_x - lo_x, hi_y - lo_y
    length, width = np.maximum(ex, ey), np.minimum(ex, ey)
    yaw = np.where(ex >= ey, 0.0, np.pi / 2)
    label, prob = classify(length, width, top, counts)
    det = Detections(
        (lo_x + hi_x) / 2, (lo_y + hi_y) / 2, top / 2, yaw, length, width, top, label, prob,
        counts.astype(np.int64), seen,
    )  # fmt: skip
    return det.select(counts >= MIN_POINTS)
