"""AD API routing client for Autoware Universe: set or change the route as /api/routing/state says.

set_route_points is accepted only in UNSET, change_route_points only in SET; after ARRIVED the
route is cleared first (autoware_default_adapi `src/routing.cpp`). A refused reroute
(ERROR_REROUTE_FAILED) comes back as a result, not an exception: the old route stays in force
and the caller must say so to the cloud. In autonomous mode the mission planner
(`autoware_mission_planner_universe/src/mission_planner/mission_planner.cpp`,
on_set_waypoint_route) answers a change with ERROR_INVALID_STATE "Cannot reroute as the planner
is not in lane following." while the behavior planner runs another module (a lane change, a
pull-over): such a change is retried until the caller's deadline (the vehicle reaching the
junction, S_thre after the request) and then reported as a failed reroute with that reason.
"""

from __future__ import annotations

import enum
import logging
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any, Literal

from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import LATCHED_QOS, AutowareBridge
from smdt.drivers.autoware.errors import (
    BridgeTimeoutError,
    CdrError,
    ServiceUnavailableError,
)

log = logging.getLogger(__name__)


class RouteState(enum.IntEnum):
    """autoware_adapi_v1_msgs/RouteState.state."""

    UNKNOWN = 0
    UNSET = 1
    SET = 2
    ARRIVED = 3
    CHANGING = 4


class RouteCode(enum.IntEnum):
    """ResponseStatus.code: SetRoutePoints' errors and the AD API's generic ones."""

    SUCCESS = 0
    ERROR_INVALID_STATE = 1
    ERROR_PLANNER_UNREADY = 2
    ERROR_PLANNER_FAILED = 3
    ERROR_REROUTE_FAILED = 4
    UNKNOWN = 50000
    SERVICE_UNREADY = 50001
    SERVICE_TIMEOUT = 50002
    TRANSFORM_ERROR = 50003
    PARAMETER_ERROR = 50004


Operation = Literal["set", "change", "clear", "none"]


@dataclass(frozen=True)
class RouteResult:
    success: bool
    code: int  # a RouteCode value, or whatever code Autoware sent
    message: str
    operation: Operation
    state_before: RouteState
    elapsed_s: float
    attempts: int = 1
    gave_up: bool = False  # still ERROR_INVALID_STATE when the deadline came

    @property
    def reroute_failed(self) -> bool:
        """Autoware did not take the new route and drives the old one: refused as unsafe, or a
        change that stayed ERROR_INVALID_STATE (not in lane following) until the deadline."""
        return self.code == RouteCode.ERROR_REROUTE_FAILED or (
            self.operation == "change" and self.code == RouteCode.ERROR_INVALID_STATE
            and self.gave_up)


