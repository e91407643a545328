"""Autoware topics, types, and messages built from plain values (ready for AutowareBridge.publish).

The inverse of autoware_convert: the routing client builds its requests here, and the fake
Autoware its perception and localization output from values a test or a SUMO world gives.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, Final, NamedTuple

import numpy as np
from scipy.spatial.transform import Rotation

from smdt.config import Pose
from smdt.drivers.autoware.convert import MAP_FRAME, Transform
from smdt.drivers.autoware.types import new
from smdt.messages import Object

# Topics (Autoware Universe) and their types.
TRACKED_OBJECTS_TOPIC: Final = "/perception/object_recognition/tracking/objects"
DETECTED_OBJECTS_TOPIC: Final = "/perception/object_recognition/detection/objects"
NDT_POSE_TOPIC: Final = "/localization/pose_estimator/pose_with_covariance"
KINEMATIC_STATE_TOPIC: Final = "/localization/kinematic_state"
VELOCITY_TOPIC: Final = "/vehicle/status/velocity_status"
ROUTE_STATE_TOPIC: Final = "/api/routing/state"
SET_ROUTE_POINTS: Final = "/api/routing/set_route_points"
CHANGE_ROUTE_POINTS: Final = "/api/routing/change_route_points"
CLEAR_ROUTE: Final = "/api/routing/clear_route"
OPERATION_MODE_TOPIC: Final = "/api/operation_mode/state"
CHANGE_TO_STOP: Final = "/api/operation_mode/change_to_stop"
CHANGE_TO_AUTONOMOUS: Final = "/api/operation_mode/change_to_autonomous"

TRACKED_OBJECTS: Final = "autoware_perception_msgs/msg/TrackedObjects"
DETECTED_OBJECTS: Final = "autoware_perception_msgs/msg/DetectedObjects"
POSE_WITH_COVARIANCE_STAMPED: Final = "geometry_msgs/msg/PoseWithCovarianceStamped"
ODOMETRY: Final = "nav_msgs/msg/Odometry"
VELOCITY_REPORT: Final = "autoware_vehicle_msgs/msg/VelocityReport"
ROUTE_STATE: Final = "autoware_adapi_v1_msgs/msg/RouteState"
SET_ROUTE_POINTS_SRV: Final = "autoware_adapi_v1_msgs/srv/SetRoutePoints"  # also change_...
CLEAR_ROUTE_SRV: Final = "autoware_adapi_v1_msgs/srv/ClearRoute"
OPERATION_MODE_STATE: Final = "autoware_adapi_v1_msgs/msg/OperationModeState"
CHANGE_OPERATION_MODE_SRV: Final = "autoware_adapi_v1_msgs/srv/ChangeOperationMode"

_AVAILABLE = 2  # orientation_availability
_BOUNDING_BOX = 0


class MapPose(NamedTuple):
    """A pose in the map frame: position (m) and heading (rad)."""

    x: float
    y: float
    z: float = 0.0
    yaw: float = 0.0


def time_msg(stamp: float) -> Any:
    sec = math.floor(stamp)
    return new("builtin_interfaces/msg/Time", sec=sec, nanosec=min(int((stamp - sec) * 1e9),
                                                                   999_999_999))


def header(stamp: float, frame_id: str = MAP_FRAME) -> Any:
    return new("std_msgs/msg/Header", stamp=time_msg(stamp), frame_id=frame_id)


def _vector(kind: str, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> Any:
    return new(kind, x=float(x), y=float(y), z=float(z))


def _quaternion(q: Sequence[float]) -> Any:
    return new("geometry_msgs/msg/Quaternion", x=float(q[0]), y=float(q[1]), z=float(q[2]),
               w=float(q[3]))


def pose_msg(p: MapPose) -> Any:
    """geometry_msgs/Pose with a heading-only orientation."""
    return new("geometry_msgs/msg/Pose", position=_vector("geometry_msgs/msg/Point", p.x, p.y, p.z),
               orientation=_quaternion((0.0, 0.0, math.sin(p.yaw / 2), math.cos(p.yaw / 2))))


def _with_cov(kind: str, name: str, value: Any) -> Any:
    return new(kind, **{name: value}, covariance=np.zeros(36, dtype=np.float64))


def _twist(vx: float, vy: float = 0.0, yaw_rate: float = 0.0) -> Any:
    twist = new("geometry_msgs/msg/Twist", linear=_vector("geometry_msgs/msg/Vector3", vx, vy),
                angular=_vector("geometry_msgs/msg/Vector3", 0.0, 0.0, yaw_rate))
    return _with_cov("geometry_msgs/msg/TwistWithCovariance", "twist", twist)


def pose_with_covariance_stamped(p: MapPose, stamp: float, frame_id: str = MAP_FRAME) -> Any:
    """What NDT publishes on /localization/pose_estimator/pose_with_covariance."""
    return new(POSE_WITH_COVARIANCE_STAMPED, header=header(stamp, frame_id),
               pose=_with_cov("geometry_msgs/msg/PoseWithCovariance", "pose", pose_msg(p)))


def odometry(p: MapPose, speed: float, stamp: float, *, yaw_rate: float = 0.0,
             frame_id: str = MAP_FRAME, child_frame_id: str = "base_link") -> Any:
    """What /localization/kinematic_state carries: pose in the map, twist in base_link."""
    return new(ODOMETRY, header=header(stamp, frame_id), child_frame_id=child_frame_id,
               pose=_with_cov("geometry_msgs/msg/PoseWithCovariance", "pose", pose_msg(p)),
               twist=_twist(speed, 0.0, yaw_rate))


def velocity_report(longitudinal: float, stamp: float, *, lateral: float = 0.0,
                    heading_rate: float = 0.0, frame_id: str = "base_link") -> Any:
    return new(VELOCITY_REPORT, header=header(stamp, frame_id),
               longitudinal_velocity=float(longitudinal), lateral_velocity=float(lateral),
               heading_rate=float(heading_rate))


def route_state(state: int, stamp: float) -> Any:
    return new(ROUTE_STATE, stamp=time_msg(stamp), state=int(state))


def response_status(success: bool, code: int = 0, message: str = "") -> Any:
    return new("autoware_adapi_v1_msgs/msg/ResponseStatus", success=success, code=int(code),
               message=message)


def route_points_request(goal: MapPose, waypoints: Sequence[MapPose], stamp: float, *,
                         allow_goal_modification: bool = False,
                         frame_id: str = MAP_FRAME) -> Any:
    """Request of set_route_points and change_route_points (both SetRoutePoints)."""
    return new(f"{SET_ROUTE_POINTS_SRV}_Request", header=header(stamp, frame_id),
               option=new("autoware_adapi_v1_msgs/msg/RouteOption",
                          allow_goal_modification=allow_goal_modification),
               goal=pose_msg(goal), waypoints=[pose_msg(w) for w in waypoints])


def route_points_response(status: Any) -> Any:
    return new(f"{SET_ROUTE_POINTS_SRV}_Response", status=status)


def clear_route_request() -> Any:
    return new(f"{CLEAR_ROUTE_SRV}_Request", structure_needs_at_least_one_member=0)


def clear_route_response(status: Any) -> Any:
    return new(f"{CLEAR_ROUTE_SRV}_Response", status=status)


def operation_mode_state(mode: int, stamp: float, *, control: bool = True,
                         in_transition: bool = False, stop: bool = True,
                         autonomous: bool = False, local: bool = False,
                         remote: bool = False) -> Any:
    """What /api/operation_mode/state carries (flags: is_<mode>_mode_available)."""
    return new(OPERATION_MODE_STATE, stamp=time_msg(stamp), mode=int(mode),
               is_autoware_control_enabled=control, is_in_transition=in_transition,
               is_stop_mode_available=stop, is_autonomous_mode_available=autonomous,
               is_local_mode_available=local, is_remote_mode_available=remote)


def change_operation_mode_request() -> Any:
    return new(f"{CHANGE_OPERATION_MODE_SRV}_Request", structure_needs_at_least_one_member=0)


def change_operation_mode_response(status: Any) -> Any:
    return new(f"{CHANGE_OPERATION_MODE_SRV}_Response", status=status)


def _to_frame(frame_id: str, sensor_pose: Pose | None) -> Transform | None:
    if frame_id == MAP_FRAME:
        return None
    if sensor_pose is None:
        raise ValueError(f"objects in frame {frame_id!r} need the sensor_pose of that frame")
    return Transform.of(sensor_pose)


def _object_parts(obj: Object, to_frame: Transform | None) -> tuple[Any, Any, Any]:
    """(pose with covariance, twist with covariance, shape) of one wire object."""
    heading = Rotation.from_euler("z", obj.yaw)
    position = np.array([obj.x, obj.y, obj.z])
    orientation = heading
    if to_frame is not None:  # map -> sensor: the inverse of the sensor's pose
        inverse = to_frame.rotation.inv()
        position = inverse.apply(position - to_frame.translation)
        orientation = inverse * heading
    pose = new("geometry_msgs/msg/Pose",
               position=_vector("geometry_msgs/msg/Point", *position),
               orientation=_quaternion(orientation.as_quat()))
    v_object = heading.inv().apply([obj.vx, obj.vy, 0.0])  # Autoware: twist in the object frame
    shape = new("autoware_perception_msgs/msg/Shape", type=_BOUNDING_BOX,
                footprint=new("geometry_msgs/msg/Polygon", points=[]),
                dimensions=_vector("geometry_msgs/msg/Vector3", obj.length, obj.width,
                                   obj.height))
    return (_with_cov("geometry_msgs/msg/PoseWithCovariance", "pose", pose),
            _twist(v_object[0], v_object[1]), shape)


def _classification(obj: Object) -> list[Any]:
    return [new("autoware_perception_msgs/msg/ObjectClassification", label=int(obj.label),
                probability=1.0)]


def tracked_objects(objects: Sequence[Object], stamp: float, *, frame_id: str = MAP_FRAME,
                    sensor_pose: Pose | None = None) -> Any:
    """TrackedObjects for wire objects given in the map frame (UUID = the 16-byte track id);
    with a frame other than the map, `sensor_pose` says where that frame is."""
    to_frame = _to_frame(frame_id, sensor_pose)
    items = []
    for obj in objects:
        pose, twist, shape = _object_parts(obj, to_frame)
        accel = new("geometry_msgs/msg/Accel", linear=_vector("geometry_msgs/msg/Vector3"),
                    angular=_vector("geometry_msgs/msg/Vector3"))
        kinematics = new(
            "autoware_perception_msgs/msg/TrackedObjectKinematics", pose_with_covariance=pose,
            twist_with_covariance=twist,
            acceleration_with_covariance=_with_cov("geometry_msgs/msg/AccelWithCovariance",
                                                   "accel", accel),
            orientation_availability=_AVAILABLE, is_stationary=obj.vx == obj.vy == 0.0)
        uuid = np.frombuffer(obj.track_id.to_bytes(16, "big"), dtype=np.uint8).copy()
        items.append(new("autoware_perception_msgs/msg/TrackedObject",
                         object_id=new("unique_identifier_msgs/msg/UUID", uuid=uuid),
                         existence_probability=obj.existence,
                         classification=_classification(obj), kinematics=kinematics,
                         shape=shape))
    return new(TRACKED_OBJECTS, header=header(stamp, frame_id), objects=items)


def detected_objects(objects: Sequence[Object], stamp: float, *, frame_id: str = MAP_FRAME,
                     sensor_pose: Pose | None = None) -> Any:
    """DetectedObjects for wire objects given in the map frame (track ids are not carried)."""
    to_frame = _to_frame(frame_id, sensor_pose)
    items = []
    for obj in objects:
        pose, twist, shape = _object_parts(obj, to_frame)
        kinematics = new(
            "autoware_perception_msgs/msg/DetectedObjectKinematics", pose_with_covariance=pose,
            has_position_covariance=False, orientation_availability=_AVAILABLE,
            twist_with_covariance=twist, has_twist=True, has_twist_covariance=False)
        items.append(new("autoware_perception_msgs/msg/DetectedObject",
                         existence_probability=obj.existence,
                         classification=_classification(obj), kinematics=kinematics,
                         shape=shape))
    return new(DETECTED_OBJECTS, header=header(stamp, frame_id), objects=items)
