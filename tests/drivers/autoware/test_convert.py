"""Autoware -> SMDT conversions: objects into the map frame, labels, ids, bounds; poses and speed.

Messages are built with rosbags' classes and pass through CDR, as they would off the wire.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from smdt.config import Pose
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware import types
from smdt.drivers.autoware.convert import (
    convert_objects,
    pose_from_ndt,
    pose_from_odometry,
    track_id_of,
    velocity_from_report,
)
from smdt.drivers.autoware.errors import MapFrameError
from smdt.messages import MAX_OBJECTS, Label, Object, ObjectList, decode, encode

new = types.new


def wire(msg: Any, typename: str) -> Any:
    return types.deserialize(types.serialize(msg, typename), typename, "test")


def vec(kind: str, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> Any:
    return new(kind, x=x, y=y, z=z)


def quat(yaw: float) -> Any:
    return new("geometry_msgs/msg/Quaternion", x=0.0, y=0.0, z=math.sin(yaw / 2),
               w=math.cos(yaw / 2))


def cov(kind: str, name: str, value: Any) -> Any:
    return new(kind, **{name: value}, covariance=np.zeros(36))


def tracked(uuid: bytes, *, x: float, y: float, yaw: float | None, vx: float = 0.0,
            vy: float = 0.0, classes: tuple[tuple[int, float], ...] = ((1, 1.0),),
            dims: tuple[float, float, float] = (4.0, 2.0, 1.5), shape_type: int = 0,
            footprint: tuple[tuple[float, float], ...] = (), existence: float = 0.9,
            orientation: Any = None) -> Any:
    pose = new("geometry_msgs/msg/Pose", position=vec("geometry_msgs/msg/Point", x, y, 0.5),
               orientation=orientation if orientation is not None else quat(yaw or 0.0))
    twist = new("geometry_msgs/msg/Twist", linear=vec("geometry_msgs/msg/Vector3", vx, vy),
                angular=vec("geometry_msgs/msg/Vector3"))
    accel = new("geometry_msgs/msg/Accel", linear=vec("geometry_msgs/msg/Vector3"),
                angular=vec("geometry_msgs/msg/Vector3"))
    kin = new("autoware_perception_msgs/msg/TrackedObjectKinematics",
              pose_with_covariance=cov("geometry_msgs/msg/PoseWithCovariance", "pose", pose),
              twist_with_covariance=cov("geometry_msgs/msg/TwistWithCovariance", "twist", twist),
              acceleration_with_covariance=cov("geometry_msgs/msg/AccelWithCovariance", "accel",
                                               accel),
              orientation_availability=2, is_stationary=False)
    shape = new("autoware_perception_msgs/msg/Shape", type=shape_type,
                footprint=new("geometry_msgs/msg/Polygon", points=[
                    vec("geometry_msgs/msg/Point32", px, py) for px, py in footprint]),
                dimensions=vec("geometry_msgs/msg/Vector3", *dims))
    return new("autoware_perception_msgs/msg/TrackedObject",
               object_id=new("unique_identifier_msgs/msg/UUID",
                             uuid=np.frombuffer(uuid, dtype=np.uint8).copy()),
               existence_probability=existence,
               classification=[new("autoware_perception_msgs/msg/ObjectClassification",
                                   label=label, probability=p) for label, p in classes],
               kinematics=kin, shape=shape)


def tracked_msg(objects: list[Any], frame: str = "map", stamp: float = 100.5) -> Any:
    return wire(new(msgs.TRACKED_OBJECTS, header=msgs.header(stamp, frame), objects=objects),
                msgs.TRACKED_OBJECTS)


UUID_A = bytes(range(16))
UUID_B = bytes(range(1, 17))


def test_tracked_objects_in_the_map_frame() -> None:
    msg = tracked_msg([
        # a car heading 90°, driving 5 m/s forward in its own frame: +y in the map
        tracked(UUID_A, x=10.0, y=20.0, yaw=math.pi / 2, vx=5.0,
                classes=((7, 0.2), (1, 0.7), (2, 0.1))),
        tracked(UUID_B, x=-1.0, y=2.0, yaw=0.0, classes=((7, 0.95),), dims=(0.6, 0.6, 1.7)),
    ])
    out = convert_objects(msg)
    assert out.stamp == 100.5
    assert out.frame_id == "map"
    assert not out.dropped
    car, walker = out.objects
    assert car.label is Label.CAR
    assert walker.label is Label.PEDESTRIAN
    assert (car.x, car.y, car.z) == pytest.approx((10.0, 20.0, 0.5))
    assert car.yaw == pytest.approx(math.pi / 2)
    assert (car.vx, car.vy) == pytest.approx((0.0, 5.0), abs=1e-9)
    assert (car.length, car.width, car.height) == (4.0, 2.0, 1.5)
    assert car.existence == pytest.approx(0.9)
    assert car.track_id == track_id_of(UUID_A) != walker.track_id
    # the same UUID in a later message keeps its id
    again = convert_objects(tracked_msg([tracked(UUID_A, x=11.0, y=20.0, yaw=0.0)]))
    assert again.objects[0].track_id == car.track_id
    # and the result is valid wire data
    lst = ObjectList(src="rsu-1", seq=1, stamp=101.0, sensed_at=out.stamp, objects=out.objects)
    assert decode(encode(lst), ObjectList) == lst


def test_objects_in_a_sensor_frame_use_the_sensor_pose() -> None:
    sensor = Pose(x=100.0, y=50.0, z=2.0, yaw_deg=90.0)
    # 10 m ahead of the sensor, heading along the sensor's x, moving 3 m/s forward
    msg = tracked_msg([tracked(UUID_A, x=10.0, y=0.0, yaw=0.0, vx=3.0)], frame="base_link")
    obj = convert_objects(msg, sensor_pose=sensor).objects[0]
    assert (obj.x, obj.y, obj.z) == pytest.approx((100.0, 60.0, 2.5))
    assert obj.yaw == pytest.approx(math.pi / 2)
    assert (obj.vx, obj.vy) == pytest.approx((0.0, 3.0), abs=1e-9)
    with pytest.raises(MapFrameError, match="base_link"):
        convert_objects(msg)


def test_twist_given_in_the_header_frame() -> None:
    sensor = Pose(x=0.0, y=0.0, yaw_deg=90.0)
    msg = tracked_msg([tracked(UUID_A, x=1.0, y=0.0, yaw=1.0, vx=2.0)], frame="lidar")
    obj = convert_objects(msg, sensor_pose=sensor, twist_frame="header").objects[0]
    assert (obj.vx, obj.vy) == pytest.approx((0.0, 2.0), abs=1e-9)


def test_shapes_give_length_width_height() -> None:
    msg = tracked_msg([
        tracked(UUID_A, x=0.0, y=0.0, yaw=0.0, shape_type=1, dims=(0.8, 0.0, 1.8)),
        tracked(UUID_B, x=0.0, y=0.0, yaw=0.0, shape_type=2, dims=(0.0, 0.0, 1.2),
                footprint=((-2.0, -1.0), (2.5, -1.0), (2.5, 1.0), (-2.0, 1.0))),
    ])
    cylinder, polygon = convert_objects(msg).objects
    assert (cylinder.length, cylinder.width, cylinder.height) == (0.8, 0.8, 1.8)
    assert (polygon.length, polygon.width, polygon.height) == (4.5, 2.0, 1.2)


def test_out_of_bounds_objects_are_dropped_and_counted() -> None:
    nan_q = new("geometry_msgs/msg/Quaternion", x=math.nan, y=0.0, z=0.0, w=1.0)
    zero_q = new("geometry_msgs/msg/Quaternion", x=0.0, y=0.0, z=0.0, w=0.0)
    msg = tracked_msg([
        tracked(UUID_A, x=math.nan, y=0.0, yaw=0.0),
        tracked(UUID_A, x=0.0, y=0.0, yaw=0.0, existence=1.5),
        tracked(UUID_A, x=0.0, y=0.0, yaw=0.0, dims=(80.0, 2.0, 2.0)),
        tracked(UUID_A, x=0.0, y=0.0, yaw=0.0, vx=500.0),
        tracked(UUID_A, x=0.0, y=0.0, yaw=None, orientation=nan_q),
        tracked(UUID_B, x=1.0, y=2.0, yaw=None, orientation=zero_q, classes=((42, 1.0),)),
        tracked(UUID_B, x=1.0, y=2.0, yaw=0.0, classes=()),
    ])
    out = convert_objects(msg)
    assert dict(out.dropped) == {"x": 1, "existence": 1, "length": 1, "vx": 1, "yaw": 1}
    unavailable, unclassified = out.objects
    assert unavailable.yaw == 0.0  # zero quaternion: orientation unavailable
    assert unavailable.label is Label.UNKNOWN  # label 42 is not an Autoware label
    assert unclassified.label is Label.UNKNOWN


def test_no_more_objects_than_an_object_list_holds() -> None:
    many = [tracked(i.to_bytes(16, "big"), x=float(i), y=0.0, yaw=0.0)
            for i in range(MAX_OBJECTS + 3)]
    out = convert_objects(tracked_msg(many))
    assert len(out.objects) == MAX_OBJECTS
    assert out.dropped["max_objects"] == 3


def test_detected_objects_get_their_index_as_id() -> None:
    objects = [Object(track_id=99, label=Label.BICYCLE, x=3.0, y=4.0, yaw=0.5, vx=1.0,
                      length=1.8, width=0.6, height=1.5),
               Object(track_id=98, x=-3.0, y=4.0)]
    msg = wire(msgs.detected_objects(objects, 7.0), msgs.DETECTED_OBJECTS)
    bike, other = convert_objects(msg).objects
    assert (bike.track_id, other.track_id) == (0, 1)
    assert bike.label is Label.BICYCLE
    assert (bike.x, bike.y, bike.yaw, bike.vx, bike.vy) == pytest.approx((3, 4, 0.5, 1, 0))


def test_ndt_pose_and_kinematic_state() -> None:
    ndt = wire(msgs.pose_with_covariance_stamped(msgs.MapPose(1.0, 2.0, 3.0, -2.5), 12.25),
               msgs.POSE_WITH_COVARIANCE_STAMPED)
    pose = pose_from_ndt(ndt)
    assert pose[:5] == pytest.approx((1.0, 2.0, 3.0, -2.5, 12.25))
    assert pose.speed is None
    odom = wire(msgs.odometry(msgs.MapPose(5.0, 6.0, 0.0, 3.0), 4.2, 13.5), msgs.ODOMETRY)
    state = pose_from_odometry(odom)
    assert state[:5] == pytest.approx((5.0, 6.0, 0.0, 3.0, 13.5))
    assert state.speed == pytest.approx(4.2)
    wrong = wire(msgs.pose_with_covariance_stamped(msgs.MapPose(0, 0), 1.0, frame_id="odom"),
                 msgs.POSE_WITH_COVARIANCE_STAMPED)
    with pytest.raises(MapFrameError, match="odom"):
        pose_from_ndt(wrong)


def test_velocity_report() -> None:
    report = wire(msgs.velocity_report(-3.0, 20.0, lateral=0.4, heading_rate=0.1),
                  msgs.VELOCITY_REPORT)
    velocity = velocity_from_report(report)
    assert velocity.longitudinal == pytest.approx(-3.0)
    assert velocity.heading_rate == pytest.approx(0.1)
    assert velocity.stamp == 20.0
    assert velocity.speed == pytest.approx(math.hypot(3.0, 0.4))
