"""A rospy subscriber of autoware_msgs/LaneArray (or std_msgs/String) for the tests, run with
the system Python.

Its message class is built the ROS 1 way, independently of the daemon's rosbags code: genpy
from the repository's autoware_msgs .msg files and the installed geometry_msgs/std_msgs
definitions, so genmsg computes the md5sum rospy checks at connection. It prints one JSON line
first ({"ready", "md5"}), then one per message received: the lanes' waypoints as plain values.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import threading
from pathlib import Path

import genpy.dynamic
import rospy
from geometry_msgs.msg import PoseStamped, TwistStamped
from std_msgs.msg import String

SEP = "=" * 80 + "\n"
NAMES = ("Lane", "Waypoint", "WaypointState", "DTLane")


def lane_array_class(msg_dir: Path) -> type:
    parts = [(msg_dir / "LaneArray.msg").read_text()]
    parts += [f"MSG: autoware_msgs/{n}\n" + (msg_dir / f"{n}.msg").read_text() for n in NAMES]
    for cls in (PoseStamped, TwistStamped):
        first, *rest = cls._full_text.split(SEP)
        parts += [f"MSG: {cls._type}\n" + first, *rest]
    text = ("\n" + SEP).join(p.rstrip("\n") for p in parts)
    name = "autoware_msgs/LaneArray"
    return genpy.dynamic.generate_dynamic(name, text)[name]


def plain(msg) -> dict:
    if isinstance(msg, String):
        return {"data": msg.data}
    return {"id": msg.id, "lanes": [{
        "frame_id": lane.header.frame_id,
        "waypoints": [{
            "x": w.pose.pose.position.x, "y": w.pose.pose.position.y,
            "z": w.pose.pose.position.z,
            "yaw": 2 * math.atan2(w.pose.pose.orientation.z, w.pose.pose.orientation.w),
            "velocity_mps": w.twist.twist.linear.x, "change_flag": w.change_flag,
            "steering_state": w.wpstate.steering_state, "stop_state": w.wpstate.stop_state,
            "gid": w.gid} for w in lane.waypoints]} for lane in msg.lanes]}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--msg-dir", required=True)
    ap.add_argument("--topic", default="/based/lane_waypoints_raw")
    ap.add_argument("--string", action="store_true", help="std_msgs/String, not LaneArray")
    args = ap.parse_args()
    out = os.fdopen(os.dup(sys.stdout.fileno()), "w", buffering=1)
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())
    cls = String if args.string else lane_array_class(Path(args.msg_dir))
    lock = threading.Lock()

    def on_msg(msg) -> None:
        with lock:
            out.write(json.dumps(plain(msg)) + "\n")

    rospy.init_node("smdt_test_listener", anonymous=True, disable_signals=True)
    rospy.Subscriber(args.topic, cls, on_msg)
    out.write(json.dumps({"ready": rospy.get_name(), "md5": cls._md5sum}) + "\n")
    sys.stdin.read()  # until the test closes stdin
    rospy.signal_shutdown("done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
