"""What the RSU daemon perceives, whatever the source: wire objects in the map frame per frame.

A perception source (the built-in LiDAR detector or Autoware's output) is started, asked for
its next result by the main loop, reports counters, and says when it is ready to serve.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, TypeVar

import msgspec

from smdt.agents.rsu.detector.detections import TrackedObject
from smdt.agents.rsu.detector.detector import DetectorConfig
from smdt.config import RsuConfig
from smdt.messages import MAX_OBJECTS, LidarStatus, Object

if TYPE_CHECKING:
    from smdt.drivers.robosense import LidarFrame

# Points this far beyond range_m still feed the detector, so that an object whose centre is
# just inside the reported range keeps its whole cluster (a 12 m bus reaches 6 m past it).
RANGE_MARGIN_M = 10.0


class _Positioned(Protocol):
    x: float
    y: float


P = TypeVar("P", bound=_Positioned)


@dataclass(frozen=True)
class Perceived:
    """One result: objects (map frame, within range), the sensing time (LiDAR frame stamp or
    Autoware header stamp, s since epoch), T_RSU (s) and, from the LiDAR, the frame itself."""

    objects: list[Object]
    sensed_at: float
    t_rsu_s: float
    frame: LidarFrame | None = None


class Perception(Protocol):
    """A source of `Perceived` results for the daemon's main loop."""

    kind: str

    def start(self) -> None: ...

    def ready(self) -> bool: ...

    def next(self, timeout: float) -> Perceived | None:
        """Wait up to `timeout` s for input and turn it into a result (None: nothing usable)."""
        ...

    def temperature_c(self) -> float | None:
        """The sensor's own temperature (°C) where it reports one, for Health."""
        ...

    def lidar_status(self) -> LidarStatus | None:
        """What the sensor's own diagnosis says (boards, motor, time lock), for Health."""
        ...

    def failure(self) -> str | None:
        """Why the source stopped for good, or None while it runs."""
        ...

    def counters(self) -> dict[str, int]: ...

    def ports(self) -> dict[str, int]:
        """The ports this source bound (name -> port), as the kernel gave them."""
        ...

    def close(self) -> None: ...


def detector_config(rsu: RsuConfig) -> DetectorConfig:
    """The built-in detector's crop for an RSU: the LiDAR's own distance band, cut at the
    slant distance of a point RANGE_MARGIN_M beyond `range_m` on the road. No map ROI: a
    rectangle around the sensor would keep nothing the distance crop drops."""
    default = DetectorConfig()
    reach = math.hypot(rsu.range_m + RANGE_MARGIN_M, rsu.pose.z)
    max_range = min(rsu.lidar.max_range_m, reach)
    min_range = min(max(default.min_range, rsu.lidar.min_range_m), max_range / 2)
    return dataclasses.replace(default, min_range=min_range, max_range=max_range, roi=None)


def in_range(objects: list[P], rsu: RsuConfig) -> tuple[list[P], int]:
    """The objects within `range_m` of the sensor (horizontally), and how many were not."""
    near = [o for o in objects if math.hypot(o.x - rsu.pose.x, o.y - rsu.pose.y) <= rsu.range_m]
    return near, len(objects) - len(near)


def wire_objects(tracks: Iterable[TrackedObject]) -> tuple[list[Object], dict[str, int]]:
    """Tracks as wire Objects, checked against the schema's bounds (a value the cloud would
    refuse would cost it the whole list); refused ones are counted by reason."""
    out: list[Object] = []
    dropped = {"invalid": 0, "max_objects": 0}
    for track in tracks:
        try:
            obj = msgspec.convert(dataclasses.asdict(track), Object)
        except msgspec.ValidationError:
            dropped["invalid"] += 1
            continue
        if len(out) == MAX_OBJECTS:
            dropped["max_objects"] += 1
            continue
        out.append(obj)
    return out, dropped
