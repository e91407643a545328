"""The spatial index behind map matching: short lane pieces and per-cell candidate lists.

Lane shapes are cut into pieces of at most `piece_length` m. For every grid cell near a lane
and every heading bin (plus one bin for "no heading"), a list keeps only the pieces that can
be the nearest admissible piece for some point of the cell: a piece is dropped when its
nearest distance to the cell exceeds the farthest distance from the cell to a piece that is
admissible for every heading of the bin. A lookup therefore yields a handful of candidates
whose exact projection gives the same answer as a brute-force search up to `max_dist`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smdt.errors import RoadNetError
from smdt.roadnet import RoadNet

TWO_PI = 2 * np.pi
Pieces = dict[str, np.ndarray]


def seg_dist(
    px: np.ndarray, py: np.ndarray, p: Pieces, idx: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Distance from points to pieces `idx`, and the projection parameter t in [0, 1]."""
    rx, ry = px - p["ax"][idx], py - p["ay"][idx]
    bx, by = p["bx"][idx], p["by"][idx]
    t = np.clip((rx * bx + ry * by) * p["inv2"][idx], 0.0, 1.0)
    gx, gy = rx - t * bx, ry - t * by
    return np.sqrt(gx * gx + gy * gy), t


def _box_bounds(
    cx: np.ndarray, cy: np.ndarray, h: float, p: Pieces, idx: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Nearest and farthest distance from pieces `idx` to the squares of half-side `h` at
    (cx, cy): the farthest point of a square is a corner; the nearest is 0 if they overlap."""
    ax, ay, bx, by = p["ax"][idx], p["ay"][idx], p["bx"][idx], p["by"][idx]
    # separating axes: x, y and the piece's normal
    apart = (
        (np.minimum(ax, ax + bx) > cx + h)
        | (np.maximum(ax, ax + bx) < cx - h)
        | (np.minimum(ay, ay + by) > cy + h)
        | (np.maximum(ay, ay + by) < cy - h)
        | (np.abs(by * (cx - ax) - bx * (cy - ay)) > h * (np.abs(bx) + np.abs(by)))
    )
    ends = [
        np.hypot(np.maximum(np.abs(ex - cx) - h, 0), np.maximum(np.abs(ey - cy) - h, 0))
        for ex, ey in ((ax, ay), (ax + bx, ay + by))
    ]
    corners = [seg_dist(cx + sx, cy + sy, p, idx)[0] for sx in (-h, h) for sy in (-h, h)]
    nearest = np.where(apart, np.min([*ends, *corners], axis=0), 0.0)
    return nearest, np.max(corners, axis=0)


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


@dataclass(frozen=True)
class LaneIndex:
    """Candidate pieces per (cell, heading bin); `lookup` turns positions into candidates."""

    pieces: Pieces
    max_dist: float
    cos_err: float  # cos(max_heading_err): a piece is admissible when u·heading >= this
    cell: float
    bins: int
    lo: np.ndarray  # (2,) grid origin, m
    shape: tuple[int, int]  # cells along x, y
    keys: np.ndarray  # sorted (cell * (bins + 1) + bin) of every non-empty list
    ptr: np.ndarray  # list k is cand[ptr[k]:ptr[k + 1]]
    cand: np.ndarray

    def lookup(self, pos: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, ...]:
        """Positions sorted by cell (`order`), then per candidate its row in that order and
        its piece; also `count` candidates per sorted row and the row's `first` candidate."""
        cell = np.floor((pos - self.lo) / self.cell)
        inside = np.all((cell >= 0) & (cell < self.shape), axis=1)
        cell = np.where(inside[:, None], cell, 0).astype(np.int64)
        known = ~np.isnan(yaw)
        # NaN through `%` takes a slow path in libm: keep NaN away from it
        b = np.floor((np.where(known, yaw, 0.0) % TWO_PI) / (TWO_PI / self.bins))
        b = np.where(known, np.minimum(b, self.bins - 1), self.bins).astype(np.int64)
        key = (cell[:, 0] * self.shape[1] + cell[:, 1]) * (self.bins + 1) + b
        order = np.argsort(key)  # sorted lookups walk the index in order: fewer cache misses
        key = key[order]
        at = np.minimum(np.searchsorted(self.keys, key), self.keys.size - 1)
        start = self.ptr[at]
        count = np.where(inside[order] & (self.keys[at] == key), self.ptr[at + 1] - start, 0)
        first = np.cumsum(count) - count
        row = np.repeat(np.arange(len(pos)), count)
        cand = self.cand[np.repeat(start - first, count) + np.arange(row.size)]
        return order, row, cand, count, first


def build_lane_index(
    net: RoadNet,
    *,
    max_dist: float,
    max_heading_err: float,
    cell: float,
    piece_length: float,
    heading_bins: int,
    junctions: bool,
) -> LaneIndex:
    """Cut the lanes into pieces and list each cell's candidates for every heading bin."""
    if not (min(max_dist, cell, piece_length, heading_bins) > 0 and max_heading_err >= 0):
        raise RoadNetError(net.file, "max_dist, cell, piece_length, heading_bins must be > 0")
    p = lane_pieces(net, piece_length, junctions)
    x0, y0 = p["ax"] + np.minimum(p["bx"], 0), p["ay"] + np.minimum(p["by"], 0)
    x1, y1 = p["ax"] + np.maximum(p["bx"], 0), p["ay"] + np.maximum(p["by"], 0)
    lo = np.array([x0.min(), y0.min()]) - max_dist - cell
    i0 = np.floor((np.c_[x0, y0] - max_dist - lo) / cell).astype(np.int64)
    i1 = np.floor((np.c_[x1, y1] + max_dist - lo) / cell).astype(np.int64)
    shape = (int(i1[:, 0].max()) + 2, int(i1[:, 1].max()) + 2)
    nx, ny = i1[:, 0] - i0[:, 0] + 1, i1[:, 1] - i0[:, 1] + 1
    piece = np.repeat(np.arange(nx.size), nx * ny)
    k = np.arange(piece.size) - np.repeat(np.cumsum(nx * ny) - nx * ny, nx * ny)
    ix, iy = i0[piece, 0] + k // ny[piece], i0[piece, 1] + k % ny[piece]
    centre_x, centre_y = lo[0] + (ix + 0.5) * cell, lo[1] + (iy + 0.5) * cell
    lower, upper = _box_bounds(centre_x, centre_y, cell / 2, p, piece)
    near = lower <= max_dist
    piece, lower, upper = piece[near], lower[near], upper[near]
    key = ix[near] * shape[1] + iy[near]
    order = np.argsort(key, kind="stable")
    piece, key, lower, upper = piece[order], key[order], lower[order], upper[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    group = np.repeat(np.arange(starts.size), np.diff(np.r_[starts, key.size]))
    direction = np.arctan2(p["uy"][piece], p["ux"][piece])
    width = TWO_PI / heading_bins
    keys, cands = [], []
    for b in range(heading_bins + 1):  # the last bin is for positions without a heading
        if b == heading_bins:
            sure = maybe = np.ones(piece.size, dtype=bool)
        else:
            err = np.abs((direction - (b + 0.5) * width + np.pi) % TWO_PI - np.pi)
            sure, maybe = err <= max_heading_err - width / 2, err <= max_heading_err + width / 2
        bound = np.minimum.reduceat(np.where(sure, upper, np.inf), starts)
        keep = maybe & (lower <= bound[group])
        keys.append(key[keep] * (heading_bins + 1) + b)
        cands.append(piece[keep])
    all_keys, all_cands = np.concatenate(keys), np.concatenate(cands)
    order = np.argsort(all_keys, kind="stable")
    all_keys = all_keys[order]
    first = np.flatnonzero(np.r_[True, all_keys[1:] != all_keys[:-1]])
    return LaneIndex(
        pieces=p,
        max_dist=float(max_dist),
        cos_err=float(np.cos(min(max_heading_err, np.pi))),
        cell=float(cell),
        bins=int(heading_bins),
        lo=lo,
        shape=shape,
        keys=all_keys[first],
        ptr=np.r_[first, all_keys.size],
        cand=all_cands[order],
    )
