"""A point-cloud stand-in for a pole-mounted LiDAR: rays cast against boxes and a flat road.

Not a packet generator (the RoboSense fake makes MSOP bytes): this yields the decoded
`PointFrame` a driver would hand the detector, plus the ground truth each point came from.
Rays go through the packet fake's caster (`lidar_scene.cast_rays`), so both see one world.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.frame import PointFrame
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.scene import Box, Scene, cast_rays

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


LIDAR_LABELS = {Label.CAR: "car", Label.TRUCK: "truck", Label.BUS: "bus",
                Label.BICYCLE: "cyclist", Label.PEDESTRIAN: "pedestrian"}


def lidar_boxes(objects: list[SceneObject], t: float, ground_z: float = 0.0) -> tuple[Box, ...]:
    """The objects as the packet fake's boxes at time `t` (same frame; UNKNOWN is structure)."""
    boxes = []
    for o in objects:
        at = o.at(t)
        label = LIDAR_LABELS.get(Label(o.label), "building")
        boxes.append(Box(at.x, at.y, ground_z + o.height / 2, o.length, o.width, o.height,
                         o.yaw, label, o.vx, o.vy))
    return tuple(boxes)


def lidar_scene(objects: list[SceneObject], t: float, ground_z: float = 0.0) -> Scene:
    """A packet-fake scene of `objects` standing on the road z = ground_z, referenced at `t`."""
    return Scene(boxes=lidar_boxes(objects, t, ground_z), ground_z=ground_z, t_ref=t)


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
    t_ray = stamp + period * np.repeat(az_deg, n_el) / 360.0
    hits = cast_rays(lidar_scene(objects, stamp, ground_z), np.broadcast_to(origin, dirs.shape),
                     dirs, t_ray)
    best, hit = hits.first, hits.first_surface - 1  # surface 0 is the road (GROUND = -1)
    seen = []
    for obj in objects:
        a0 = _azimuth_cw(pose, np.array([obj.x]), np.array([obj.y]), np.array([ground_z]))[0]
        seen.append(obj.at(stamp + period * a0 / 360.0))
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
