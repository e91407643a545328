"""The route state machine of Autoware Universe's mission planner, as a pure object for the fake.

Follows autoware_mission_planner_universe (`src/mission_planner/mission_planner.cpp`,
on_set_waypoint_route and check_reroute_safety; AD API 1.x): set only in UNSET, change only in
SET passing through CHANGING and back to SET, clear to UNSET, ARRIVED when the vehicle stands
at the goal. A change needs the operation mode state; in autonomous mode (AUTONOMOUS with
Autoware control) it is refused with ERROR_INVALID_STATE while the behavior planner is not in
lane following, and only there is the new route's safety checked (a refused one keeps the old
route: ERROR_REROUTE_FAILED; a stopped vehicle always passes). Time comes in as arguments; the
state callback is how the wiring publishes RouteState.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from smdt.drivers.autoware.messages import MapPose
from smdt.drivers.autoware.routing import RouteCode, RouteState


@dataclass(frozen=True)
class PlannedRoute:
    start: MapPose  # where the vehicle was when the route was planned (Autoware's start_pose)
    goal: MapPose
    waypoints: tuple[MapPose, ...] = ()

    def polyline(self) -> np.ndarray:
        return np.array([(p.x, p.y) for p in (self.start, *self.waypoints, self.goal)])


@dataclass(frozen=True)
class VehicleState:
    pose: MapPose
    speed: float
    stamp: float


@dataclass(frozen=True)
class Decision:
    success: bool
    code: int
    message: str = ""


RerouteCheck = Callable[[PlannedRoute, PlannedRoute, VehicleState], "str | None"]


def _distances_to_polyline(points: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distance of each of (n, 2) points to the (m, 2) polyline."""
    a, b = line[:-1], line[1:]
    ab = b - a
    denom = np.maximum((ab**2).sum(axis=1), 1e-12)
    t = np.clip(((points[:, None, :] - a) * ab).sum(axis=2) / denom, 0.0, 1.0)
    nearest = a + t[..., None] * ab
    return np.linalg.norm(points[:, None, :] - nearest, axis=2).min(axis=1)


