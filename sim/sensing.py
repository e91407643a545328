"""Simulated sensing: what RSUs at intersections and CAV users' onboard sensors detect of the
world's vehicles and pedestrians, with position noise and missed detections.

A sensor detects every object within its range (no occlusion model); each detection is missed
with probability `dropout` and its position gets Gaussian noise of `noise_m` per coordinate.
Velocities are reported as the truth (a tracker's estimate), so a stopped car reads as stopped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from smdt.roadnet.net import RoadNet
from smdt.sim.config import SensingSpec
from smdt.sim.demand import Flow

SENSING_STREAM = 4


def busiest_nodes(net: RoadNet, flow: Flow, share: float) -> np.ndarray:
    """The `share` of junctions that most routes pass (ties: lower index first); the RSUs
    stand still while the demand of each run changes."""
    k = math.ceil(share * net.n_nodes)
    order = np.lexsort((np.arange(net.n_nodes), -flow.node))
    return np.sort(order[:k]).astype(np.int64)


@dataclass(frozen=True)
class Truth:
    """Every object of the world at one time: vehicles first, then pedestrians."""

    xy: np.ndarray  # (n, 2) m
    vel: np.ndarray  # (n, 2) m/s
    yaw: np.ndarray  # (n,) rad, ENU
    label: np.ndarray  # (n,) int64 Autoware label

    def __len__(self) -> int:
        return self.label.size


@dataclass(frozen=True)
class Detections:
    """Detections grouped by sensor: rows of sensor i are [ptr[i]:ptr[i + 1]]."""

    ptr: np.ndarray  # (n_sensors + 1,)
    obj: np.ndarray  # (m,) truth row
    xy: np.ndarray  # (m, 2) reported position

    def of(self, i: int) -> slice:
        return slice(int(self.ptr[i]), int(self.ptr[i + 1]))


class Sensors:
    """Range sensors with noise and dropout drawn from one seeded stream."""

    def __init__(self, spec: SensingSpec, seed: int) -> None:
        self.noise_m, self.dropout = spec.noise_m, spec.dropout
        self.rng = np.random.default_rng([seed, SENSING_STREAM])

    def detect(self, truth: Truth, centers: np.ndarray, ranges: np.ndarray | float,
               own: np.ndarray | None = None) -> Detections:
        """What sensors at `centers` (k, 2) see; `own[i]` is sensor i's own truth row (a CAV
        does not detect itself), -1 for none."""
        centers = np.asarray(centers, dtype=np.float64).reshape(-1, 2)
        k = centers.shape[0]
        if k == 0 or len(truth) == 0:
            return Detections(np.zeros(k + 1, np.int64), np.zeros(0, np.int64), np.zeros((0, 2)))
        radii = np.broadcast_to(np.asarray(ranges, np.float64), (k,))
        hits = cKDTree(truth.xy).query_ball_point(centers, r=radii)
        counts = np.array([len(h) for h in hits], dtype=np.int64)
        obj = np.fromiter((j for h in hits for j in h), dtype=np.int64, count=int(counts.sum()))
        sensor = np.repeat(np.arange(k), counts)
        keep = self.rng.random(obj.size) >= self.dropout
        if own is not None:
            keep &= obj != np.asarray(own)[sensor]
        obj, sensor = obj[keep], sensor[keep]
        xy = truth.xy[obj]
        if self.noise_m > 0:
            xy = xy + self.rng.normal(0.0, self.noise_m, xy.shape)
        ptr = np.concatenate(([0], np.cumsum(np.bincount(sensor, minlength=k))))
        return Detections(ptr, obj, xy)
