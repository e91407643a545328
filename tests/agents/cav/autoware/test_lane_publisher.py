"""Route delivery to a real Autoware.AI over ROS 1: the sink installs the file and the lane is
latched on /based/lane_waypoints_raw; a rospy subscriber in another process (a real ROS master)
gets waypoints equal to the file's."""

from __future__ import annotations

import json

import numpy as np
import pytest

from smdt.agents.cav.autoware.ai import AiWaypointSink
from smdt.agents.cav.autoware.lane_publisher import Ros1LaneTrigger, Ros1RestartTrigger
from smdt.agents.cav.autoware.sink import DeliveryError
from smdt.drivers.autoware.ros1.client import Ros1Adapter, Ros1Settings
from smdt.drivers.autoware.ros1.master import Ros1Master
from smdt.fakes.autoware.ros1_loader import FakeRos1WaypointLoader
from smdt.waypoints import build_waypoints, parse_waypoints

ROUTE_1 = ("O2A", "A2B", "B2C", "C2E")  # straight at A, left at B, right at C
ROUTE_2 = ("O2A", "A2D", "D2C", "C2E")


def _route(net, edges, end=None):
    idx = np.array([net.link(e) for e in edges])
    return build_waypoints(net, idx, start_offset=0.0,
                           end_offset=end or float(net.link_length[idx[-1]]), spacing_m=1.0,
                           v_max_kmh=20.0)


def _as_file(got):
    return np.array([[w["x"], w["y"], w["z"], w["yaw"], w["velocity_mps"] * 3.6,
                      w["change_flag"], w["steering_state"]] for w in got])


@pytest.fixture
def sink(rosmaster, tmp_path):
    adapter = Ros1Adapter(Ros1Settings(master_uri=rosmaster.uri, node_name="/smdt_cav_1",
                                       ros_ip="127.0.0.1", log_dir=rosmaster.home))
    yield AiWaypointSink(tmp_path / "waypoints", Ros1LaneTrigger(adapter), load_timeout_s=20.0)
    adapter.close()


def test_the_route_reaches_autoware_ai_as_its_loader_would_publish_it(field_net, sink,
                                                                       ros1_listener):
    lane_rule = ros1_listener()  # a node of the chain, up before the route comes
    wp = _route(field_net, ROUTE_1)
    data = wp.csv()
    out = sink.deliver("route-1", 1, data, parse_waypoints(data, "route-1"))
    assert out.detail == f"route-1_v1.csv: {len(wp)} points (ver3)"
    (lane,) = lane_rule.next()["lanes"]
    assert lane["frame_id"] == "/map"
    file = parse_waypoints(data)  # the file's values (as written, 4-6 decimals)
    want = np.column_stack([file.rows, file.columns["steering_flag"]])
    assert _as_file(lane["waypoints"]) == pytest.approx(want, abs=1e-9)
    assert set(want[:, 6].tolist()) == {0, 1, 2, 3}  # the turns are on the wire
    # a route change: the new lane replaces the old, and a node started later gets it (latched)
    wp2 = _route(field_net, ROUTE_2)
    sink.deliver("route-1", 2, wp2.csv(), parse_waypoints(wp2.csv(), "route-1"))
    assert len(lane_rule.next()["lanes"][0]["waypoints"]) == len(wp2)
    late = ros1_listener()
    got = _as_file(late.next()["lanes"][0]["waypoints"])[:, :2]
    assert got == pytest.approx(parse_waypoints(wp2.csv()).xy, abs=1e-9)


def test_a_file_the_real_loader_refuses_is_not_published_and_the_old_one_stays(
        field_net, sink, ros1_listener):
    listener = ros1_listener()
    good = _route(field_net, ROUTE_1).csv()
    sink.deliver("route-1", 1, good)
    assert listener.next()["lanes"][0]["waypoints"]
    bad = good.replace(b"\n", b"\n\n", 1)  # a blank line: waypoint_loader refuses the file
    with pytest.raises(DeliveryError, match="refuses the file: line 2 has 0 fields"):
        sink.deliver("route-2", 1, bad)
    assert sink.current.read_bytes() == good
    short = _route(field_net, ROUTE_1, end=20.0).csv()
    sink.deliver("route-3", 1, short)
    # the next lane on the wire is route-3's: the refused one never went out
    assert len(listener.next()["lanes"][0]["waypoints"]) == len(parse_waypoints(short))


def test_the_mode_is_latched_for_the_operator(sink, ros1_listener):
    sink.tell_mode("standalone", "no radio link")
    listener = ros1_listener("/smdt/mode", string=True)  # later than the message: latched
    assert json.loads(listener.next()["data"]) == {"mode": "standalone",
                                                    "reason": "no radio link"}


def test_restart_delivery_relaunches_the_loader_on_the_new_file(field_net, rosmaster,
                                                                 ros1_listener, tmp_path):
    first = tmp_path / "first.csv"
    first.write_bytes(_route(field_net, ROUTE_1, end=30.0).csv())
    master = Ros1Master(rosmaster.uri, "/smdt_cav_1")
    master.set_param("/waypoint_loader/multi_lane_csv", str(first))
    loader = FakeRos1WaypointLoader(rosmaster.uri, rosmaster.home).start()
    lane_rule = ros1_listener()
    try:
        assert len(lane_rule.next(60.0)["lanes"][0]["waypoints"]) == len(
            parse_waypoints(first.read_bytes()))
        sink = AiWaypointSink(tmp_path / "wp", Ros1RestartTrigger(master), load_timeout_s=60.0)
        data = _route(field_net, ROUTE_2).csv()
        sink.deliver("route-2", 1, data, parse_waypoints(data))
        got = lane_rule.next(60.0)["lanes"][0]["waypoints"]  # from the respawned loader
        assert np.array([(w["x"], w["y"]) for w in got]) == pytest.approx(
            parse_waypoints(data).xy, abs=1e-9)
        assert [s.path for s in loader.starts] == [str(first), str(sink.current)]
    finally:
        loader.close()


def test_restart_without_a_respawning_loader_fails_and_keeps_the_old_file(field_net, rosmaster,
                                                                           tmp_path):
    sink = AiWaypointSink(tmp_path / "wp", Ros1RestartTrigger(
        Ros1Master(rosmaster.uri, "/smdt_cav_1")), load_timeout_s=1.0)
    with pytest.raises(DeliveryError, match="did not come back"):
        sink.deliver("route-1", 1, _route(field_net, ROUTE_1).csv())
    assert not sink.current.exists()
