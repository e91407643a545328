"""Route delivery to Autoware Universe over the AD API, and the mode on /diagnostics.

The route goes as route points: the goal is the waypoint file's last point (with its yaw), the
via points are taken every `VIA_SPACING_M` along the path so that the mission planner follows
the cloud's links and not a shortcut. The routing client picks set_route_points (UNSET) or
change_route_points (SET) from /api/routing/state; ERROR_REROUTE_FAILED means Autoware keeps
the old route, which the route service reports to the cloud. The mode goes out as a
diagnostic_msgs/DiagnosticArray (OK autonomous, WARN standalone) that Autoware's diagnostic
aggregation and the operator's tools show.
"""

from __future__ import annotations

import time

import numpy as np

from smdt.agents.cav.autoware.sink import Delivery, DeliveryError
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import AutowareBridge
from smdt.drivers.autoware.routing import RoutingClient
from smdt.drivers.autoware.types import new
from smdt.waypoints import Waypoints

VIA_SPACING_M = 10.0
MAX_VIA = 100
DIAGNOSTICS_TOPIC = "/diagnostics"
DIAGNOSTIC_ARRAY = "diagnostic_msgs/msg/DiagnosticArray"
OK, WARN = 0, 1


def route_points(wp: Waypoints, spacing_m: float = VIA_SPACING_M,
                 max_via: int = MAX_VIA) -> tuple[msgs.MapPose, list[msgs.MapPose]]:
    """(goal, via points) along a waypoint path."""
    c = wp.columns
    s = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(c["x"]), np.diff(c["y"])))))
    total = s[-1]
    if total > 2 * spacing_m:
        marks = np.arange(spacing_m, total - spacing_m, max(spacing_m, total / (max_via + 1)))
    else:
        marks = np.zeros(0)
    idx = np.searchsorted(s, marks)
    via = [msgs.MapPose(float(c["x"][i]), float(c["y"][i]), float(c["z"][i]), float(c["yaw"][i]))
           for i in idx.tolist()]
    goal = msgs.MapPose(float(c["x"][-1]), float(c["y"][-1]), float(c["z"][-1]),
                        float(c["yaw"][-1]))
    return goal, via


class UniverseRouteSink:
    flavour = "universe"

    def __init__(self, bridge: AutowareBridge, routing: RoutingClient, cav_id: str) -> None:
        self.bridge = bridge
        self.routing = routing
        self.cav_id = cav_id

    def deliver(self, route_id: str, version: int, data: bytes,  # noqa: ARG002 (poses, not a file)
                wp: Waypoints) -> Delivery:
        t0 = time.perf_counter()
        goal, via = route_points(wp)
        t1 = time.perf_counter()
        result = self.routing.apply_route(goal, via)
        t2 = time.perf_counter()
        if result.success:
            return Delivery((t1 - t0) * 1e3, (t2 - t1) * 1e3,
                            f"{result.operation}_route_points from {result.state_before.name}: "
                            f"{len(via)} via points")
        code = "reroute_failed" if result.reroute_failed else f"{result.operation}:{result.code}"
        raise DeliveryError(f"Autoware refused {route_id} v{version} ({result.operation} in "
                            f"{result.state_before.name}, code {result.code}): {result.message}",
                            code)

    def tell_mode(self, mode: str, reason: str) -> None:
        level = WARN if mode == "standalone" else OK
        status = new("diagnostic_msgs/msg/DiagnosticStatus", level=level,
                     name="smdt: cloud navigation", message=f"{mode}: {reason}"[:200],
                     hardware_id=self.cav_id, values=[
                         new("diagnostic_msgs/msg/KeyValue", key="mode", value=mode)])
        array = new(DIAGNOSTIC_ARRAY, header=msgs.header(time.time(), ""), status=[status])
        self.bridge.publish(DIAGNOSTICS_TOPIC, DIAGNOSTIC_ARRAY, array)
