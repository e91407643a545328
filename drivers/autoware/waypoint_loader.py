"""Autoware.AI's waypoint_loader over zenoh, as SMDT asks it: the keys and the payloads.

`<ns>/autoware_ai/waypoint_loader/load` is a query (payload: the file path) that the loader side
answers once the lane is published, with JSON {"path", "format", "points"}, or an error reply
naming what was wrong. `<ns>/autoware_ai/smdt/mode` carries JSON {"mode", "reason"}
(autonomous/standalone) for the operator's view on the vehicle.

The load query is SMDT's own trigger, not the real node's interface: Autoware.AI's loader
(autowarefoundation/autoware_ai_planning, `waypoint_maker/nodes/waypoint_loader/
waypoint_loader_core.cpp`) reads the files of its `~multi_lane_csv` parameter once at start and
publishes a latched `autoware_msgs/LaneArray` on `/based/lane_waypoints_raw`; nothing asks it
to reload (see ../shared/facts/autoware.md; the field-conformance issue replaces this trigger).
"""

from __future__ import annotations

import json
from dataclasses import dataclass

LOAD_KEY = "autoware_ai/waypoint_loader/load"
MODE_KEY = "autoware_ai/smdt/mode"


def prefixed(namespace: str, key: str) -> str:
    """`key` under the Autoware side's zenoh namespace (none: the key itself)."""
    return f"{namespace.strip('/')}/{key}" if namespace.strip("/") else key


@dataclass(frozen=True)
class LoadReport:
    """The loader's answer to a load query: the file, how many points, which format."""

    path: str
    points: int
    format: str

    def encode(self) -> bytes:
        return json.dumps({"path": self.path, "format": self.format,
                           "points": self.points}).encode()

    @classmethod
    def decode(cls, payload: bytes) -> LoadReport:
        """ValueError, KeyError or TypeError when the payload is not a report."""
        body = json.loads(payload)
        return cls(path=str(body["path"]), points=int(body["points"]), format=str(body["format"]))


def encode_mode(mode: str, reason: str) -> bytes:
    return json.dumps({"mode": mode, "reason": reason}).encode()


def decode_mode(payload: bytes) -> dict[str, str]:
    return dict(json.loads(payload))
