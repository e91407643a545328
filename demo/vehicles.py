"""A CAV's vehicle side in the demo world: its fake Autoware (Autoware.AI's waypoint loader or
Universe's AD API) on the CAV's own zenoh endpoint and namespace, and its fake ECU on the CAV's
own CAN bus (python-can udp_multicast: the CAV daemon is another process).

The world feeds it the SUMO vehicle (pose, speed) and what the vehicle's sensors see; it tells
the world which path Autoware was last given, as map points, and `path_edges` turns such a path
into the network edges SUMO should drive.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import can
import numpy as np

from smdt.config import AutowareZenoh, CavConfig, ZenohConfig
from smdt.drivers.autoware.bridge import open_bridge
from smdt.drivers.autoware.messages import MapPose
from smdt.drivers.can.vehicle import load_map
from smdt.fakes.autoware.ai import FakeAutowareAi
from smdt.fakes.autoware.universe import FakeAutowareUniverse
from smdt.fakes.vehicle.ecu import FakeEcu
from smdt.messages import Object
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.net import RoadNet
from smdt.transport import asks_kernel_port, listen_locators, open_session


class CavStack:
    """Autoware and the ECU of one CAV; `publish` once per world tick."""

    def __init__(self, cav: CavConfig) -> None:
        self.cav = cav
        aw = cav.autoware.zenoh
        if not aw.connect or cav.can is None:
            raise ValueError(f"{cav.id}: the demo needs autoware.zenoh.connect and a can section")
        self.session = open_session(ZenohConfig(mode="peer", listen=[aw.connect[0]]))
        # where the CAV dials this Autoware (port 0 in the config: the port it was given)
        self.locator = (listen_locators(self.session, "peer")[0]
                        if asks_kernel_port(aw.connect[0]) else aw.connect[0])
        self.bridge = open_bridge(AutowareZenoh(mapping="ros2dds", namespace=aw.namespace),
                                  session=self.session)
        self.ai: FakeAutowareAi | None = None
        self.universe: FakeAutowareUniverse | None = None
        if cav.autoware.flavour == "ai":
            self.ai = FakeAutowareAi(self.bridge, self.session, aw.namespace)
        else:
            self.universe = FakeAutowareUniverse(self.bridge)
        bus = can.Bus(interface=cav.can.interface, channel=cav.can.channel)
        self.ecu = FakeEcu(bus, load_map(cav.can)).start()
        self._given: object = None

    def publish(self, pose: MapPose, speed: float, objects: Sequence[Object], stamp: float) -> None:
        """The vehicle as Autoware sees it at `stamp`: NDT pose, odometry, velocity, perception;
        and its speed on CAN."""
        fake = self.ai or self.universe
        assert fake is not None
        fake.publish_vehicle(pose, speed, stamp)
        fake.publish_objects(list(objects), stamp)
        self.ecu.speed_kph = speed * 3.6

    def new_path(self) -> np.ndarray | None:
        """(N, 3) x, y, yaw of the path Autoware was given, when it changed since the last call."""
        if self.ai is not None:
            lanes = self.ai.loader.lanes
            given: object = lanes[-1] if lanes else None
            if given is None or given is self._given:
                return None
            self._given = given
            return np.array([(p.x, p.y, p.yaw) for p in lanes[-1].points])
        assert self.universe is not None
        route = self.universe.planner.route
        if route is None or route is self._given:
            return None
        self._given = route
        return np.array([(p.x, p.y, p.yaw) for p in (route.start, *route.waypoints, route.goal)])

    def close(self) -> None:
        self.ecu.stop()
        for fake in (self.ai, self.universe):
            if fake is not None:
                fake.close()
        self.bridge.close()
        self.session.close()


def path_edges(net: RoadNet, matcher: MapMatcher, path: np.ndarray) -> list[str]:
    """The edges a path of map points (x, y, yaw) runs along, in order, each once in a row."""
    res = matcher.match(path[:, :2], path[:, 2])
    links = [int(x) for x in res.link if x >= 0]
    edges: list[str] = []
    for link in links:
        edge = str(net.link_ids[link])
        if not edges or edges[-1] != edge:
            edges.append(edge)
    return edges


def centre_pose(front_xy: tuple[float, float], yaw: float, length: float) -> MapPose:
    """Centre pose of a vehicle from its front bumper (what SUMO gives) and heading (rad, ENU)."""
    return MapPose(front_xy[0] - 0.5 * length * math.cos(yaw),
                   front_xy[1] - 0.5 * length * math.sin(yaw), 0.0,
                   math.atan2(math.sin(yaw), math.cos(yaw)))

