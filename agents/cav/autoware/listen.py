"""What the CAV daemon reads from Autoware: pose (kinematic state, else NDT), velocity, objects.

Through the Autoware bridge of `drivers/` (rclpy, or zenoh with rosbags CDR). The newest of
each is kept; perception messages become ObjectLists and are handed to `on_objects` (the
daemon's queue). T_local of a pose is its age when read: receive time minus the header stamp,
which covers NDT matching of the scan it was computed from.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import SENSOR_QOS, AutowareBridge, Handle
from smdt.drivers.autoware.convert import (
    convert_objects,
    pose_from_ndt,
    pose_from_odometry,
    velocity_from_report,
)
from smdt.drivers.autoware.errors import BridgeError
from smdt.messages import Object

log = logging.getLogger(__name__)
FRESH_S = 0.5  # older than this, a pose or speed is stale


@dataclass(frozen=True)
class PoseSample:
    x: float
    y: float
    z: float
    yaw: float
    stamp: float  # header stamp (s since epoch)
    received: float  # wall clock
    speed: float | None  # from the odometry twist, when it has one
    source: str  # kinematic_state | ndt


class AutowareInputs:
    """Subscriptions on the bridge; `pose()`, `speed()` give the newest values."""

    def __init__(self, bridge: AutowareBridge, on_objects: Callable[[list[Object], float], None],
                 *, objects_topic: str = msgs.TRACKED_OBJECTS_TOPIC,
                 clock: Callable[[], float] = time.time) -> None:
        self.bridge = bridge
        self.on_objects = on_objects
        self.clock = clock
        self.dropped_objects = 0
        self._lock = threading.Lock()
        self._odom: PoseSample | None = None
        self._ndt: PoseSample | None = None
        self._velocity: tuple[float, float] | None = None  # (speed, received)
        kind = msgs.TRACKED_OBJECTS if "tracking" in objects_topic else msgs.DETECTED_OBJECTS
        self._handles: list[Handle] = [
            bridge.subscribe(msgs.KINEMATIC_STATE_TOPIC, msgs.ODOMETRY, self._on_odom,
                             qos=SENSOR_QOS),
            bridge.subscribe(msgs.NDT_POSE_TOPIC, msgs.POSE_WITH_COVARIANCE_STAMPED,
                             self._on_ndt, qos=SENSOR_QOS),
            bridge.subscribe(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT, self._on_velocity,
                             qos=SENSOR_QOS),
            bridge.subscribe(objects_topic, kind, self._on_perception, qos=SENSOR_QOS),
        ]

    def _sample(self, msg: Any, convert: Callable[..., Any], source: str) -> PoseSample | None:
        try:
            p = convert(msg)
        except BridgeError as err:
            self.bridge.report(err)
            return None
        return PoseSample(p.x, p.y, p.z, p.yaw, p.stamp, self.clock(), p.speed, source)

    def _on_odom(self, msg: Any, _stamp: float) -> None:
        sample = self._sample(msg, pose_from_odometry, "kinematic_state")
        if sample is not None:
            with self._lock:
                self._odom = sample

    def _on_ndt(self, msg: Any, _stamp: float) -> None:
        sample = self._sample(msg, pose_from_ndt, "ndt")
        if sample is not None:
            with self._lock:
                self._ndt = sample

    def _on_velocity(self, msg: Any, _stamp: float) -> None:
        v = velocity_from_report(msg)
        with self._lock:
            self._velocity = (v.speed, self.clock())

    def _on_perception(self, msg: Any, _stamp: float) -> None:
        try:
            converted = convert_objects(msg)
        except BridgeError as err:
            self.bridge.report(err)
            return
        self.dropped_objects += sum(converted.dropped.values())
        self.on_objects(converted.objects, converted.stamp)

    def pose(self) -> PoseSample | None:
        """The kinematic state when fresh, else the NDT pose when fresh, else the newest."""
        now = self.clock()
        with self._lock:
            found = [p for p in (self._odom, self._ndt) if p is not None]
        fresh = [p for p in found if now - p.received <= FRESH_S]
        pick = fresh or found
        return pick[0] if pick else None

    def speed(self) -> float | None:
        """The velocity report's speed when fresh, else the odometry twist's."""
        now = self.clock()
        with self._lock:
            vel, odom = self._velocity, self._odom
        if vel is not None and now - vel[1] <= FRESH_S:
            return vel[0]
        if odom is not None and odom.speed is not None and now - odom.received <= FRESH_S:
            return odom.speed
        return None

    def close(self) -> None:
        for handle in self._handles:
            handle.close()
