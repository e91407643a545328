"""The spatial index behind map matching: per grid cell, the lane pieces worth projecting on.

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
from smdt.roadnet.lanepieces import TWO_PI, Pieces, box_bounds, lane_pieces
from smdt.roadnet.net import RoadNet


@dataclass(frozen=True)
class LaneIndex:
    """Candidate pieces per (cell, heading bin); `lookup` turns positions into candidates."""

    pieces: Pieces
    max_dist: float
    cos_err: float  # cos(max_heading_err): a piece is admissible when u·heading >= this
    cell: float
    bins: int  # heading bins; bin `bins` is for positions without a heading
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


_CHUNK = 1 << 18  # (piece, cell) pairs per stripe of columns: bounds the build's memory


def _near_pairs(
    p: Pieces,
    sel: np.ndarray,
    cols: tuple[np.ndarray, np.ndarray],
    rows: tuple[np.ndarray, ...],
    grid: tuple[np.ndarray, int, float, float],
) -> tuple[np.ndarray, ...]:
    """(cell key, piece, nearest, farthest) for pieces `sel` and the cells of their column
    range `cols` and row range `rows` within reach `r`; `grid` is (origin, rows, cell, r)."""
    lo, n_rows, cell, r = grid
    ny = rows[1] - rows[0] + 1
    n = (cols[1] - cols[0] + 1) * ny
    k = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    ix = np.repeat(cols[0], n) + k // np.repeat(ny, n)
    iy = np.repeat(rows[0], n) + k % np.repeat(ny, n)
    seg = tuple(np.repeat(p[f][sel], n) for f in ("ax", "ay", "bx", "by", "inv2"))
    lower, upper = box_bounds(lo[0] + (ix + 0.5) * cell, lo[1] + (iy + 0.5) * cell, cell / 2, seg)
    near = lower <= r
    key = ix[near] * n_rows + iy[near]
    order = np.argsort(key, kind="stable")
    piece = np.repeat(sel.astype(np.int32), n)[near]
    return key[order], piece[order], lower[near][order], upper[near][order]


def _lists(
    p: Pieces, pairs: tuple[np.ndarray, ...], max_heading_err: float, bins: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per (cell, bin): the pieces that can be the nearest admissible one for some point of
    the cell and some heading of the bin. Returns list keys (sorted), sizes and pieces."""
    key, piece, lower, upper = pairs
    width = TWO_PI / bins
    # angle to a bin's centre <= e  <=>  cos(angle) >= cos(e), for e in [0, pi]
    cos_sure = np.cos(max_heading_err - width / 2) + 1e-9 if max_heading_err >= width / 2 else 2
    cos_maybe = np.cos(min(max_heading_err + width / 2, np.pi)) - 1e-9
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    group = np.repeat(np.arange(starts.size), np.diff(np.r_[starts, key.size]))
    ux, uy = p["ux"][piece], p["uy"][piece]
    keys, cands = [], []
    for i in range(bins + 1):
        if i == bins:  # positions without a heading
            sure = maybe = np.ones(piece.size, dtype=bool)
        else:
            along = ux * np.cos((i + 0.5) * width) + uy * np.sin((i + 0.5) * width)
            sure, maybe = along >= cos_sure, along >= cos_maybe
        bound = np.minimum.reduceat(np.where(sure, upper, np.inf), starts)
        keep = maybe & (lower <= bound[group])
        keys.append(key[keep] * (bins + 1) + i)
        cands.append(piece[keep])
    all_keys = np.concatenate(keys)
    order = np.argsort(all_keys, kind="stable")
    all_keys = all_keys[order]
    first = np.flatnonzero(np.r_[True, all_keys[1:] != all_keys[:-1]])
    return all_keys[first], np.diff(np.r_[first, all_keys.size]), np.concatenate(cands)[order]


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
    """Cut the lanes into pieces and list each cell's candidates, a stripe of columns at a
    time (stripes run in key order, so their lists concatenate sorted)."""
    if not (min(max_dist, cell, piece_length, heading_bins) > 0 and max_heading_err >= 0):
        raise RoadNetError(net.file, "max_dist, cell, piece_length, heading_bins must be > 0")
    p = lane_pieces(net, piece_length, junctions)
    x0, y0 = p["ax"] + np.minimum(p["bx"], 0), p["ay"] + np.minimum(p["by"], 0)
    x1, y1 = p["ax"] + np.maximum(p["bx"], 0), p["ay"] + np.maximum(p["by"], 0)
    lo = np.array([x0.min(), y0.min()]) - max_dist - cell
    i0 = np.floor((np.c_[x0, y0] - max_dist - lo) / cell).astype(np.int64)
    i1 = np.floor((np.c_[x1, y1] + max_dist - lo) / cell).astype(np.int64)
    shape = (int(i1[:, 0].max()) + 2, int(i1[:, 1].max()) + 2)
    grid = (lo, shape[1], float(cell), float(max_dist))
    by_col = np.argsort(i0[:, 0], kind="stable")
    first_col = i0[by_col, 0]
    reach = int((i1[:, 0] - i0[:, 0]).max())
    pairs = int(((i1 - i0 + 1).prod(axis=1)).sum())
    stripe = max(1, shape[0] * _CHUNK // max(pairs, 1))
    keys, sizes, cands = [], [], []
    for c0 in range(0, shape[0], stripe):
        c1 = c0 + stripe - 1
        sel = by_col[
            np.searchsorted(first_col, c0 - reach) : np.searchsorted(first_col, c1, "right")
        ]
        sel = sel[i1[sel, 0] >= c0]
        if sel.size == 0:
            continue
        cols = (np.maximum(i0[sel, 0], c0), np.minimum(i1[sel, 0], c1))
        near = _near_pairs(p, sel, cols, (i0[sel, 1], i1[sel, 1]), grid)
        k, n, c = _lists(p, near, max_heading_err, heading_bins)
        keys.append(k)
        sizes.append(n)
        cands.append(c)
    size = np.concatenate(sizes)
    return LaneIndex(
        pieces=p,
        max_dist=float(max_dist),
        cos_err=float(np.cos(min(max_heading_err, np.pi))),
        cell=float(cell),
        bins=int(heading_bins),
        lo=lo,
        shape=shape,
        keys=np.concatenate(keys),
        ptr=np.r_[0, np.cumsum(size)].astype(np.int64),
        cand=np.concatenate(cands),
    )
