"""Autoware perception: Autoware's TrackedObjects/DetectedObjects via the bridge, converted with
the RSU's pose into map-frame wire objects.

The topic says the type: a `.../detection/...` topic carries DetectedObjects, any other
TrackedObjects. Without `autoware.connect` the bridge shares the daemon's zenoh session.
"""

from __future__ import annotations

import logging
import re
import threading
import time
from collections import Counter
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from smdt.agents.rsu.gating import LatestSlot, RateGate
from smdt.agents.rsu.perception.protocol import Perceived, in_range
from smdt.config import RsuConfig
from smdt.drivers.autoware.bridge import SENSOR_QOS, Handle, open_bridge
from smdt.drivers.autoware.convert import convert_objects
from smdt.drivers.autoware.messages import DETECTED_OBJECTS, TRACKED_OBJECTS
from smdt.frames import DeviceFrame, objects_to_net
from smdt.logs import EveryMinute
from smdt.messages import LidarStatus

if TYPE_CHECKING:
    import zenoh

log = logging.getLogger(__name__)

MAX_LAG_S = 10.0  # a header stamp further back (or ahead) is another clock: not a latency
# The bridge's and this stage's counters, reported from the start (zero until they happen).
COUNTERS = ("received", "malformed", "bad_attachment", "callback_errors",
            "messages_skipped_rate", "messages_skipped_busy", "processed", "convert_errors",
            "objects_invalid", "objects_out_of_range")


def object_type(topic: str) -> str:
    return DETECTED_OBJECTS if "/detection/" in f"/{topic.strip('/')}/" else TRACKED_OBJECTS


def node_name(rsu_id: str) -> str:
    """A ROS 2 node name for the RSU (letters, digits and underscores)."""
    return "smdt_rsu_" + re.sub(r"[^A-Za-z0-9_]", "_", rsu_id)


class AutowarePerception:
    """Autoware's object lists -> objects within `range_m`, at most `rate_hz` a second.

    T_RSU is Autoware's latency as seen here (now - header stamp) when that stamp is on
    this clock, else the conversion time.
    """

    kind = "autoware"

    def __init__(self, rsu: RsuConfig, session: zenoh.Session | None,
                 clock: Callable[[], float] = time.time, *,
                 frame: DeviceFrame | None = None) -> None:
        self.rsu = rsu
        self.frame = frame or DeviceFrame.identity()  # Autoware's map frame in the net's
        self.topic = rsu.perception.topic
        self.msgtype = object_type(self.topic)
        cfg = rsu.perception.autoware
        self.bridge = open_bridge(cfg, session=None if cfg.connect else session,
                                  node_name=node_name(rsu.id))
        self._clock = clock
        self._gate = RateGate(rsu.rate_hz)
        self._slot: LatestSlot[Any] = LatestSlot()
        self._lock = threading.Lock()
        self._counts: Counter[str] = Counter()
        self._limiter = EveryMinute()
        self._sub: Handle | None = None

    def _count(self, key: str, n: int = 1) -> None:
        with self._lock:
            self._counts[key] += n

    def _on_message(self, msg: Any, _stamp: float) -> None:
        """On the bridge's thread: admit at most rate_hz lists; keep only the newest."""
        if not self._gate.admit(time.monotonic()):
            self._count("messages_skipped_rate")
        elif self._slot.put(msg):
            self._count("messages_skipped_busy")

    def start(self) -> None:
        self._sub = self.bridge.subscribe(self.topic, self.msgtype, self._on_message,
                                          qos=SENSOR_QOS)
        log.info("Autoware perception: %s (%s) over %s", self.topic, self.msgtype,
                 self.bridge.mapping)

    def ready(self) -> bool:
        return self._sub is not None

    def temperature_c(self) -> float | None:
        return None  # Autoware's objects say nothing of the sensor

    def lidar_status(self) -> LidarStatus | None:
        return None

    def failure(self) -> str | None:
        return None

    def next(self, timeout: float) -> Perceived | None:
        msg = self._slot.take(timeout)
        if msg is None:
            return None
        t0 = time.perf_counter()
        try:
            conv = convert_objects(msg, sensor_pose=self.rsu.pose)
        except Exception as err:  # e.g. a frame the pose cannot bring to the map
            self._count("convert_errors")
            if self._limiter.allow("convert"):
                log.warning("cannot convert Autoware objects on %s: %s", self.topic, err)
            return None
        objects, far = in_range(objects_to_net(self.frame, conv.objects), self.rsu)
        now = self._clock()
        lag = now - conv.stamp
        t_rsu = lag if 0.0 <= lag <= MAX_LAG_S else time.perf_counter() - t0
        with self._lock:
            self._counts["processed"] += 1
            self._counts["objects_out_of_range"] += far
            self._counts["objects_invalid"] += sum(conv.dropped.values())
        sensed_at = conv.stamp if conv.stamp > 0 else now
        return Perceived(objects, sensed_at, t_rsu)

    def ports(self) -> dict[str, int]:
        return {}  # Autoware's output comes over the zenoh session: nothing bound here

    def counters(self) -> dict[str, int]:
        """The bridge's counters (received, malformed, bad_attachment, ...) and this stage's."""
        out = dict.fromkeys(COUNTERS, 0)
        out.update(self.bridge.counters())
        with self._lock:
            out.update(self._counts)
        return out

    def close(self) -> None:
        self.bridge.close()
