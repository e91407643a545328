"""A fake LiDAR world: a ground plane plus oriented, moving boxes; vectorized ray casting."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

GROUND = "ground"
SCENE_EPOCH = 1_717_000_000.0  # 2024-05-29 16:26:40 UTC: default scene time and fake start
DEFAULT_INTENSITY: Mapping[str, int] = {
    GROUND: 12, "car": 90, "truck": 110, "bus": 110, "pedestrian": 45, "cyclist": 70,
    "bicycle": 70, "building": 150,
}  # fmt: skip


@dataclass(frozen=True)
class Box:
    """An oriented box in the sensor frame: centre (m), size (m), yaw (rad, length along +x at 0),
    constant velocity (m/s) from the scene's reference time."""

    x: float
    y: float
    z: float
    length: float
    width: float
    height: float
    yaw: float = 0.0
    label: str = "car"
    vx: float = 0.0
    vy: float = 0.0

    def at(self, dt: float) -> Box:
        """The box `dt` seconds after the reference time."""
        return replace(self, x=self.x + self.vx * dt, y=self.y + self.vy * dt)

    def surface_distance(self, points: np.ndarray) -> np.ndarray:
        """Distance of each (N, 3) point to the box surface (0 on it, inside or out)."""
        local = _to_local(points - [self.x, self.y, self.z], self.yaw)
        q = np.abs(local) - np.array([self.length, self.width, self.height]) / 2
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return np.abs(outside + inside)


def _to_local(vectors: np.ndarray, yaw: float | np.ndarray) -> np.ndarray:
    """Rotate world vectors by -yaw about z (into a box's frame)."""
    c, s = np.cos(yaw), np.sin(yaw)
    x, y = vectors[..., 0], vectors[..., 1]
    return np.stack([c * x + s * y, -s * x + c * y, vectors[..., 2]], axis=-1)


@dataclass(frozen=True)
class Scene:
    """Ground plane z = `ground_z` (sensor frame; None for no ground) and boxes given at `t_ref`
    (s since the epoch; by default the time the fake unit starts sending)."""

    boxes: tuple[Box, ...] = ()
    ground_z: float | None = -1.8
    t_ref: float = SCENE_EPOCH
    intensity: Mapping[str, int] = field(default_factory=lambda: dict(DEFAULT_INTENSITY))

    def boxes_at(self, t: float) -> list[Box]:
        """Ground truth: every box where it is at time `t`."""
        return [box.at(t - self.t_ref) for box in self.boxes]

    def labels(self) -> list[str]:
        return [GROUND, *(box.label for box in self.boxes)]

    def intensity_of(self, label: str) -> int:
        return int(self.intensity.get(label, 60))


@dataclass(frozen=True, eq=False)
class Hits:
    """Per ray: nearest and farthest surface hit (distance in m, inf = none; surface index into
    `Scene.labels()`, -1 = none)."""

    first: np.ndarray
    first_surface: np.ndarray
    last: np.ndarray
    last_surface: np.ndarray


Columns = tuple[np.ndarray, np.ndarray, np.ndarray]
CHUNK_RAYS = 512  # rays per cone of the coarse cull (a few firings of a spinning unit)


