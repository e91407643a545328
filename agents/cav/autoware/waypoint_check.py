"""Checks a downloaded Autoware.AI waypoint file (ver3) before it may reach the vehicle.

ver3 (waypoint_loader): a header row of column names, parsed by name; required
x, y, z, yaw, velocity, change_flag; optional steering_flag, accel_flag, stop_flag, event_flag;
every row has as many fields as the header. Beyond the format SMDT also asks for finite values,
a sane velocity (km/h) and change_flag, and a connected path (no jump between consecutive
points larger than `max_gap_m`).
"""

from __future__ import annotations

import csv
import hashlib
import io
from dataclasses import dataclass

import numpy as np

from smdt.errors import SmdtError

REQUIRED = ("x", "y", "z", "yaw", "velocity", "change_flag")
OPTIONAL = ("steering_flag", "accel_flag", "stop_flag", "event_flag")
MAX_VELOCITY_KMH = 200.0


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
    """A validated path: columns by name, (N,) float64 each; `xy` is (N, 2)."""

    columns: dict[str, np.ndarray]
    sha256: str

    @property
    def xy(self) -> np.ndarray:
        return np.column_stack((self.columns["x"], self.columns["y"]))

    def __len__(self) -> int:
        return len(self.columns["x"])

    @property
    def length_m(self) -> float:
        return float(np.hypot(*np.diff(self.xy, axis=0).T).sum())


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def check_digest(data: bytes, expected: str, source: str) -> str:
    """The digest of `data`; a WaypointError when it is not `expected`."""
    got = sha256_hex(data)
    if expected and got != expected.lower():
        raise WaypointError(source, f"sha256 mismatch: expected {expected}, got {got}")
    return got


def parse_ver3(data: bytes, source: str, *, max_gap_m: float = 5.0,
               expected_sha256: str = "") -> Waypoints:
    """Validate ver3 CSV bytes; any problem is a WaypointError naming where it is."""
    digest = check_digest(data, expected_sha256, source)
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
    return Waypoints(columns=columns, sha256=digest)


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
