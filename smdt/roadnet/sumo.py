"""Read a SUMO network (``.net.xml`` or ``.net.xml.gz``) with sumolib into a `RoadNet`.

Kept: non-internal edges with at least one lane the vehicle class may use (``vclass=None``
keeps every edge and lane), their lanes of that class, and the lane-level connections between
such lanes, merged per pair of edges (the one with the shortest internal path represents the
pair; every internal path stays in the lane table for map matching).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import xml.sax
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

from smdt.errors import RoadNetError
from smdt.roadnet.net import DEFAULT_JAM_DENSITY, RoadNet, build_roadnet

_PARSE_ERRORS = (
    xml.sax.SAXException,
    ET.ParseError,
    OSError,
    EOFError,
    KeyError,
    ValueError,
    IndexError,
    AttributeError,
    TypeError,
)


def load_roadnet(
    path: str | Path,
    *,
    vclass: str | None = "passenger",
    jam_density: float = DEFAULT_JAM_DENSITY,
    v_free: float | Mapping[str, float] | None = None,
) -> RoadNet:
    """Load a SUMO network file. `v_free` overrides the edges' speed limits (m/s): one value
    for every link, or a mapping from edge id to speed for some of them."""
    file = str(path)
    if not Path(path).is_file():
        raise RoadNetError(file, "no such file")
    try:
        lefthand = _root_attrs(file).get("lefthand", "false") == "true"
        net = sumolib.net.readNet(file, withInternal=True, withFoes=False)
    except _PARSE_ERRORS as err:
        reason = f"not a readable SUMO network ({type(err).__name__}: {err})"
        raise RoadNetError(file, reason) from err
    return _arrays(file, net, lefthand, vclass=vclass, jam_density=jam_density, v_free=v_free)


def _root_attrs(file: str) -> dict[str, str]:
    with sumolib.openz(file) as stream:
        for _, elem in ET.iterparse(stream, events=("start",)):
            if elem.tag != "net":
                raise ValueError(f"root element is <{elem.tag}>, not <net>")
            return dict(elem.attrib)
    raise ValueError("empty document")


def _allowed(lanes: list[Any], vclass: str | None) -> list[Any]:
    return [lane for lane in lanes if vclass is None or lane.allows(vclass)]


def _via_chain(net: Any, via_id: str) -> tuple[list[str], float, float, list[tuple[float, ...]]]:
    """Internal lanes from a connection's via lane to the next normal edge."""
    ids: list[str] = []
    length = time = 0.0
    shape: list[tuple[float, ...]] = []
    while via_id and via_id not in ids:
        lane = net.getLane(via_id)
        ids.append(via_id)
        length += lane.getLength()
        time += lane.getLength() / max(lane.getSpeed(), 0.1)
        points = [(p[0], p[1], p[2]) for p in lane.getShape3D()]
        shape.extend(points[1:] if shape and points and shape[-1] == points[0] else points)
        outgoing = lane.getOutgoing()
        via_id = outgoing[0].getViaLaneID() if outgoing else ""
    return ids, length, time, shape


def _speeds(
    file: str, edges: list[Any], native: list[float], v_free: float | Mapping[str, float] | None
) -> list[float]:
    if v_free is None:
        speeds = native
    elif isinstance(v_free, Mapping):
        ids = {e.getID(): i for i, e in enumerate(edges)}
        unknown = sorted(set(v_free) - set(ids))
        if unknown:
            raise RoadNetError(file, f"v_free names edges the network lacks: {unknown[:5]}")
        speeds = [float(v_free.get(e.getID(), s)) for e, s in zip(edges, native, strict=True)]
    else:
        speeds = [float(v_free)] * len(edges)
    if not all(s > 0 for s in speeds):
        raise RoadNetError(file, "every free-flow speed must be positive")
    return speeds


class _LaneTable:
    """Rows of the lane table as they are added: an edge's lanes (link set, conn -1) and the
    internal paths of connections (conn set, link -1)."""

    def __init__(self) -> None:
        self.ids: list[str] = []
        self.link: list[int] = []
        self.conn: list[int] = []
        self.length: list[float] = []
        self.shapes: list[list[tuple[float, float, float]]] = []  # x, y, z (0: no elevation)

    def add(self, lane_id: str, link: int, conn: int, length: float, shape: list[Any]) -> int:
        self.ids.append(lane_id)
        self.link.append(link)
        self.conn.append(conn)
        self.length.append(length)
        self.shapes.append([(p[0], p[1], p[2] if len(p) > 2 else 0.0) for p in shape])
        return len(self.ids) - 1

    def columns(self) -> dict[str, Any]:
        """The table as `build_roadnet` takes it: shapes flattened, with row pointers."""
        ptr = np.concatenate(([0], np.cumsum([len(s) for s in self.shapes]))).astype(np.int64)
        flat = np.array([p for s in self.shapes for p in s], dtype=np.float64).reshape(-1, 3)
        return {"ids": self.ids, "link": self.link, "conn": self.conn, "length": self.length,
                "ptr": ptr, "xy": flat[:, :2], "z": flat[:, 2]}


