"""Autoware.AI waypoint files (waypoint_loader / waypoint_saver ver3): writing one for a route,
and the strict check a file passes before it may reach the vehicle.

ver3 as the real loader reads it (autowarefoundation/autoware_ai_planning,
`waypoint_maker/nodes/waypoint_loader/waypoint_loader_core.cpp`): lines split on '\n', fields
on ',' with spaces removed (no quoting); the format is told by the first line's first field (no
digit: ver3); the header names the columns: x, y, z, yaw, velocity, change_flag required,
steering_flag, accel_flag, stop_flag, event_flag optional; every line has as many fields as the
header — a blank line therefore makes the loader refuse the whole file. Beyond the format SMDT
asks for finite values, integer flags, a sane velocity (km/h) and a connected path (no jump
between consecutive points over `max_gap_m`).

The writer's points follow the lanes: each link's driving lane, and between links the
connection's internal lanes through the junction, from the user's position on its first link
to the destination offset on the last, resampled every `spacing_m`. x, y, z from the network's
lane shapes (z is the net's elevation, 0 where it has none); yaw (radians, ENU) is the path's
direction at each point; velocity (km/h) the lane's speed limit capped at the vehicle's v_max.
Flags as Autoware.AI reads them (Autoware-AI/messages `autoware_msgs/msg/WaypointState.msg`):
`steering_flag` is the turn intent (blinkers) of the junction a point lies in — STR_LEFT 1,
STR_RIGHT 2, STR_STRAIGHT 3 (as decision_maker marks straight passages), 0 (NULLSTATE) outside
junctions; a turnaround counts as a turn towards the kerb-free side (left where traffic keeps
right). `change_flag` is lane_select's lane-change flag: SMDT's routes keep each link's driving
lane, so it is 0 on every point.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from smdt.errors import SmdtError
from smdt.roadnet.net import RoadNet

REQUIRED = ("x", "y", "z", "yaw", "velocity", "change_flag")
OPTIONAL = ("steering_flag", "accel_flag", "stop_flag", "event_flag")
COLUMNS = (*REQUIRED, *OPTIONAL)
HEADER = ",".join(COLUMNS)
MAX_VELOCITY_KMH = 200.0
STR_NULL, STR_LEFT, STR_RIGHT, STR_STRAIGHT = 0, 1, 2, 3  # WaypointState steering_state
FLAG_VALUES = {"change_flag": (0, 1, 2),  # lane_select ChangeFlag: straight, right, left
               "steering_flag": (0, 1, 2, 3, 4)}  # NULLSTATE, STR_LEFT/RIGHT/STRAIGHT/BACK
_STEER = {"s": STR_STRAIGHT, "r": STR_RIGHT, "R": STR_RIGHT, "l": STR_LEFT, "L": STR_LEFT}


class WaypointError(SmdtError, ValueError):
    """A waypoint file that must not be installed; names the file, and the row/column if any."""

    def __init__(self, source: str, reason: str, row: int | None = None,
                 column: str | None = None) -> None:
        self.source, self.reason, self.row, self.column = source, reason, row, column
        where = "".join([f" row {row}" if row is not None else "",
                         f" column {column!r}" if column else ""])
        super().__init__(f"{source}:{where}: {reason}" if where else f"{source}: {reason}")


@dataclass(frozen=True)
class Waypoints:
    """A ver3 file's bytes and its columns by name, (N,) float64 each (optional ones default
    to zeros); `rows` is (N, 6) in ver3's required order, `xy` (N, 2)."""

    data: bytes
    columns: dict[str, np.ndarray]

    @classmethod
    def from_rows(cls, rows: np.ndarray, **optional: np.ndarray) -> Waypoints:
        """The file for (N, 6) rows x, y, z, yaw, velocity, change_flag and optional columns
        by name (zeros when not given); every column is written, one line per point."""
        unknown = sorted(set(optional) - set(OPTIONAL))
        if unknown:
            raise ValueError(f"unknown waypoint column(s) {unknown}")
        columns = {c: np.asarray(rows[:, k], dtype=np.float64) for k, c in enumerate(REQUIRED)}
        for c in OPTIONAL:
            columns[c] = np.asarray(optional.get(c, np.zeros(len(rows))), dtype=np.float64)
        flags = np.column_stack([columns[c] for c in ("change_flag", *OPTIONAL)]).astype(int)
        lines = [HEADER] + [f"{x:.4f},{y:.4f},{z:.4f},{yaw:.6f},{v:.4f},{','.join(map(str, f))}"
                            for (x, y, z, yaw, v, _), f in zip(rows.tolist(), flags.tolist(),
                                                               strict=True)]
        return cls(("\n".join(lines) + "\n").encode(), columns)

    @property
    def rows(self) -> np.ndarray:
        return np.column_stack([self.columns[c] for c in REQUIRED])

    @property
    def xy(self) -> np.ndarray:
        return np.column_stack((self.columns["x"], self.columns["y"]))

    def __len__(self) -> int:
        return len(self.columns["x"])

    @property
    def length_m(self) -> float:
        return float(np.hypot(*np.diff(self.xy, axis=0).T).sum())

    def csv(self) -> bytes:
        return self.data

    def sha256(self) -> str:
        return sha256_hex(self.data)


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def steering_flag(direction: str, lefthand: bool) -> int:
    """WaypointState steering_state for a junction passage in SUMO's connection `dir`."""
    if direction in ("t", "T"):
        return STR_RIGHT if lefthand else STR_LEFT
    return _STEER.get(direction, STR_STRAIGHT)


