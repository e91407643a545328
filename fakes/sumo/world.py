"""The SUMO world (libsumo, one per process): vehicles on their routes, a batched view of them
each step, and what events do to traffic (a stopped car blocking a lane, a slowed junction).

libsumo keeps one global simulation per process: open one `SumoWorld` at a time, and run
parallel simulations in separate processes (DESIGN.md, "Known constraints").
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType

import libsumo
import numpy as np

from smdt.roadnet.net import RoadNet
from smdt.sim.events import WorldEvent
from smdt.sumo_home import sumo_binary, sumo_home

VARS = (libsumo.VAR_ROAD_ID, libsumo.VAR_LANEPOSITION, libsumo.VAR_POSITION, libsumo.VAR_SPEED,
        libsumo.VAR_ANGLE, libsumo.VAR_ROUTE_INDEX)
ACCIDENT_PREFIX = "accident-"


@dataclass(frozen=True)
class Vehicles:
    """Every vehicle on the network at one step, as columns."""

    ids: list[str]
    road: list[str]  # SUMO edge id, ":junction_i" inside a junction
    lanepos: np.ndarray  # m along the current lane
    xy: np.ndarray  # (n, 2) m
    speed: np.ndarray  # m/s
    yaw: np.ndarray  # rad, ENU (counter-clockwise from +x)
    route_index: np.ndarray  # index of the current (or last normal) edge in the route
    link: np.ndarray  # link index, -1 inside a junction
    node: np.ndarray  # node index while inside a junction, else -1

    def __len__(self) -> int:
        return len(self.ids)


class SumoWorld:
    """One libsumo simulation of `net` (opened with `with`)."""

    def __init__(self, net: RoadNet, *, step_s: float = 1.0, seed: int = 0,
                 time_to_teleport_s: float = 300.0, tripinfo: Path | None = None,
                 extra_args: Sequence[str] = ()) -> None:
        self.net = net
        self.args = [sumo_binary("sumo"), "-n", net.file, "--step-length", str(step_s),
                     "--seed", str(seed), "--time-to-teleport", str(time_to_teleport_s),
                     "--no-step-log", "true", "--no-warnings", "true",
                     "--duration-log.disable", "true"]
        if tripinfo is not None:
            self.args += ["--tripinfo-output", str(tripinfo),
                          "--tripinfo-output.write-unfinished", "true"]
        self.args += list(extra_args)
        self._link = {str(e): i for i, e in enumerate(net.link_ids)}
        self._node: dict[str, int] = {}
        self._junction_lanes: dict[int, list[tuple[str, float]]] = {}
        self.teleports = 0
        self.departed: list[str] = []
        self.arrived: list[str] = []

    def __enter__(self) -> SumoWorld:
        sumo_home()
        libsumo.start(self.args)
        return self

    def __exit__(self, kind: type[BaseException] | None, err: BaseException | None,
                 tb: TracebackType | None) -> None:
        libsumo.close()

    @property
    def time(self) -> float:
        return float(libsumo.simulation.getTime())

    def edges(self, links: Sequence[int]) -> list[str]:
        return [str(self.net.link_ids[i]) for i in links]

    def add(self, vid: str, links: Sequence[int], depart: float) -> None:
        """A vehicle entering at the start of links[0] and leaving at the end of links[-1]."""
        libsumo.route.add(f"route-{vid}", self.edges(links))
        libsumo.vehicle.add(vid, f"route-{vid}", depart=f"{depart:.2f}", departLane="best",
                            departPos="base", departSpeed="max", arrivalPos="max")

    def set_route(self, vid: str, links: Sequence[int]) -> bool:
        """Replace the rest of a vehicle's route (links[0] must be its current link); False if
        SUMO refuses it (it may only warn, so the route it keeps is checked)."""
        edges = self.edges(links)
        try:
            libsumo.vehicle.setRoute(vid, edges)
        except libsumo.TraCIException:
            return False
        held = libsumo.vehicle.getRoute(vid)
        return list(held[len(held) - len(edges):]) == edges

    def step(self) -> float:
        libsumo.simulation.step()
        self.departed = list(libsumo.simulation.getDepartedIDList())
        self.arrived = list(libsumo.simulation.getArrivedIDList())
        self.teleports += libsumo.simulation.getStartingTeleportNumber()
        for vid in self.departed:
            libsumo.vehicle.subscribe(vid, VARS)
        return self.time

    def pending(self) -> int:
        """Vehicles still driving or waiting to enter."""
        return int(libsumo.simulation.getMinExpectedNumber())

    def vehicles(self) -> Vehicles:
        res = libsumo.vehicle.getAllSubscriptionResults()
        ids = list(res)
        rows = [res[v] for v in ids]
        road = [r[libsumo.VAR_ROAD_ID] for r in rows]
        xy = np.array([r[libsumo.VAR_POSITION] for r in rows], dtype=np.float64).reshape(-1, 2)
        angle = np.array([r[libsumo.VAR_ANGLE] for r in rows], dtype=np.float64)
        link = np.array([self._link.get(e, -1) for e in road], dtype=np.int64)
        node = np.array([self._junction(e) if e.startswith(":") else -1 for e in road],
                        dtype=np.int64)
        return Vehicles(
            ids=ids, road=road,
            lanepos=np.array([r[libsumo.VAR_LANEPOSITION] for r in rows], dtype=np.float64),
            xy=xy,
            speed=np.array([r[libsumo.VAR_SPEED] for r in rows], dtype=np.float64),
            yaw=np.radians(90.0 - angle),
            route_index=np.array([r[libsumo.VAR_ROUTE_INDEX] for r in rows], dtype=np.int64),
            link=link, node=node)

    def _junction(self, internal_edge: str) -> int:
        node = self._node.get(internal_edge)
        if node is None:
            junction = internal_edge[1:].rsplit("_", 1)[0]
            node = self._node[internal_edge] = self.net.node(junction)
        return node

    # ---- events --------------------------------------------------------------------------
    def start_accident(self, ev: WorldEvent) -> None:
        """A car standing on lane `ev.lane` of the link at `ev.pos`, until `end_accident`
        (held by a speed of 0, not a stop: a stop the car cannot reach would be aborted)."""
        vid, edge = ACCIDENT_PREFIX + ev.eid, str(self.net.link_ids[ev.index])
        lane = self.car_lane(ev.index, ev.lane)
        libsumo.route.add(f"route-{vid}", [edge])
        libsumo.vehicle.add(vid, f"route-{vid}", depart="now", departLane=str(lane),
                            departPos=f"{ev.pos:.2f}", departSpeed="0")
        libsumo.vehicle.setSpeed(vid, 0.0)
        libsumo.vehicle.setLaneChangeMode(vid, 0)
        libsumo.vehicle.setColor(vid, (255, 0, 0, 255))

    def car_lane(self, link: int, k: int) -> int:
        """SUMO's index of the k-th lane of a link that cars may use (not a sidewalk)."""
        rows = np.flatnonzero(self.net.lane_link == link)
        index = sorted(int(str(self.net.lane_ids[r]).rsplit("_", 1)[1]) for r in rows)
        return index[k % len(index)] if index else 0

    def end_accident(self, ev: WorldEvent) -> None:
        vid = ACCIDENT_PREFIX + ev.eid
        if vid in libsumo.vehicle.getIDList():
            libsumo.vehicle.unsubscribe(vid)  # else the next step reports it unknown
            libsumo.vehicle.remove(vid)
        elif vid in libsumo.simulation.getPendingVehicles():
            libsumo.vehicle.remove(vid)

    def slow_junction(self, node: int, speed: float) -> None:
        """Every internal lane of the junction limited to `speed` (a crowd on the road)."""
        lanes = self._junction_lanes.get(node)
        if lanes is None:
            prefix = f":{self.net.node_ids[node]}_"
            lanes = [(lane, libsumo.lane.getMaxSpeed(lane)) for lane in libsumo.lane.getIDList()
                     if lane.startswith(prefix) and lane.count("_") == prefix.count("_") + 1]
            self._junction_lanes[node] = lanes
        for lane, _ in lanes:
            libsumo.lane.setMaxSpeed(lane, speed)

    def restore_junction(self, node: int) -> None:
        for lane, speed in self._junction_lanes.get(node, []):
            libsumo.lane.setMaxSpeed(lane, speed)


def read_tripinfo(path: Path) -> dict[str, dict[str, float]]:
    """Vehicle id -> depart, arrival (-1 when unfinished), duration (s), routeLength (m),
    rerouteNo, from SUMO's tripinfo output."""
    out: dict[str, dict[str, float]] = {}
    for _, elem in ET.iterparse(path, events=("end",)):
        if elem.tag == "tripinfo":
            out[elem.get("id", "")] = {
                key: float(elem.get(key, "0"))
                for key in ("depart", "arrival", "duration", "routeLength", "rerouteNo")}
            elem.clear()
    return out