def _drivable_edges(file: str, net: Any, vclass: str | None) -> list[Any]:
    edges = [
        e
        for e in net.getEdges(withInternal=False)
        if e.getFunction() == "" and _allowed(e.getLanes(), vclass)
    ]
    if not edges:
        who = f"{vclass} vehicles" if vclass else "any vehicle"
        raise RoadNetError(file, f"the network has no edge that {who} may drive")
    return edges


def _edge_lanes(
    edges: list[Any], vclass: str | None, table: _LaneTable
) -> tuple[list[int], list[float], list[int]]:
    """Every edge's lanes of the class into the table; per edge the row of its first lane,
    its fastest lane's speed and its lane count."""
    drive_lane: list[int] = []
    native_speed: list[float] = []
    lane_count: list[int] = []
    for i, edge in enumerate(edges):
        lanes = _allowed(edge.getLanes(), vclass)
        rows = [table.add(ln.getID(), i, -1, ln.getLength(), ln.getShape3D()) for ln in lanes]
        drive_lane.append(rows[0])
        native_speed.append(max(ln.getSpeed() for ln in lanes))
        lane_count.append(len(lanes))
    return drive_lane, native_speed, lane_count


def _connections(
    net: Any,
    edges: list[Any],
    link_index: dict[str, int],
    vclass: str | None,
    table: _LaneTable,
) -> dict[tuple[int, int], dict[str, Any]]:
    """Lane connections merged per (from link, to link): its index and the best (direction,
    length, time, lane row) of the shortest internal path; every path goes into the table."""
    pairs: dict[tuple[int, int], dict[str, Any]] = {}
    for i, edge in enumerate(edges):
        for lane in _allowed(edge.getLanes(), vclass):
            for c in lane.getOutgoing():
                j = link_index.get(c.getTo().getID(), -1)
                if (
                    j < 0
                    or not _allowed([c.getToLane()], vclass)
                    or not (vclass is None or c.allows(vclass))
                ):
                    continue
                ids, length, time, shape = _via_chain(net, c.getViaLaneID())
                pair = pairs.setdefault((i, j), {"index": len(pairs), "best": None})
                row = table.add(ids[0], -1, pair["index"], length, shape) if ids else -1
                if pair["best"] is None or length < pair["best"][1]:
                    pair["best"] = (c.getDirection(), length, time, row)
    return pairs


def _arrays(
    file: str,
    net: Any,
    lefthand: bool,
    *,
    vclass: str | None,
    jam_density: float,
    v_free: float | Mapping[str, float] | None,
) -> RoadNet:
    edges = _drivable_edges(file, net, vclass)
    touched = {n.getID() for e in edges for n in (e.getFromNode(), e.getToNode())}
    nodes = [n for n in net.getNodes() if n.getID() in touched]
    node_index = {n.getID(): i for i, n in enumerate(nodes)}
    link_index = {e.getID(): i for i, e in enumerate(edges)}
    table = _LaneTable()
    drive_lane, native_speed, lane_count = _edge_lanes(edges, vclass, table)
    pairs = _connections(net, edges, link_index, vclass, table)
    best = [p["best"] for p in pairs.values()]
    return build_roadnet(
        file,
        lefthand=lefthand,
        node_ids=list(node_index),
        node_xy=np.array([n.getCoord()[:2] for n in nodes], dtype=np.float64),
        links={
            "ids": [e.getID() for e in edges],
            "from": [node_index[e.getFromNode().getID()] for e in edges],
            "to": [node_index[e.getToNode().getID()] for e in edges],
            "length": [e.getLength() for e in edges],
            "lanes": lane_count,
            "v_free": _speeds(file, edges, native_speed, v_free),
            "lane": drive_lane,
        },
        conns={
            "from": np.array([k[0] for k in pairs], dtype=np.int32),
            "to": np.array([k[1] for k in pairs], dtype=np.int32),
            "dir": [b[0] for b in best],
            "via_length": [b[1] for b in best],
            "via_time": [b[2] for b in best],
            "lane": [b[3] for b in best],
        },
        lanes=table.columns(),
        jam_density=jam_density,
    )
