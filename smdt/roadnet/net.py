"""The road network as numpy arrays: nodes, directed links, link-to-link connections, lane shapes.

A *link* is one non-internal SUMO edge. A route is a sequence of links joined by *connections*
(SUMO's ``<connection>`` elements, merged per pair of edges), so turn restrictions hold. Each
connection carries the internal junction lane it drives over (its *via*): length, free-flow
time, shape and SUMO's turn direction ``dir`` (``s`` straight, ``l``/``r`` left/right,
``L``/``R`` partially, ``t``/``T`` turnaround).

Geometry: the *lane table* holds every lane of a link that the loaded vehicle class may use,
plus one row per connection-level via chain (internal lanes concatenated); all shapes are
stored CSR-style (``lane_xy[lane_ptr[j]:lane_ptr[j + 1]]``). ``link_lane[i]`` names the link's
*driving lane*: the kerb-side lane (lowest SUMO index) that the vehicle class may use, which is
where waypoints are placed. Shape lengths differ slightly from SUMO's lane length; positions
along a shape are scaled to the link length (``lane_length`` is SUMO's value).

Capacity: ``k_max = lanes × jam_density`` veh/m, ``lanes`` counting only lanes the vehicle class
may use, ``jam_density`` 1/7.5 veh/m per lane by default (7.5 m = SUMO's default car length
5 m plus minGap 2.5 m), configurable at load time.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from functools import cached_property

import numpy as np

from smdt.errors import RoadNetError

DEFAULT_JAM_DENSITY = 1.0 / 7.5  # veh/m per lane


@dataclass(frozen=True, eq=False)
class RoadNet:
    """A loaded road network; every array is read-only. Build with `build_roadnet`."""

    file: str
    lefthand: bool
    node_ids: np.ndarray  # (n_nodes,) str, junction ids
    node_xy: np.ndarray  # (n_nodes, 2) float64, m, map frame
    link_ids: np.ndarray  # (n_links,) str, edge ids
    link_from: np.ndarray  # (n_links,) int32 node index
    link_to: np.ndarray  # (n_links,) int32 node index
    link_length: np.ndarray  # (n_links,) float64 m
    link_lanes: np.ndarray  # (n_links,) int16, lanes the vehicle class may use
    link_v_free: np.ndarray  # (n_links,) float64 m/s
    link_k_max: np.ndarray  # (n_links,) float64 veh/m
    link_lane: np.ndarray  # (n_links,) int32 lane-table row of the driving lane
    out_ptr: np.ndarray  # (n_nodes + 1,) int32: links leaving node n are out_links[ptr[n]:ptr[n+1]]
    out_links: np.ndarray  # (n_links,) int32
    conn_from: np.ndarray  # (n_conns,) int32 link, sorted by (from, to)
    conn_to: np.ndarray  # (n_conns,) int32 link
    conn_dir: np.ndarray  # (n_conns,) <U1, SUMO dir
    conn_via_length: np.ndarray  # (n_conns,) float64 m, 0 when the junction has no internal lanes
    conn_via_time: np.ndarray  # (n_conns,) float64 s at the internal lanes' speed limits
    conn_lane: np.ndarray  # (n_conns,) int32 lane-table row of the via chain, -1 if none
    succ_ptr: np.ndarray  # (n_links + 1,) int32: connections of link i are [ptr[i]:ptr[i+1]]
    lane_ids: np.ndarray  # (n_lanes,) str, SUMO lane id (first lane of a via chain)
    lane_link: np.ndarray  # (n_lanes,) int32 link, -1 for via chains
    lane_conn: np.ndarray  # (n_lanes,) int32 connection, -1 for link lanes
    lane_length: np.ndarray  # (n_lanes,) float64 m (SUMO's length)
    lane_ptr: np.ndarray  # (n_lanes + 1,) int64 into lane_xy
    lane_xy: np.ndarray  # (n_points, 2) float64 m
    lane_z: np.ndarray  # (n_points,) float64 m, the net's elevation (0 where it has none)
    _link_index: dict[str, int] = field(repr=False)
    _node_index: dict[str, int] = field(repr=False)

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, np.ndarray):
                value.flags.writeable = False

    @property
    def n_nodes(self) -> int:
        return len(self.node_ids)

    @property
    def n_links(self) -> int:
        return len(self.link_ids)

    @property
    def n_conns(self) -> int:
        return len(self.conn_from)

    def link(self, edge_id: str) -> int:
        """Link index of a SUMO edge id."""
        try:
            return self._link_index[edge_id]
        except KeyError:
            raise RoadNetError(self.file, f"no drivable edge {edge_id!r}") from None

    def node(self, junction_id: str) -> int:
        """Node index of a SUMO junction id."""
        try:
            return self._node_index[junction_id]
        except KeyError:
            raise RoadNetError(self.file, f"no junction {junction_id!r}") from None

    def lane_shape(self, lane: int) -> np.ndarray:
        """(M, 2) shape of one lane-table row."""
        return self.lane_xy[self.lane_ptr[lane] : self.lane_ptr[lane + 1]]

    def lane_shape_z(self, lane: int) -> np.ndarray:
        """(M,) elevation of one lane-table row's shape points."""
        return self.lane_z[self.lane_ptr[lane] : self.lane_ptr[lane + 1]]

    def link_shape(self, link: int) -> np.ndarray:
        """(M, 2) shape of a link's driving lane, from its start to its end."""
        return self.lane_shape(int(self.link_lane[link]))

    def conn_shape(self, conn: int) -> np.ndarray:
        """(M, 2) shape of a connection's via chain; empty when it has none."""
        row = int(self.conn_lane[conn])
        return self.lane_shape(row) if row >= 0 else np.empty((0, 2))

    def successors(self, link: int) -> np.ndarray:
        """Links reachable from `link` through one connection."""
        return self.conn_to[self.succ_ptr[link] : self.succ_ptr[link + 1]]

    def connection(self, from_link: np.ndarray | int, to_link: np.ndarray | int) -> np.ndarray:
        """Connection index for each (from, to) pair, -1 where the two are not connected."""
        src = np.asarray(from_link, dtype=np.int64)
        dst = np.asarray(to_link, dtype=np.int64)
        keys = self._conn_keys
        if keys.size == 0:
            return np.full(np.broadcast(src, dst).shape, -1, dtype=np.int64)
        want = src * self.n_links + dst
        pos = np.minimum(np.searchsorted(keys, want), keys.size - 1)
        return np.where(keys[pos] == want, pos, -1)

    @cached_property
    def _conn_keys(self) -> np.ndarray:
        keys = self.conn_from.astype(np.int64) * self.n_links + self.conn_to
        keys.flags.writeable = False
        return keys

    def route_length(
        self, links: Sequence[int], start_offset: float = 0.0, end_offset: float | None = None
    ) -> float:
        """Metres driven from `start_offset` on the first link to `end_offset` on the last one,
        through the connections' internal lanes; a pair that is not connected is an error."""
        seq = np.asarray(links, dtype=np.int64)
        if seq.size == 0:
            raise RoadNetError(self.file, "a route needs at least one link")
        end = float(self.link_length[seq[-1]]) if end_offset is None else end_offset
        conns = self.connection(seq[:-1], seq[1:])
        if np.any(conns < 0):
            k = int(np.flatnonzero(conns < 0)[0])
            a, b = str(self.link_ids[seq[k]]), str(self.link_ids[seq[k + 1]])
            raise RoadNetError(self.file, f"no connection from {a!r} to {b!r}")
        inner = float(self.link_length[seq[:-1]].sum() + self.conn_via_length[conns].sum())
        return inner - start_offset + end


