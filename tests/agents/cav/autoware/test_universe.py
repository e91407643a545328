"""Route delivery to Autoware Universe (fake AD API over zenoh, real cloud): set_route_points in
UNSET and engaged while the vehicle stands, change_route_points in SET, and a refused reroute
(unsafe, or not in lane following until the S_thre deadline) keeps the old route and is
reported."""

from __future__ import annotations

import itertools
import math
import queue

import pytest

from smdt.agents.cav.autoware.universe import (
    DIAGNOSTIC_ARRAY,
    DIAGNOSTICS_TOPIC,
    UniverseRouteSink,
    route_points,
)
from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.metrics import CavMetrics
from smdt.agents.cav.node import route_verifier
from smdt.agents.cav.routing.confirmed import RouteMemory
from smdt.agents.cav.routing.service import RouteService, VehiclePose
from smdt.config import AutowareZenoh, LinkConfig, s_thre, service_budget_s
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import open_bridge
from smdt.drivers.autoware.operation_mode import OperationMode, OperationModeClient
from smdt.drivers.autoware.routing import RouteCode, RouteState, RoutingClient
from smdt.fakes.autoware.universe import FakeAutowareUniverse
from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import CAV, TOKEN, RigOptions
from smdt.fakes.rigs.ports import listening_session
from smdt.messages import Place
from smdt.waypoints import parse_waypoints

pytestmark = pytest.mark.timeout(90)
A_ENTRY_Y = -7.37
V = 20 / 3.6


@pytest.fixture(scope="module")
def world(tmp_path_factory, field_net):
    tmp = tmp_path_factory.mktemp("universe")
    rig = CavRig(tmp, RigOptions(flavour="universe", can=False)).start_cloud()
    session, locator = listening_session("peer")
    cfg = AutowareZenoh(mapping="ros2dds", connect=[locator])
    fake_bridge = open_bridge(cfg, session=session, node_name="mission_planner")
    fake = FakeAutowareUniverse(fake_bridge)
    bridge = open_bridge(cfg, node_name="smdt_cav")
    routing = RoutingClient(bridge)
    modes = OperationModeClient(bridge)
    holder: dict = {}
    sink = UniverseRouteSink(bridge, routing, CAV, modes=modes, engage=True,
                             deadline=lambda: holder["service"].deadline())  # noqa: PLW0108
    link = LinkConfig(name="wimax", kind="wimax", priority=1, http=rig.cloud_url)
    seq = itertools.count()
    dest = {"place": Place(edge="C2E", pos=30)}
    service = RouteService(
        cav_id=CAV, sink=sink, clients={"wimax": CloudClient(link, CAV, TOKEN, verify=rig.verify)},
        active_link=lambda: "wimax", destination=lambda: dest["place"],
        next_seq=lambda _s: next(seq), net=field_net, s_thre_m=s_thre(V),
        budget_ms=service_budget_s(V) * 1e3, max_gap_m=3.0, memory=RouteMemory(None),
        metrics=CavMetrics(CAV), verifier=route_verifier(rig.dep))
    holder["service"] = service
    service.start(None)
    yield {"fake": fake, "fake_bridge": fake_bridge, "sink": sink, "service": service,
           "dest": dest, "routing": routing, "modes": modes}
    service.stop()
    modes.close()
    routing.close()
    bridge.close()
    fake.close()
    fake_bridge.close()
    session.close()
    rig.stop()


def at(world, y: float, speed: float = V) -> None:
    pose = msgs.MapPose(-1.6, y, 0.0, math.pi / 2)
    world["fake"].publish_vehicle(pose, speed)
    world["service"].track(VehiclePose(pose.x, pose.y, pose.yaw, speed))


def rounds(service: RouteService, n: int, reason: str = "manual"):
    start = service.rounds
    service.request(reason)
    assert service.wait_rounds(start + n, 10)
    return list(service.timings)[-n:]


def test_route_points_follow_the_waypoint_path():
    data = ("x,y,z,yaw,velocity,change_flag\n" + "\n".join(
        f"0,{i},0,1.5708,20,0" for i in range(101))).encode()
    goal, via = route_points(parse_waypoints(data, "r"))
    assert (goal.x, goal.y) == (0.0, 100.0)
    assert [round(p.y) for p in via] == list(range(10, 90, 10))


