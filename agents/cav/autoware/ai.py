"""Route delivery to Autoware.AI: install the waypoint file where waypoint_loader reads it, reload.

Files: `<waypoint_dir>/<route_id>_v<version>.csv` (kept, the newest few) and `smdt_route.csv`,
the path the loader's `multi_lane_csv` names; both are replaced atomically. The load is the
trigger's: on a real car `lane_publisher.Ros1LaneTrigger` (the file's LaneArray latched on
ROS 1), with the fakes the zenoh load query of drivers.autoware.waypoint_loader; its round trip
is T_exe's loading part. The mode (autonomous/standalone) goes out through the trigger too.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Protocol

import zenoh

from smdt.agents.cav.autoware.atomic_file import install_atomically, prune
from smdt.agents.cav.autoware.sink import Delivery, DeliveryError
from smdt.drivers.autoware.waypoint_loader import (
    LOAD_KEY,
    MODE_KEY,
    LoadReport,
    encode_mode,
    prefixed,
)
from smdt.waypoints import Waypoints

CURRENT = "smdt_route.csv"


class LoaderTrigger(Protocol):
    def load(self, path: Path, timeout_s: float) -> LoadReport: ...

    def mode(self, mode: str, reason: str) -> None: ...


class ZenohLoaderTrigger:
    """Asks the loader over zenoh to (re)load a file and waits for its answer."""

    def __init__(self, session: zenoh.Session, namespace: str = "") -> None:
        self.session = session
        self.load_key = prefixed(namespace, LOAD_KEY)
        self.mode_key = prefixed(namespace, MODE_KEY)

    def load(self, path: Path, timeout_s: float) -> LoadReport:
        errors = []
        for reply in self.session.get(self.load_key, payload=str(path).encode(),
                                      timeout=timeout_s):
            if reply.ok is None:
                errors.append(reply.err.payload.to_bytes().decode(errors="replace"))
                continue
            try:
                return LoadReport.decode(reply.ok.payload.to_bytes())
            except (ValueError, KeyError, TypeError) as err:
                errors.append(f"unreadable loader reply: {err}")
        why = "; ".join(errors) or f"no loader answered on {self.load_key} within {timeout_s} s"
        raise DeliveryError(why, "loader")

    def mode(self, mode: str, reason: str) -> None:
        self.session.put(self.mode_key, encode_mode(mode, reason))


class AiWaypointSink:
    """Installs validated waypoint bytes and has waypoint_loader load them."""

    flavour = "ai"

    def __init__(self, directory: Path, trigger: LoaderTrigger, *, keep: int = 5,
                 load_timeout_s: float = 2.0) -> None:
        self.directory = directory
        self.trigger = trigger
        self.keep = keep
        self.load_timeout_s = load_timeout_s

    @property
    def current(self) -> Path:
        return self.directory / CURRENT

    def deliver(self, route_id: str, version: int, data: bytes,
                wp: Waypoints | None = None) -> Delivery:
        """Install and load; on a loader failure the previous file is put back, then it raises."""
        t0 = time.perf_counter()
        previous = self.current.read_bytes() if self.current.is_file() else None
        versioned = install_atomically(data, self.directory / f"{route_id}_v{version}.csv")
        install_atomically(data, self.current)
        prune(self.directory, "*_v*.csv", self.keep, {versioned})
        t1 = time.perf_counter()
        try:
            report = self.trigger.load(self.current, self.load_timeout_s)
        except DeliveryError:
            if previous is not None:
                install_atomically(previous, self.current)
            else:  # nothing was installed before: nothing stays installed
                self.current.unlink(missing_ok=True)
            versioned.unlink(missing_ok=True)
            raise
        t2 = time.perf_counter()
        if wp is not None and report.points != len(wp):
            raise DeliveryError(f"the loader read {report.points} points of {len(wp)}", "loader")
        return Delivery(install_ms=(t1 - t0) * 1e3, load_ms=(t2 - t1) * 1e3,
                        detail=f"{versioned.name}: {report.points} points ({report.format})")

    def tell_mode(self, mode: str, reason: str) -> None:
        self.trigger.mode(mode, reason)
