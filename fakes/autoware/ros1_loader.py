"""Fake Autoware.AI waypoint_loader on a real ROS 1 graph, behaving as the real node does
(waypoint_maker/nodes/waypoint_loader/waypoint_loader_core.cpp): a node named
/waypoint_loader reads its `~multi_lane_csv` parameter once at start (default
/tmp/driving_lane.csv), latches the LaneArray on /based/lane_waypoints_raw and then only lives
until ROS asks it to shut down; it is then started again, as roslaunch does with
`respawn="true"`. Files are read with read_lane (the real node's reading): a file the node
refuses gives an empty lane, one it would crash on publishes nothing. The node is a ROS 1
adapter process carrying the loader's name.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from smdt.drivers.autoware.ros1.client import Ros1Adapter, Ros1Error, Ros1Settings
from smdt.drivers.autoware.ros1.lane import LANE_ARRAY, LANE_TOPIC, lane_array
from smdt.drivers.autoware.ros1.master import Ros1Master
from smdt.drivers.autoware.waypoint_loader import LoadedWaypoint, LoaderRefusedError, read_lane

DEFAULT_CSV = "/tmp/driving_lane.csv"  # the real node's default for ~multi_lane_csv
RESPAWN_DELAY_S = 0.2


@dataclass
class Start:
    """One start of the node: the file it read and what it published (None: it crashed)."""

    path: str
    points: list[LoadedWaypoint] | None
    error: str = ""


@dataclass
class FakeRos1WaypointLoader:
    master_uri: str
    log_dir: Path
    node: str = "/waypoint_loader"
    starts: list[Start] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.changed = threading.Condition()
        self._stop = threading.Event()
        self._adapter: Ros1Adapter | None = None
        self._thread = threading.Thread(target=self._run, name="fake-ros1-loader", daemon=True)

    def start(self) -> FakeRos1WaypointLoader:
        self._thread.start()
        return self

    def _read(self) -> Start:
        master = Ros1Master(self.master_uri, self.node)
        try:
            path = str(master.get_param(f"{self.node}/multi_lane_csv"))
        except Ros1Error:
            path = DEFAULT_CSV
        try:
            _, points = read_lane(Path(path).read_bytes().decode("utf-8", errors="replace"))
        except (OSError, LoaderRefusedError) as err:  # an unreadable file is refused too
            crash = isinstance(err, LoaderRefusedError) and err.crash
            return Start(path, None if crash else [], str(err))
        return Start(path, points)

    def _run(self) -> None:
        while not self._stop.is_set():
            start = self._read()
            if start.points is not None:
                adapter = self._adapter = Ros1Adapter(Ros1Settings(
                    master_uri=self.master_uri, node_name=self.node, ros_ip="127.0.0.1",
                    log_dir=self.log_dir))
                try:
                    adapter.publish(LANE_TOPIC, LANE_ARRAY, lane_array([start.points]),
                                    timeout_s=30.0)
                except Ros1Error as err:
                    start.error = str(err)
            with self.changed:
                self.starts.append(start)
                self.changed.notify_all()
            if self._adapter is not None:
                while not self._stop.is_set() and self._adapter.wait_exit(0.5) is None:
                    pass  # spinning, as the real node does after publishing
                self._adapter.close()
                self._adapter = None
            self._stop.wait(RESPAWN_DELAY_S)

    def wait(self, pred: Callable[[FakeRos1WaypointLoader], bool], timeout: float) -> bool:
        with self.changed:
            return self.changed.wait_for(lambda: pred(self), timeout)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=30.0)
        if self._adapter is not None:
            self._adapter.close()