def test_set_then_refused_reroute_keeps_the_old_route_and_tells_the_cloud(world):
    service, fake, routing = world["service"], world["fake"], world["routing"]
    service.online = False
    at(world, -36.0, speed=0.0)  # standing at the start: the set route can be engaged
    assert routing.wait_for(lambda s: s is RouteState.UNSET, 5) is RouteState.UNSET
    (first,) = rounds(service, 1)
    assert first.outcome == "applied", first.detail
    assert "set_route_points from UNSET" in first.detail
    assert "; engaged" in first.detail
    assert routing.wait_for(lambda s: s is RouteState.SET, 5) is RouteState.SET
    assert world["modes"].wait_for(lambda s: s.autonomous, 5).autonomous
    driven = service.current
    assert driven.links[:2] == ("O2A", "A2B")
    # the user changes the destination 20 m before A: the new route turns left at A, which the
    # mission planner refuses this close (it wants max(30 m, 10 s x speed) of shared route)
    world["dest"]["place"] = Place(edge="D2C", pos=30)
    at(world, A_ENTRY_Y - 20.0)
    refused, reported = rounds(service, 2)
    assert refused.outcome == "refused"
    assert "change in SET, code 4" in refused.detail
    assert fake.requests[-1][1].code == RouteCode.ERROR_REROUTE_FAILED
    assert reported.reason == "reroute_failed"  # the cloud was told, with a route request
    assert reported.outcome == "rejected"
    assert "only the current path" in reported.detail
    assert service.current is driven
    assert routing.state is RouteState.SET
    world["dest"]["place"] = Place(edge="C2E", pos=30)


def test_not_in_lane_following_until_s_thre_is_a_failed_reroute(world):
    """In autonomous mode the planner refuses changes while not in lane following: the CAV
    retries until the round's S_thre budget is spent, then tells the cloud reroute_failed."""
    service, fake = world["service"], world["fake"]
    assert fake.modes.mode is OperationMode.AUTONOMOUS  # engaged by the test before
    driven = service.current
    world["dest"]["place"] = Place(edge="D2C", pos=30)
    at(world, -34.0)  # refused before any safety check: not in lane following
    fake.planner.reroute_available = False
    before = len(fake.requests)
    try:
        refused, reported = rounds(service, 2)
    finally:
        fake.planner.reroute_available = True
        world["dest"]["place"] = Place(edge="C2E", pos=30)
    assert refused.outcome == "refused", refused.detail
    assert "code 1 after" in refused.detail
    assert "not in lane following" in refused.detail
    tries = [d for s, d in fake.requests[before:] if s == msgs.CHANGE_ROUTE_POINTS]
    assert len(tries) >= 2
    assert all(d.code == RouteCode.ERROR_INVALID_STATE for d in tries)
    assert reported.reason == "reroute_failed"
    assert service.current is driven


def test_mode_goes_to_autoware_diagnostics(world):
    got: queue.Queue = queue.Queue()
    handle = world["fake_bridge"].subscribe(DIAGNOSTICS_TOPIC, DIAGNOSTIC_ARRAY,
                                            lambda msg, _t: got.put(msg))
    try:
        for _ in range(50):  # until the new subscription is known on the publishing side
            world["sink"].tell_mode("standalone", "no radio link; keeping cav-1-1")
            try:
                msg = got.get(timeout=0.1)
                break
            except queue.Empty:
                continue
        else:
            raise AssertionError("no DiagnosticArray reached Autoware")
    finally:
        handle.close()
    status = msg.status[0]
    assert status.level == 1  # WARN
    assert status.name == "smdt: cloud navigation"
    assert status.message.startswith("standalone: no radio link")
    assert status.hardware_id == CAV


def test_the_daemon_drives_autoware_universe(tmp_path):
    rig = CavRig(tmp_path, RigOptions(flavour="universe", can=False, start_s=0.0, speed_mps=1.0))
    try:
        rig.start()
        fake = rig.universe
        assert rig.observer.wait(lambda o: len(o.states) >= 5, 30)
        assert rig.wait_log("cav", "set_route_points from UNSET", 30)
        assert fake.state is RouteState.SET
        assert any(svc == msgs.SET_ROUTE_POINTS and d.success for svc, d in fake.requests)
        for radio in rig.radios.values():
            radio.cut("refuse")
        assert rig.wait_log("cav", "standalone: no link up", 30)
        assert fake.state is RouteState.SET  # the route Autoware drives is left alone
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}


def test_the_daemon_engages_a_route_set_while_standing(tmp_path):
    """`autoware.engage: true`: the daemon sets the default route and, the vehicle standing,
    engages it once Autoware says autonomous is available."""
    rig = CavRig(tmp_path, RigOptions(flavour="universe", can=False, engage=True, start_s=0.0,
                                      speed_mps=0.0))
    try:
        rig.start()
        fake = rig.universe
        assert rig.wait_log("cav", "set_route_points from UNSET", 30)
        assert rig.wait_log("cav", "; engaged (", 30)  # not "not engaged"
        assert fake.modes.mode is OperationMode.AUTONOMOUS
        calls = [(s, d.success) for s, d in fake.requests if s == msgs.CHANGE_TO_AUTONOMOUS]
        assert calls == [(msgs.CHANGE_TO_AUTONOMOUS, True)]
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}