def _box_entry(box: Box, origins: Columns, dirs: Columns, dt: np.ndarray) -> np.ndarray:
    """Slab test: distance to where each ray enters `box` (moved by dt), inf if it misses."""
    dist = np.full(dt.shape, np.inf)
    near = np.flatnonzero(_near_box(box, origins, dirs, dt))
    if near.size == 0:
        return dist
    dt = dt[near]
    ox = origins[0][near] - (box.x + box.vx * dt)
    oy = origins[1][near] - (box.y + box.vy * dt)
    oz = origins[2][near] - box.z
    dx, dy, dz = (d[near] for d in dirs)
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    local = (
        (c * ox + s * oy, c * dx + s * dy, box.length / 2),
        (-s * ox + c * oy, -s * dx + c * dy, box.width / 2),
        (oz, dz, box.height / 2),
    )
    t_near = np.full(near.size, -np.inf)
    t_far = np.full(near.size, np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for o, d, half in local:
            inv = 1.0 / d
            t1 = (-half - o) * inv
            t2 = (half - o) * inv
            # fmax/fmin skip the nan of a ray lying in a slab plane (0 * inf): no hit from it
            t_near = np.fmax(t_near, np.minimum(t1, t2))
            t_far = np.fmin(t_far, np.maximum(t1, t2))
    hit = (t_near <= t_far) & (t_near > 0.0)
    dist[near] = np.where(hit, t_near, np.inf)
    return dist


def _bounding_sphere(box: Box, lo: float, hi: float) -> tuple[float, float, float, float]:
    """Centre and radius of a sphere holding the box over the time span lo..hi (s)."""
    mid = 0.5 * (lo + hi)
    drift = np.hypot(box.vx, box.vy) * 0.5 * (hi - lo)
    radius = 0.5 * float(np.linalg.norm([box.length, box.width, box.height])) + drift
    return box.x + box.vx * mid, box.y + box.vy * mid, box.z, radius


def _near_box(box: Box, origins: Columns, dirs: Columns, dt: np.ndarray) -> np.ndarray:
    """Rays that pass within the bounding sphere of the box over the rays' time span (cheap
    reject before the exact slab test)."""
    cx, cy, cz, radius = _bounding_sphere(box, float(dt.min()), float(dt.max()))
    tx, ty, tz = cx - origins[0], cy - origins[1], cz - origins[2]
    along = tx * dirs[0] + ty * dirs[1] + tz * dirs[2]
    miss2 = tx * tx + ty * ty + tz * tz - along * along
    return (miss2 <= radius * radius) & (along > -radius)


def _wrap(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2 * np.pi) - np.pi


@dataclass(frozen=True, eq=False)
class _Sectors:
    """Consecutive runs of CHUNK_RAYS rays as angular sectors seen from their mean origin
    (azimuth centre and half-width, elevation range, time span): a box whose bounding sphere
    lies outside a sector skips that run's rays altogether."""

    starts: np.ndarray
    apex: np.ndarray  # (k, 3) mean origin
    apex_radius: np.ndarray
    az_mid: np.ndarray
    az_half: np.ndarray
    el_lo: np.ndarray
    el_hi: np.ndarray
    t_lo: np.ndarray
    t_hi: np.ndarray
    n: int

    @classmethod
    def of(cls, origins: np.ndarray, dirs: np.ndarray, dt: np.ndarray) -> _Sectors:
        n = origins.shape[0]
        starts = np.arange(0, n, CHUNK_RAYS)
        counts = np.diff(np.append(starts, n))
        apex = np.add.reduceat(origins, starts, axis=0) / counts[:, None]
        spread = np.linalg.norm(origins - np.repeat(apex, counts, axis=0), axis=1)
        sx, sy = np.add.reduceat(dirs[:, 0], starts), np.add.reduceat(dirs[:, 1], starts)
        az_mid = np.arctan2(sy, sx)
        off = np.abs(_wrap(np.arctan2(dirs[:, 1], dirs[:, 0]) - np.repeat(az_mid, counts)))
        az_half = np.maximum.reduceat(off, starts)
        az_half[np.hypot(sx, sy) < 1e-9] = np.pi  # directions all round: keep every ray
        el = np.arcsin(np.clip(dirs[:, 2], -1.0, 1.0))
        return cls(starts, apex, np.maximum.reduceat(spread, starts), az_mid, az_half,
                   np.minimum.reduceat(el, starts), np.maximum.reduceat(el, starts),
                   np.minimum.reduceat(dt, starts), np.maximum.reduceat(dt, starts), n)

    def rays_near(self, box: Box) -> np.ndarray:
        """Indices of the rays in every sector the box's bounding sphere may reach."""
        cx, cy, cz, radius = _bounding_sphere(box, 0.0, 0.0)
        mid = 0.5 * (self.t_lo + self.t_hi)
        reach = (radius + float(np.hypot(box.vx, box.vy)) * 0.5 * (self.t_hi - self.t_lo)
                 + self.apex_radius)
        tx = cx + box.vx * mid - self.apex[:, 0]
        ty = cy + box.vy * mid - self.apex[:, 1]
        tz = cz - self.apex[:, 2]
        flat = np.hypot(tx, ty)
        dist = np.hypot(flat, tz)
        with np.errstate(divide="ignore", invalid="ignore"):
            az_slack = np.where(flat > reach, np.arcsin(np.clip(reach / flat, 0.0, 1.0)), np.pi)
            el_slack = np.arcsin(np.clip(reach / dist, 0.0, 1.0))
            el = np.arcsin(np.clip(tz / dist, -1.0, 1.0))
        in_az = np.abs(_wrap(np.arctan2(ty, tx) - self.az_mid)) <= self.az_half + az_slack
        in_el = (el + el_slack >= self.el_lo) & (el - el_slack <= self.el_hi)
        hit = np.flatnonzero((dist <= reach) | (in_az & in_el))
        if hit.size == 0:
            return hit
        ends = np.append(self.starts, self.n)
        return np.concatenate([np.arange(self.starts[k], ends[k + 1]) for k in hit])


def cast_rays(scene: Scene, origins: np.ndarray, dirs: np.ndarray, times: np.ndarray) -> Hits:
    """Cast N rays (origins, unit dirs: (N, 3); times: (N,) s) against the scene.

    Ties go to the surface listed first (the ground, then the boxes in order).
    """
    n = origins.shape[0]
    dt = np.asarray(times, dtype=np.float64) - scene.t_ref
    first, last = np.full(n, np.inf), np.full(n, -np.inf)
    first_surface, last_surface = np.full(n, -1), np.full(n, -1)

    def take(rows: np.ndarray, dist: np.ndarray, surface: int) -> None:
        nearer = dist < first[rows]
        farther = np.isfinite(dist) & (dist > last[rows])
        first[rows[nearer]], first_surface[rows[nearer]] = dist[nearer], surface
        last[rows[farther]], last_surface[rows[farther]] = dist[farther], surface

    if scene.ground_z is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (scene.ground_z - origins[:, 2]) / dirs[:, 2]
        take(np.arange(n), np.where((dirs[:, 2] < 0) & (t > 0), t, np.inf), 0)
    if scene.boxes and n:
        sectors = _Sectors.of(origins, dirs, dt)
        for i, box in enumerate(scene.boxes, start=1):
            rays = sectors.rays_near(box)
            if rays.size:
                o_cols: Columns = (origins[rays, 0], origins[rays, 1], origins[rays, 2])
                d_cols: Columns = (dirs[rays, 0], dirs[rays, 1], dirs[rays, 2])
                take(rays, _box_entry(box, o_cols, d_cols, dt[rays]), i)
    last[last_surface < 0] = np.inf
    return Hits(first, first_surface, last, last_surface)
