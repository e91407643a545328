"""Route delivery to Autoware Universe over the AD API, and the mode on /diagnostics.

The route goes as route points: the goal is the waypoint file's last point (with its yaw), the
via points are taken every `VIA_SPACING_M` along the path so that the mission planner follows
the cloud's links and not a shortcut. The routing client picks set_route_points (UNSET) or
change_route_points (SET) from /api/routing/state; ERROR_REROUTE_FAILED, or a change that stays
ERROR_INVALID_STATE ("not in lane following", retried until the round's S_thre deadline), means
Autoware keeps the old route, which the route service reports to the cloud. With `engage` (the
deployment's `autoware.engage`), a route set while the vehicle stands is engaged with
/api/operation_mode/change_to_autonomous once /api/operation_mode/state says autonomous is
available, never before; after ARRIVED Autoware is back in STOP, so each new route is engaged
again (autoware_default_adapi routing.cpp, operation_mode.cpp). The mode goes out as a
diagnostic_msgs/DiagnosticArray (OK autonomous, WARN standalone) that Autoware's diagnostic
aggregation and the operator's tools show.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

import numpy as np

from smdt.agents.cav.autoware.sink import Delivery, DeliveryError
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import AutowareBridge
from smdt.drivers.autoware.operation_mode import OperationModeClient
from smdt.drivers.autoware.routing import RoutingClient
from smdt.drivers.autoware.types import new
from smdt.waypoints import Waypoints

log = logging.getLogger(__name__)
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

    def __init__(self, bridge: AutowareBridge, routing: RoutingClient, cav_id: str, *,
                 modes: OperationModeClient | None = None, engage: bool = False,
                 engage_timeout_s: float = 5.0,
                 deadline: Callable[[], float | None] = lambda: None) -> None:
        """`deadline()`: time.monotonic() by which the running round must be done (S_thre
        reached), or None; `engage` needs `modes`."""
        if engage and modes is None:
            raise ValueError("engaging needs an OperationModeClient")
        self.bridge = bridge
        self.routing = routing
        self.cav_id = cav_id
        self.modes = modes
        self.engage = engage
        self.engage_timeout_s = engage_timeout_s
        self.deadline = deadline

    def deliver(self, route_id: str, version: int, data: bytes,  # noqa: ARG002 (poses, not a file)
                wp: Waypoints) -> Delivery:
        t0 = time.perf_counter()
        goal, via = route_points(wp)
        t1 = time.perf_counter()
        result = self.routing.apply_route(goal, via, deadline=self.deadline())
        if not result.success:
            code = ("reroute_failed" if result.reroute_failed
                    else f"{result.operation}:{result.code}")
            tries = f" after {result.attempts} attempts" if result.attempts > 1 else ""
            raise DeliveryError(f"Autoware refused {route_id} v{version} ({result.operation} in "
                                f"{result.state_before.name}, code {result.code}{tries}): "
                                f"{result.message}", code)
        detail = (f"{result.operation}_route_points from {result.state_before.name}: "
                  f"{len(via)} via points")
        if self.engage and result.operation == "set":
            detail += "; " + self._engage()
        return Delivery((t1 - t0) * 1e3, (time.perf_counter() - t1) * 1e3, detail)

    def _engage(self) -> str:
        """change_to_autonomous for a route just set; the route stays set if that fails."""
        assert self.modes is not None
        engaged = self.modes.engage(self.engage_timeout_s)
        if engaged.success:
            return f"engaged ({engaged.message or 'change_to_autonomous'})"
        log.warning("route set but not engaged (code %d): %s", engaged.code, engaged.message)
        return f"not engaged (code {engaged.code}): {engaged.message}"

    def tell_mode(self, mode: str, reason: str) -> None:
        level = WARN if mode == "standalone" else OK
        status = new("diagnostic_msgs/msg/DiagnosticStatus", level=level,
                     name="smdt: cloud navigation", message=f"{mode}: {reason}"[:200],
                     hardware_id=self.cav_id, values=[
                         new("diagnostic_msgs/msg/KeyValue", key="mode", value=mode)])
        array = new(DIAGNOSTIC_ARRAY, header=msgs.header(time.time(), ""), status=[status])
        self.bridge.publish(DIAGNOSTICS_TOPIC, DIAGNOSTIC_ARRAY, array)
