"""A fake Autoware Universe on the real wire: AD API routing services and the topics SMDT reads.

It answers /api/routing/{set_route_points, change_route_points, clear_route} through an
AutowareBridge (either zenoh mapping) with the mission planner's state machine, and
/api/operation_mode/change_to_{stop,autonomous} with the transition manager's; publishes
RouteState and OperationModeState transient-local, and perception (TrackedObjects /
DetectedObjects), the NDT pose, the kinematic state and velocity reports from values a test or
a SUMO world feeds it. As autoware_default_adapi's routing.cpp does, ARRIVED changes the mode
to STOP, and clear_route is refused while Autoware drives a moving vehicle.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from smdt.config import Pose
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import LATCHED_QOS, SENSOR_QOS, AutowareBridge, Handle
from smdt.drivers.autoware.convert import MAP_FRAME, yaw_of
from smdt.drivers.autoware.operation_mode import ModeState, OperationMode
from smdt.drivers.autoware.routing import RouteCode, RouteState
from smdt.fakes.autoware.mission import Decision, MissionPlanner, VehicleState
from smdt.fakes.autoware.operation_mode import STOPPED_MPS, OperationModeMachine
from smdt.messages import Object


def _map_pose(pose_msg: Any) -> msgs.MapPose:
    p = pose_msg.position
    return msgs.MapPose(p.x, p.y, p.z, yaw_of(pose_msg.orientation))


class FakeAutowareUniverse:
    """One fake vehicle stack. `change_delay_s` keeps it in CHANGING that long per reroute."""

    def __init__(self, bridge: AutowareBridge, *, planner: MissionPlanner | None = None,
                 modes: OperationModeMachine | None = None, change_delay_s: float = 0.0,
                 clock: Callable[[], float] = time.time) -> None:
        self.bridge = bridge
        self.modes = modes or OperationModeMachine()
        self.modes.on_state = self.publish_mode
        self.planner = planner or MissionPlanner()
        self.planner.on_state = self.publish_state
        self.planner.operation_mode = lambda: self.modes.autonomous
        self.change_delay_s = change_delay_s
        self.clock = clock
        self.requests: list[tuple[str, Decision]] = []  # (service, what it answered), in order
        self.states: list[RouteState] = []  # every state published, in order
        self.mode_states: list[ModeState] = []  # every OperationModeState published, in order
        self._log_lock = threading.Lock()
        self.publish_state(self.planner.state, clock())
        self._servers: list[Handle] = [
            bridge.serve(msgs.CHANGE_TO_AUTONOMOUS, msgs.CHANGE_OPERATION_MODE_SRV,
                         lambda _r: self._on_mode(msgs.CHANGE_TO_AUTONOMOUS,
                                                  OperationMode.AUTONOMOUS)),
            bridge.serve(msgs.CHANGE_TO_STOP, msgs.CHANGE_OPERATION_MODE_SRV,
                         lambda _r: self._on_mode(msgs.CHANGE_TO_STOP, OperationMode.STOP)),
            bridge.serve(msgs.SET_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV, self._on_set),
            # concurrent: while one change is planned (CHANGING), other requests get answers
            bridge.serve(msgs.CHANGE_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV, self._on_change,
                         concurrent=True),
            bridge.serve(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, self._on_clear),
        ]

    @property
    def state(self) -> RouteState:
        return self.planner.state

    # -- routing services ------------------------------------------------------------------
    def publish_state(self, state: RouteState, now: float) -> None:
        """Publish RouteState (transient local); the planner calls this on every transition.
        Planning has a trajectory while a route is set; on ARRIVED the AD API asks for STOP."""
        with self._log_lock:
            self.states.append(state)
        self.bridge.publish(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE,
                            msgs.route_state(state, now), qos=LATCHED_QOS)
        if state is RouteState.ARRIVED and self.modes.mode is OperationMode.AUTONOMOUS:
            self.modes.change(OperationMode.STOP, now)
        self.modes.update(now, trajectory=state in (RouteState.SET, RouteState.CHANGING))

    def publish_mode(self, state: ModeState, now: float) -> None:
        """Publish OperationModeState (transient local) on every change of it."""
        with self._log_lock:
            self.mode_states.append(state)
        self.bridge.publish(msgs.OPERATION_MODE_TOPIC, msgs.OPERATION_MODE_STATE,
                            msgs.operation_mode_state(
                                state.mode, now, control=state.control,
                                in_transition=state.in_transition, stop=state.stop_available,
                                autonomous=state.autonomous_available), qos=LATCHED_QOS)

    def _on_mode(self, service: str, mode: OperationMode) -> Any:
        return self._answer(service, self.modes.change(mode, self.clock()),
                            msgs.change_operation_mode_response)

    def _answer(self, service: str, decision: Decision, response: Callable[[Any], Any]) -> Any:
        with self._log_lock:
            self.requests.append((service, decision))
        return response(msgs.response_status(decision.success, decision.code, decision.message))

    def _route_of(self, request: Any) -> tuple[msgs.MapPose, tuple[msgs.MapPose, ...]] | None:
        if request.header.frame_id not in (MAP_FRAME, ""):
            return None
        return _map_pose(request.goal), tuple(_map_pose(w) for w in request.waypoints)

    def _on_set(self, request: Any) -> Any:
        route = self._route_of(request)
        decision = (self.planner.set_route(*route, self.clock()) if route is not None
                    else Decision(False, RouteCode.TRANSFORM_ERROR,
                                  "Failed to transform pose to map frame."))
        return self._answer(msgs.SET_ROUTE_POINTS, decision, msgs.route_points_response)

    def _on_change(self, request: Any) -> Any:
        route = self._route_of(request)
        if route is None:
            decision: Decision | None = Decision(False, RouteCode.TRANSFORM_ERROR,
                                                 "Failed to transform pose to map frame.")
        else:
            decision = self.planner.begin_change(self.clock())
            if decision is None:
                if self.change_delay_s > 0:  # planning takes time; other requests see CHANGING
                    time.sleep(self.change_delay_s)
                decision = self.planner.finish_change(*route, self.clock())
        return self._answer(msgs.CHANGE_ROUTE_POINTS, decision, msgs.route_points_response)

    def _on_clear(self, _request: Any) -> Any:
        vehicle = self.planner.vehicle
        if self.modes.autonomous and (vehicle is None or abs(vehicle.speed) >= STOPPED_MPS):
            decision = Decision(False, RouteCode.UNKNOWN,
                                "The route cannot be cleared while it is in use.")
        else:
            decision = self.planner.clear_route(self.clock())
        return self._answer(msgs.CLEAR_ROUTE, decision, msgs.clear_route_response)

    # -- what Autoware publishes -----------------------------------------------------------
    def publish_vehicle(self, pose: msgs.MapPose, speed: float, stamp: float | None = None, *,
                        ndt: bool = True, kinematic: bool = True, velocity: bool = True) -> None:
        """The ego vehicle: NDT pose, kinematic state and velocity report; also what the
        mission planner uses for planning starts and arrival."""
        now = self.clock() if stamp is None else stamp
        self.planner.update_vehicle(VehicleState(pose, speed, now))
        self.modes.update(now, speed=speed)
        if ndt:
            self.bridge.publish(msgs.NDT_POSE_TOPIC, msgs.POSE_WITH_COVARIANCE_STAMPED,
                                msgs.pose_with_covariance_stamped(pose, now), qos=SENSOR_QOS)
        if kinematic:
            self.bridge.publish(msgs.KINEMATIC_STATE_TOPIC, msgs.ODOMETRY,
                                msgs.odometry(pose, speed, now), qos=SENSOR_QOS)
        if velocity:
            self.bridge.publish(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT,
                                msgs.velocity_report(speed, now), qos=SENSOR_QOS)

    def publish_objects(self, objects: Sequence[Object], stamp: float | None = None, *,
                        tracked: bool = True, frame_id: str = MAP_FRAME,
                        sensor_pose: Pose | None = None) -> None:
        """Perception output for objects given in the map frame (sent in `frame_id`)."""
        now = self.clock() if stamp is None else stamp
        if tracked:
            self.bridge.publish(msgs.TRACKED_OBJECTS_TOPIC, msgs.TRACKED_OBJECTS,
                                msgs.tracked_objects(objects, now, frame_id=frame_id,
                                                     sensor_pose=sensor_pose), qos=SENSOR_QOS)
        else:
            self.bridge.publish(msgs.DETECTED_OBJECTS_TOPIC, msgs.DETECTED_OBJECTS,
                                msgs.detected_objects(objects, now, frame_id=frame_id,
                                                      sensor_pose=sensor_pose), qos=SENSOR_QOS)

    def close(self) -> None:
        for server in self._servers:
            server.close()
