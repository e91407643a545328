"""Recording an RSU to a ROS 2 bag (MCAP, rosbags) that ros2 bag and Foxglove open as is.

Topics: /tf_static (map -> the LiDAR, from the RSU pose), the LiDAR frames as
sensor_msgs/PointCloud2 (when `record.points`), and the published object lists as
autoware_perception_msgs/TrackedObjects in the map frame. Log times are the write times; the
headers carry the sensing times. The RSU, site and pose go in the bag's custom metadata, so
`smdt rsu replay` needs no config.
"""

from __future__ import annotations

import json
import logging
import time
from collections import Counter
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.rosbag2 import StoragePlugin, Writer

from smdt.agents.rsu.bag.pointcloud2 import (
    POINT_CLOUD2,
    TF_MESSAGE,
    cloud_msg,
    lidar_frame_id,
    static_transform,
)
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.config import RsuConfig
from smdt.drivers.autoware.messages import TRACKED_OBJECTS, TRACKED_OBJECTS_TOPIC, tracked_objects
from smdt.drivers.autoware.types import typestore
from smdt.drivers.robosense import LidarFrame
from smdt.logs import EveryMinute
from smdt.messages import Object

log = logging.getLogger(__name__)

POINTS_TOPIC = "/sensing/lidar/pointcloud"
OBJECTS_TOPIC = TRACKED_OBJECTS_TOPIC
TF_STATIC_TOPIC = "/tf_static"
META_PREFIX = "smdt."
_ZERO = QosTime(0, 0)
LATCHED = Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL,
              _ZERO, _ZERO, QosLiveliness.AUTOMATIC, _ZERO, False)


def free_bag_path(path: Path, now: float) -> Path:
    """`path`, or beside it with the timezone.utc time appended when a bag is already there."""
    if not path.exists():
        return path
    suffix = datetime.fromtimestamp(now, timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    candidate = path.with_name(f"{path.name}-{suffix}")
    n = 1
    while candidate.exists():
        candidate = path.with_name(f"{path.name}-{suffix}-{n}")
        n += 1
    return candidate


def bag_metadata(site: str, rsu: RsuConfig) -> dict[str, str]:
    return {
        f"{META_PREFIX}site": site,
        f"{META_PREFIX}rsu": rsu.id,
        f"{META_PREFIX}pose": json.dumps(rsu.pose.model_dump()),
        f"{META_PREFIX}lidar_model": rsu.lidar.model,
        f"{META_PREFIX}range_m": str(rsu.range_m),
    }


class BagRecorder:
    """Writes one bag; a failed write is counted and logged once a minute, never raised."""

    def __init__(self, path: str | Path, *, site: str, rsu: RsuConfig, points: bool,
                 clock: Any = time.time) -> None:
        self._clock = clock
        self.path = free_bag_path(Path(path), clock())
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.counts: Counter[str] = Counter()
        self._limiter = EveryMinute()
        self._store = typestore()
        self._frame_id = lidar_frame_id(rsu.id)
        self._writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        for key, value in bag_metadata(site, rsu).items():
            self._writer.set_custom_data(key, value)
        self._writer.open()
        tf = self._writer.add_connection(TF_STATIC_TOPIC, TF_MESSAGE, typestore=self._store,
                                         offered_qos_profiles=[LATCHED])
        self._points = (self._writer.add_connection(POINTS_TOPIC, POINT_CLOUD2,
                                                    typestore=self._store)
                        if points else None)
        self._objects = self._writer.add_connection(OBJECTS_TOPIC, TRACKED_OBJECTS,
                                                    typestore=self._store)
        now = clock()
        pose = SensorPose(**rsu.pose.model_dump())
        self._write(tf, TF_MESSAGE, static_transform(pose, self._frame_id, now), now)
        log.info("recording to %s (points %s)", self.path, "on" if points else "off")

    def _write(self, connection: Any, msgtype: str, msg: Any, now: float) -> None:
        try:
            raw = self._store.serialize_cdr(msg, msgtype)
            self._writer.write(connection, int(now * 1e9), raw)
        except Exception as err:  # a full disk must not stop the RSU
            self.counts["record_errors"] += 1
            if self._limiter.allow("write"):
                log.warning("cannot write %s to %s (%d errors): %s", connection.topic,
                            self.path, self.counts["record_errors"], err)
            return
        self.counts[f"recorded_{msgtype.rsplit('/', 1)[-1]}"] += 1

    def write_points(self, frame: LidarFrame) -> None:
        if self._points is not None:
            self._write(self._points, POINT_CLOUD2, cloud_msg(frame, self._frame_id),
                        self._clock())

    def write_objects(self, objects: list[Object], sensed_at: float) -> None:
        self._write(self._objects, TRACKED_OBJECTS, tracked_objects(objects, sensed_at),
                    self._clock())

    def close(self) -> None:
        try:
            self._writer.close()
        except Exception:
            log.exception("closing the bag %s failed", self.path)
