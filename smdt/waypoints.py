"""Autoware.AI waypoint files (waypoint_loader / waypoint_saver ver3): writing one for a route,
and the strict check a file passes before it may reach the vehicle.

ver3 is a header row of column names, parsed by name: x, y, z, yaw, velocity, change_flag
required, steering_flag, accel_flag, stop_flag, event_flag optional; every row has as many
fields as the header. Beyond the format SMDT asks for finite values, a sane velocity (km/h) and
change_flag, and a connected path (no jump between consecutive points over `max_gap_m`).

The writer's points follow the lanes: each link's driving lane, and between links the
connection's internal lanes through the junction, from the user's position on its first link
to the destination offset on the last, resampled every `spacing_m`. yaw (radians, ENU) is the
path's direction at each point, velocity (km/h) the lane's speed limit capped at the vehicle's
v_max, change_flag the turn of the junction a point lies in (0 straight, 1 right, 2 left; a
turnaround counts as a turn towards the kerb-free side: left where traffic keeps right, right
in left-hand traffic).
"""

from __future__ import annotations

import csv
import hashlib
import io
from dataclasses import dataclass

import numpy as np

from smdt.errors import SmdtError
from smdt.roadnet.net import RoadNet

REQUIRED = ("x", "y", "z", "yaw", "velocity", "change_flag")
OPTIONAL = ("steering_flag", "accel_flag", "stop_flag", "event_flag")
HEADER = ",".join(REQUIRED)
MAX_VELOCITY_KMH = 200.0
_TURN = {"s": 0, "r": 1, "R": 1, "l": 2, "L": 2}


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
    def from_rows(cls, rows: np.ndarray) -> Waypoints:
        """The file for (N, 6) rows x, y, z, yaw, velocity, change_flag."""
        lines = [HEADER] + [f"{x:.4f},{y:.4f},{z:.4f},{yaw:.6f},{v:.4f},{int(f)}"
                            for x, y, z, yaw, v, f in rows.tolist()]
        columns = {c: rows[:, k] for k, c in enumerate(REQUIRED)}
        columns.update({c: np.zeros(len(rows)) for c in OPTIONAL})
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


def turn_flag(direction: str, lefthand: bool) -> int:
    if direction in ("t", "T"):
        return 1 if lefthand else 2
    return _TURN.get(direction, 0)


def _cut(shape: np.ndarray, scale_len: float, start: float, stop: float) -> np.ndarray:
    """Part of a polyline between two offsets given in SUMO length units (scaled to the shape)."""
    seg = np.hypot(*np.diff(shape, axis=0).T)
    cum = np.concatenate(([0.0], np.cumsum(seg)))
    if cum[-1] <= 0:
        return shape[:1]
    k = cum[-1] / scale_len if scale_len > 0 else 1.0
    a, b = np.clip(start * k, 0, cum[-1]), np.clip(stop * k, 0, cum[-1])
    inner = (cum > a) & (cum < b)
    xs = np.concatenate(([np.interp(a, cum, shape[:, 0])], shape[inner, 0],
                         [np.interp(b, cum, shape[:, 0])]))
    ys = np.concatenate(([np.interp(a, cum, shape[:, 1])], shape[inner, 1],
                         [np.interp(b, cum, shape[:, 1])]))
    return np.column_stack([xs, ys])


