"""Autoware.AI's waypoint_loader: what the real node makes of a file, and SMDT's zenoh trigger.

`read_lane` is the real node's reading of one file, step by step as
autowarefoundation/autoware_ai_planning `waypoint_maker/nodes/waypoint_loader/
waypoint_loader_core.cpp` does it (checkFileFormat, verifyFileConsistency, loadWaypointsForVer1/2/3,
parseColumns, countColumns, std::stod/stoi): the format from the first line (first field
without a digit: ver3; else 3 fields: ver1, 4: ver2; else unknown), every later line with the
format's field count (ver3: the header's) or the file is refused — the node then publishes an
empty lane — and the inputs on which the node throws (an empty first line, a field stod/stoi
cannot read, a ver1 file of one point, a ver3 row with an empty field) end it without
publishing anything. Both are a `LoaderRefusedError` (`crash` tells which). The CAV builds the
LaneArray it publishes with it, and the fake loader reads files with it.

`<ns>/autoware_ai/waypoint_loader/load` is a query (payload: the file path) that the loader side
answers once the lane is published, with JSON {"path", "format", "points"}, or an error reply
naming what was wrong. `<ns>/autoware_ai/smdt/mode` carries JSON {"mode", "reason"}
(autonomous/standalone) for the operator's view on the vehicle.

The load query is SMDT's own trigger, not the real node's interface: Autoware.AI's loader
reads the files of its `~multi_lane_csv` parameter once at start and publishes a latched
`autoware_msgs/LaneArray` on `/based/lane_waypoints_raw`; nothing asks it to reload. Only the
fake loader answers the query; a real car takes the route as that LaneArray
(`autoware.loader: ros1`, agents/cav/autoware/lane_publisher.py).
"""

from __future__ import annotations

import itertools
import json
import math
import re
from dataclasses import dataclass

from smdt.waypoints import count_fields, split_fields, split_lines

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


FORMATS = ("ver1", "ver2", "ver3")
_STOD = re.compile(r"[ \t\n\v\f\r]*[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf(?:inity)?|nan)",
                   re.IGNORECASE)
_STOI = re.compile(r"[ \t\n\v\f\r]*[+-]?\d+")
_INT32 = 2**31


class LoaderRefusedError(ValueError):
    """The real waypoint_loader would not publish this file's points: `crash` when the node
    throws (nothing published), else it logs "lane data is something wrong" (empty lane)."""

    def __init__(self, reason: str, *, crash: bool = False) -> None:
        self.reason, self.crash = reason, crash
        super().__init__(f"waypoint_loader {'would crash' if crash else 'refuses the file'}: "
                         f"{reason}")


@dataclass(frozen=True)
class LoadedWaypoint:
    """One autoware_msgs/Waypoint as the loader fills it (m, rad, m/s; the wpstate bytes)."""

    x: float
    y: float
    z: float
    yaw: float
    velocity_mps: float
    change_flag: int = 0
    steering_state: int = 0
    accel_state: int = 0
    stop_state: int = 0
    event_state: int = 0


def stod(text: str) -> float:
    """std::stod: the longest leading number; invalid_argument/out_of_range are refusals."""
    m = _STOD.match(text)
    if m is None:
        raise LoaderRefusedError(f"std::stod cannot read {text!r} (invalid_argument)", crash=True)
    value = float(m.group().strip())
    if math.isinf(value) and "inf" not in m.group().lower():
        raise LoaderRefusedError(f"std::stod: {text!r} is out of range", crash=True)
    return value


def stoi(text: str) -> int:
    """std::stoi (base 10, leading integer part) into an int."""
    m = _STOI.match(text)
    if m is None:
        raise LoaderRefusedError(f"std::stoi cannot read {text!r} (invalid_argument)", crash=True)
    value = int(m.group())
    if not -_INT32 <= value < _INT32:
        raise LoaderRefusedError(f"std::stoi: {text!r} is out of range", crash=True)
    return value


def file_format(first_line: str) -> str:
    """checkFileFormat: ver1, ver2, ver3 or unknown, from the first line alone."""
    fields = split_fields(first_line)
    if not fields:
        raise LoaderRefusedError("empty first line (parsed_columns.at(0) throws)", crash=True)
    if not any(ch.isdigit() for ch in fields[0]):
        return "ver3"
    return {3: "ver1", 4: "ver2"}.get(count_fields(first_line), "unknown")


def read_lane(text: str) -> tuple[str, list[LoadedWaypoint]]:
    """(format, waypoints) of one file's text as the real node reads it; LoaderRefusedError else."""
    lines = split_lines(text)
    fmt = file_format(lines[0] if lines else "")
    if fmt == "unknown":
        raise LoaderRefusedError(f"unknown file format ({count_fields(lines[0])} fields on line 1)")
    ncol = {"ver1": 4, "ver2": 5}.get(fmt, count_fields(lines[0]))
    for i, line in enumerate(lines[1:], start=2):
        if count_fields(line) != ncol:
            raise LoaderRefusedError(f"line {i} has {count_fields(line)} fields, not {ncol}"
                                + (" (a blank line)" if not line else ""))
    body = lines[1:]
    if fmt == "ver3":
        return fmt, _ver3(split_fields(lines[0]), body)
    return fmt, _ver12(fmt, body)


def _ver12(fmt: str, body: list[str]) -> list[LoadedWaypoint]:
    width = 4 if fmt == "ver1" else 5
    points = []
    for i, line in enumerate(body, start=2):
        c = split_fields(line)
        if len(c) < width:  # columns[k] past the end: undefined behaviour in the node
            raise LoaderRefusedError(f"line {i}: an empty field leaves {len(c)} of {width}",
                                     crash=True)
        yaw = stod(c[3]) if fmt == "ver2" else 0.0
        points.append(LoadedWaypoint(stod(c[0]), stod(c[1]), stod(c[2]), yaw,
                                     stod(c[width - 1]) * 1000.0 / 3600.0))
    if fmt == "ver1":  # yaw towards the next point; the last copies the one before (at(i - 1))
        if len(points) == 1:
            raise LoaderRefusedError("a ver1 file of one point (wps->at(-1) throws)", crash=True)
        yaws = [math.atan2(b.y - a.y, b.x - a.x) for a, b in itertools.pairwise(points)]
        yaws += yaws[-1:]
        points = [LoadedWaypoint(p.x, p.y, p.z, yaw, p.velocity_mps)
                  for p, yaw in zip(points, yaws, strict=True)]
    return points


def _ver3(header: list[str], body: list[str]) -> list[LoadedWaypoint]:
    points = []
    for i, line in enumerate(body, start=2):
        c = split_fields(line)
        if len(c) < len(header):
            raise LoaderRefusedError(f"line {i}: an empty field leaves {len(c)} of {len(header)} "
                                "(columns.at throws)", crash=True)
        row = dict(zip(header, c[: len(header)], strict=True))  # a repeated name: the last wins

        def need(name: str, row: dict[str, str] = row) -> str:
            return row.get(name, "")  # map[name] inserts "" for a missing column

        def flag(name: str, row: dict[str, str] = row) -> int:
            return stoi(row[name]) % 256 if name in row else 0  # uint8 fields

        points.append(LoadedWaypoint(
            x=stod(need("x")), y=stod(need("y")), z=stod(need("z")), yaw=stod(need("yaw")),
            velocity_mps=stod(need("velocity")) * 1000.0 / 3600.0,
            change_flag=stoi(need("change_flag")), steering_state=flag("steering_flag"),
            accel_state=flag("accel_flag"), stop_state=flag("stop_flag"),
            event_state=flag("event_flag")))
    return points
