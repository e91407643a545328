"""Replay of an RSU bag: its point clouds through the detector (or its object lists as they are)
as `Perceived` results in log-time order, paced like the recording or as fast as possible.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import msgspec
import yaml
from rosbags.rosbag2 import Reader

from smdt.agents.rsu.bag.pointcloud2 import POINT_CLOUD2, PointCloudError, frame_of_cloud
from smdt.agents.rsu.bag.record import META_PREFIX, OBJECTS_TOPIC, POINTS_TOPIC
from smdt.agents.rsu.detector.detector import Detector
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.perception.protocol import Perceived, detector_config, in_range, wire_objects
from smdt.config import RsuConfig
from smdt.drivers.autoware.convert import convert_objects, track_id_of
from smdt.drivers.autoware.errors import BridgeError
from smdt.drivers.autoware.messages import DETECTED_OBJECTS, TRACKED_OBJECTS
from smdt.drivers.autoware.types import deserialize
from smdt.errors import SmdtError
from smdt.messages import Object

log = logging.getLogger(__name__)

OBJECT_TYPES = (TRACKED_OBJECTS, DETECTED_OBJECTS)


class ReplayError(SmdtError, ValueError):
    """A bag that cannot be replayed; names the file and what is wrong."""

    def __init__(self, path: str | Path, reason: str) -> None:
        self.path = str(path)
        super().__init__(f"{path}: {reason}")


@dataclass(frozen=True)
class BagInfo:
    """What the recording says about itself (custom metadata), and its topics."""

    path: Path
    meta: dict[str, str]
    topics: dict[str, str]  # topic -> message type

    @property
    def site(self) -> str | None:
        return self.meta.get(f"{META_PREFIX}site")

    @property
    def rsu_id(self) -> str | None:
        return self.meta.get(f"{META_PREFIX}rsu")

    def rsu_config(self) -> RsuConfig:
        """The recorded RSU's pose, range and LiDAR model as a config."""
        try:
            return RsuConfig.model_validate({
                "id": self.meta[f"{META_PREFIX}rsu"],
                "pose": json.loads(self.meta[f"{META_PREFIX}pose"]),
                "range_m": self.meta.get(f"{META_PREFIX}range_m", 40.0),
                "lidar": {"model": self.meta.get(f"{META_PREFIX}lidar_model", "RS80")},
            })
        except (KeyError, ValueError, TypeError) as err:
            raise ReplayError(self.path, f"no usable RSU metadata ({err}); give --config "
                                         "and --id") from None


def bag_info(path: str | Path) -> BagInfo:
    path = Path(path)
    try:
        data = yaml.safe_load((path / "metadata.yaml").read_text(encoding="utf-8"))
        info = data["rosbag2_bagfile_information"]
        topics = {t["topic_metadata"]["name"]: t["topic_metadata"]["type"]
                  for t in info["topics_with_message_count"]}
    except (OSError, yaml.YAMLError, KeyError, TypeError) as err:
        raise ReplayError(path, f"not a ROS 2 bag directory ({err})") from None
    return BagInfo(path, dict(info.get("custom_data") or {}), topics)


def recorded_track_id(uuid: Any) -> int:
    """The track id an RSU recording put in a UUID (16-byte big-endian); another tracker's
    UUID gets the bridge's stable hash."""
    value = int.from_bytes(bytes(uuid), "big")
    return value if value < 2**63 else track_id_of(bytes(uuid))


@dataclass
class BagReplay:
    """Results of one bag: with a `detector` and recorded points, detections on them;
    otherwise the recorded object lists. Bad messages are counted in `counts` and skipped."""

    info: BagInfo
    rsu: RsuConfig
    use_points: bool = True
    counts: Counter[str] = field(default_factory=Counter)

    def __post_init__(self) -> None:
        has_points = self.info.topics.get(POINTS_TOPIC) == POINT_CLOUD2
        self.use_points = self.use_points and has_points
        if not self.use_points and self.info.topics.get(OBJECTS_TOPIC) not in OBJECT_TYPES:
            raise ReplayError(self.info.path, f"neither {POINTS_TOPIC} nor {OBJECTS_TOPIC}")
        self.detector = (Detector(SensorPose(**self.rsu.pose.model_dump()),
                                  detector_config(self.rsu)) if self.use_points else None)

    @property
    def source(self) -> str:
        return "points" if self.use_points else "objects"

    def results(self) -> Iterator[tuple[float, Perceived]]:
        """(log time in s, result) in log-time order."""
        topic = POINTS_TOPIC if self.use_points else OBJECTS_TOPIC
        try:
            with Reader(self.info.path) as reader:
                conns = [c for c in reader.connections if c.topic == topic]
                for conn, log_ns, raw in reader.messages(connections=conns):
                    result = self._result(conn.msgtype, bytes(raw), conn.topic)
                    if result is not None:
                        yield log_ns * 1e-9, result
        except (OSError, ValueError) as err:
            if isinstance(err, SmdtError):
                raise
            raise ReplayError(self.info.path, f"cannot read: {err}") from err

    def _result(self, msgtype: str, raw: bytes, topic: str) -> Perceived | None:
        try:
            msg = deserialize(raw, msgtype, topic)
            if self.detector is not None:
                frame = frame_of_cloud(msg)
                res = self.detector.process(frame)
                objects, _ = wire_objects(res.objects)
                objects, _ = in_range(objects, self.rsu)
                self.counts["frames"] += 1
                return Perceived(objects, frame.stamp, res.t_rsu)
            conv = convert_objects(msg, sensor_pose=self.rsu.pose)
        except (BridgeError, PointCloudError, ValueError) as err:
            self.counts["bad_messages"] += 1
            log.warning("skipping a message on %s: %s", topic, err)
            return None
        listed: list[Object] = conv.objects
        if msgtype == TRACKED_OBJECTS and len(msg.objects) == len(listed):
            ids = [recorded_track_id(o.object_id.uuid) for o in msg.objects]
            listed = [msgspec.structs.replace(o, track_id=i) for o, i in zip(listed, ids,
                                                                              strict=True)]
        self.counts["object_lists"] += 1
        return Perceived(listed, conv.stamp, 0.0)


def play(results: Iterator[tuple[float, Perceived]], send: Callable[[Perceived], None], *,
         speed: float | None, stop: threading.Event,
         clock: Callable[[], float] = time.monotonic) -> int:
    """Hand each result to `send` at its log time divided by `speed` (None or 0: at once).
    Returns how many were sent before the end or `stop`."""
    sent = 0
    start: tuple[float, float] | None = None
    for log_t, result in results:
        if stop.is_set():
            break
        if speed:
            if start is None:
                start = (clock(), log_t)
            delay = start[0] + (log_t - start[1]) / speed - clock()
            if delay > 0 and stop.wait(delay):
                break
        send(result)
        sent += 1
    return sent