def split_fields(line: str) -> list[str]:
    """The fields of a line as waypoint_loader's parseColumns gives them: split on ',', spaces
    removed, empty fields dropped (the loader's std::getline loop)."""
    return [f for f in (c.replace(" ", "") for c in _pieces(line)) if f]


def count_fields(line: str) -> int:
    """waypoint_loader's countColumns: the ',' pieces std::getline yields (a trailing empty
    piece is not one; a blank line has none)."""
    return len(_pieces(line))


def _pieces(line: str) -> list[str]:
    parts = line.split(",")
    return parts[:-1] if parts[-1] == "" else parts


def split_lines(text: str) -> list[str]:
    """The lines std::getline yields: split on '\n', no empty line after a final newline."""
    lines = text.split("\n")
    return lines[:-1] if lines[-1] == "" else lines


def _cut(shape: np.ndarray, scale_len: float, start: float, stop: float) -> np.ndarray:
    """Part of a polyline (M, 2+) between two offsets in SUMO length units (scaled to the
    shape's xy length); every column is interpolated."""
    seg = np.hypot(*np.diff(shape[:, :2], axis=0).T)
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    if cum[-1] <= 0:
        return shape[:1]
    k = cum[-1] / scale_len if scale_len > 0 else 1.0
    a, b = np.clip(start * k, 0, cum[-1]), np.clip(stop * k, 0, cum[-1])
    inner = (cum > a) & (cum < b)
    return np.column_stack([np.concatenate(([np.interp(a, cum, col)], col[inner],
                                            [np.interp(b, cum, col)])) for col in shape.T])


def _shape3(net: RoadNet, lane: int) -> np.ndarray:
    """(M, 3) x, y, z of a lane-table row."""
    return np.column_stack((net.lane_shape(lane), net.lane_shape_z(lane)))


