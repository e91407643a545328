"""Built-in perception: the RoboSense source the config names -> detector and tracker.

Frames arrive on the source's thread; a rate gate and a one-frame slot stand between it and
the main loop, so a slow frame makes the next ones skip (counted), never queue.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import Counter
from collections.abc import Callable
from typing import Any

from smdt.agents.rsu.detector.detector import Detector
from smdt.agents.rsu.detector.frame import PointFrameError
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.gating import LatestSlot, RateGate
from smdt.agents.rsu.perception.protocol import Perceived, detector_config, in_range, wire_objects
from smdt.config import LidarConfig, RsuConfig
from smdt.drivers.robosense import LidarFrame, load_angle_csv, model_by_name, open_source
from smdt.logs import EveryMinute
from smdt.messages import LidarStatus

log = logging.getLogger(__name__)

# This stage's counters, reported from the start (zero until something happens).
COUNTERS = ("frames_partial", "frames_skipped_rate", "frames_skipped_busy", "processed",
            "detector_errors", "objects_invalid", "objects_max_objects", "objects_out_of_range")


def source_settings(lidar: LidarConfig) -> tuple[str, dict[str, Any]]:
    """`open_source` name and options for the `lidar:` section of an RSU.

    A capture (`source: pcap`) is replayed at the sensor's own pace, once. With `sensor_host`,
    only that sender's packets are taken (on the wire and in a capture).
    """
    options: dict[str, Any] = {
        "sensor_host": lidar.sensor_host,
        "msop_port": lidar.msop_port,
        "difop_port": lidar.difop_port,
        "min_range": lidar.min_range_m,
        "max_range": lidar.max_range_m,
        "split_deg": lidar.split_angle_deg,
        "calendar_tz": lidar.calendar_tz,
    }
    if lidar.angles_csv is not None:
        options["calibration"] = load_angle_csv(lidar.angles_csv, model_by_name(lidar.model))
    if lidar.source == "udp":
        options["host"] = lidar.host
    else:
        options.update(path=lidar.pcap, realtime=True)
    return lidar.source, options


class LidarPerception:
    """LiDAR frames -> `Detector` with the RSU's pose -> objects within `range_m`."""

    kind = "builtin"

    def __init__(
        self,
        rsu: RsuConfig,
        *,
        source_kind: str | None = None,
        source_options: dict[str, Any] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        """`source_kind`/`source_options` replace the config's source (tests, simulations)."""
        self.rsu = rsu
        self.detector = Detector(SensorPose(**rsu.pose.model_dump()), detector_config(rsu))
        self._gate = RateGate(rsu.rate_hz)
        self._slot: LatestSlot[LidarFrame] = LatestSlot()
        self._clock = clock
        self._lock = threading.Lock()
        self._counts: Counter[str] = Counter(dict.fromkeys(COUNTERS, 0))
        self._limiter = EveryMinute()
        kind, options = source_settings(rsu.lidar)
        if kind == "udp" and rsu.lidar.sensor_host is None and source_kind is None:
            log.warning("rsu %s: LiDAR packets are taken from any sender; set "
                        "rsus[].lidar.sensor_host to the unit's address", rsu.id)
        if source_kind is not None:
            kind, options = source_kind, dict(source_options or {})
        self.source = open_source(kind, rsu.lidar.model, on_frame=self._on_frame, **options)

    def _count(self, key: str, n: int = 1) -> None:
        with self._lock:
            self._counts[key] += n

    def _on_frame(self, frame: LidarFrame) -> None:
        """On the source's thread: admit at most rate_hz frames; keep only the newest."""
        if not frame.complete:  # the first turn of a stream, or a capture's last
            self._count("frames_partial")
        elif not self._gate.admit(self._clock()):
            self._count("frames_skipped_rate")
        elif self._slot.put(frame):
            self._count("frames_skipped_busy")

    def start(self) -> None:
        self.source.start()

    def ports(self) -> dict[str, int]:
        """MSOP/DIFOP ports of a UDP source as bound (a capture or fake source binds none)."""
        out = {}
        for name in ("msop", "difop"):
            address = getattr(self.source, f"{name}_address", None)
            if address is not None:
                out[name] = int(address[1])
        return out

    def ready(self) -> bool:
        """Receiving: calibrated (DIFOP seen, or an angle CSV) and packets coming in."""
        return self.source.stream.calibrated and self.source.counters["packets"] > 0

    def temperature_c(self) -> float | None:
        return self.source.temperature_c

    def lidar_status(self) -> LidarStatus | None:
        diag = self.source.diagnosis
        if diag is None:
            return None
        return LidarStatus(bottom_board_c=diag.bottom_board_c, top_board_c=diag.top_board_c,
                           motor_rpm=diag.motor_rpm, pps_lock=diag.pps_lock,
                           gprmc_lock=diag.gprmc_lock, utc_lock=diag.utc_lock,
                           compensation_ok=diag.compensation_ok)

    def failure(self) -> str | None:
        if not self.source.finished.is_set():
            return None
        if self.source.error is not None:
            return f"LiDAR source failed: {self.source.error}"
        return "LiDAR source ended (end of capture)"

    def next(self, timeout: float) -> Perceived | None:
        frame = self._slot.take(timeout)
        if frame is None:
            return None
        try:
            result = self.detector.process(frame)
        except Exception as err:  # a detector bug or a bad frame must not stop the RSU
            self._count("detector_errors")
            if self._limiter.allow("detector"):
                log.warning("detector failed on frame %d (%d failures so far): %s", frame.seq,
                            self.counters()["detector_errors"], err,
                            exc_info=not isinstance(err, PointFrameError))
            return None
        objects, dropped = wire_objects(result.objects)
        objects, dropped["out_of_range"] = in_range(objects, self.rsu)
        with self._lock:
            self._counts["processed"] += 1
            for reason, n in dropped.items():
                self._counts[f"objects_{reason}"] += n
        return Perceived(objects, frame.stamp, result.t_rsu, frame)

    def counters(self) -> dict[str, int]:
        """The driver's counters (packets, bad packets, frames, ...) and this stage's."""
        out = self.source.counters
        with self._lock:
            out.update(self._counts)
        return out

    def close(self) -> None:
        self.source.stop()
