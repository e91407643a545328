"""AD API routing client for Autoware Universe: set or change the route as /api/routing/state says.

set_route_points is accepted only in UNSET, change_route_points only in SET; after ARRIVED the
route is cleared first. A refused reroute (ERROR_REROUTE_FAILED) comes back as a result, not an
exception: the old route stays in force and the caller must say so to the cloud.
"""

from __future__ import annotations

import enum
import logging
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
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

    @property
    def reroute_failed(self) -> bool:
        """Autoware refused the new route as unsafe: the old one is still being driven."""
        return self.code == RouteCode.ERROR_REROUTE_FAILED


class RoutingClient:
    """Tracks /api/routing/state (transient local) and calls the routing services over a bridge."""

    def __init__(self, bridge: AutowareBridge, *, call_timeout_s: float = 3.0,
                 state_timeout_s: float = 2.0, clock: Callable[[], float] = time.time) -> None:
        self.bridge = bridge
        self.call_timeout_s = call_timeout_s
        self.state_timeout_s = state_timeout_s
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
                    allow_goal_modification: bool = False) -> RouteResult:
        """Set the route (UNSET, or ARRIVED after a clear) or change it (SET)."""
        started = time.monotonic()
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
        with self._cond:
            seen = self._updates
        request = msgs.route_points_request(goal, waypoints, self._clock(),
                                            allow_goal_modification=allow_goal_modification)
        result = self._route_call(state, request, before, started)
        if result.code == RouteCode.ERROR_INVALID_STATE:
            # Our view of the state may be older than Autoware's: act on the next update once.
            newer = self._wait_for_update(seen, self.state_timeout_s)
            if newer in (RouteState.UNSET, RouteState.SET) and newer != state:
                result = self._route_call(newer, request, before, started)
        return result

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
