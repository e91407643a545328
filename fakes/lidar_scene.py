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


def _near_box(box: Box, origins: Columns, dirs: Columns, dt: np.ndarray) -> np.ndarray:
    """Rays that pass within the bounding sphere of the box over the rays' time span (cheap
    reject before the exact slab test)."""
    lo, hi = float(dt.min()), float(dt.max())
    mid = 0.5 * (lo + hi)
    drift = np.hypot(box.vx, box.vy) * 0.5 * (hi - lo)
    radius = 0.5 * float(np.linalg.norm([box.length, box.width, box.height])) + drift
    tx = (box.x + box.vx * mid) - origins[0]
    ty = (box.y + box.vy * mid) - origins[1]
    tz = box.z - origins[2]
    along = tx * dirs[0] + ty * dirs[1] + tz * dirs[2]
    miss2 = tx * tx + ty * ty + tz * tz - along * along
    return (miss2 <= radius * radius) & (along > -radius)


def cast_rays(scene: Scene, origins: np.ndarray, dirs: np.ndarray, times: np.ndarray) -> Hits:
    """Cast N rays (origins, unit dirs: (N, 3); times: (N,) s) against the scene."""
    n = origins.shape[0]
    dt = np.asarray(times, dtype=np.float64) - scene.t_ref
    o_cols: Columns = (origins[:, 0].copy(), origins[:, 1].copy(), origins[:, 2].copy())
    d_cols: Columns = (dirs[:, 0].copy(), dirs[:, 1].copy(), dirs[:, 2].copy())
    dist = np.full((len(scene.boxes) + 1, n), np.inf)
    if scene.ground_z is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (scene.ground_z - origins[:, 2]) / dirs[:, 2]
        dist[0] = np.where((dirs[:, 2] < 0) & (t > 0), t, np.inf)
    for i, box in enumerate(scene.boxes, start=1):
        dist[i] = _box_entry(box, o_cols, d_cols, dt)
    first_surface = np.argmin(dist, axis=0)
    first = dist[first_surface, np.arange(n)]
    finite = np.where(np.isfinite(dist), dist, -np.inf)
    last_surface = np.argmax(finite, axis=0)
    last = dist[last_surface, np.arange(n)]
    none = ~np.isfinite(first)
    first_surface[none] = -1
    last_surface[none] = -1
    return Hits(first, first_surface, last, last_surface)
