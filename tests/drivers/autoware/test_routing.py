"""AD API routing and operation mode: the clients against the fake Autoware Universe over
loopback zenoh, both mappings.

Road: a straight street along x from (0, 0) to (200, 0), and a right-of-way turn at x = 100 up
to (100, 200). The fake's reroute check wants 50 m of shared route at 5 m/s (10 s, >= 30 m),
and runs only in autonomous mode, as the mission planner's does.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterator
from typing import Any

import pytest
import zenoh

from smdt.config import AutowareZenoh
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import AutowareBridge, open_bridge
from smdt.drivers.autoware.messages import MapPose
from smdt.drivers.autoware.operation_mode import ModeCode, OperationMode, OperationModeClient
from smdt.drivers.autoware.routing import RouteCode, RouteState, RoutingClient
from smdt.fakes.autoware.mission import (
    DivergenceCheck,
    MissionPlanner,
    PlannedRoute,
    VehicleState,
)
from smdt.fakes.autoware.universe import FakeAutowareUniverse
from smdt.fakes.rigs.ports import listening_session, refusing_port

MAPPINGS = ["ros2dds", "rmw_zenoh"]
STRAIGHT = (MapPose(200.0, 0.0), (MapPose(100.0, 0.0),))
TURN = (MapPose(100.0, 200.0, 0.0, math.pi / 2), (MapPose(100.0, 0.0), MapPose(100.0, 100.0)))


class Stack:
    """A fake Autoware on its own listening session, and a routing client that dials it."""

    def __init__(self, mapping: str, change_delay_s: float = 0.0, **client: Any) -> None:
        self.session: zenoh.Session
        self.session, locator = listening_session("peer")
        cfg = AutowareZenoh(mapping=mapping, connect=[locator])
        self.fake_bridge = open_bridge(cfg, session=self.session, node_name="mission_planner")
        self.fake = FakeAutowareUniverse(self.fake_bridge, change_delay_s=change_delay_s)
        self.bridge: AutowareBridge = open_bridge(cfg, node_name="smdt_cav")
        self.client = RoutingClient(self.bridge, **client)
        self.modes = OperationModeClient(self.bridge)

    def engaged(self) -> None:
        """Set STRAIGHT while standing at the start and engage, as a CAV with engage does."""
        self.fake.publish_vehicle(MapPose(0.0, 0.0), 0.0)
        assert self.client.apply_route(*STRAIGHT).success
        engaged = self.modes.engage(5)
        assert engaged.success, engaged
        assert self.modes.wait_for(lambda s: s.autonomous, 5).autonomous

    def close(self) -> None:
        self.modes.close()
        self.client.close()
        self.bridge.close()
        self.fake.close()
        self.fake_bridge.close()
        self.session.close()


@pytest.fixture(params=MAPPINGS)
def stack(request: pytest.FixtureRequest) -> Iterator[Stack]:
    s = Stack(request.param)
    yield s
    s.close()


def test_set_change_and_refused_reroute(stack: Stack) -> None:
    client, fake = stack.client, stack.fake
    # the fake published UNSET before the client existed: transient local brings it
    assert client.wait_for(lambda s: s is RouteState.UNSET, 5) is RouteState.UNSET
    stack.engaged()
    assert [s for s, _ in fake.requests] == [msgs.SET_ROUTE_POINTS, msgs.CHANGE_TO_AUTONOMOUS]
    assert fake.modes.mode is OperationMode.AUTONOMOUS

    fake.publish_vehicle(MapPose(10.0, 0.0), 5.0)  # 90 m before the turn: time to reroute
    second = client.apply_route(*TURN)
    assert (second.success, second.operation, second.code) == (True, "change", RouteCode.SUCCESS)
    assert fake.states[-2:] == [RouteState.CHANGING, RouteState.SET]
    assert fake.planner.route is not None
    assert fake.planner.route.goal == pytest.approx(TURN[0])

    fake.publish_vehicle(MapPose(90.0, 0.0), 5.0)  # 10 m before the turn: too late
    third = client.apply_route(*STRAIGHT)
    assert third.reroute_failed
    assert (third.success, third.operation, third.code) == (
        False, "change", RouteCode.ERROR_REROUTE_FAILED)
    assert third.message.startswith("New route is not safe. Reroute failed.")
    assert fake.planner.route.goal == pytest.approx(TURN[0])  # the old route is kept
    assert fake.state is RouteState.SET
    assert [service for service, _ in fake.requests] == [
        msgs.SET_ROUTE_POINTS, msgs.CHANGE_TO_AUTONOMOUS, msgs.CHANGE_ROUTE_POINTS,
        msgs.CHANGE_ROUTE_POINTS]


def test_no_safety_check_outside_autonomous_mode(stack: Stack) -> None:
    """The mission planner checks a reroute's safety only in autonomous mode: in STOP the late
    change that test_set_change_and_refused_reroute sees refused is taken."""
    client, fake = stack.client, stack.fake
    fake.publish_vehicle(MapPose(0.0, 0.0), 5.0)
    assert client.apply_route(*TURN).success
    assert stack.modes.wait_for(lambda s: s.mode is OperationMode.STOP, 5).mode is (
        OperationMode.STOP)
    fake.publish_vehicle(MapPose(90.0, 0.0), 5.0)
    late = client.apply_route(*STRAIGHT)
    assert (late.success, late.operation) == (True, "change")
    assert fake.planner.route is not None
    assert fake.planner.route.goal == pytest.approx(STRAIGHT[0])


def test_engage_only_when_autonomous_is_available(stack: Stack) -> None:
    client, fake, modes = stack.client, stack.fake, stack.modes
    fake.publish_vehicle(MapPose(0.0, 0.0), 0.0)
    state = modes.wait_for(lambda s: s.mode is not OperationMode.UNKNOWN, 5)
    assert (state.mode, state.autonomous_available) == (OperationMode.STOP, False)  # no route
    early = modes.engage(0.3)
    assert (early.success, early.code) == (False, ModeCode.ERROR_NOT_AVAILABLE)
    assert msgs.CHANGE_TO_AUTONOMOUS not in [s for s, _ in fake.requests]  # never called
    # the transition manager refuses too, when asked anyway
    raw = stack.bridge.call(msgs.CHANGE_TO_AUTONOMOUS, msgs.CHANGE_OPERATION_MODE_SRV,
                            msgs.change_operation_mode_request()).status
    assert (raw.success, raw.code) == (False, ModeCode.ERROR_NOT_AVAILABLE)
    assert raw.message == "The mode change condition is not satisfied."

    fake.publish_vehicle(MapPose(0.0, 0.0), 3.0)  # a route, but the vehicle rolls
    assert client.apply_route(*STRAIGHT).success
    assert not modes.wait_for(lambda s: s.autonomous_available, 0.3).autonomous_available
    assert not modes.engage(0.3).success
    fake.publish_vehicle(MapPose(0.5, 0.0), 0.0)  # stands: available now
    engaged = modes.engage(5)
    assert (engaged.success, engaged.code) == (True, ModeCode.SUCCESS)
    assert engaged.state_before.autonomous_available
    assert modes.wait_for(lambda s: s.autonomous, 5).autonomous
    again = modes.engage(1)
    assert (again.success, again.code) == (True, ModeCode.NO_EFFECT)
    mode_calls = [d for s, d in fake.requests if s == msgs.CHANGE_TO_AUTONOMOUS]
    assert [d.success for d in mode_calls] == [False, True]  # the raw call, then the engage


def test_arrival_stops_and_a_new_route_engages_again(stack: Stack) -> None:
    client, fake, modes = stack.client, stack.fake, stack.modes
    stack.engaged()
    fake.publish_vehicle(MapPose(100.0, 0.0), 5.0)
    # in use: the AD API does not clear a route Autoware is driving
    refused = client.clear_route()
    assert (refused.success, refused.code) == (False, RouteCode.UNKNOWN)
    assert refused.message == "The route cannot be cleared while it is in use."
    fake.publish_vehicle(MapPose(199.6, 0.2), 0.0, stamp=1000.0)
    fake.publish_vehicle(MapPose(199.6, 0.2), 0.0, stamp=1001.0)
    assert client.wait_for(lambda s: s is RouteState.ARRIVED, 5) is RouteState.ARRIVED
    # ARRIVED -> STOP (routing.cpp's change_stop_mode): the next route is not driven by itself
    assert modes.wait_for(lambda s: s.mode is OperationMode.STOP, 5).mode is OperationMode.STOP
    result = client.apply_route(*TURN)
    assert (result.success, result.operation, result.state_before) == (
        True, "set", RouteState.ARRIVED)
    assert fake.modes.mode is OperationMode.STOP
    assert modes.engage(5).success
    assert modes.wait_for(lambda s: s.autonomous, 5).autonomous
    assert [d.success for s, d in fake.requests if s == msgs.CHANGE_TO_AUTONOMOUS] == [True, True]


def test_not_in_lane_following_is_retried_until_the_deadline(stack: Stack,
                                                             wait_until: Any) -> None:
    client, fake = stack.client, stack.fake
    stack.engaged()
    fake.publish_vehicle(MapPose(10.0, 0.0), 5.0)
    fake.planner.reroute_available = False  # e.g. an avoidance module is running
    late = client.apply_route(*TURN, deadline=time.monotonic() + 0.8)
    assert (late.success, late.operation, late.code) == (
        False, "change", RouteCode.ERROR_INVALID_STATE)
    assert late.gave_up
    assert late.reroute_failed
    assert late.attempts >= 2
    assert late.message == "Cannot reroute as the planner is not in lane following."
    assert fake.planner.route is not None
    assert fake.planner.route.goal == pytest.approx(STRAIGHT[0])  # the old route is kept
    # lane following again before the deadline: a retry takes the change
    refusals = len(fake.requests)
    done: list[Any] = []
    worker = threading.Thread(target=lambda: done.append(
        client.apply_route(*TURN, deadline=time.monotonic() + 30)))
    worker.start()
    assert wait_until(lambda: len(fake.requests) >= refusals + 1)
    fake.planner.reroute_available = True
    worker.join(30)
    assert (done[0].success, done[0].operation) == (True, "change")
    assert done[0].attempts >= 2
    assert fake.planner.route.goal == pytest.approx(TURN[0])


def raw_call(bridge: AutowareBridge, service: str, route: tuple[MapPose, tuple[MapPose, ...]]
             ) -> Any:
    request = msgs.route_points_request(route[0], route[1], time.time())
    return bridge.call(service, msgs.SET_ROUTE_POINTS_SRV, request).status


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_wrong_state_is_refused(mapping: str, wait_until: Any) -> None:
    stack = Stack(mapping, change_delay_s=0.4)
    try:
        fake, bridge = stack.fake, stack.bridge
        fake.publish_vehicle(MapPose(0.0, 0.0), 5.0)
        status = raw_call(bridge, msgs.CHANGE_ROUTE_POINTS, STRAIGHT)
        assert (status.success, status.code) == (False, RouteCode.ERROR_INVALID_STATE)
        assert "hasn't set yet" in status.message
        assert raw_call(bridge, msgs.SET_ROUTE_POINTS, STRAIGHT).success
        status = raw_call(bridge, msgs.SET_ROUTE_POINTS, STRAIGHT)
        assert (status.success, status.code) == (False, RouteCode.ERROR_INVALID_STATE)
        assert status.message == "The route is already set."

        # while a change is being planned the state is CHANGING: both services refuse
        changing = threading.Thread(target=raw_call,
                                    args=(bridge, msgs.CHANGE_ROUTE_POINTS, TURN))
        changing.start()
        assert wait_until(lambda: fake.state is RouteState.CHANGING)
        for service in (msgs.SET_ROUTE_POINTS, msgs.CHANGE_ROUTE_POINTS):
            assert raw_call(bridge, service, STRAIGHT).code == RouteCode.ERROR_INVALID_STATE
        # the client waits for CHANGING to end and then changes the route
        assert stack.client.wait_for(lambda s: s is RouteState.CHANGING, 2) is RouteState.CHANGING
        result = stack.client.apply_route(*STRAIGHT)
        changing.join()
        assert (result.success, result.operation) == (True, "change")
        assert fake.planner.route is not None
        assert fake.planner.route.goal == pytest.approx(STRAIGHT[0])
    finally:
        stack.close()


def test_arrival_then_a_new_route_clears_first(stack: Stack) -> None:
    client, fake = stack.client, stack.fake
    fake.publish_vehicle(MapPose(0.0, 0.0), 5.0)
    assert client.apply_route(*STRAIGHT).success
    fake.publish_vehicle(MapPose(199.6, 0.2), 0.0, stamp=1000.0)
    assert fake.state is RouteState.SET  # standing at the goal, but not yet for 1 s
    fake.publish_vehicle(MapPose(199.6, 0.2), 0.0, stamp=1001.0)
    assert fake.state is RouteState.ARRIVED
    assert client.wait_for(lambda s: s is RouteState.ARRIVED, 5) is RouteState.ARRIVED
    result = client.apply_route(*TURN)
    assert (result.success, result.operation, result.state_before) == (
        True, "set", RouteState.ARRIVED)
    assert [service for service, _ in fake.requests] == [
        msgs.SET_ROUTE_POINTS, msgs.CLEAR_ROUTE, msgs.SET_ROUTE_POINTS]


def test_stale_state_view_retries_once(stack: Stack, wait_until: Any) -> None:
    client, fake = stack.client, stack.fake
    fake.publish_vehicle(MapPose(0.0, 0.0), 5.0)
    assert client.wait_for(lambda s: s is RouteState.UNSET, 5) is RouteState.UNSET
    # Autoware becomes SET but the update is late: the client's set is refused, then the
    # state arrives and the client changes the route instead.
    fake.planner.on_state = None
    assert fake.planner.set_route(*STRAIGHT, now=3.0).success
    fake.planner.on_state = fake.publish_state
    done: list[Any] = []
    worker = threading.Thread(target=lambda: done.append(client.apply_route(*TURN)))
    worker.start()
    assert wait_until(lambda: len(fake.requests) == 1)
    assert fake.requests[0][1].code == RouteCode.ERROR_INVALID_STATE
    fake.publish_state(RouteState.SET, 4.0)
    worker.join(5)
    assert (done[0].success, done[0].operation) == (True, "change")


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_no_autoware_or_a_slow_one(mapping: str) -> None:
    with refusing_port() as port, open_bridge(
            AutowareZenoh(mapping=mapping, connect=[f"tcp/127.0.0.1:{port}"])) as lonely:
        client = RoutingClient(lonely, state_timeout_s=0.2)
        result = client.apply_route(*STRAIGHT)
        assert (result.success, result.code, result.operation) == (
            False, RouteCode.SERVICE_UNREADY, "none")
        cleared = client.clear_route()
        assert (cleared.success, cleared.code) == (False, RouteCode.SERVICE_UNREADY)
        client.close()
    stack = Stack(mapping, change_delay_s=0.6, call_timeout_s=0.2)
    try:
        stack.fake.publish_vehicle(MapPose(0.0, 0.0), 5.0)
        assert stack.client.apply_route(*STRAIGHT).success
        result = stack.client.apply_route(*TURN)
        assert (result.success, result.code, result.operation) == (
            False, RouteCode.SERVICE_TIMEOUT, "change")
        assert result.elapsed_s < 0.6
    finally:
        stack.close()


def test_planner_needs_the_vehicle_pose() -> None:
    planner = MissionPlanner()
    refused = planner.set_route(*STRAIGHT, now=0.0)
    assert (refused.success, refused.code) == (False, RouteCode.ERROR_PLANNER_UNREADY)
    assert refused.message == "The vehicle pose is not received."
    planner.update_vehicle(VehicleState(MapPose(0.0, 0.0), 0.0, 0.0))
    planner.planner_ready = False
    assert planner.set_route(*STRAIGHT, now=0.0).message == "The planner is not ready."
    planner.planner_ready = True
    assert planner.set_route(*STRAIGHT, now=0.0).success
    assert planner.state is RouteState.SET


def test_divergence_check() -> None:
    check = DivergenceCheck()
    current = PlannedRoute(MapPose(0.0, 0.0), *STRAIGHT)
    same = PlannedRoute(MapPose(30.0, 0.5), *STRAIGHT)
    assert check.shared_length(current, same) == math.inf
    turn = PlannedRoute(MapPose(40.0, 0.0), *TURN)
    assert check.shared_length(current, turn) == pytest.approx(62.0, abs=0.6)
    slow = VehicleState(MapPose(40.0, 0.0), 2.0, 0.0)  # needs the 30 m minimum
    fast = VehicleState(MapPose(40.0, 0.0), 8.0, 0.0)  # needs 80 m
    assert check(current, turn, slow) is None
    reason = check(current, turn, fast)
    assert reason is not None
    assert "80.0 m needed" in reason
