"""The demo's traffic in SUMO (libsumo: one simulation per process): the CAVs held at their
starts until released, parked cars, routes replaced as Autoware loads them, and the fake
planner's brake for what stands on a vehicle's lane."""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo

from smdt.config import Deployment
from smdt.demo.cases import CAR_SIZE, CaseSpec
from smdt.demo.vehicles import vehicle_pose
from smdt.drivers.autoware.messages import MapPose
from smdt.sumo_home import sumo_binary, sumo_home

VTYPE = "smdt-car"
DECEL = 2.5  # m/s², the fake planner's braking (below a_comfy = 3.048)
STOP_MARGIN_M = 3.0  # what the planner keeps between the bumper and an obstacle, at least
CORRIDOR_M = 1.8  # half width of the lane the planner watches ahead
STILL_MPS = 0.05


@dataclass(frozen=True)
class Car:
    pose: MapPose  # centre, map frame
    speed: float
    road: str  # SUMO edge id, ":junction_i" inside a junction
    front: tuple[float, float]


class Traffic:
    def __init__(self, net_file: str, dep: Deployment, case: CaseSpec, tick_s: float) -> None:
        self.net_file, self.dep, self.case, self.tick_s = net_file, dep, case, tick_s
        self.released: set[str] = set()
        self.arrived: set[str] = set()
        self.last: dict[str, Car] = {}
        self._still_since: dict[str, float] = {}
        self._braking: set[str] = set()

    def start(self) -> None:
        sumo_home()
        libsumo.start([sumo_binary("sumo"), "-n", self.net_file, "--step-length",
                       str(self.tick_s), "--no-step-log", "true", "--no-warnings", "true",
                       "--collision.action", "none", "--time-to-teleport", "-1",
                       "--duration-log.disable", "true"])
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", VTYPE)
        length, width, height = CAR_SIZE
        for name, value in (("Length", length), ("Width", width), ("Height", height),
                            ("MinGap", 1.5), ("SpeedFactor", 1.0), ("SpeedDeviation", 0.0),
                            ("Decel", DECEL), ("Accel", 2.0)):
            getattr(libsumo.vehicletype, f"set{name}")(VTYPE, value)
        dest = self.dep.poc.destination if self.dep.poc else None
        for cav in self.dep.cavs:
            start = self.case.starts[cav.id]
            route = next(r for r in self.dep.routes if r.id == (cav.default_route or ""))
            libsumo.route.add(f"start-{cav.id}", route.edges)
            libsumo.vehicle.add(cav.id, f"start-{cav.id}", typeID=VTYPE, depart="now",
                                departPos=f"{start.pos:.2f}", departSpeed="0",
                                arrivalPos=f"{dest.pos:.2f}" if dest else "max")
            libsumo.vehicle.setSpeed(cav.id, 0.0)
        for i, parked in enumerate(self.case.parked):
            vid = f"parked-{i + 1}"
            libsumo.route.add(f"start-{vid}", [parked.edge])
            libsumo.vehicle.add(vid, f"start-{vid}", typeID=VTYPE, depart="now",
                                departPos=f"{parked.pos:.2f}", departSpeed="0")
            libsumo.vehicle.setSpeed(vid, 0.0)
            libsumo.vehicle.setLaneChangeMode(vid, 0)

    def step(self) -> dict[str, Car]:
        libsumo.simulation.step()
        now = float(libsumo.simulation.getTime())
        self.arrived.update(libsumo.simulation.getArrivedIDList())
        cars = {}
        for vid in libsumo.vehicle.getIDList():
            front = libsumo.vehicle.getPosition(vid)
            speed = float(libsumo.vehicle.getSpeed(vid))
            car = Car(vehicle_pose(front, libsumo.vehicle.getAngle(vid), CAR_SIZE[0]), speed,
                      libsumo.vehicle.getRoadID(vid), (float(front[0]), float(front[1])))
            cars[vid] = self.last[vid] = car
            if speed > STILL_MPS:
                self._still_since.pop(vid, None)
            else:
                self._still_since.setdefault(vid, now)
        return cars

    def stood_for(self, vid: str) -> float:
        """Seconds the vehicle has been standing (0 while it moves)."""
        since = self._still_since.get(vid)
        return 0.0 if since is None else float(libsumo.simulation.getTime()) - since

    def release(self, vid: str) -> None:
        self.released.add(vid)
        libsumo.vehicle.setSpeed(vid, -1.0)

    def connected(self, edges: list[str]) -> list[str]:
        """`edges` with any gap between two of them filled by SUMO's fastest path."""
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

    def set_route(self, vid: str, edges: list[str]) -> bool:
        """Drive the rest of `edges` from where the vehicle is; False while that cannot be done
        yet (inside a junction, not inserted), True once done or impossible (left behind)."""
        if vid not in self.last or vid in self.arrived:
            return vid in self.arrived
        road = libsumo.vehicle.getRoadID(vid)
        if road.startswith(":") or not road:
            return False
        if road not in edges:
            return True
        try:
            libsumo.vehicle.setRoute(vid, edges[edges.index(road):])
        except libsumo.TraCIException:
            return True
        return True

    def brake_for(self, vid: str, obstacles: list[tuple[float, float, float]]) -> float | None:
        """The fake planner: brake to stand before the nearest obstacle (x, y, length) on the
        lane ahead; drive on once it is gone. Returns the gap (m) when it starts braking."""
        car = self.last.get(vid)
        if vid not in self.released or car is None or vid in self.arrived:
            return None
        ux, uy = math.cos(car.pose.yaw), math.sin(car.pose.yaw)
        gaps = []
        for x, y, length in obstacles:
            dx, dy = x - car.front[0], y - car.front[1]
            along, side = dx * ux + dy * uy, -dx * uy + dy * ux
            if along > -0.5 and abs(side) < CORRIDOR_M:
                gaps.append(along - length / 2)
        gap = min(gaps, default=math.inf)
        need = car.speed**2 / (2 * DECEL) + STOP_MARGIN_M
        if gap <= need and vid not in self._braking:
            self._braking.add(vid)
            libsumo.vehicle.setSpeed(vid, 0.0)
            return gap
        if gap > need + 2.0 and vid in self._braking:
            self._braking.discard(vid)
            libsumo.vehicle.setSpeed(vid, -1.0)
        return None

    def close(self) -> None:
        libsumo.close()
