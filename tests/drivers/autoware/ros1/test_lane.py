"""The kept autoware_msgs (ROS 1, 1.14.0) definitions and the LaneArray built from a file."""

from __future__ import annotations

import math

import pytest

from smdt.drivers.autoware.ros1 import lane
from smdt.drivers.autoware.waypoint_loader import read_lane
from smdt.waypoints import HEADER

FILE = HEADER + "\n" + "\n".join(
    f"{i}.5,-3.25,{i * 0.1:.1f},{0.1 * i:.2f},18,0,{(1, 2, 3, 0)[i % 4]},0,{i % 2},0"
    for i in range(6)) + "\n"


@pytest.mark.parametrize(("msgtype", "md5"), sorted(lane.MD5.items()))
def test_md5sums_from_the_kept_files_are_the_real_packages(msgtype, md5):
    # pinned from Autoware-AI/messages ros-1.14.0's files; genmsg gives the same (see the
    # rospy listener's hello in test_client.py)
    assert lane.definition(msgtype)[1] == md5


def test_the_kept_files_are_ros_1_14_0s_waypoint_state():
    text = lane.msg_text("WaypointState")
    assert "uint8 stop_state" in text
    assert "uint8 STR_LEFT=1" in text
    assert "uint8 STR_RIGHT=2" in text
    assert "stopline_state" not in text  # the older releases' field


def test_the_lane_array_carries_the_file_as_the_loader_fills_it():
    _, points = read_lane(FILE)
    ts = lane.typestore()
    msg = ts.deserialize_ros1(lane.lane_array([points]), lane.LANE_ARRAY)
    (only,) = msg.lanes
    assert only.header.frame_id == "/map"
    assert only.header.stamp.sec == 0
    assert len(only.waypoints) == 6
    w = only.waypoints[3]
    assert (w.pose.pose.position.x, w.pose.pose.position.y) == (3.5, -3.25)
    assert w.pose.pose.position.z == pytest.approx(0.3)
    assert 2 * math.atan2(w.pose.pose.orientation.z, w.pose.pose.orientation.w) == \
        pytest.approx(0.3)
    assert w.twist.twist.linear.x == pytest.approx(5.0)  # 18 km/h
    assert [x.wpstate.steering_state for x in only.waypoints] == [1, 2, 3, 0, 1, 2]
    assert [x.wpstate.stop_state for x in only.waypoints] == [0, 1, 0, 1, 0, 1]
    assert w.gid == 0  # the loader leaves ids to waypoint_replanner
