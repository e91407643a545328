"""The demo's vehicles in the SUMO world (smdt.fakes.sumo): the CAVs held at their starts until
released, the parked cars, the routes Autoware loads, and the fake planner's brake for what
stands on a vehicle's lane."""

from __future__ import annotations

import math
from dataclasses import dataclass

from smdt.config import Deployment
from smdt.demo.cases import CAR_SIZE, CaseSpec
from smdt.demo.vehicles import centre_pose
from smdt.drivers.autoware.messages import MapPose
from smdt.fakes.sumo.world import SumoWorld
from smdt.roadnet.net import RoadNet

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
    """The case's vehicles on a SUMO world of `net` stepped every `tick_s`."""

    def __init__(self, net: RoadNet, dep: Deployment, case: CaseSpec, tick_s: float) -> None:
        self.dep, self.case = dep, case
        self.world = SumoWorld(net, step_s=tick_s, seed=None, time_to_teleport_s=-1,
                               extra_args=("--collision.action", "none"))
        self.released: set[str] = set()
        self.arrived: set[str] = set()
        self.last: dict[str, Car] = {}
        self._still_since: dict[str, float] = {}
        self._braking: set[str] = set()
        self.laps: dict[str, int] = {}

    def start(self) -> None:
        world = self.world.open()
        world.add_type(VTYPE, CAR_SIZE, min_gap=1.5, decel=DECEL, accel=2.0)
        dest = self.dep.poc.destination if self.dep.poc else None
        for cav in self.dep.cavs:
            start = self.case.starts[cav.id]
            route = next(r for r in self.dep.routes if r.id == (cav.default_route or ""))
            world.add_held(cav.id, route.edges, start.pos, vtype=VTYPE,
                           arrival_pos=dest.pos if dest else None)
        for i, parked in enumerate(self.case.parked):
            world.add_standing(f"parked-{i + 1}", parked.edge, parked.pos, vtype=VTYPE)

    def step(self) -> dict[str, Car]:
        now = self.world.step()
        self.arrived.update(self.world.arrived)
        veh = self.world.vehicles()
        cars = {}
        for i, vid in enumerate(veh.ids):
            front = (float(veh.xy[i, 0]), float(veh.xy[i, 1]))
            speed = float(veh.speed[i])
            car = Car(centre_pose(front, float(veh.yaw[i]), CAR_SIZE[0]), speed, veh.road[i],
                      front)
            cars[vid] = self.last[vid] = car
            if speed > STILL_MPS:
                self._still_since.pop(vid, None)
            else:
                self._still_since.setdefault(vid, now)
        return cars

    def stood_for(self, vid: str) -> float:
        """Seconds the vehicle has been standing (0 while it moves)."""
        since = self._still_since.get(vid)
        return 0.0 if since is None else self.world.time - since

    def again(self, vid: str) -> None:
        """A CAV that arrived starts its next lap from where the case began (`CaseSpec.laps`)."""
        start = self.case.starts[vid]
        route = next(r for r in self.dep.routes
                     if r.id == (self.dep.cav(vid).default_route or ""))
        dest = self.dep.poc.destination if self.dep.poc else None
        self.laps[vid] = self.laps.get(vid, 0) + 1
        self.world.add_held(vid, route.edges, start.pos, vtype=VTYPE,
                            arrival_pos=dest.pos if dest else None, lap=self.laps[vid])
        self.arrived.discard(vid)
        self._braking.discard(vid)
        self._still_since.pop(vid, None)
        self.world.release(vid)

    def release(self, vid: str) -> None:
        self.released.add(vid)
        self.world.release(vid)

    def connected(self, edges: list[str]) -> list[str]:
        """`edges` with any gap between two of them filled by SUMO's fastest path."""
        return self.world.connected(edges)

    def set_route(self, vid: str, edges: list[str]) -> bool:
        """Drive the rest of `edges` from where the vehicle is; False while that cannot be done
        yet (inside a junction, not inserted), True once done or impossible (left behind)."""
        if vid not in self.last or vid in self.arrived:
            return vid in self.arrived
        road = self.last[vid].road  # this tick's: nothing moved since the step
        if road.startswith(":") or not road:
            return False
        if road in edges:
            self.world.set_edges(vid, edges[edges.index(road):])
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
            self.world.hold(vid)
            return gap
        if gap > need + 2.0 and vid in self._braking:
            self._braking.discard(vid)
            self.world.release(vid)
        return None

    def close(self) -> None:
        self.world.close()