def build_waypoints(net: RoadNet, links: np.ndarray, *, start_offset: float, end_offset: float,
                    spacing_m: float, v_max_kmh: float, v_free: np.ndarray | None = None
                    ) -> Waypoints:
    """Waypoints along `links` (link indices) from `start_offset` on the first link to
    `end_offset` on the last; `v_free` (m/s per link) defaults to the network's speed limits."""
    links = np.asarray(links, dtype=np.int64)
    speeds = net.link_v_free if v_free is None else np.asarray(v_free)
    pieces: list[tuple[np.ndarray, float, int]] = []  # (x,y,z polyline, m/s, steering_flag)
    conns = net.connection(links[:-1], links[1:]) if links.size > 1 else np.zeros(0, np.int64)
    for k, link in enumerate(links.tolist()):
        length = float(net.link_length[link])
        a = start_offset if k == 0 else 0.0
        b = end_offset if k == links.size - 1 else length
        lane = int(net.link_lane[link])
        pieces.append((_cut(_shape3(net, lane), length, a, b), float(speeds[link]), STR_NULL))
        if k < conns.size:
            c = int(conns[k])
            row = int(net.conn_lane[c])
            via = _shape3(net, row) if row >= 0 else np.empty((0, 3))
            flag = steering_flag(str(net.conn_dir[c]), net.lefthand)
            if via.shape[0] >= 2:
                t, s = float(net.conn_via_time[c]), float(net.conn_via_length[c])
                v = min(s / t if t > 0 else speeds[link], float(speeds[links[k + 1]]))
                pieces.append((via, v, flag))
            else:  # a junction without internal lanes: flag the first point of the next link
                first = _shape3(net, int(net.link_lane[int(links[k + 1])]))[:1]
                pieces.append((first, float(speeds[link]), flag))
    return _resample(pieces, spacing_m, v_max_kmh)


def _resample(pieces: list[tuple[np.ndarray, float, int]], spacing_m: float,
              v_max_kmh: float) -> Waypoints:
    pts = np.vstack([p for p, _, _ in pieces])
    speed = np.concatenate([np.full(len(p), v) for p, v, _ in pieces])
    flag = np.concatenate([np.full(len(p), f) for p, _, f in pieces])
    step = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    keep = np.r_[step > 1e-6, True]  # pieces share end points: the next piece's start stays
    pts, speed, flag = pts[keep], speed[keep], flag[keep]
    cum = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(pts[:, :2], axis=0).T))))
    total = cum[-1]
    s = np.arange(0.0, total, spacing_m) if total > 0 else np.zeros(1)
    if total > 0 and total - s[-1] > 1e-6:
        s = np.append(s, total)
    x, y, z = (np.interp(s, cum, pts[:, j]) for j in range(3))
    # attributes of the polyline vertex at or before each sample
    idx = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(cum) - 1)
    if s.size > 1:
        dx, dy = np.gradient(x), np.gradient(y)
    else:
        dx, dy = np.ones(1), np.zeros(1)
    yaw = np.arctan2(dy, dx)
    velocity = np.minimum(speed[idx] * 3.6, v_max_kmh)
    rows = np.column_stack([x, y, z, yaw, velocity, np.zeros_like(x)])  # no lane change
    return Waypoints.from_rows(rows, steering_flag=flag[idx].astype(float))


def check_digest(data: bytes, expected: str, source: str) -> None:
    """A WaypointError when the digest of `data` is not `expected` (empty: not checked)."""
    got = sha256_hex(data)
    if expected and got != expected.lower():
        raise WaypointError(source, f"sha256 mismatch: expected {expected}, got {got}")


def parse_waypoints(data: bytes, source: str = "waypoints", *, max_gap_m: float = 5.0,
                    expected_sha256: str = "") -> Waypoints:
    """Validate ver3 CSV bytes; any problem is a WaypointError naming where it is."""
    check_digest(data, expected_sha256, source)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise WaypointError(source, f"not UTF-8 text (byte {err.start})") from None
    if "\r" in text:
        raise WaypointError(source, "carriage return in the file (the loader would read it as "
                            "part of a field): use '\\n' line ends", row=text[:text.index("\r")]
                            .count("\n") + 1)
    lines = split_lines(text)
    if not lines:
        raise WaypointError(source, "empty file")
    header = _header(lines[0], source)
    body = _body(lines, header, source)
    wanted = [c for c in (*REQUIRED, *OPTIONAL) if c in header]
    table = _floats(body, [header.index(c) for c in wanted], wanted, source)
    columns = {c: table[:, k] for k, c in enumerate(wanted)}
    for c in OPTIONAL:
        columns.setdefault(c, np.zeros(len(body)))
    _check_values(columns, source, max_gap_m)
    return Waypoints(data, columns)


