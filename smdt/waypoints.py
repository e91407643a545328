"""A route as an Autoware.AI waypoint file (waypoint_loader ver3: x,y,z,yaw,velocity,change_flag).

Points follow the lanes: each link's driving lane, and between links the connection's internal
lanes through the junction, from the user's position on its first link to the destination
offset on the last, resampled every `spacing_m`. yaw (radians, ENU) is the path's direction at
each point, velocity (km/h) the lane's speed limit capped at the vehicle's v_max, change_flag
the turn of the junction a point lies in (0 straight, 1 right, 2 left; a turnaround counts as a
turn towards the kerb-free side: left where traffic keeps right, right in left-hand traffic).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from smdt.errors import SmdtError
from smdt.roadnet.net import RoadNet

HEADER = "x,y,z,yaw,velocity,change_flag"
COLUMNS = tuple(HEADER.split(","))
_TURN = {"s": 0, "r": 1, "R": 1, "l": 2, "L": 2}


class WaypointError(SmdtError, ValueError):
    """A waypoint file that does not parse as ver3."""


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


@dataclass(frozen=True)
class Waypoints:
    """Rows of a waypoint file: (n, 6) float columns x, y, z, yaw, velocity, change_flag."""

    rows: np.ndarray

    def csv(self) -> bytes:
        lines = [HEADER] + [f"{x:.4f},{y:.4f},{z:.4f},{yaw:.6f},{v:.4f},{int(f)}"
                            for x, y, z, yaw, v, f in self.rows.tolist()]
        return ("\n".join(lines) + "\n").encode()

    def sha256(self) -> str:
        return hashlib.sha256(self.csv()).hexdigest()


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
    return Waypoints(rows)


def parse_waypoints(data: bytes | str) -> np.ndarray:
    """Read a ver3 file (header row, then rows of the header's columns) into (n, 6) floats."""
    text = data.decode() if isinstance(data, bytes) else data
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        raise WaypointError("empty waypoint file")
    header = lines[0].split(",")
    if any(ch.isdigit() for ch in header[0]) or not set(COLUMNS) <= set(header):
        raise WaypointError(f"not a ver3 header (needs {HEADER}): {lines[0]!r}")
    cols = [header.index(c) for c in COLUMNS]
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        fields = line.split(",")
        if len(fields) != len(header):
            raise WaypointError(f"line {n}: {len(fields)} fields, header has {len(header)}")
        try:
            rows.append([float(fields[c]) for c in cols])
        except ValueError as err:
            raise WaypointError(f"line {n}: {err}") from None
    return np.array(rows, dtype=np.float64).reshape(-1, 6)