def _resample(line: np.ndarray, step: float) -> np.ndarray:
    seg = np.linalg.norm(np.diff(line, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    at = np.arange(0.0, s[-1] + step, step)
    return np.column_stack([np.interp(at, s, line[:, 0]), np.interp(at, s, line[:, 1])])


@dataclass(frozen=True)
class DivergenceCheck:
    """Autoware's reroute safety rule: the new route may leave the current one only far enough
    ahead, at least max(min_length_m, speed * time_threshold_s) along the shared path."""

    min_length_m: float = 30.0  # mission planner's minimum_reroute_length
    time_threshold_s: float = 10.0  # reroute_time_threshold
    tolerance_m: float = 2.0  # how far apart two routes may be and still count as shared
    step_m: float = 0.5

    def shared_length(self, current: PlannedRoute, new: PlannedRoute) -> float:
        """Length along `new` from its start until it leaves `current` (inf if it never does)."""
        samples = _resample(new.polyline(), self.step_m)
        off = _distances_to_polyline(samples, current.polyline()) > self.tolerance_m
        return math.inf if not off.any() else float(np.argmax(off)) * self.step_m

    def __call__(self, current: PlannedRoute, new: PlannedRoute,
                 vehicle: VehicleState) -> str | None:
        if vehicle.speed < 0.01:  # "if vehicle is stopped, do not check safety"
            return None
        needed = max(self.min_length_m, vehicle.speed * self.time_threshold_s)
        shared = self.shared_length(current, new)
        if shared >= needed:
            return None
        return f"the new route leaves the current one {shared:.1f} m ahead, {needed:.1f} m needed"


class MissionPlanner:
    """State, route and vehicle of the fake; every method is safe to call from any thread."""

    def __init__(self, *, reroute_check: RerouteCheck | None = None,
                 on_state: Callable[[RouteState, float], None] | None = None,
                 operation_mode: Callable[[], bool | None] = lambda: False,
                 arrival_distance_m: float = 1.0, arrival_angle_rad: float = math.radians(45),
                 arrival_duration_s: float = 1.0) -> None:
        self.reroute_check: RerouteCheck = reroute_check or DivergenceCheck()
        self.on_state = on_state
        # True: autonomous driving, False: not, None: no OperationModeState received yet
        self.operation_mode = operation_mode
        self.planner_ready = True
        self.reroute_available = True  # the behavior planner is in lane following
        self.arrival_distance_m = arrival_distance_m
        self.arrival_angle_rad = arrival_angle_rad
        self.arrival_duration_s = arrival_duration_s
        self.state = RouteState.UNSET
        self.route: PlannedRoute | None = None
        self.vehicle: VehicleState | None = None
        self._stopped_since: float | None = None
        self._lock = threading.RLock()

    def _enter(self, state: RouteState, now: float) -> None:
        self.state = state
        if self.on_state is not None:
            self.on_state(state, now)

    def _not_ready(self) -> Decision | None:
        if not self.planner_ready:
            return Decision(False, RouteCode.ERROR_PLANNER_UNREADY, "The planner is not ready.")
        if self.vehicle is None:
            return Decision(False, RouteCode.ERROR_PLANNER_UNREADY,
                            "The vehicle pose is not received.")
        return None

    def set_route(self, goal: MapPose, waypoints: tuple[MapPose, ...], now: float) -> Decision:
        with self._lock:
            if self.state is not RouteState.UNSET:
                return Decision(False, RouteCode.ERROR_INVALID_STATE, "The route is already set.")
            refused = self._not_ready()
            if refused is not None or self.vehicle is None:
                return refused or Decision(False, RouteCode.ERROR_PLANNER_UNREADY)
            self.route = PlannedRoute(self.vehicle.pose, goal, waypoints)
            self._enter(RouteState.SET, now)
            return Decision(True, RouteCode.SUCCESS)

    def begin_change(self, now: float) -> Decision | None:
        """Enter CHANGING if a change is allowed now; else the refusal."""
        with self._lock:
            if self.state is not RouteState.SET:
                return Decision(False, RouteCode.ERROR_INVALID_STATE,
                                "The route hasn't set yet. Cannot reroute.")
            refused = self._not_ready()
            if refused is not None:
                return refused
            autonomous = self.operation_mode()
            if autonomous is None:
                return Decision(False, RouteCode.ERROR_PLANNER_UNREADY,
                                "Operation mode state is not received.")
            if autonomous and not self.reroute_available:
                return Decision(False, RouteCode.ERROR_INVALID_STATE,
                                "Cannot reroute as the planner is not in lane following.")
            self._enter(RouteState.CHANGING, now)
            return None

    def finish_change(self, goal: MapPose, waypoints: tuple[MapPose, ...],
                      now: float) -> Decision:
        """Plan the new route (after begin_change) and keep it, or the old one if unsafe."""
        with self._lock:
            if self.state is not RouteState.CHANGING or self.route is None or self.vehicle is None:
                return Decision(False, RouteCode.ERROR_INVALID_STATE,
                                "The route was cleared while it was being changed.")
            new = PlannedRoute(self.vehicle.pose, goal, waypoints)
            reason = (self.reroute_check(self.route, new, self.vehicle)
                      if self.operation_mode() else None)
            self._enter(RouteState.SET, now)
            if reason is not None:
                return Decision(False, RouteCode.ERROR_REROUTE_FAILED,
                                f"New route is not safe. Reroute failed. ({reason})")
            self.route = new
            return Decision(True, RouteCode.SUCCESS)

    def clear_route(self, now: float) -> Decision:
        with self._lock:
            self.route = None
            self._enter(RouteState.UNSET, now)
            return Decision(True, RouteCode.SUCCESS)

    def update_vehicle(self, vehicle: VehicleState) -> None:
        """New odometry; in SET, standing at the goal for arrival_duration_s means ARRIVED."""
        with self._lock:
            self.vehicle = vehicle
            if self.state is not RouteState.SET or self.route is None:
                self._stopped_since = None
                return
            goal, pose = self.route.goal, vehicle.pose
            heading_error = abs(math.remainder(pose.yaw - goal.yaw, math.tau))
            at_goal = (math.hypot(pose.x - goal.x, pose.y - goal.y) <= self.arrival_distance_m
                       and heading_error <= self.arrival_angle_rad and vehicle.speed < 0.01)
            if not at_goal:
                self._stopped_since = None
                return
            if self._stopped_since is None:
                self._stopped_since = vehicle.stamp
            if vehicle.stamp - self._stopped_since >= self.arrival_duration_s:
                self._enter(RouteState.ARRIVED, vehicle.stamp)