def _header(line: str, source: str) -> list[str]:
    header = split_fields(line)
    if not header:
        raise WaypointError(source, "first line has no fields", row=1)
    if any(ch.isdigit() for ch in header[0]):
        raise WaypointError(source, f"no ver3 header: first field {header[0]!r} has a digit",
                            row=1)
    if len(header) != count_fields(line):
        raise WaypointError(source, "empty column name in the header", row=1)
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise WaypointError(source, f"header lacks required column(s) {', '.join(missing)}",
                            row=1)
    dupes = sorted({h for h in header if header.count(h) > 1})
    if dupes:
        raise WaypointError(source, f"duplicate column(s) {', '.join(dupes)}", row=1)
    return header


def _body(lines: list[str], header: list[str], source: str) -> list[list[str]]:
    body = []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip(" "):
            raise WaypointError(source, "blank line (the real waypoint_loader refuses the file)",
                                row=i)
        row = split_fields(line)
        if count_fields(line) != len(header) or len(row) != len(header):
            raise WaypointError(source, f"{count_fields(line)} fields ({len(row)} non-empty), "
                                f"header has {len(header)}", row=i)
        body.append(row)
    if len(body) < 2:
        raise WaypointError(source, f"a path needs at least 2 points, got {len(body)}")
    return body


def _floats(body: list[list[str]], idx: list[int], names: list[str], source: str) -> np.ndarray:
    cells = np.array([[row[j] for j in idx] for row in body], dtype=object)
    try:
        table = cells.astype(np.float64)
    except ValueError:
        for i, row in enumerate(cells):
            for k, cell in enumerate(row):
                try:
                    float(cell)
                except ValueError:
                    raise WaypointError(source, f"not a number: {cell!r}", row=i + 2,
                                        column=names[k]) from None
        raise
    bad = ~np.isfinite(table)
    if bad.any():
        i, k = np.argwhere(bad)[0]
        raise WaypointError(source, f"not finite: {body[i][idx[k]]!r}", row=int(i) + 2,
                            column=names[k])
    return table


def _check_values(cols: dict[str, np.ndarray], source: str, max_gap_m: float) -> None:
    checks = [
        ("velocity", (cols["velocity"] < 0) | (cols["velocity"] > MAX_VELOCITY_KMH),
         f"velocity outside 0..{MAX_VELOCITY_KMH:g} km/h"),
        ("change_flag", ~np.isin(cols["change_flag"], FLAG_VALUES["change_flag"]),
         "change_flag must be 0 (straight), 1 (right) or 2 (left)"),
        ("steering_flag", ~np.isin(cols["steering_flag"], FLAG_VALUES["steering_flag"]),
         "steering_flag must be 0 (none), 1 (left), 2 (right), 3 (straight) or 4 (back)"),
        ("yaw", np.abs(cols["yaw"]) > 2 * np.pi + 1e-6, "yaw outside -2π..2π rad"),
    ]
    checks += [(c, (cols[c] != np.round(cols[c])) | (cols[c] < 0) | (cols[c] > 255),
                "flags are integers 0..255 (the loader truncates anything else)")
               for c in ("accel_flag", "stop_flag", "event_flag")]
    for column, bad, reason in checks:
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise WaypointError(source, f"{reason}: {cols[column][i]:g}", row=i + 2,
                                column=column)
    gaps = np.hypot(np.diff(cols["x"]), np.diff(cols["y"]))
    if (gaps > max_gap_m).any():
        i = int(np.flatnonzero(gaps > max_gap_m)[0])
        raise WaypointError(source, f"path not connected: {gaps[i]:.2f} m between points "
                            f"(tolerance {max_gap_m:g} m)", row=i + 3)