def _csr_ptr(keys: np.ndarray, n: int) -> np.ndarray:
    return np.concatenate(([0], np.cumsum(np.bincount(keys, minlength=n)))).astype(np.int32)


def build_roadnet(
    file: str,
    *,
    lefthand: bool,
    node_ids: Sequence[str],
    node_xy: np.ndarray,
    links: dict[str, np.ndarray],
    conns: dict[str, np.ndarray],
    lanes: dict[str, np.ndarray],
    jam_density: float = DEFAULT_JAM_DENSITY,
) -> RoadNet:
    """Assemble a `RoadNet` from per-item arrays, deriving k_max, the CSR tables and lookups.

    `links` has ids, from, to, length, lanes, v_free, lane; `conns` has from, to, dir,
    via_length, via_time, lane (any order); `lanes` has ids, link, conn, length, ptr, xy, with
    `conn` numbering connections in the given order (remapped here after sorting)."""
    if not jam_density > 0:
        raise RoadNetError(file, f"jam density must be positive, got {jam_density}")
    n_nodes, n_links = len(node_ids), len(links["ids"])
    order = np.lexsort((conns["to"], conns["from"]))
    remap = np.full(len(order) + 1, -1, dtype=np.int32)  # remap[-1] = -1 keeps "no connection"
    remap[order] = np.arange(len(order), dtype=np.int32)
    lane_conn = np.asarray(lanes["conn"], dtype=np.int32)
    link_from = np.asarray(links["from"], dtype=np.int32)
    n_lanes = np.asarray(links["lanes"], dtype=np.int16)
    conn_from = np.asarray(conns["from"], dtype=np.int32)[order]
    return RoadNet(
        file=file,
        lefthand=lefthand,
        node_ids=np.asarray(node_ids, dtype=str),
        node_xy=np.asarray(node_xy, dtype=np.float64).reshape(n_nodes, 2),
        link_ids=np.asarray(links["ids"], dtype=str),
        link_from=link_from,
        link_to=np.asarray(links["to"], dtype=np.int32),
        link_length=np.asarray(links["length"], dtype=np.float64),
        link_lanes=n_lanes,
        link_v_free=np.asarray(links["v_free"], dtype=np.float64),
        link_k_max=n_lanes * jam_density,
        link_lane=np.asarray(links["lane"], dtype=np.int32),
        out_ptr=_csr_ptr(link_from, n_nodes),
        out_links=np.argsort(link_from, kind="stable").astype(np.int32),
        conn_from=conn_from,
        conn_to=np.asarray(conns["to"], dtype=np.int32)[order],
        conn_dir=np.asarray(conns["dir"], dtype="<U1")[order],
        conn_via_length=np.asarray(conns["via_length"], dtype=np.float64)[order],
        conn_via_time=np.asarray(conns["via_time"], dtype=np.float64)[order],
        conn_lane=np.asarray(conns["lane"], dtype=np.int32)[order],
        succ_ptr=_csr_ptr(conn_from, n_links),
        lane_ids=np.asarray(lanes["ids"], dtype=str),
        lane_link=np.asarray(lanes["link"], dtype=np.int32),
        lane_conn=remap[lane_conn],
        lane_length=np.asarray(lanes["length"], dtype=np.float64),
        lane_ptr=np.asarray(lanes["ptr"], dtype=np.int64),
        lane_xy=np.asarray(lanes["xy"], dtype=np.float64).reshape(-1, 2),
        lane_z=np.asarray(lanes["z"] if "z" in lanes else np.zeros(len(lanes["xy"])),
                          dtype=np.float64).reshape(-1),
        _link_index={str(e): i for i, e in enumerate(links["ids"])},
        _node_index={str(n): i for i, n in enumerate(node_ids)},
    )
