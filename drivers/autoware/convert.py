"""Autoware messages -> SMDT values: perception to wire Objects, localization to poses and speed.

Pure functions of the decoded rosbags messages. Geometry is vectorised over a message's objects
with scipy's Rotation. Autoware gives an object's twist in the object's own frame (x along its
heading), so velocities are rotated by the object's orientation in the map frame; objects in
any frame other than the map need the sensor's pose in the map (the RSU pose of the config).
"""

from __future__ import annotations

import hashlib
import math
import re
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Literal, NamedTuple

import msgspec
import numpy as np
from scipy.spatial.transform import Rotation

from smdt.config import Pose
from smdt.drivers.autoware.errors import MapFrameError
from smdt.messages import MAX_OBJECTS, Label, Object

MAP_FRAME = "map"
_SHAPE_CYLINDER, _SHAPE_POLYGON = 1, 2
_LABELS = frozenset(int(label) for label in Label)
_AT_FIELD = re.compile(r"at `\$\.(\w+)`")


class Transform(NamedTuple):
    """A rigid transform sensor -> map: rotate, then translate."""

    rotation: Rotation
    translation: np.ndarray

    @classmethod
    def of(cls, pose: Pose) -> Transform:
        """From a config pose (degrees; ROS convention: roll about x, pitch y, yaw z)."""
        rotation = Rotation.from_euler(
            "xyz", [pose.roll_deg, pose.pitch_deg, pose.yaw_deg], degrees=True)
        return cls(rotation, np.array([pose.x, pose.y, pose.z], dtype=float))


class VehiclePose(NamedTuple):
    x: float
    y: float
    z: float
    yaw: float  # rad, in the map frame
    stamp: float  # s, the message header's stamp
    speed: float | None = None  # m/s, when the message carries a twist


class Velocity(NamedTuple):
    longitudinal: float
    lateral: float
    heading_rate: float
    stamp: float

    @property
    def speed(self) -> float:
        return math.hypot(self.longitudinal, self.lateral)


@dataclass(frozen=True)
class Converted:
    """Objects of one perception message that fit the wire schema, and what was dropped."""

    objects: list[Object]
    stamp: float
    frame_id: str
    dropped: Counter[str] = field(default_factory=Counter)  # reason (field name) -> count


def seconds(stamp: Any) -> float:
    """builtin_interfaces/Time -> seconds."""
    return stamp.sec + stamp.nanosec * 1e-9


def yaw_of(q: Any) -> float:
    """Heading (rotation about z) of a geometry_msgs/Quaternion."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def track_id_of(uuid: bytes) -> int:
    """A stable 63-bit id for a tracker's 16-byte UUID (same UUID, same id, in every process)."""
    return int.from_bytes(hashlib.blake2b(bytes(uuid), digest_size=8).digest(), "big") >> 1


def _extent(shape: Any) -> tuple[float, float, float]:
    d = shape.dimensions
    if shape.type == _SHAPE_CYLINDER:  # x is the diameter
        return d.x, d.x, d.z
    if shape.type == _SHAPE_POLYGON:
        points = shape.footprint.points
        if not points:
            return 0.0, 0.0, d.z
        xs = [p.x for p in points]
        ys = [p.y for p in points]
        return max(xs) - min(xs), max(ys) - min(ys), d.z
    return d.x, d.y, d.z


def _label(classification: list[Any]) -> int:
    if not classification:
        return Label.UNKNOWN
    best = max(classification, key=lambda c: c.probability)
    return best.label if best.label in _LABELS else Label.UNKNOWN


def _rotations(quats: np.ndarray) -> tuple[Rotation, np.ndarray]:
    """Rotations for (n, 4) x,y,z,w quaternions; zero ones (orientation unavailable) become the
    identity, non-finite ones too but are flagged."""
    norms = np.linalg.norm(quats, axis=1)
    bad = ~np.isfinite(norms)
    unset = bad | (norms < 1e-9)
    quats = np.where(unset[:, None], [0.0, 0.0, 0.0, 1.0], quats)
    return Rotation.from_quat(quats), bad


