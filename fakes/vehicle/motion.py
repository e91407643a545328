"""A vehicle that drives the path Autoware was given: constant speed along a polyline.

`VehicleFeed` asks `path()` for the current path (the fake loader's lane, or the fake
mission planner's route) on every tick, keeps its place when the path changes (it is
re-projected onto the new one), and hands each pose to `publish` (e.g. a fake Autoware's
`publish_vehicle`). The demo's SUMO world replaces this with real traffic.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable

import numpy as np

from smdt.drivers.autoware.messages import MapPose

Path = np.ndarray  # (N, 2)


def _arc(xy: np.ndarray) -> np.ndarray:
    return np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))


def pose_at(xy: np.ndarray, s: float) -> MapPose:
    """The pose `s` metres along a polyline (clamped to its ends), heading along it."""
    arc = _arc(xy)
    s = float(np.clip(s, 0.0, arc[-1]))
    k = int(np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(xy) - 2))
    seg = xy[k + 1] - xy[k]
    length = float(np.hypot(*seg)) or 1.0
    p = xy[k] + seg * (s - arc[k]) / length
    return MapPose(float(p[0]), float(p[1]), 0.0, math.atan2(seg[1], seg[0]))


def project(xy: np.ndarray, point: np.ndarray) -> float:
    """Arc length of the point of the polyline closest to `point`."""
    a, d = xy[:-1], np.diff(xy, axis=0)
    seg2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    t = np.clip(np.einsum("ij,ij->i", point - a, d) / seg2, 0.0, 1.0)
    dist = np.hypot(*(a + t[:, None] * d - point).T)
    k = int(np.argmin(dist))
    return float(_arc(xy)[k] + t[k] * math.sqrt(seg2[k]))


class VehicleFeed:
    """Publishes the vehicle's pose at `rate_hz` while it drives `path()` at `speed_mps`."""

    def __init__(self, path: Callable[[], Path | None], publish: Callable[[MapPose, float], None],
                 *, speed_mps: float = 20 / 3.6, rate_hz: float = 20.0, start_s: float = 0.0,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.path, self.publish = path, publish
        self.speed_mps, self.period_s = speed_mps, 1.0 / rate_hz
        self.s = start_s
        self.pose: MapPose | None = None
        self.clock = clock
        self._xy: np.ndarray | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="vehicle-feed", daemon=True)

    def start(self) -> VehicleFeed:
        self._thread.start()
        return self

    def step(self, dt: float) -> MapPose | None:
        xy = self.path()
        if xy is None or len(xy) < 2:
            return None
        if self._xy is None or (xy is not self._xy and not np.array_equal(xy, self._xy)):
            if self._xy is not None and self.pose is not None:
                self.s = project(xy, np.array([self.pose.x, self.pose.y]))
            self._xy = xy
        self.s = min(self.s + self.speed_mps * dt, float(_arc(xy)[-1]))
        self.pose = pose_at(xy, self.s)
        self.publish(self.pose, self.speed_mps if self.s < _arc(xy)[-1] else 0.0)
        return self.pose

    def _run(self) -> None:
        last = self.clock()
        while not self._stop.wait(self.period_s):
            now = self.clock()
            self.step(now - last)
            last = now

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
