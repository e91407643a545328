"""A point-cloud stand-in for a pole-mounted LiDAR: rays cast against boxes and a flat road.

Not a packet generator (the RoboSense fake makes MSOP bytes): this yields the decoded
`PointFrame` a driver would hand the detector, plus the ground truth each point came from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.frame import PointFrame
from smdt.agents.rsu.pose import SensorPose

Array = NDArray[np.float64]

GROUND = -1
INTENSITY = {GROUND: 15, "object": 70}


def ruby_like_elevations(n: int = 80, low: float = -25.0, high: float = 15.0) -> Array:
    """`n` beam elevations (deg, ascending) spread like an 80-beam Ruby: about 0.18 deg apart
    just below the horizon, about 1.3 deg at the edges. A stand-in, not the device table."""
    grid = np.linspace(low, high, 20001)
    density = 0.8 + 5.0 * np.exp(-(((grid + 1.5) / 4.0) ** 2) / 2)
    cdf = np.cumsum(density)
    cdf = (cdf - cdf[0]) / (cdf[-1] - cdf[0])
    return np.interp(np.linspace(0.0, 1.0, n), cdf, grid)


@dataclass(frozen=True, slots=True)
class SceneObject:
    """A box standing on the road: centre x, y (m, map frame) at time `t0`, heading yaw
    (rad), size (m), constant velocity (m/s), Autoware label."""

    label: int
    x: float
    y: float
    yaw: float
    length: float
    width: float
    height: float
    vx: float = 0.0
    vy: float = 0.0
    t0: float = 0.0

    def at(self, t: float) -> SceneObject:
        dt = t - self.t0
        return replace(self, x=self.x + self.vx * dt, y=self.y + self.vy * dt, t0=t)


@dataclass(frozen=True, slots=True)
class Scan:
    """A cast frame: `objects` are the boxes where the sensor saw them (each at the instant
    the beam swept its centre, `objects[i].t0`), `hit` the object index per point
    (GROUND for the road), `points_on` the number of points per object."""

    frame: PointFrame
    objects: list[SceneObject]
    hit: NDArray[np.int64]
    points_on: NDArray[np.int64]


def _azimuth_cw(pose: SensorPose, x: Array, y: Array, z: Array) -> Array:
    """Clockwise azimuth (deg, 0..360) in the sensor frame, as RoboSense counts it."""
    s = pose.points_to_sensor(np.column_stack((x, y, z)))
    return np.degrees(np.arctan2(-s[:, 1], s[:, 0])) % 360.0


def _box_hits(obj: SceneObject, ground_z: float, origin: Array, dirs: Array) -> Array:
    """Ray parameter of the first hit on the box for each ray (inf where missed)."""
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    ox, oy, oz = origin - (obj.x, obj.y, ground_z + obj.height / 2)
    o = np.array([c * ox + s * oy, c * oy - s * ox, oz])
    # element-wise rather than dirs @ rot.T: see SensorPose.columns_to_map
    d = np.column_stack(
        (c * dirs[:, 0] + s * dirs[:, 1], c * dirs[:, 1] - s * dirs[:, 0], dirs[:, 2])
    )
    half = np.array([obj.length, obj.width, obj.height]) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - o) / d
        t2 = (half - o) / d
    near = np.nanmax(np.minimum(t1, t2), axis=1)
    far = np.nanmin(np.maximum(t1, t2), axis=1)
    return np.where((near <= far) & (near > 0), near, np.inf)


def scan(
    objects: list[SceneObject],
    pose: SensorPose,
    stamp: float,
    *,
    elevations: Array | None = None,
    azimuth_step_deg: float = 0.2,
    period: float = 0.1,
    min_range: float = 0.4,
    max_range: float = 250.0,
    range_noise: float = 0.02,
    dropout: float = 0.0,
    ground_z: float = 0.0,
    seed: int = 0,
) -> Scan:
    """Cast one revolution starting at `stamp` (azimuth 0) against `objects` and the plane
    z = ground_z; ranges get Gaussian noise, a `dropout` share of returns is lost."""
    rng = np.random.default_rng(seed)
    elev = np.radians(ruby_like_elevations() if elevations is None else np.sort(elevations))
    az_deg = np.arange(0.0, 360.0, azimuth_step_deg)
    az = np.radians(az_deg)
    # rays ordered column by column (azimuth-major), as a spinning sensor fires them
    ce, se = np.cos(elev)[None, :], np.sin(elev)[None, :]
    ca, sa = np.cos(az)[:, None], np.sin(az)[:, None]
    dirs_s = np.stack((ce * ca, -ce * sa, se * np.ones_like(ca)), axis=-1).reshape(-1, 3)
    n_el, n_rays = elev.shape[0], dirs_s.shape[0]
    origin = pose.translation
    dirs = pose.points_to_map(dirs_s) - origin
    with np.errstate(divide="ignore"):
        best = np.where(dirs[:, 2] < 0, (ground_z - origin[2]) / dirs[:, 2], np.inf)
    hit = np.full(n_rays, GROUND, np.int64)
    seen: list[SceneObject] = []
    for k, obj in enumerate(objects):
        a0 = _azimuth_cw(pose, np.array([obj.x]), np.array([obj.y]), np.array([ground_z]))[0]
        moved = obj.at(stamp + period * a0 / 360.0)
        seen.append(moved)
        corners = _corners(moved, ground_z)
        rel = (_azimuth_cw(pose, *corners.T) - a0 + 180.0) % 360.0 - 180.0
        cols = (
            np.arange(
                math.floor((a0 + rel.min()) / azimuth_step_deg) - 1,
                math.ceil((a0 + rel.max()) / azimuth_step_deg) + 2,
            )
            % az_deg.shape[0]
        )
        rays = (cols[:, None] * n_el + np.arange(n_el)[None, :]).ravel()
        t_box = _box_hits(moved, ground_z, origin, dirs[rays])
        closer = t_box < best[rays]
        best[rays[closer]] = t_box[closer]
        hit[rays[closer]] = k
    rng_m = best + rng.normal(0.0, range_noise, n_rays)
    keep = np.isfinite(best) & (rng_m >= min_range) & (rng_m <= max_range)
    if dropout > 0:
        keep &= rng.random(n_rays) >= dropout
    idx = np.flatnonzero(keep)
    pts = dirs_s[idx] * rng_m[idx, None]
    hit = hit[idx]
    column, ring = np.divmod(idx, n_el)
    base = np.where(hit == GROUND, INTENSITY[GROUND], INTENSITY["object"])
    intensity = np.clip(base + rng.integers(-10, 11, idx.shape[0]), 0, 255).astype(np.uint8)
    t = stamp + period * az_deg[column] / 360.0
    frame = PointFrame(
        pts[:, 0], pts[:, 1], pts[:, 2], intensity, ring.astype(np.uint16), t, float(stamp)
    )
    points_on = np.bincount(hit[hit >= 0], minlength=len(objects)).astype(np.int64)
    return Scan(frame, seen, hit, points_on)


def _corners(obj: SceneObject, ground_z: float) -> Array:
    """The 8 corners (map frame) of an object's box."""
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    hl, hw = obj.length / 2, obj.width / 2
    local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
    xy = local @ np.array([[c, s], [-s, c]]) + (obj.x, obj.y)
    bottom = np.column_stack((xy, np.full(4, ground_z)))
    top = np.column_stack((xy, np.full(4, ground_z + obj.height)))
    return np.vstack((bottom, top))
