"""Ray casting for a spinning unit: its rays as firings x channels, each box culled per firing by
azimuth and per channel by elevation as the sensor sees it, before the exact slab test.

Same hits as `lidar_scene.cast_rays` on the same rays (up to float rounding), at a fraction of
the cost: the ground distance of every ray comes from angle sums of a firing's azimuth and a
channel's offsets (no trigonometric call per ray), and full ray geometry is made only for the
rays that can reach a box's bounding sphere. This lets three RS80 heads run in real time on
two cores (`smdt demo`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.scene import (
    Box,
    Columns,
    Hits,
    Scene,
    _bounding_sphere,
    _box_entry,
    _wrap,
)


@dataclass(frozen=True, eq=False)
class Head:
    """A head's channel geometry (C channels), angles in radians, sensor frame.

    `turn`: rotation of the head between a firing's start and a channel's shot; `horiz`,
    `vert`: the channel's calibrated offsets; `rx`, `rz`: lens-centre offset (m).
    """

    turn: np.ndarray
    horiz: np.ndarray
    vert: np.ndarray
    rx: float
    rz: float


@dataclass(frozen=True, eq=False)
class _Rays:
    """The rays of F firings x C channels in the scene's frame, made for given flat indices."""

    head: Head
    azimuth: np.ndarray  # (F,) start azimuth of each firing, rad
    rot: np.ndarray
    move: np.ndarray

    def columns(self, rows: np.ndarray) -> tuple[Columns, Columns]:
        """(origins, directions) as x, y, z columns for the flat ray indices `rows`."""
        head, channels = self.head, self.head.vert.size
        c = rows % channels
        h = self.azimuth[rows // channels] + head.turn[c]
        hf = h + head.horiz[c]
        cv = np.cos(head.vert[c])
        sensor_o = (head.rx * np.cos(h), -head.rx * np.sin(h), np.full(rows.size, head.rz))
        sensor_d = (cv * np.cos(hf), -cv * np.sin(hf), np.sin(head.vert[c]))
        r, t = self.rot, self.move
        o = [r[i, 0] * sensor_o[0] + r[i, 1] * sensor_o[1] + r[i, 2] * sensor_o[2] + t[i]
             for i in range(3)]
        d = [r[i, 0] * sensor_d[0] + r[i, 1] * sensor_d[1] + r[i, 2] * sensor_d[2]
             for i in range(3)]
        return (o[0], o[1], o[2]), (d[0], d[1], d[2])


def _ground(ground_z: float, head: Head, azimuth: np.ndarray, rot: np.ndarray,
            move: np.ndarray) -> np.ndarray:
    """Distance along every ray (F * C) to the ground plane, inf where it does not reach it."""
    cv, sv = np.cos(head.vert), np.sin(head.vert)
    shape = (azimuth.size, head.vert.size)
    if rot[2, 0] or rot[2, 1]:
        # a tilted head: z of R @ (cv cos(a + b), -cv sin(a + b), sv) and of the lens offset,
        # expanded with the angle-sum identities (a per firing, b per channel)
        ca, sa = np.cos(azimuth)[:, None], np.sin(azimuth)[:, None]
        hf = head.turn + head.horiz
        ux, uy = rot[2, 0] * cv, -rot[2, 1] * cv
        fc, fs = np.cos(hf), np.sin(hf)
        dz = ca * (ux * fc + uy * fs) + sa * (uy * fc - ux * fs) + rot[2, 2] * sv
        tc, ts = np.cos(head.turn), np.sin(head.turn)
        ox, oy = rot[2, 0] * head.rx, -rot[2, 1] * head.rx
        oz = ca * (ox * tc + oy * ts) + sa * (oy * tc - ox * ts) + rot[2, 2] * head.rz + move[2]
    else:  # level: a ray's height only depends on its channel
        dz = rot[2, 2] * sv
        oz = np.full(dz.shape, rot[2, 2] * head.rz + move[2])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (ground_z - oz) / dz
    return np.broadcast_to(np.where((dz < 0) & (t > 0), t, np.inf), shape).copy().ravel()


def cast_spinning(scene: Scene, head: Head, azimuth: np.ndarray, times: np.ndarray,
                  mount: SensorPose | None = None) -> Hits:
    """Cast the rays of F firings (start azimuth (F,) rad; shot times (F, C) s) of `head`,
    mounted at `mount` in the scene's frame (None: the scene is in the sensor frame).

    Rays are in firing-major order (F * C), as `cast_rays` takes them flattened; ties go to
    the surface listed first (the ground, then the boxes in order).
    """
    rot = np.eye(3) if mount is None else mount.rotation
    move = np.zeros(3) if mount is None else mount.translation
    dt = (np.asarray(times, dtype=np.float64) - scene.t_ref).ravel()
    n = dt.size
    first_surface, last_surface = np.full(n, -1), np.full(n, -1)
    if scene.ground_z is not None:
        first = _ground(scene.ground_z, head, azimuth, rot, move)
        hit = np.isfinite(first)
        first_surface[hit] = 0
        last_surface[hit] = 0
        last = np.where(hit, first, -np.inf)
    else:
        first, last = np.full(n, np.inf), np.full(n, -np.inf)
    if scene.boxes and n:
        rays = _Rays(head, azimuth, rot, move)
        hf = head.turn + head.horiz
        view = _View(span=(float(dt.min()), float(dt.max())), mount=mount,
                     lens=float(np.hypot(head.rx, head.rz)),
                     mid=0.5 * float(hf.max() + hf.min()), half=0.5 * float(hf.max() - hf.min()))
        for i, box in enumerate(scene.boxes, start=1):
            rows = view.candidates(box, azimuth, head.vert)
            if not rows.size:
                continue
            o_cols, d_cols = rays.columns(rows)
            dist = _box_entry(box, o_cols, d_cols, dt[rows])
            nearer = dist < first[rows]
            farther = np.isfinite(dist) & (dist > last[rows])
            first[rows[nearer]], first_surface[rows[nearer]] = dist[nearer], i
            last[rows[farther]], last_surface[rows[farther]] = dist[farther], i
    last[last_surface < 0] = np.inf
    return Hits(first, first_surface, last, last_surface)


@dataclass(frozen=True)
class _View:
    """What the culling needs of one cast: its time span (s from the scene's reference), the
    head's mount and lens offset, and the spread of its channels' azimuth offsets (rad)."""

    span: tuple[float, float]
    mount: SensorPose | None
    lens: float
    mid: float
    half: float

    def candidates(self, box: Box, azimuth: np.ndarray, vert: np.ndarray) -> np.ndarray:
        """Flat indices of the rays whose direction from the head's centre enters the box's
        bounding sphere (grown by the lens offset): a cone test, so no hit is left out."""
        channels = vert.size
        cx, cy, cz, radius = _bounding_sphere(box, *self.span)
        radius += self.lens + 1e-6
        c = np.array([cx, cy, cz])
        if self.mount is not None:
            c = self.mount.rotation.T @ (c - self.mount.translation)
        flat = float(np.hypot(c[0], c[1]))
        dist = float(np.linalg.norm(c))
        if dist <= radius:
            return np.arange(azimuth.size * channels)
        if flat > radius:
            # the sensor's azimuth h turns clockwise seen from above: x = cos h, y = -sin h
            width = float(np.arcsin(radius / flat))
            heading = float(np.arctan2(-c[1], c[0]))
            firings = np.flatnonzero(
                np.abs(_wrap(azimuth + self.mid - heading)) <= width + self.half)
        else:  # the sphere covers the pole: every azimuth
            firings = np.arange(azimuth.size)
        elevation = float(np.arctan2(c[2], flat))
        beams = np.flatnonzero(np.abs(vert - elevation) <= float(np.arcsin(radius / dist)))
        if not firings.size or not beams.size:
            return np.zeros(0, dtype=np.int64)
        return (firings[:, None] * channels + beams[None, :]).ravel()
