"""The CAV's ROS 1 adapter: a small process, run with the system Python that has rospy, that
publishes what the CAV daemon hands it on Autoware.AI's ROS 1 graph.

Why a separate process: Autoware.AI is ROS 1, and rospy is not on PyPI — it comes with the
distribution's ROS packages for that distribution's own Python (Debian's python3-rospy for
/usr/bin/python3; ROS Noetic's for Ubuntu 20.04). The daemon runs in its own venv, which cannot
import it; rather than re-implementing ROS 1's master API and TCPROS, the daemon starts this
file with that Python (`autoware.ros1.python`). It imports only the standard library, rospy,
rosgraph, genmsg and genpy (never smdt), so it runs wherever rospy does.

Protocol, one JSON object per line: the first line on stdout is {"ok": true, "node": ...} once
the node is up, or {"ok": false, "error"} when the master does not answer (then it exits).
Then each request on stdin gets one answer line:
  {"op": "publish", "topic", "type" ("pkg/Name"), "md5", "definition", "data" (base64 of the
   ROS 1 serialized message), "latch", "timeout_s"}
  -> {"ok": true, "subscribers": [...]}: published once the master lists this node as the
     topic's publisher; or {"ok": false, "error": "..."} and nothing was published
The message class is generated from the given definition (genpy.dynamic, as rosbag does) and
must have the given md5sum; the bytes must deserialize into it. rospy's own output goes to
stderr: stdout carries only the protocol. The process ends when stdin closes or when ROS asks
the node to shut down.
"""

from __future__ import annotations

import argparse
import base64
import json
import os
import sys
import time
from typing import Any

import genmsg
import genpy
import genpy.dynamic
import rosgraph
import rospy


class Adapter:
    """Publishers by topic, message classes by (type, md5)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.publishers: dict[str, Any] = {}
        self.classes: dict[tuple[str, str], Any] = {}

    def message_class(self, msgtype: str, md5: str, definition: str) -> Any:
        key = (msgtype, md5)
        if key not in self.classes:
            try:
                cls = genpy.dynamic.generate_dynamic(msgtype, definition)[msgtype]
            except (genmsg.InvalidMsgSpec, genmsg.MsgGenerationException, KeyError) as err:
                raise ValueError(f"{msgtype}: unusable definition: {err}") from err
            if cls._md5sum != md5:
                raise ValueError(f"{msgtype}: the definition's md5sum is {cls._md5sum}, "
                                 f"the daemon says {md5}")
            self.classes[key] = cls
        return self.classes[key]

    def publish(self, req: dict[str, Any]) -> dict[str, Any]:
        topic, msgtype = str(req["topic"]), str(req["type"])
        cls = self.message_class(msgtype, str(req["md5"]), str(req["definition"]))
        msg = cls()
        try:
            msg.deserialize(base64.b64decode(req["data"]))
        except (genpy.DeserializationError, ValueError) as err:
            raise ValueError(f"{msgtype}: the bytes do not deserialize: {err}") from err
        pub = self.publishers.get(topic)
        if pub is None or pub.data_class is not cls:
            if pub is not None:
                pub.unregister()
            pub = rospy.Publisher(topic, cls, latch=bool(req.get("latch", True)), queue_size=1)
            self.publishers[topic] = pub
        # the master must know the publisher first: a lane sent while the graph cannot see it
        # would reach the connected nodes while the daemon reports a failed delivery
        subscribers = self.registered(topic, float(req["timeout_s"]))
        pub.publish(msg)
        return {"ok": True, "subscribers": subscribers}

    def registered(self, topic: str, timeout_s: float) -> list[str]:
        """The topic's subscribers once the master lists this node as its publisher."""
        master = rosgraph.Master(self.name)
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                pubs, subs, _ = master.getSystemState()
            except (OSError, rosgraph.MasterException) as err:
                raise ValueError(f"ROS master {rosgraph.get_master_uri()}: {err}") from err
            if self.name in dict(pubs).get(topic, []):
                return list(dict(subs).get(topic, []))
            if time.monotonic() > deadline:
                raise ValueError(f"the master does not list {self.name} as publisher of "
                                 f"{topic} after {timeout_s} s")
            time.sleep(0.05)  # polling the master's registration; no event to wait on


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--name", required=True, help="ROS node name, e.g. /smdt_cav_1")
    args = parser.parse_args()
    out = os.fdopen(os.dup(sys.stdout.fileno()), "w", buffering=1)
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())  # rospy's prints must not mix in
    if not rosgraph.Master(args.name).is_online():  # init_node would wait for it forever
        out.write(json.dumps({"ok": False, "error": "ROS master "
                              f"{rosgraph.get_master_uri()} does not answer"}) + "\n")
        return 1
    rospy.init_node(args.name.lstrip("/"), disable_signals=True)
    # asked to shut down (rosnode kill, another node with this name): leave, so the daemon
    # sees it and starts a new adapter, as roslaunch would respawn a node
    rospy.on_shutdown(lambda: os._exit(0))
    adapter = Adapter(rospy.get_name())
    out.write(json.dumps({"ok": True, "node": adapter.name,
                          "master": rosgraph.get_master_uri()}) + "\n")
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            req = json.loads(line)
            if req.get("op") != "publish":
                raise ValueError(f"unknown op {req.get('op')!r}")
            answer = adapter.publish(req)
        except (ValueError, KeyError, TypeError) as err:
            answer = {"ok": False, "error": str(err)}
        out.write(json.dumps(answer) + "\n")
    rospy.signal_shutdown("stdin closed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
