"""`RsuNode`: one RSU, perception -> uplink (+ recording), Health every second.

The constructor opens the zenoh session, perception, uplink and recorder; `open()` starts the
input; `step()` is one main-loop iteration; `close()` drains and closes. Only the input threads
(LiDAR receiver, zenoh callbacks) run beside the loop, so a stalled detector stops the watchdog.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

import zenoh

from smdt import keys
from smdt.agents.rsu.bag.record import BagRecorder
from smdt.agents.rsu.health import HealthReport, HealthTracker
from smdt.agents.rsu.metrics import RsuMetrics
from smdt.agents.rsu.perception.autoware import AutowarePerception
from smdt.agents.rsu.perception.lidar import LidarPerception
from smdt.agents.rsu.perception.protocol import Perceived, Perception
from smdt.agents.rsu.uplink import Uplink
from smdt.config import Deployment, RsuConfig
from smdt.frames import DeviceFrame, device_frame
from smdt.lifecycle import Closers
from smdt.logs import EveryMinute
from smdt.security.tls import device_settings
from smdt.transport import open_session

log = logging.getLogger("smdt.rsu")

HEALTH_PERIOD_S = 1.0
POLL_S = 0.05  # longest the loop waits for input before it looks at health and the stop flag


def open_perception(rsu: RsuConfig, session: zenoh.Session, frame: DeviceFrame) -> Perception:
    """The perception source `perception.source` names: builtin (LiDAR: its `pose` places the
    sensor in the net's frame) or autoware (objects in Autoware's map frame, brought into the
    net's by the RSU's `frame`)."""
    if rsu.perception.source == "autoware":
        return AutowarePerception(rsu, session, frame=frame)
    return LidarPerception(rsu)


class RsuNode:
    """One RSU: its zenoh session, perception source, uplink, metrics, health and recorder."""

    def __init__(self, dep: Deployment, rsu_id: str,
                 perception: Callable[[RsuConfig, zenoh.Session, DeviceFrame], Perception]
                 = open_perception,
                 ) -> None:
        self.site = dep.site
        self.rsu = dep.rsu(rsu_id)
        self._closers = Closers(f"rsu {rsu_id}")  # perception is closed first, by close()
        self.session = open_session(self.rsu.zenoh or dep.transport.edge,
                                    device_settings(dep, rsu_id))
        self._closers.push("zenoh session", self.session.close)
        self.recorder: BagRecorder | None = None
        opened: Perception | None = None
        try:
            self.uplink = Uplink(self.session, dep.site, rsu_id)
            self._closers.push("uplink", self.uplink.close)
            frame = device_frame(self.rsu.frame, dep.network.net, f"rsu {rsu_id}: frame")
            self.perception = opened = perception(self.rsu, self.session, frame)
            if self.rsu.record.bag is not None:
                self.recorder = BagRecorder(self.rsu.record.bag, site=dep.site, rsu=self.rsu,
                                            points=self.rsu.record.points)
                self._closers.push("recorder", self.recorder.close)
        except BaseException:
            if opened is not None:  # e.g. bound LiDAR sockets
                opened.close()
            self._closers.close()
            raise
        self.metrics = RsuMetrics(rsu_id)
        self.health = HealthTracker(time.monotonic(), HEALTH_PERIOD_S)
        self.published = 0
        self.last_status = ""
        self._limiter = EveryMinute()

    def open(self) -> None:
        """Start the input (LiDAR receiver or Autoware subscription)."""
        self.perception.start()
        log.info("rsu %s: %s perception, objects on %s", self.rsu.id, self.perception.kind,
                 keys.rsu_objects(self.site, self.rsu.id))

    def ready(self) -> bool:
        return self.perception.ready()

    def step(self, timeout: float = POLL_S) -> Perceived | None:
        """One loop iteration: waits up to `timeout` for the next result and publishes it,
        then sends Health when due. The input paces the loop, so it takes a wait, not a time."""
        result = self.perception.next(timeout)
        if result is not None:
            self.publish(result)
        now = time.monotonic()
        if self.health.due(now):
            self.send_health(now)
        return result

    def publish(self, result: Perceived) -> None:
        self.uplink.send_objects(result.objects, result.sensed_at)
        self.published += 1
        self.health.record(result.t_rsu_s)
        self.metrics.frame(result.t_rsu_s)
        if self.recorder is not None:  # after sending: recording never delays the uplink
            self.recorder.write_objects(result.objects, result.sensed_at)
            if result.frame is not None:
                self.recorder.write_points(result.frame)

    def counters(self) -> dict[str, int]:
        out = self.perception.counters()
        out["published"] = self.published
        if self.recorder is not None:
            out.update(self.recorder.counts)
        return out

    def send_health(self, now: float, failure: str | None = None) -> HealthReport:
        report = self.health.report(now, self.counters(), ready=self.perception.ready(),
                                    failure=failure or self.perception.failure(),
                                    temperature_c=self.perception.temperature_c(),
                                    lidar=self.perception.lidar_status())
        self.uplink.send_health(report.status, report.rates, report.counters, report.t_rsu_ms,
                                temperature_c=report.temperature_c, lidar=report.lidar)
        self.metrics.health(report)
        if report.status != self.last_status:
            log.info("rsu %s: status %s%s", self.rsu.id, report.status,
                     f" ({report.reason})" if report.reason else "")
            self.last_status = report.status
        elif report.problems and self._limiter.allow("problems"):
            log.warning("rsu %s: %s (logged once a minute)", self.rsu.id, report.reason)
        return report

    def close(self) -> None:
        """Drain: stop the input, publish what is still waiting, a last Health, then close."""
        self.perception.close()
        try:
            last = self.perception.next(0.0)
            if last is not None:
                self.publish(last)
            self.send_health(time.monotonic(), failure="stopping")
        finally:
            self._closers.close()  # recorder, uplink, session
