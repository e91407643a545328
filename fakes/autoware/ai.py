"""Fake Autoware.AI waypoint_loader: loads waypoint files when asked over zenoh, reports the lane.

Reads a file exactly as the real node does (drivers.autoware.waypoint_loader.read_lane, the
steps of waypoint_loader_core.cpp: ver1/ver2/ver3 told by the first line, every line with the
format's field count, blank lines refused, std::stod/stoi semantics). It answers the load
query of drivers.autoware.waypoint_loader once loaded, or with an error reply naming what the
real node would have done instead (refused the file and published an empty lane, or crashed);
modes put on that module's mode key are recorded.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import zenoh

from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import SENSOR_QOS, AutowareBridge
from smdt.drivers.autoware.waypoint_loader import (
    LOAD_KEY,
    MODE_KEY,
    LoadedWaypoint,
    LoaderRefusedError,
    LoadReport,
    decode_mode,
    prefixed,
    read_lane,
)
from smdt.messages import Object


@dataclass(frozen=True)
class Lane:
    """What the loader published: the file, its format and the points (as dicts)."""

    path: str
    format: str
    points: list[LoadedWaypoint]
    loaded_at: float


class FakeWaypointLoader:
    """Serves the load query on a zenoh session; `lanes` and `modes` record what happened."""

    def __init__(self, session: zenoh.Session, namespace: str = "", *,
                 load_delay_s: float = 0.0) -> None:
        self.session = session
        self.load_delay_s = load_delay_s
        self.lanes: list[Lane] = []
        self.modes: list[dict[str, str]] = []
        self.changed = threading.Condition()
        self._queryable = session.declare_queryable(prefixed(namespace, LOAD_KEY), self._on_load)
        self._sub = session.declare_subscriber(prefixed(namespace, MODE_KEY), self._on_mode)

    def _on_load(self, query: zenoh.Query) -> None:
        path = query.payload.to_bytes().decode() if query.payload else ""
        try:
            fmt, points = read_lane(Path(path).read_bytes().decode("utf-8", errors="replace"))
        except (OSError, LoaderRefusedError) as err:  # unreadable: the real node refuses it too
            query.reply_err(f"cannot load {path!r}: {err}".encode())
            return
        if self.load_delay_s:
            time.sleep(self.load_delay_s)
        lane = Lane(path=path, format=fmt, points=points, loaded_at=time.time())
        with self.changed:
            self.lanes.append(lane)
            self.changed.notify_all()
        query.reply(query.key_expr, LoadReport(path=path, points=len(points), format=fmt).encode())

    def _on_mode(self, sample: zenoh.Sample) -> None:
        with self.changed:
            self.modes.append(decode_mode(sample.payload.to_bytes()))
            self.changed.notify_all()

    def wait(self, pred: Callable[[FakeWaypointLoader], bool], timeout: float) -> bool:
        """Block until `pred(self)` holds."""
        with self.changed:
            return self.changed.wait_for(lambda: pred(self), timeout)

    def close(self) -> None:
        self._queryable.undeclare()
        self._sub.undeclare()


class FakeAutowareAi:
    """A fake Autoware.AI vehicle stack: the waypoint loader plus the pose and velocity it
    publishes (on the ROS names the CAV daemon reads through its bridge)."""

    def __init__(self, bridge: AutowareBridge, session: zenoh.Session, namespace: str = "", *,
                 load_delay_s: float = 0.0) -> None:
        self.bridge = bridge
        self.loader = FakeWaypointLoader(session, namespace, load_delay_s=load_delay_s)

    def lane_xy(self) -> np.ndarray | None:
        """The path waypoint_loader published last, (N, 2)."""
        lanes = self.loader.lanes
        if not lanes:
            return None
        return np.array([(p.x, p.y) for p in lanes[-1].points])

    def publish_vehicle(self, pose: msgs.MapPose, speed: float, stamp: float | None = None) -> None:
        now = time.time() if stamp is None else stamp
        self.bridge.publish(msgs.NDT_POSE_TOPIC, msgs.POSE_WITH_COVARIANCE_STAMPED,
                            msgs.pose_with_covariance_stamped(pose, now), qos=SENSOR_QOS)
        self.bridge.publish(msgs.KINEMATIC_STATE_TOPIC, msgs.ODOMETRY,
                            msgs.odometry(pose, speed, now), qos=SENSOR_QOS)
        self.bridge.publish(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT,
                            msgs.velocity_report(speed, now), qos=SENSOR_QOS)

    def publish_objects(self, objects: list[Object], stamp: float | None = None) -> None:
        """Onboard perception output (TrackedObjects in the map frame)."""
        now = time.time() if stamp is None else stamp
        self.bridge.publish(msgs.TRACKED_OBJECTS_TOPIC, msgs.TRACKED_OBJECTS,
                            msgs.tracked_objects(objects, now), qos=SENSOR_QOS)

    def close(self) -> None:
        self.loader.close()
