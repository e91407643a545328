"""The RSU sensor's pose in the map frame, and transforms of points and objects through it."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

Array = NDArray[np.float64]


@dataclass(frozen=True)
class SensorPose:
    """Sensor origin (x, y, z in m, map frame) and attitude in degrees.

    REP-103 convention: roll about x, then pitch about y, then yaw about z, all fixed
    axes (R = Rz(yaw) Ry(pitch) Rx(roll)); positive pitch tilts the sensor's x axis down.
    """

    x: float
    y: float
    z: float
    yaw_deg: float = 0.0
    pitch_deg: float = 0.0
    roll_deg: float = 0.0

    def __post_init__(self) -> None:
        for name in ("x", "y", "z", "yaw_deg", "pitch_deg", "roll_deg"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"SensorPose.{name} must be finite")
        if abs(self.pitch_deg) >= 80 or abs(self.roll_deg) >= 80:
            raise ValueError("SensorPose pitch and roll must be within +-80 degrees")

    @cached_property
    def rotation(self) -> Array:
        """3x3 matrix taking sensor-frame vectors to map-frame vectors."""
        angles = [self.yaw_deg, self.pitch_deg, self.roll_deg]
        return Rotation.from_euler("ZYX", angles, degrees=True).as_matrix()

    @cached_property
    def translation(self) -> Array:
        return np.array([self.x, self.y, self.z])

    @cached_property
    def _plane_inverse(self) -> Array:
        # Horizontal part of R restricted to the sensor's x-y plane, inverted: maps map-frame
        # ground vectors back to the sensor-plane vectors that produced them.
        return np.linalg.inv(self.rotation[:2, :2])

    def columns_to_map(self, x: Array, y: Array, z: Array) -> tuple[Array, Array, Array]:
        """Sensor-frame point coordinates -> map-frame coordinates, column by column.

        Element-wise on purpose: a large (n, 3) @ (3, 3) product goes to a multi-threaded
        BLAS that stalls when the cores are shared (measured 70x slower here).
        """
        r, t = self.rotation, self.translation
        return (
            r[0, 0] * x + r[0, 1] * y + r[0, 2] * z + t[0],
            r[1, 0] * x + r[1, 1] * y + r[1, 2] * z + t[1],
            r[2, 0] * x + r[2, 1] * y + r[2, 2] * z + t[2],
        )

    def columns_to_sensor(self, x: Array, y: Array, z: Array) -> tuple[Array, Array, Array]:
        """Map-frame point coordinates -> sensor-frame coordinates, column by column."""
        r, t = self.rotation, self.translation
        dx, dy, dz = x - t[0], y - t[1], z - t[2]
        return (
            r[0, 0] * dx + r[1, 0] * dy + r[2, 0] * dz,
            r[0, 1] * dx + r[1, 1] * dy + r[2, 1] * dz,
            r[0, 2] * dx + r[1, 2] * dy + r[2, 2] * dz,
        )

    def points_to_map(self, points: Array) -> Array:
        """(n, 3) sensor-frame points -> (n, 3) map-frame points."""
        return np.column_stack(self.columns_to_map(points[:, 0], points[:, 1], points[:, 2]))

    def points_to_sensor(self, points: Array) -> Array:
        """(n, 3) map-frame points -> (n, 3) sensor-frame points."""
        return np.column_stack(self.columns_to_sensor(points[:, 0], points[:, 1], points[:, 2]))

    def objects_to_map(
        self, position: Array, yaw: Array, velocity: Array
    ) -> tuple[Array, Array, Array]:
        """Object centres (n, 3), yaw (n,) in rad and planar velocities (n, 2) from the
        sensor to the map frame.

        Headings and velocities are vectors in the sensor's x-y plane; their map values are
        the horizontal part of the rotated vector (objects move on the ground).
        """
        rot = self.rotation[:2, :2]
        hx, hy = rot @ np.vstack((np.cos(yaw), np.sin(yaw)))
        return self.points_to_map(position), np.arctan2(hy, hx), (rot @ velocity.T).T

    def objects_to_sensor(
        self, position: Array, yaw: Array, velocity: Array
    ) -> tuple[Array, Array, Array]:
        """The exact inverse of `objects_to_map`."""
        inv = self._plane_inverse
        hx, hy = inv @ np.vstack((np.cos(yaw), np.sin(yaw)))
        return self.points_to_sensor(position), np.arctan2(hy, hx), (inv @ velocity.T).T
