"""The autoware_msgs/LaneArray that Autoware.AI's waypoint_loader publishes for a waypoint file.

Definitions: the .msg files beside this module, verbatim from Autoware-AI/messages tag
ros-1.14.0 (commit bf9d6e7c), `autoware_msgs/msg/{LaneArray,Lane,Waypoint,WaypointState,
DTLane}.msg`. Releases differ (facts/autoware.md), so the ROS 1 md5sums are pinned in `MD5`:
rosbags computes them from these files, genmsg (ROS 1's own) computes the same from the real
package's files, and a rospy peer refuses a connection whose md5sum is not its own.

The message is filled as waypoint_loader_core.cpp fills it (createLaneArray/createLaneWaypoint
and parseWaypointForVer3): one Lane per file, header frame_id "/map" and stamp 0; per point the
pose (orientation from yaw as tf::createQuaternionMsgFromYaw), twist.linear.x in m/s,
change_flag and the wpstate bytes; everything the loader leaves alone (gid, lid, dtlane, ids,
costs) stays 0 — waypoint_replanner and lane_rule fill those downstream.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache
from pathlib import Path
from typing import Any, Final

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from smdt.drivers.autoware.waypoint_loader import LoadedWaypoint

LANE_TOPIC: Final = "/based/lane_waypoints_raw"
LANE_ARRAY: Final = "autoware_msgs/msg/LaneArray"
STRING: Final = "std_msgs/msg/String"
NAMES: Final = ("LaneArray", "Lane", "Waypoint", "WaypointState", "DTLane")
MD5: Final[dict[str, str]] = {
    "autoware_msgs/msg/LaneArray": "23abb100bdfa4ee58530bb628c974c2a",
    "autoware_msgs/msg/Lane": "40bde126fe5f348ef74699a32398ac74",
    "autoware_msgs/msg/Waypoint": "f980f8144ba8190e8db52ab486d506e2",
    "autoware_msgs/msg/WaypointState": "623a0ffbb0a052490adc981c2a3e8edd",
    "autoware_msgs/msg/DTLane": "1e60021b42021278e47be71f881d31aa",
}
FRAME_ID: Final = "/map"
MSG_DIR: Final = Path(__file__).resolve().parent


def msg_text(name: str) -> str:
    """The kept .msg file of autoware_msgs/`name`."""
    return (MSG_DIR / f"{name}.msg").read_text(encoding="utf-8")


@cache
def typestore() -> Typestore:
    """ROS 1 (Noetic) types plus the kept autoware_msgs definitions."""
    ts = get_typestore(Stores.ROS1_NOETIC)
    types: dict[str, Any] = {}
    for name in NAMES:
        types.update(get_types_from_msg(msg_text(name), f"autoware_msgs/msg/{name}"))
    ts.register(types)
    return ts


def ros1_name(msgtype: str) -> str:
    """'autoware_msgs/msg/LaneArray' -> 'autoware_msgs/LaneArray' (ROS 1 spelling)."""
    return msgtype.replace("/msg/", "/")


def definition(msgtype: str) -> tuple[str, str]:
    """(full message definition as a ROS 1 connection header carries it, md5sum)."""
    text, md5 = typestore().generate_msgdef(msgtype, ros_version=1)
    return text, md5


def _header(ts: Typestore, frame_id: str = "") -> Any:
    time_t = ts.types["builtin_interfaces/msg/Time"]
    return ts.types["std_msgs/msg/Header"](seq=0, stamp=time_t(sec=0, nanosec=0),
                                           frame_id=frame_id)


def _waypoint(ts: Typestore, p: LoadedWaypoint) -> Any:
    t = ts.types
    vec = t["geometry_msgs/msg/Vector3"]
    pose = t["geometry_msgs/msg/Pose"](
        position=t["geometry_msgs/msg/Point"](x=p.x, y=p.y, z=p.z),
        orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=math.sin(p.yaw / 2),
                                                      w=math.cos(p.yaw / 2)))
    twist = t["geometry_msgs/msg/Twist"](linear=vec(x=p.velocity_mps, y=0.0, z=0.0),
                                         angular=vec(x=0.0, y=0.0, z=0.0))
    dtlane = t["autoware_msgs/msg/DTLane"](dist=0.0, dir=0.0, apara=0.0, r=0.0, slope=0.0,
                                           cant=0.0, lw=0.0, rw=0.0)
    state = t["autoware_msgs/msg/WaypointState"](
        aid=0, lanechange_state=0, steering_state=p.steering_state, accel_state=p.accel_state,
        stop_state=p.stop_state, event_state=p.event_state)
    return t["autoware_msgs/msg/Waypoint"](
        gid=0, lid=0, pose=t["geometry_msgs/msg/PoseStamped"](header=_header(ts), pose=pose),
        twist=t["geometry_msgs/msg/TwistStamped"](header=_header(ts), twist=twist),
        dtlane=dtlane, change_flag=p.change_flag, wpstate=state, lane_id=0, left_lane_id=0,
        right_lane_id=0, stop_line_id=0, cost=0.0, time_cost=0.0, direction=0)


def lane_array(lanes: Sequence[Sequence[LoadedWaypoint]]) -> bytes:
    """ROS 1 serialized LaneArray with one Lane per file's waypoints."""
    ts = typestore()
    lane_t = ts.types["autoware_msgs/msg/Lane"]
    msg = ts.types[LANE_ARRAY](id=0, lanes=[
        lane_t(header=_header(ts, FRAME_ID), increment=0, lane_id=0,
               waypoints=[_waypoint(ts, p) for p in points], lane_index=0, cost=0.0,
               closest_object_distance=0.0, closest_object_velocity=0.0, is_blocked=False)
        for points in lanes])
    return bytes(ts.serialize_ros1(msg, LANE_ARRAY))


def string(text: str) -> bytes:
    """ROS 1 serialized std_msgs/String."""
    ts = typestore()
    return bytes(ts.serialize_ros1(ts.types[STRING](data=text), STRING))
