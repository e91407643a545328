"""Map matching: snap many map-frame positions (and headings) to links, vectorized and exact.

Positions are looked up in a `LaneIndex` (see smdt.roadnet.laneindex), the few candidate pieces are
projected exactly, and the nearest admissible one wins: the answer equals a brute-force search
over every lane within `max_dist`. Lanes are every lane the loaded vehicle class may use plus
the junctions' internal lanes; offsets along lane shapes are scaled to SUMO's lane length.

Headings are yaw angles in radians, counter-clockwise from the map's +x axis (ROS/ENU, not
SUMO's navigation degrees). A lane piece is admissible when its driving direction is within
`max_heading_err` of the heading: this puts a vehicle on its side of a two-way street. A NaN
heading (unknown for that object) matches by distance alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smdt.errors import RoadNetError
from smdt.roadnet.laneindex import build_lane_index
from smdt.roadnet.lanepieces import seg_dist
from smdt.roadnet.net import RoadNet


@dataclass(frozen=True)
class MatchResult:
    """Per position: where it lies on the network; -1 / NaN / inf where nothing matched."""

    link: np.ndarray  # (N,) int32 link; on a junction lane: the link the connection leads to
    offset: np.ndarray  # (N,) float64 m from the link's start (0 on a junction lane)
    dist: np.ndarray  # (N,) float64 m from the position to the lane shape
    lane: np.ndarray  # (N,) int32 lane-table row
    conn: np.ndarray  # (N,) int32 connection when on a junction lane, else -1
    via_offset: np.ndarray  # (N,) float64 m along the connection's internal lanes, else NaN
    xy: np.ndarray  # (N, 2) float64 the matched point on the lane shape

    @property
    def matched(self) -> np.ndarray:
        return self.link >= 0


class MapMatcher:
    """Index over a `RoadNet`'s lanes for positions up to `max_dist` m from a lane shape."""

    def __init__(
        self,
        net: RoadNet,
        *,
        max_dist: float = 5.0,
        max_heading_err: float = np.pi / 2,
        cell: float = 2.0,
        piece_length: float = 8.0,
        heading_bins: int = 4,
        junctions: bool = True,
    ) -> None:
        self.net = net
        self.index = build_lane_index(
            net,
            max_dist=max_dist,
            max_heading_err=max_heading_err,
            cell=cell,
            piece_length=piece_length,
            heading_bins=heading_bins,
            junctions=junctions,
        )
        self.max_dist, self.max_heading_err = max_dist, max_heading_err

    @property
    def n_pieces(self) -> int:
        return int(self.index.pieces["lane"].size)

    def match(
        self,
        xy: np.ndarray,
        heading: np.ndarray | float | None = None,
        max_dist: float | None = None,
    ) -> MatchResult:
        """Match (N, 2) positions; `heading` is (N,) yaw in radians, a scalar, or None;
        `max_dist` (m) may tighten, never widen, the index's."""
        pos = np.asarray(xy, dtype=np.float64)
        if pos.ndim != 2 or pos.shape[1] != 2:
            raise RoadNetError(self.net.file, f"positions must have shape (N, 2), got {pos.shape}")
        limit = self.max_dist if max_dist is None else float(max_dist)
        if not 0 <= limit <= self.max_dist:
            raise RoadNetError(self.net.file, f"max_dist {limit} is outside [0, {self.max_dist}]")
        n = len(pos)
        yaw = np.full(n, np.nan)
        if heading is not None:
            yaw = np.broadcast_to(np.asarray(heading, dtype=np.float64), (n,))
        order, row, cand, count, first = self.index.lookup(pos, yaw)
        p, sorted_pos = self.index.pieces, pos[order]
        d, t = seg_dist(sorted_pos[row, 0], sorted_pos[row, 1], p, cand)
        ok = d <= limit
        if heading is not None:
            h = yaw[order]
            along = np.cos(h)[row] * p["ux"][cand] + np.sin(h)[row] * p["uy"][cand]
            ok &= np.isnan(h)[row] | (along >= self.index.cos_err)
        d = np.where(ok, d, np.inf)
        best = np.full(n, np.inf)
        if row.size:
            best[count > 0] = np.minimum.reduceat(d, first[count > 0])
        hit = np.flatnonzero(np.isfinite(d) & (d == best[row]))
        if hit.size:  # the first of equally near candidates wins
            hit = hit[np.r_[True, row[hit][1:] != row[hit][:-1]]]
        piece, t_out, dist = np.full(n, -1), np.zeros(n), np.full(n, np.inf)
        dest = order[row[hit]]
        piece[dest], t_out[dest], dist[dest] = cand[hit], t[hit], d[hit]
        return self._result(piece, t_out, dist)

    def _result(self, piece: np.ndarray, t: np.ndarray, dist: np.ndarray) -> MatchResult:
        net, p, hit = self.net, self.index.pieces, piece >= 0
        q = np.where(hit, piece, 0)
        lane = p["lane"][q]
        along = np.clip((p["s0"][q] + t * p["len"][q]) * p["scale"][q], 0, net.lane_length[lane])
        conn = np.where(hit, net.lane_conn[lane], -1)
        on_link = hit & (conn < 0)
        link = np.where(on_link, net.lane_link[lane], -1)
        link = np.where(conn >= 0, net.conn_to[np.maximum(conn, 0)], link)
        foot = np.c_[p["ax"][q] + t * p["bx"][q], p["ay"][q] + t * p["by"][q]]
        return MatchResult(
            link=link.astype(np.int32),
            offset=np.where(on_link, along, np.where(conn >= 0, 0.0, np.nan)),
            dist=dist,
            lane=np.where(hit, lane, -1).astype(np.int32),
            conn=conn.astype(np.int32),
            via_offset=np.where(conn >= 0, along, np.nan),
            xy=np.where(hit[:, None], foot, np.nan),
        )