class RoutingClient:
    """Tracks /api/routing/state (transient local) and calls the routing services over a bridge."""

    def __init__(self, bridge: AutowareBridge, *, call_timeout_s: float = 3.0,
                 state_timeout_s: float = 2.0, retry_s: float = 0.2,
                 clock: Callable[[], float] = time.time) -> None:
        self.bridge = bridge
        self.call_timeout_s = call_timeout_s
        self.state_timeout_s = state_timeout_s
        self.retry_s = retry_s
        self._clock = clock
        self._cond = threading.Condition()
        self._state = RouteState.UNKNOWN
        self._updates = 0
        self._sub = bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, self._on_state,
                                     qos=LATCHED_QOS)

    @property
    def state(self) -> RouteState:
        with self._cond:
            return self._state

    def _on_state(self, msg: Any, _stamp: float) -> None:
        try:
            state = RouteState(msg.state)
        except ValueError:
            log.warning("ignoring unknown route state %s", msg.state)
            return
        with self._cond:
            self._state = state
            self._updates += 1
            self._cond.notify_all()

    def wait_for(self, predicate: Callable[[RouteState], bool], timeout: float) -> RouteState:
        """The state once `predicate` holds for it, or the last state seen when time runs out."""
        with self._cond:
            self._cond.wait_for(lambda: predicate(self._state), timeout)
            return self._state

    def _wait_for_update(self, seen: int, timeout: float) -> RouteState:
        with self._cond:
            self._cond.wait_for(lambda: self._updates > seen, timeout)
            return self._state

    def apply_route(self, goal: msgs.MapPose, waypoints: Sequence[msgs.MapPose] = (), *,
                    allow_goal_modification: bool = False,
                    deadline: float | None = None) -> RouteResult:
        """Set the route (UNSET, or ARRIVED after a clear) or change it (SET).

        An ERROR_INVALID_STATE answer is retried, on the next state update or every `retry_s`,
        until `deadline` (time.monotonic(); default state_timeout_s from now): our view of the
        state may be older than Autoware's, or the planner is not in lane following yet.
        """
        started = time.monotonic()
        if deadline is None:
            deadline = started + self.state_timeout_s
        state = self.wait_for(lambda s: s not in (RouteState.UNKNOWN, RouteState.CHANGING),
                              self.state_timeout_s)
        before = state
        if state is RouteState.UNKNOWN:
            return RouteResult(False, RouteCode.SERVICE_UNREADY,
                               f"no {msgs.ROUTE_STATE_TOPIC} within {self.state_timeout_s:g} s",
                               "none", before, time.monotonic() - started)
        if state is RouteState.CHANGING:
            return RouteResult(False, RouteCode.ERROR_INVALID_STATE,
                               "Autoware is still changing the route", "none", before,
                               time.monotonic() - started)
        if state is RouteState.ARRIVED:
            cleared = self.clear_route()
            if not cleared.success:
                return cleared
            self.wait_for(lambda s: s is RouteState.UNSET, self.state_timeout_s)
            state = RouteState.UNSET  # what a successful clear leaves, whether or not seen yet
        request = msgs.route_points_request(goal, waypoints, self._clock(),
                                            allow_goal_modification=allow_goal_modification)
        attempts = 0
        while True:
            with self._cond:
                seen = self._updates
            result = self._route_call(state, request, before, started)
            attempts += 1
            if result.code != RouteCode.ERROR_INVALID_STATE:
                return replace(result, attempts=attempts)
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return replace(result, attempts=attempts, gave_up=True)
            newer = self._wait_for_update(seen, min(self.retry_s, remaining))
            if newer is RouteState.CHANGING:  # someone else's change: wait for its end
                newer = self.wait_for(lambda s: s is not RouteState.CHANGING,
                                      max(0.0, deadline - time.monotonic()))
            if newer not in (RouteState.UNSET, RouteState.SET):
                return replace(result, attempts=attempts, gave_up=True)
            state = newer

    def _route_call(self, state: RouteState, request: Any, before: RouteState,
                    started: float) -> RouteResult:
        if state is RouteState.UNSET:
            return self._call("set", msgs.SET_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV, request,
                              before=before, started=started)
        return self._call("change", msgs.CHANGE_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV,
                          request, before=before, started=started)

    def clear_route(self) -> RouteResult:
        started = time.monotonic()
        return self._call("clear", msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV,
                          msgs.clear_route_request(), before=self.state, started=started)

    def _call(self, operation: Operation, service: str, srvtype: str, request: Any, *,
              before: RouteState, started: float) -> RouteResult:
        try:
            response = self.bridge.call(service, srvtype, request, timeout=self.call_timeout_s)
        except BridgeTimeoutError as err:
            code, message = RouteCode.SERVICE_TIMEOUT, str(err)
        except ServiceUnavailableError as err:
            code, message = RouteCode.SERVICE_UNREADY, str(err)
        except CdrError as err:
            code, message = RouteCode.UNKNOWN, str(err)
        else:
            status = response.status
            return RouteResult(bool(status.success), int(status.code), status.message, operation,
                               before, time.monotonic() - started)
        return RouteResult(False, code, message, operation, before, time.monotonic() - started)

    def close(self) -> None:
        self._sub.close()