def convert_objects(msg: Any, *, sensor_pose: Pose | None = None, map_frame: str = MAP_FRAME,
                    twist_frame: Literal["object", "header"] = "object") -> Converted:
    """TrackedObjects or DetectedObjects -> wire Objects in the map frame.

    Track ids: tracked objects get `track_id_of(object_id)`; detected ones their index in the
    message. Objects that the wire schema's bounds reject are dropped and counted by field.
    """
    frame_id = msg.header.frame_id
    stamp = seconds(msg.header.stamp)
    transform = None
    if frame_id != map_frame:
        if sensor_pose is None:
            raise MapFrameError(frame_id, f"not {map_frame!r} and no sensor pose to bring it there")
        transform = Transform.of(sensor_pose)
    items = msg.objects
    out = Converted([], stamp, frame_id)
    if not items:
        return out
    tracked = hasattr(items[0], "object_id")
    pos, quat, lin = _kinematics(items, tracked)
    orientation, bad_orientation = _rotations(quat)
    if transform is not None:
        pos = transform.rotation.apply(pos) + transform.translation
        orientation = transform.rotation * orientation
    n = len(items)
    matrices = orientation.as_matrix().reshape(n, 3, 3)
    yaws = np.arctan2(matrices[:, 1, 0], matrices[:, 0, 0])
    if twist_frame == "object":
        vel = orientation.apply(lin).reshape(n, 3)
    else:
        vel = transform.rotation.apply(lin).reshape(n, 3) if transform is not None else lin
    for i, item in enumerate(items):
        if bad_orientation[i]:
            out.dropped["yaw"] += 1
            continue
        _append_object(out, item, track_id_of(item.object_id.uuid) if tracked else i,
                       pos[i], yaw=yaws[i], vel=vel[i])
    return out


def _kinematics(items: Any, tracked: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions (n, 3), orientation quaternions (n, 4) and linear twists (n, 3) of the
    objects; a detected object without a twist moves at zero."""
    n = len(items)
    pos, quat, lin = np.empty((n, 3)), np.empty((n, 4)), np.empty((n, 3))
    for i, item in enumerate(items):
        kin = item.kinematics
        p = kin.pose_with_covariance.pose
        pos[i] = (p.position.x, p.position.y, p.position.z)
        quat[i] = (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w)
        v = kin.twist_with_covariance.twist.linear
        lin[i] = (v.x, v.y, v.z) if tracked or kin.has_twist else (0.0, 0.0, 0.0)
    return pos, quat, lin


def _append_object(out: Converted, item: Any, track_id: int, pos: np.ndarray, *, yaw: float,
                   vel: np.ndarray) -> None:
    """One object onto `out` as a wire Object, or counted under the field the schema refuses."""
    length, width, height = _extent(item.shape)
    fields = {
        "track_id": track_id,
        "label": _label(item.classification),
        "x": pos[0], "y": pos[1], "z": pos[2], "yaw": yaw,
        "vx": vel[0], "vy": vel[1],
        "length": length, "width": width, "height": height,
        "existence": item.existence_probability,
    }
    try:
        obj = msgspec.convert({k: float(v) if isinstance(v, np.floating) else v
                               for k, v in fields.items()}, Object)
    except msgspec.ValidationError as err:
        where = _AT_FIELD.search(str(err))
        out.dropped[where.group(1) if where else "object"] += 1
        return
    if len(out.objects) == MAX_OBJECTS:
        out.dropped["max_objects"] += 1
        return
    out.objects.append(obj)


def _check_map(frame_id: str, map_frame: str) -> None:
    if frame_id not in (map_frame, ""):
        raise MapFrameError(frame_id, f"localization is expected in {map_frame!r}")


def pose_from_ndt(msg: Any, *, map_frame: str = MAP_FRAME) -> VehiclePose:
    """geometry_msgs/PoseWithCovarianceStamped (NDT) -> pose, without speed."""
    _check_map(msg.header.frame_id, map_frame)
    p = msg.pose.pose
    return VehiclePose(p.position.x, p.position.y, p.position.z, yaw_of(p.orientation),
                       seconds(msg.header.stamp))


def pose_from_odometry(msg: Any, *, map_frame: str = MAP_FRAME) -> VehiclePose:
    """nav_msgs/Odometry (/localization/kinematic_state) -> pose and speed (twist in base_link)."""
    _check_map(msg.header.frame_id, map_frame)
    p = msg.pose.pose
    v = msg.twist.twist.linear
    return VehiclePose(p.position.x, p.position.y, p.position.z, yaw_of(p.orientation),
                       seconds(msg.header.stamp), math.hypot(v.x, v.y))


def velocity_from_report(msg: Any) -> Velocity:
    """autoware_vehicle_msgs/VelocityReport -> velocity (m/s, rad/s)."""
    return Velocity(float(msg.longitudinal_velocity), float(msg.lateral_velocity),
                    float(msg.heading_rate), seconds(msg.header.stamp))
