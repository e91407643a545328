"""The ROS 1 adapter against a real ROS master: a rospy subscriber in another process gets the
LaneArray, with rospy's md5sum check between the two sides."""

from __future__ import annotations

import pytest

from smdt.drivers.autoware.ros1 import lane
from smdt.drivers.autoware.ros1.client import Ros1Adapter, Ros1Error, Ros1Settings
from smdt.drivers.autoware.waypoint_loader import read_lane
from smdt.fakes.rigs.ports import refusing_port

FILE = "x,y,z,yaw,velocity,change_flag,steering_flag\n1,2,3,0.5,36,0,1\n2,2,3,0.5,36,0,2\n"


def test_a_latched_lane_reaches_a_rospy_subscriber(rosmaster, ros1_listener):
    early = ros1_listener()
    assert early.hello["md5"] == lane.MD5[lane.LANE_ARRAY]  # genmsg's md5sum = the pinned one
    adapter = Ros1Adapter(Ros1Settings(master_uri=rosmaster.uri, node_name="/smdt_test",
                                       ros_ip="127.0.0.1", log_dir=rosmaster.home))
    try:
        _, points = read_lane(FILE)
        subscribers = adapter.publish(lane.LANE_TOPIC, lane.LANE_ARRAY, lane.lane_array([points]),
                                      timeout_s=20.0)
        assert early.hello["ready"] in subscribers
        got = early.next()["lanes"][0]["waypoints"]
        assert [(w["x"], w["y"], w["z"]) for w in got] == [(1.0, 2.0, 3.0), (2.0, 2.0, 3.0)]
        assert [w["steering_state"] for w in got] == [1, 2]
        assert got[0]["velocity_mps"] == pytest.approx(10.0)
        late = ros1_listener()  # latched: a node that comes later gets the lane as well
        assert len(late.next()["lanes"][0]["waypoints"]) == 2
    finally:
        adapter.close()


def test_no_master_is_a_clear_error_and_nothing_is_published(tmp_path):
    with refusing_port() as port:  # held, never listening: no master can be there
        _no_master(tmp_path, port)


def _no_master(tmp_path, port: int) -> None:
    adapter = Ros1Adapter(Ros1Settings(master_uri=f"http://127.0.0.1:{port}",
                                       node_name="/smdt_test", ros_ip="127.0.0.1",
                                       log_dir=tmp_path))
    _, points = read_lane(FILE)
    try:
        with pytest.raises(Ros1Error, match=r"ROS master http://127\.0\.0\.1:\d+ does not answer"):
            adapter.publish(lane.LANE_TOPIC, lane.LANE_ARRAY, lane.lane_array([points]),
                            timeout_s=1.0)
    finally:
        adapter.close()


def test_a_python_without_rospy_is_named(tmp_path):
    adapter = Ros1Adapter(Ros1Settings(master_uri="http://127.0.0.1:1", node_name="/smdt_t",
                                       python=str(tmp_path / "no-python")))
    with pytest.raises(Ros1Error, match="cannot start the ROS 1 adapter"):
        adapter.publish(lane.LANE_TOPIC, lane.STRING, lane.string("x"))
