"""Detections seen against the boxes of live tracks: which fall inside one, and the merging
of the pieces a far or partly hidden object broke into back into one detection."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.detector.detections import Detections

Array = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class TrackBoxes:
    """Track footprints moving at constant velocity: centre x, y (m) at time t (s), velocity
    vx, vy (m/s), yaw (rad), length and width (m)."""

    x: Array
    y: Array
    vx: Array
    vy: Array
    t: Array
    yaw: Array
    length: Array
    width: Array

    def offsets(self, det: Detections) -> tuple[Array, Array]:
        """(tracks, detections) positions of each detection centre along and across each
        track's box, the box moved to the instant the detection was seen."""
        dt = det.t[None, :] - self.t[:, None]
        dx = det.x[None, :] - (self.x[:, None] + self.vx[:, None] * dt)
        dy = det.y[None, :] - (self.y[:, None] + self.vy[:, None] * dt)
        c, s = np.cos(self.yaw)[:, None], np.sin(self.yaw)[:, None]
        return c * dx + s * dy, c * dy - s * dx

    def contains(self, det: Detections, margin: float) -> NDArray[np.bool_]:
        """(tracks, detections): the detection centre lies within `margin` of the box."""
        along, across = self.offsets(det)
        return (np.abs(along) <= self.length[:, None] / 2 + margin) & (
            np.abs(across) <= self.width[:, None] / 2 + margin
        )


def _corners_along(det: Detections, rows: NDArray[np.intp], yaw: float) -> tuple[Array, Array]:
    """Corners of the rows' boxes projected on the axes of a box turned by `yaw`."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = det.length[rows] / 2, det.width[rows] / 2
    dc, ds = np.cos(det.yaw[rows]), np.sin(det.yaw[rows])
    xs, ys = [], []
    for sl, sw in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
        xs.append(det.x[rows] + sl * hl * dc - sw * hw * ds)
        ys.append(det.y[rows] + sl * hl * ds + sw * hw * dc)
    px, py = np.concatenate(xs), np.concatenate(ys)
    return c * px + s * py, c * py - s * px


def merge_fragments(det: Detections, boxes: TrackBoxes, growth: float) -> Detections:
    """Replace two or more detections centred inside one track's box by their union, when
    the union is at most `growth` (m) longer and wider than that box."""
    if len(det) < 2 or boxes.x.shape[0] == 0:
        return det
    inside = boxes.contains(det, 0.0)
    owner = np.where(inside.any(axis=0), np.argmax(inside, axis=0), -1)
    tracks, counts = np.unique(owner[owner >= 0], return_counts=True)
    if not np.any(counts >= 2):
        return det
    keep = np.ones(len(det), bool)
    merged: list[Detections] = []
    for k in tracks[counts >= 2]:
        rows = np.flatnonzero(owner == k)
        yaw = float(boxes.yaw[k])
        u, v = _corners_along(det, rows, yaw)
        length, width = u.max() - u.min(), v.max() - v.min()
        if length > boxes.length[k] + growth or width > boxes.width[k] + growth:
            continue
        mu, mv = (u.max() + u.min()) / 2, (v.max() + v.min()) / 2
        c, s = math.cos(yaw), math.sin(yaw)
        top = np.max(det.z[rows] + det.height[rows] / 2)
        bottom = np.min(det.z[rows] - det.height[rows] / 2)
        biggest = rows[np.argmax(det.n_points[rows])]
        weight = det.n_points[rows] / det.n_points[rows].sum()
        folded = (yaw + math.pi / 2) % math.pi - math.pi / 2
        if width > length:
            length, width = width, length
            folded = (folded + math.pi) % math.pi - math.pi / 2
        merged.append(
            Detections(
                np.array([c * mu - s * mv]),
                np.array([s * mu + c * mv]),
                np.array([(top + bottom) / 2]),
                np.array([folded]),
                np.array([length]),
                np.array([width]),
                np.array([top - bottom]),
                det.label[[biggest]],
                np.array([det.probability[rows].max()]),
                np.array([det.n_points[rows].sum()]),
                np.array([float(weight @ det.t[rows])]),
            )
        )
        keep[rows] = False
    if not merged:
        return det
    return Detections.concat([det.select(keep), *merged])
