"""Class from box shape (Autoware labels), existence probability, and completion of boxes whose
far sides the sensor could not see."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.detector.boxfit import Footprints
from smdt.agents.rsu.detector.detections import Label

Array = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class ShapeRule:
    """Observed long side, short side and height ranges (m) that make a class."""

    label: Label
    length: tuple[float, float]
    width: tuple[float, float]
    height: tuple[float, float]


# First match wins. Ranges are for what a pole-mounted LiDAR sees: a car seen end-on shows
# its full width but only part of its length, hence the second CAR rule.
RULES: tuple[ShapeRule, ...] = (
    ShapeRule(Label.PEDESTRIAN, (0.0, 1.1), (0.0, 0.9), (0.9, 2.2)),
    ShapeRule(Label.BICYCLE, (1.1, 2.3), (0.0, 1.0), (1.0, 2.2)),
    ShapeRule(Label.CAR, (2.3, 6.0), (0.0, 2.6), (0.9, 2.4)),
    ShapeRule(Label.CAR, (1.4, 2.3), (1.0, 2.3), (0.9, 2.4)),
    ShapeRule(Label.BUS, (9.5, 16.0), (0.0, 3.2), (2.6, 4.5)),
    ShapeRule(Label.TRUCK, (5.0, 16.0), (0.0, 3.2), (1.8, 4.5)),
)

# Full-size footprint a truncated box is completed to: (length, width) in m.
TYPICAL_SIZE: dict[Label, tuple[float, float]] = {
    Label.CAR: (4.4, 1.8),
    Label.TRUCK: (7.0, 2.4),
    Label.BUS: (11.0, 2.5),
}
# Completion applies below these fractions of the typical size: a box nearly full size is
# trusted as measured...
TRUNCATED_FRACTION = (0.75, 0.8)
# ... unless the line of sight runs within this angle of the side's axis: then that side's
# far end is hidden (a car seen from behind shows no front), and any shortfall is grown.
HIDDEN_END_DEG = 30.0
END_ON_MAX_LENGTH = 2.3

POINTS_FOR_HALF_CONFIDENCE = 4.0
UNKNOWN_CONFIDENCE = 0.5


def _within(value: Array, bounds: tuple[float, float]) -> NDArray[np.bool_]:
    return (value >= bounds[0]) & (value <= bounds[1])


def classify(
    length: Array, width: Array, height: Array, n_points: NDArray[np.int64]
) -> tuple[NDArray[np.int64], Array]:
    """Label each box by the first shape rule it fits and give it an existence probability.

    The probability rises with the number of points (half at POINTS_FOR_HALF_CONFIDENCE
    points beyond the minimum of one) and is scaled down for shapes no rule explains.
    """
    label = np.full(length.shape[0], int(Label.UNKNOWN), np.int64)
    open_ = np.ones(length.shape[0], bool)
    for rule in RULES:
        hit = (
            open_
            & _within(length, rule.length)
            & _within(width, rule.width)
            & _within(height, rule.height)
        )
        label[hit] = int(rule.label)
        open_ &= ~hit
    points = np.maximum(n_points.astype(np.float64) - 1.0, 0.0)
    support = points / (points + POINTS_FOR_HALF_CONFIDENCE)
    probability = np.where(open_, UNKNOWN_CONFIDENCE, 1.0) * support
    return label, np.clip(probability, 0.01, 0.99)


def complete_boxes(
    boxes: Footprints, label: NDArray[np.int64], sensor_xy: tuple[float, float]
) -> Footprints:
    """Grow truncated vehicle boxes to a typical size, away from the sensor.

    The sensor sees the near sides of a vehicle; a side it did not see lies behind the
    visible one, so the centre moves away from the sensor by half of what was added. A car
    seen end-on (long side no longer than a car is wide) is turned a quarter first: its
    visible long side is its width. A side looked along (within HIDDEN_END_DEG) has its far
    end hidden and grows to the typical size; others grow only when clearly truncated.
    """
    end_on = (label == int(Label.CAR)) & (boxes.length <= END_ON_MAX_LENGTH)
    x, y = boxes.x.copy(), boxes.y.copy()
    size = {
        "length": np.where(end_on, boxes.width, boxes.length),
        "width": np.where(end_on, boxes.length, boxes.width),
    }
    yaw = np.where(end_on, boxes.yaw + np.pi / 2, boxes.yaw)
    yaw = np.where(yaw > np.pi / 2, yaw - np.pi, yaw)
    dx, dy = x - sensor_xy[0], y - sensor_xy[1]
    axes = {"length": (np.cos(yaw), np.sin(yaw)), "width": (-np.sin(yaw), np.cos(yaw))}
    sight = np.hypot(dx, dy) + 1e-9
    hidden_cos = np.cos(np.radians(HIDDEN_END_DEG))
    for cls, full_size in TYPICAL_SIZE.items():
        mine = label == int(cls)
        for side, full, frac in zip(
            ("length", "width"), full_size, TRUNCATED_FRACTION, strict=True
        ):
            ax, ay = axes[side]
            along = (dx * ax + dy * ay) / sight
            limit = np.where(np.abs(along) >= hidden_cos, 1.0, frac) * full
            grow = np.where(mine & (size[side] < limit), full - size[side], 0.0)
            away = np.where(along >= 0, 1.0, -1.0)
            x += away * ax * grow / 2
            y += away * ay * grow / 2
            size[side] = size[side] + grow
    return Footprints(x, y, size["length"], size["width"], yaw)
