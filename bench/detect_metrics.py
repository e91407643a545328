"""Scoring boxes and tracks against the point-cloud stand-in's ground truth, by class and range."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from smdt.agents.rsu.detector.detections import Label
from smdt.fakes.lidar.point_cloud import SceneObject

CLASSES: dict[str, Label] = {
    "car": Label.CAR,
    "pedestrian": Label.PEDESTRIAN,
    "cyclist": Label.BICYCLE,
}
BANDS: tuple[tuple[float, float], ...] = ((0.0, 25.0), (25.0, 50.0), (50.0, 75.0))
# A box further than this from an object's centre is not a detection of it (m).
MATCH_RADIUS = {Label.CAR: 2.0, Label.PEDESTRIAN: 1.0, Label.BICYCLE: 1.5}
# An object with fewer LiDAR points on it is occluded and not expected to be found.
MIN_VISIBLE_POINTS = 10


@dataclass(frozen=True, slots=True)
class Boxes:
    """What is scored: centres (m), yaw (rad), labels, velocities (m/s, zero for boxes),
    ids (-1 for boxes)."""

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    yaw: NDArray[np.float64]
    label: NDArray[np.int64]
    vx: NDArray[np.float64]
    vy: NDArray[np.float64]
    ids: NDArray[np.int64]


@dataclass(slots=True)
class Cell:
    """Tallies of one class in one range band."""

    visible: int = 0
    occluded: int = 0
    found: int = 0
    found_any_class: int = 0
    errors: list[float] = field(default_factory=list)
    yaw_errors: list[float] = field(default_factory=list)
    speed_errors: list[float] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        def stat(values: list[float], q: float) -> float | None:
            return float(np.quantile(values, q)) if values else None

        return {
            "visible": self.visible,
            "occluded": self.occluded,
            "recall": self.found / self.visible if self.visible else None,
            "recall_any_class": self.found_any_class / self.visible if self.visible else None,
            "pos_err_mean_m": float(np.mean(self.errors)) if self.errors else None,
            "pos_err_p95_m": stat(self.errors, 0.95),
            "yaw_err_p95_deg": stat(self.yaw_errors, 0.95),
            "speed_err_mean_mps": float(np.mean(self.speed_errors)) if self.speed_errors else None,
            "speed_err_p95_mps": stat(self.speed_errors, 0.95),
        }


def _match(
    tx: NDArray[np.float64], ty: NDArray[np.float64], bx: NDArray[np.float64],
    by: NDArray[np.float64], radius: NDArray[np.float64],
) -> dict[int, int]:  # fmt: skip
    """Optimal one-to-one truth -> box matching within each truth's radius."""
    if tx.size == 0 or bx.size == 0:
        return {}
    dist = np.hypot(tx[:, None] - bx[None, :], ty[:, None] - by[None, :])
    ok = dist <= radius[:, None]
    rows, cols = linear_sum_assignment(np.where(ok, dist, 1e6))
    return {int(r): int(c) for r, c in zip(rows, cols, strict=True) if ok[r, c]}


def _axis_error_deg(a: float, b: float, directed: bool) -> float:
    period = 2 * math.pi if directed else math.pi
    d = (a - b + period / 2) % period - period / 2
    return abs(math.degrees(d))


@dataclass(slots=True)
class Scorer:
    """Accumulates per-class, per-band tallies over frames; `ids` tracks identity switches."""

    sensor_xy: tuple[float, float]
    directed_yaw: bool = False
    cells: dict[tuple[str, int], Cell] = field(default_factory=dict)
    last_id: dict[int, int] = field(default_factory=dict)
    id_switches: int = 0

    def add(self, truth: list[SceneObject], points_on: NDArray[np.int64], boxes: Boxes) -> None:
        """Score one frame: truth objects (with the points that fell on each) against boxes."""
        keep = [i for i, o in enumerate(truth) if o.label in MATCH_RADIUS]
        tx = np.array([truth[i].x for i in keep])
        ty = np.array([truth[i].y for i in keep])
        radius = np.array([MATCH_RADIUS[Label(truth[i].label)] for i in keep])
        seen = np.array([points_on[i] >= MIN_VISIBLE_POINTS for i in keep], bool)
        any_match = _match(tx[seen], ty[seen], boxes.x, boxes.y, radius[seen])
        visible_ids = np.flatnonzero(seen)
        matched_any = {int(visible_ids[r]) for r in any_match}
        for name, label in CLASSES.items():
            mine = np.array([truth[i].label == label for i in keep], bool)
            same = boxes.label == label
            cls_rows = np.flatnonzero(mine & seen)
            pairs = _match(tx[cls_rows], ty[cls_rows], boxes.x[same], boxes.y[same],
                           radius[cls_rows])  # fmt: skip
            box_index = np.flatnonzero(same)
            for row in np.flatnonzero(mine):
                obj = truth[keep[row]]
                rng = math.hypot(obj.x - self.sensor_xy[0], obj.y - self.sensor_xy[1])
                band = next((k for k, (lo, hi) in enumerate(BANDS) if lo <= rng < hi), None)
                if band is None:
                    continue
                cell = self.cells.setdefault((name, band), Cell())
                if not seen[row]:
                    cell.occluded += 1
                    continue
                cell.visible += 1
                cell.found_any_class += int(row in matched_any)
                where = np.flatnonzero(cls_rows == row)
                if where.size == 0 or int(where[0]) not in pairs:
                    continue
                b = int(box_index[pairs[int(where[0])]])
                cell.found += 1
                cell.errors.append(math.hypot(boxes.x[b] - obj.x, boxes.y[b] - obj.y))
                if label == Label.CAR:
                    cell.yaw_errors.append(
                        _axis_error_deg(float(boxes.yaw[b]), obj.yaw, self.directed_yaw)
                    )
                cell.speed_errors.append(math.hypot(boxes.vx[b] - obj.vx, boxes.vy[b] - obj.vy))
                self._identity(keep[row], int(boxes.ids[b]))

    def _identity(self, truth_index: int, track_id: int) -> None:
        if track_id < 0:
            return
        before = self.last_id.get(truth_index)
        if before is not None and before != track_id:
            self.id_switches += 1
        self.last_id[truth_index] = track_id

    def summary(self) -> dict[str, dict[str, dict[str, Any]]]:
        out: dict[str, dict[str, dict[str, Any]]] = {}
        for name in CLASSES:
            out[name] = {
                f"{lo:.0f}-{hi:.0f}": self.cells.get((name, k), Cell()).summary()
                for k, (lo, hi) in enumerate(BANDS)
            }
        return out
