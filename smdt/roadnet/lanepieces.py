"""Lane shapes as short straight pieces, and the exact distances the map matcher needs.

A piece is a start point (ax, ay) and a vector (bx, by), with its unit direction (ux, uy),
its distance `s0` along its lane's shape, and `scale` from shape metres to SUMO lane metres.
"""

from __future__ import annotations

import numpy as np

from smdt.errors import RoadNetError
from smdt.roadnet.net import RoadNet

TWO_PI = 2 * np.pi
Pieces = dict[str, np.ndarray]


def _dist(
    px: np.ndarray, py: np.ndarray, seg: tuple[np.ndarray, ...]
) -> tuple[np.ndarray, np.ndarray]:
    ax, ay, bx, by, inv2 = seg
    rx, ry = px - ax, py - ay
    t = np.clip((rx * bx + ry * by) * inv2, 0.0, 1.0)
    gx, gy = rx - t * bx, ry - t * by
    return np.sqrt(gx * gx + gy * gy), t


def seg_dist(
    px: np.ndarray, py: np.ndarray, p: Pieces, idx: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Distance from points to pieces `idx`, and the projection parameter t in [0, 1]."""
    return _dist(px, py, tuple(p[f][idx] for f in ("ax", "ay", "bx", "by", "inv2")))


def box_bounds(
    cx: np.ndarray, cy: np.ndarray, h: float, seg: tuple[np.ndarray, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Nearest and farthest distance from pieces (ax, ay, bx, by, inv2) to the squares of
    half-side `h` at (cx, cy): the farthest point is a corner; the nearest is 0 on overlap."""
    ax, ay, bx, by, _ = seg
    ex, ey = ax + bx, ay + by
    # separating axes: x, y and the piece's normal
    apart = (
        (np.minimum(ax, ex) > cx + h)
        | (np.maximum(ax, ex) < cx - h)
        | (np.minimum(ay, ey) > cy + h)
        | (np.maximum(ay, ey) < cy - h)
        | (np.abs(by * (cx - ax) - bx * (cy - ay)) > h * (np.abs(bx) + np.abs(by)))
    )
    nearest = np.minimum(
        np.hypot(np.maximum(np.abs(ax - cx) - h, 0), np.maximum(np.abs(ay - cy) - h, 0)),
        np.hypot(np.maximum(np.abs(ex - cx) - h, 0), np.maximum(np.abs(ey - cy) - h, 0)),
    )
    farthest = np.zeros_like(cx)
    for sx in (-h, h):
        for sy in (-h, h):
            corner = _dist(cx + sx, cy + sy, seg)[0]
            nearest = np.minimum(nearest, corner)
            farthest = np.maximum(farthest, corner)
    return np.where(apart, nearest, 0.0), farthest


def lane_pieces(net: RoadNet, piece_length: float, junctions: bool) -> Pieces:
    """Every lane-table shape cut into pieces: start (ax, ay), vector (bx, by), unit direction
    (ux, uy), distance `s0` along the shape, `scale` from shape metres to SUMO lane metres."""
    pts, n_lanes = net.lane_xy, len(net.lane_ids)
    lane_of_pt = np.repeat(np.arange(n_lanes), np.diff(net.lane_ptr))
    is_seg = lane_of_pt[:-1] == lane_of_pt[1:]
    if not junctions:
        is_seg &= net.lane_conn[lane_of_pt[:-1]] < 0
    a, b, seg_lane = pts[:-1][is_seg], pts[1:][is_seg], lane_of_pt[:-1][is_seg]
    seg_len = np.hypot(*(b - a).T)
    if seg_len.size == 0:
        raise RoadNetError(net.file, "no lane has a shape to match against")
    cum = np.concatenate(([0.0], np.cumsum(seg_len)))
    seg_s0 = cum[:-1] - cum[np.searchsorted(seg_lane, seg_lane)]
    shape_len = np.bincount(seg_lane, seg_len, minlength=n_lanes)
    scale = np.where(shape_len > 0, net.lane_length / np.maximum(shape_len, 1e-9), 1.0)
    n_sub = np.maximum(1, np.ceil(seg_len / piece_length)).astype(np.int64)
    rep = np.repeat(np.arange(seg_len.size), n_sub)
    k = np.arange(rep.size) - np.repeat(np.cumsum(n_sub) - n_sub, n_sub)
    t0, dt = k / n_sub[rep], 1.0 / n_sub[rep]
    ab = (b - a)[rep]
    start = a[rep] + t0[:, None] * ab
    length = dt * seg_len[rep]
    unit = ab / np.maximum(np.hypot(*ab.T), 1e-12)[:, None]
    return {
        "ax": start[:, 0],
        "ay": start[:, 1],
        "bx": dt * ab[:, 0],
        "by": dt * ab[:, 1],
        "inv2": np.where(length > 0, 1.0 / np.maximum(length, 1e-12) ** 2, 0.0),
        "ux": unit[:, 0],
        "uy": unit[:, 1],
        "s0": seg_s0[rep] + t0 * seg_len[rep],
        "len": length,
        "lane": seg_lane[rep],
        "scale": scale[seg_lane[rep]],
    }
