"""Records the RSU detector passes between its stages: labels, per-frame detections, tracks.

Labels are the wire schema's (Autoware `ObjectClassification`); nothing else internal.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from smdt.messages import Label

__all__ = ["N_LABELS", "Detections", "Label", "TrackedObject"]


N_LABELS = len(Label)


@dataclass(frozen=True, slots=True)
class Detections:
    """One frame's boxes as columns (one row per object), in a levelled or the map frame.

    x, y, z: box centre (m); yaw: heading of the long side (rad, from +x towards +y, the
    sign of the heading unknown so folded into (-pi/2, pi/2]); length >= width (m); height (m);
    label: `Label` ints; probability: existence probability 0..1; n_points: LiDAR points
    in the cluster; t: mean time of those points (s) — the instant the box was seen.
    """

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    yaw: NDArray[np.float64]
    length: NDArray[np.float64]
    width: NDArray[np.float64]
    height: NDArray[np.float64]
    label: NDArray[np.int64]
    probability: NDArray[np.float64]
    n_points: NDArray[np.int64]
    t: NDArray[np.float64]

    def __len__(self) -> int:
        return int(self.x.shape[0])

    @classmethod
    def empty(cls) -> Detections:
        f, i = np.empty(0, np.float64), np.empty(0, np.int64)
        return cls(f, f, f, f, f, f, f, i, f, i, f)

    @classmethod
    def concat(cls, parts: list[Detections]) -> Detections:
        """All rows of `parts`, in order."""
        return cls(
            **{f.name: np.concatenate([getattr(p, f.name) for p in parts]) for f in fields(cls)}
        )

    def select(self, index: NDArray[np.bool_] | NDArray[np.intp]) -> Detections:
        """The rows picked by a boolean mask or an index array."""
        return Detections(**{f.name: getattr(self, f.name)[index] for f in fields(self)})

    def replace(self, **columns: NDArray[np.generic]) -> Detections:
        """A copy with some columns swapped (same length)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(columns)
        return Detections(**values)


@dataclass(frozen=True, slots=True)
class TrackedObject:
    """One tracked object in the map frame, named as the wire `Object` (smdt.messages) so
    that `Object(**dataclasses.asdict(obj))` converts it.

    track_id: stable per RSU, never reused; label: `Label` int; x, y, z: box centre (m,
    map frame); yaw: heading (rad, map frame, from +x towards +y, in [-pi, pi)); vx, vy:
    velocity (m/s, map frame); length, width, height (m); existence: probability 0..1.
    """

    track_id: int
    label: int
    x: float
    y: float
    z: float
    yaw: float
    vx: float
    vy: float
    length: float
    width: float
    height: float
    existence: float
