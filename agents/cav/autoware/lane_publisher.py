"""Route delivery to a real Autoware.AI: the waypoint file's autoware_msgs/LaneArray, published
latched on /based/lane_waypoints_raw as the real waypoint_loader publishes it at start
(`Ros1LaneTrigger`), or the loader restarted on the new file (`Ros1RestartTrigger`).

The real node reads its `multi_lane_csv` once and then only spins (waypoint_loader_core.cpp),
so nothing on a car answers SMDT's zenoh load query; the chain behind it (lane_rule, lane_select)
takes whatever LaneArray is latched on that topic. The file is read exactly as the loader reads
it (drivers.autoware.waypoint_loader.read_lane: a file it would refuse is refused here) and the
lane goes out through the ROS 1 adapter process (drivers.autoware.ros1.client). The mode goes out
as std_msgs/String JSON, latched, on the configured mode topic.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

from smdt.agents.cav.autoware.sink import DeliveryError
from smdt.drivers.autoware.ros1.client import Ros1Adapter, Ros1Error
from smdt.drivers.autoware.ros1.lane import LANE_ARRAY, LANE_TOPIC, STRING, lane_array, string
from smdt.drivers.autoware.ros1.master import Ros1Master
from smdt.drivers.autoware.waypoint_loader import (
    LoadedWaypoint,
    LoaderRefusedError,
    LoadReport,
    encode_mode,
    read_lane,
)

log = logging.getLogger(__name__)


def read_as_the_loader(path: Path) -> tuple[str, list[LoadedWaypoint]]:
    """The file's format and waypoints as waypoint_loader reads them; DeliveryError when the
    loader would refuse it, crash on it, or find no point in it."""
    try:
        fmt, points = read_lane(path.read_bytes().decode("utf-8"))
    except (OSError, UnicodeDecodeError, LoaderRefusedError) as err:
        raise DeliveryError(f"{path}: {err}", "loader") from err
    if not points:
        raise DeliveryError(f"{path}: no waypoints", "loader")
    return fmt, points


class Ros1LaneTrigger:
    """The LoaderTrigger of a real Autoware.AI: publishes the file's lane instead of asking."""

    def __init__(self, adapter: Ros1Adapter, *, lane_topic: str = LANE_TOPIC,
                 mode_topic: str = "/smdt/mode") -> None:
        self.adapter = adapter
        self.lane_topic = lane_topic
        self.mode_topic = mode_topic

    def load(self, path: Path, timeout_s: float) -> LoadReport:
        fmt, points = read_as_the_loader(path)
        try:
            subscribers = self.adapter.publish(self.lane_topic, LANE_ARRAY, lane_array([points]),
                                               latch=True, timeout_s=timeout_s)
        except Ros1Error as err:
            raise DeliveryError(str(err), "loader") from err
        log.info("lane of %d points latched on %s (subscribers: %s)", len(points),
                 self.lane_topic, ", ".join(subscribers) or "none yet")
        return LoadReport(path=str(path), points=len(points), format=fmt)

    def mode(self, mode: str, reason: str) -> None:
        try:
            self.adapter.publish(self.mode_topic, STRING,
                                 string(encode_mode(mode, reason).decode()), latch=True)
        except Ros1Error as err:  # the operator's view only: the route path is unaffected
            log.warning("mode %s not published on %s: %s", mode, self.mode_topic, err)

    def close(self) -> None:
        self.adapter.close()


class Ros1RestartTrigger:
    """The other way a real Autoware.AI takes a new file: the loader's `multi_lane_csv`
    parameter is set to it and the running loader is asked to shut down (the slave API's
    shutdown, as `rosnode kill` does); the launch file respawns it (`respawn="true"` on the
    waypoint_loader node), and the new instance reads the file and latches its lane. The load
    is confirmed when the loader is back (a new XML-RPC URI) and listed as the topic's
    publisher. The file is first read as the loader reads it: a file it would refuse never
    reaches the car."""

    def __init__(self, master: Ros1Master, *, loader_node: str = "/waypoint_loader",
                 lane_topic: str = LANE_TOPIC, mode: Ros1LaneTrigger | None = None) -> None:
        self.master = master
        self.loader_node = loader_node
        self.lane_topic = lane_topic
        self._mode = mode

    def load(self, path: Path, timeout_s: float) -> LoadReport:
        fmt, points = read_as_the_loader(path)
        deadline = time.monotonic() + timeout_s
        try:
            self.master.set_param(f"{self.loader_node}/multi_lane_csv", str(path))
            old = self.master.lookup_node(self.loader_node)
            if old is not None:
                self.master.shutdown_node(old, f"smdt: new route {path.name}")
            while True:
                uri = self.master.lookup_node(self.loader_node)
                if (uri is not None and uri != old
                        and self.loader_node in self.master.publishers(self.lane_topic)):
                    break
                if time.monotonic() > deadline:
                    raise DeliveryError(
                        f"{self.loader_node} did not come back with {path.name} within "
                        f"{timeout_s} s (is it launched with respawn=\"true\"?)", "loader")
                time.sleep(0.05)  # polling the master: it has no event to wait on
        except Ros1Error as err:
            raise DeliveryError(str(err), "loader") from err
        return LoadReport(path=str(path), points=len(points), format=fmt)

    def mode(self, mode: str, reason: str) -> None:
        if self._mode is not None:
            self._mode.mode(mode, reason)