def build_waypoints(net: RoadNet, links: np.ndarray, *, start_offset: float, end_offset: float,
                    spacing_m: float, v_max_kmh: float, v_free: np.ndarray | None = None
                    ) -> Waypoints:
    """Waypoints along `links` (link indices) from `start_offset` on the first link to
    `end_offset` on the last; `v_free` (m/s per link) defaults to the network's speed limits."""
    links = np.asarray(links, dtype=np.int64)
    speeds = net.link_v_free if v_free is None else np.asarray(v_free)
    pieces: list[tuple[np.ndarray, float, int]] = []  # (polyline, speed m/s, flag)
    conns = net.connection(links[:-1], links[1:]) if links.size > 1 else np.zeros(0, np.int64)
    for k, link in enumerate(links.tolist()):
        length = float(net.link_length[link])
        a = start_offset if k == 0 else 0.0
        b = end_offset if k == links.size - 1 else length
        pieces.append((_cut(net.link_shape(link), length, a, b), float(speeds[link]), 0))
        if k < conns.size:
            c = int(conns[k])
            via = net.conn_shape(c)
            flag = turn_flag(str(net.conn_dir[c]), net.lefthand)
            if via.shape[0] >= 2:
                t, s = float(net.conn_via_time[c]), float(net.conn_via_length[c])
                v = min(s / t if t > 0 else speeds[link], float(speeds[links[k + 1]]))
                pieces.append((via, v, flag))
            else:  # a junction without internal lanes: flag the first point of the next link
                pieces.append((net.link_shape(int(links[k + 1]))[:1], float(speeds[link]), flag))
    return _resample(pieces, spacing_m, v_max_kmh)


def _resample(pieces: list[tuple[np.ndarray, float, int]], spacing_m: float,
              v_max_kmh: float) -> Waypoints:
    pts = np.vstack([p for p, _, _ in pieces])
    speed = np.concatenate([np.full(len(p), v) for p, v, _ in pieces])
    flag = np.concatenate([np.full(len(p), f) for p, _, f in pieces])
    step = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.r_[step > 1e-6, True]  # pieces share end points: the next piece's start stays
    pts, speed, flag = pts[keep], speed[keep], flag[keep]
    cum = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))))
    total = cum[-1]
    s = np.arange(0.0, total, spacing_m) if total > 0 else np.zeros(1)
    if total > 0 and total - s[-1] > 1e-6:
        s = np.append(s, total)
    x, y = np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])
    # attributes of the polyline vertex at or before each sample
    idx = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(cum) - 1)
    if s.size > 1:
        dx, dy = np.gradient(x), np.gradient(y)
    else:
        dx, dy = np.ones(1), np.zeros(1)
    yaw = np.arctan2(dy, dx)
    velocity = np.minimum(speed[idx] * 3.6, v_max_kmh)
    rows = np.column_stack([x, y, np.zeros_like(x), yaw, velocity, flag[idx].astype(float)])
    return Waypoints.from_rows(rows)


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
    rows = [r for r in csv.reader(io.StringIO(text)) if r and any(f.strip() for f in r)]
    if not rows:
        raise WaypointError(source, "empty file")
    header = [h.strip() for h in rows[0]]
    if any(ch.isdigit() for ch in header[0]):
        raise WaypointError(source, f"no ver3 header: first field {header[0]!r} has a digit",
                            row=1)
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise WaypointError(source, f"header lacks required column(s) {', '.join(missing)}",
                            row=1)
    dupes = sorted({h for h in header if header.count(h) > 1})
    if dupes:
        raise WaypointError(source, f"duplicate column(s) {', '.join(dupes)}", row=1)
    body = rows[1:]
    if len(body) < 2:
        raise WaypointError(source, f"a path needs at least 2 points, got {len(body)}")
    for i, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise WaypointError(source, f"{len(row)} fields, header has {len(header)}", row=i)
    wanted = [c for c in (*REQUIRED, *OPTIONAL) if c in header]
    table = _floats(body, [header.index(c) for c in wanted], wanted, source)
    columns = {c: table[:, k] for k, c in enumerate(wanted)}
    for c in OPTIONAL:
        columns.setdefault(c, np.zeros(len(body)))
    _check_values(columns, source, max_gap_m)
    return Waypoints(data, columns)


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
    checks = (
        ("velocity", (cols["velocity"] < 0) | (cols["velocity"] > MAX_VELOCITY_KMH),
         f"velocity outside 0..{MAX_VELOCITY_KMH:g} km/h"),
        ("change_flag", ~np.isin(cols["change_flag"], (0, 1, 2)),
         "change_flag must be 0 (straight), 1 (right) or 2 (left)"),
        ("yaw", np.abs(cols["yaw"]) > 2 * np.pi + 1e-6, "yaw outside -2π..2π rad"),
    )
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
