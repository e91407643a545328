"""The one SUMO world (libsumo) that the evaluation (smdt.sim) and the field demo's world
(smdt.demo.world) drive: vehicles on routes or standing on the road, a batched view of them
each step, and what incidents do to traffic (a car standing on a lane, a slowed junction).

libsumo keeps one global simulation per process: open one `SumoWorld` at a time, and run
parallel simulations in separate processes (DESIGN.md, "Known constraints").
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Literal

import libsumo
import numpy as np

from smdt.roadnet.net import RoadNet
from smdt.sumo_home import sumo_binary, sumo_home

VARS = (libsumo.VAR_ROAD_ID, libsumo.VAR_LANEPOSITION, libsumo.VAR_POSITION, libsumo.VAR_SPEED,
        libsumo.VAR_ANGLE, libsumo.VAR_ROUTE_INDEX)
DEFAULT_VTYPE = "DEFAULT_VEHTYPE"
RED = (255, 0, 0, 255)


@dataclass(frozen=True)
class Vehicles:
    """Every vehicle on the network at one step, as columns."""

    ids: list[str]
    road: list[str]  # SUMO edge id, ":junction_i" inside a junction
    lanepos: np.ndarray  # m along the current lane
    xy: np.ndarray  # (n, 2) m, front bumper
    speed: np.ndarray  # m/s
    yaw: np.ndarray  # rad, ENU (counter-clockwise from +x)
    route_index: np.ndarray  # index of the current (or last normal) edge in the route
    link: np.ndarray  # link index, -1 inside a junction
    node: np.ndarray  # node index while inside a junction, else -1

    def __len__(self) -> int:
        return len(self.ids)


@dataclass(frozen=True)
class Incident:
    """What an event does to traffic while active, in [start, end) s of simulated time.

    "stopped_car": a car with vehicle id `key` stands on the `lane`-th car lane of link `place`,
    `pos` m from its start. "slow_junction": every internal lane of node `place` is limited to
    `speed` m/s.
    """

    key: str
    kind: Literal["stopped_car", "slow_junction"]
    place: int
    start: float
    end: float
    lane: int = 0
    pos: float = 0.0
    speed: float = 0.0


class SumoWorld:
    """One libsumo simulation of `net`: `open`/`close`, or use it with `with`.

    seed None leaves SUMO's own default seed; a negative time_to_teleport_s never teleports.
    """

    def __init__(self, net: RoadNet, *, step_s: float = 1.0, seed: int | None = 0,
                 time_to_teleport_s: float = 300.0, tripinfo: Path | None = None,
                 extra_args: Sequence[str] = ()) -> None:
        self.net = net
        self.args = [sumo_binary("sumo"), "-n", net.file, "--step-length", str(step_s)]
        if seed is not None:
            self.args += ["--seed", str(seed)]
        self.args += ["--time-to-teleport", str(time_to_teleport_s),
                      "--no-step-log", "true", "--no-warnings", "true",
                      "--duration-log.disable", "true"]
        if tripinfo is not None:
            self.args += ["--tripinfo-output", str(tripinfo),
                          "--tripinfo-output.write-unfinished", "true"]
        self.args += list(extra_args)
        self._link = {str(e): i for i, e in enumerate(net.link_ids)}
        self._node: dict[str, int] = {}
        self._junction_lanes: dict[int, list[tuple[str, float]]] = {}
        self._incidents: list[Incident] = []
        self._started: set[str] = set()
        self._ended: set[str] = set()
        self.teleports = 0
        self.departed: list[str] = []
        self.arrived: list[str] = []

    def open(self) -> SumoWorld:
        sumo_home()
        libsumo.start(self.args)
        return self

    def close(self) -> None:
        libsumo.close()

    def __enter__(self) -> SumoWorld:
        return self.open()

    def __exit__(self, kind: type[BaseException] | None, err: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def time(self) -> float:
        return float(libsumo.simulation.getTime())

    def step(self) -> float:
        """Start and end the incidents due now, advance one step, and subscribe the vehicles
        that entered to the batched view; returns the new time."""
        self._apply_incidents(self.time)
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

    # ---- vehicles ---------------------------------------------------------------------------
    def edges(self, links: Sequence[int]) -> list[str]:
        return [str(self.net.link_ids[i]) for i in links]

    def add_type(self, vtype: str, size: tuple[float, float, float], *, min_gap: float,
                 decel: float, accel: float) -> None:
        """A vehicle type of the given (length, width, height) m that drives exactly at the
        speed limit (speed factor 1, no deviation)."""
        libsumo.vehicletype.copy(DEFAULT_VTYPE, vtype)
        length, width, height = size
        for name, value in (("Length", length), ("Width", width), ("Height", height),
                            ("MinGap", min_gap), ("SpeedFactor", 1.0), ("SpeedDeviation", 0.0),
                            ("Decel", decel), ("Accel", accel)):
            getattr(libsumo.vehicletype, f"set{name}")(vtype, value)

    def add(self, vid: str, links: Sequence[int], depart: float) -> None:
        """A vehicle entering at the start of links[0] and leaving at the end of links[-1]."""
        libsumo.route.add(f"route-{vid}", self.edges(links))
        libsumo.vehicle.add(vid, f"route-{vid}", depart=f"{depart:.2f}", departLane="best",
                            departPos="base", departSpeed="max", arrivalPos="max")

    def add_held(self, vid: str, edges: Sequence[str], pos: float, *, lane: int | None = None,
                 vtype: str = DEFAULT_VTYPE, arrival_pos: float | None = None,
                 lap: int = 0) -> None:
        """A vehicle standing from now `pos` m along edges[0] (on SUMO's lane index `lane`, the
        first when None) until `release`; it then drives `edges` and leaves `arrival_pos` m
        along the last one (at its end when None). `lap` > 0 adds it again after it arrived
        (SUMO route ids cannot be reused)."""
        route = f"route-{vid}" if lap == 0 else f"route-{vid}-lap{lap}"
        libsumo.route.add(route, list(edges))
        libsumo.vehicle.add(vid, route, typeID=vtype, depart="now",
                            departLane="first" if lane is None else str(lane),
                            departPos=f"{pos:.2f}", departSpeed="0",
                            arrivalPos="max" if arrival_pos is None else f"{arrival_pos:.2f}")
        self.hold(vid)

    def add_standing(self, vid: str, edge: str, pos: float, *, lane: int | None = None,
                     vtype: str = DEFAULT_VTYPE) -> None:
        """A car standing for good `pos` m along `edge`, never changing lanes (a parked car,
        a crash; held by a speed of 0, not a stop: a stop it cannot reach would be aborted)."""
        self.add_held(vid, [edge], pos, lane=lane, vtype=vtype)
        libsumo.vehicle.setLaneChangeMode(vid, 0)

    def hold(self, vid: str) -> None:
        """Brake to a standstill and stay there."""
        libsumo.vehicle.setSpeed(vid, 0.0)

    def release(self, vid: str) -> None:
        """Drive as SUMO's car following says again."""
        libsumo.vehicle.setSpeed(vid, -1.0)

    def set_route(self, vid: str, links: Sequence[int]) -> bool:
        """Replace the rest of a vehicle's route (links[0] must be its current link); False if
        SUMO refuses it (it may only warn, so the route it keeps is checked)."""
        return self.set_edges(vid, self.edges(links))

    def set_edges(self, vid: str, edges: Sequence[str]) -> bool:
        """`set_route` by SUMO edge ids."""
        edges = list(edges)
        try:
            libsumo.vehicle.setRoute(vid, edges)
        except libsumo.TraCIException:
            return False
        held = libsumo.vehicle.getRoute(vid)
        return list(held[len(held) - len(edges):]) == edges

    def connected(self, edges: Sequence[str]) -> list[str]:
        """The known ones of `edges`, any gap between two of them filled by SUMO's fastest
        path."""
        known = set(libsumo.edge.getIDList())
        out: list[str] = []
        for edge in edges:
            if edge not in known:
                continue
            if out:
                gap = list(libsumo.simulation.findRoute(out[-1], edge).edges)
                out.extend(gap[1:] if gap and gap[0] == out[-1] else [edge])
            else:
                out.append(edge)
        return out

    def vehicles(self) -> Vehicles:
        """The batched view of every vehicle that entered and has not left."""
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

    # ---- incidents ----------------------------------------------------------------------
    def schedule(self, incidents: Sequence[Incident]) -> None:
        """Incidents that `step` starts and ends when their time comes."""
        self._incidents += incidents

    def _apply_incidents(self, t: float) -> None:
        for inc in self._incidents:
            if inc.key not in self._started and inc.start <= t:
                self._started.add(inc.key)
                if inc.kind == "stopped_car":
                    self._stop_car(inc)
                else:
                    self._slow_junction(inc.place, inc.speed)
            if inc.key in self._started and inc.key not in self._ended and inc.end <= t:
                self._ended.add(inc.key)
                if inc.kind == "stopped_car":
                    self.remove(inc.key)
                else:
                    self._restore_junction(inc.place)

    def _stop_car(self, inc: Incident) -> None:
        """The incident's car, standing (red) on its lane."""
        edge = str(self.net.link_ids[inc.place])
        self.add_standing(inc.key, edge, inc.pos, lane=self.car_lane(inc.place, inc.lane))
        libsumo.vehicle.setColor(inc.key, RED)

    def car_lane(self, link: int, k: int) -> int:
        """SUMO's index of the k-th lane of a link that cars may use (not a sidewalk)."""
        rows = np.flatnonzero(self.net.lane_link == link)
        index = sorted(int(str(self.net.lane_ids[r]).rsplit("_", 1)[1]) for r in rows)
        return index[k % len(index)] if index else 0

    def remove(self, vid: str) -> None:
        """Take a vehicle off the road (or out of the queue to enter it)."""
        if vid in libsumo.vehicle.getIDList():
            libsumo.vehicle.unsubscribe(vid)  # else the next step reports it unknown
            libsumo.vehicle.remove(vid)
        elif vid in libsumo.simulation.getPendingVehicles():
            libsumo.vehicle.remove(vid)

    def _slow_junction(self, node: int, speed: float) -> None:
        """Every internal lane of the junction limited to `speed` (a crowd on the road)."""
        lanes = self._junction_lanes.get(node)
        if lanes is None:
            prefix = f":{self.net.node_ids[node]}_"
            lanes = [(lane, libsumo.lane.getMaxSpeed(lane)) for lane in libsumo.lane.getIDList()
                     if lane.startswith(prefix) and lane.count("_") == prefix.count("_") + 1]
            self._junction_lanes[node] = lanes
        for lane, _ in lanes:
            libsumo.lane.setMaxSpeed(lane, speed)

    def _restore_junction(self, node: int) -> None:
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
