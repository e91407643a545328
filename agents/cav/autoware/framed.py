"""Routes in the vehicle's own map frame: the cloud's waypoints (SUMO net coordinates) are
converted (smdt.frames, the CAV's `frame`) before Autoware gets them, as a file (Autoware.AI)
or as route points (Universe). The file's sha256 was checked on the cloud's bytes first."""

from __future__ import annotations

import numpy as np

from smdt.agents.cav.autoware.sink import Delivery, RouteSink
from smdt.frames import DeviceFrame
from smdt.waypoints import REQUIRED, Waypoints


def waypoints_in(frame: DeviceFrame, wp: Waypoints) -> Waypoints:
    """WP with x, y, z and yaw in the device's frame (the other columns as they were)."""
    c = wp.columns
    xy, z, yaw = frame.to_device(wp.xy, c["z"], c["yaw"])
    rows = wp.rows.copy()
    rows[:, REQUIRED.index("x")], rows[:, REQUIRED.index("y")] = xy[:, 0], xy[:, 1]
    rows[:, REQUIRED.index("z")], rows[:, REQUIRED.index("yaw")] = z, yaw
    out = Waypoints.from_rows(rows)
    for name, column in c.items():  # optional columns the file had
        if name not in REQUIRED:
            out.columns[name] = np.asarray(column)
    return out


class FramedSink:
    """A RouteSink that hands the inner sink the route in the vehicle's frame."""

    def __init__(self, inner: RouteSink, frame: DeviceFrame) -> None:
        self.inner = inner
        self.frame = frame
        self.flavour = inner.flavour

    def deliver(self, route_id: str, version: int, data: bytes, wp: Waypoints) -> Delivery:
        del data  # the cloud's bytes (net frame), checked already; the vehicle gets its own
        local = waypoints_in(self.frame, wp)
        return self.inner.deliver(route_id, version, local.csv(), local)

    def tell_mode(self, mode: str, reason: str) -> None:
        self.inner.tell_mode(mode, reason)
