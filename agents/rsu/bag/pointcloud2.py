"""LiDAR frames as ROS 2 messages: sensor_msgs/PointCloud2 (both ways) and the sensor's static
transform in the map (tf2_msgs/TFMessage), built with the bridge's rosbags typestore.

Points keep the driver's own types: x, y, z float32, intensity uint8, ring uint16, t float64
(s since epoch), 24 bytes a point, little endian. Clouds from other drivers are read by field
name (intensity and t optional; `timestamp` or `time` also taken for t).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from smdt.agents.rsu.detector.frame import PointFrame
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.drivers.autoware.messages import header
from smdt.drivers.autoware.types import new
from smdt.drivers.robosense import LidarFrame
from smdt.errors import SmdtError

POINT_CLOUD2 = "sensor_msgs/msg/PointCloud2"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"
# sensor_msgs/PointField datatypes
_DTYPES = {1: "i1", 2: "u1", 3: "<i2", 4: "<u2", 5: "<i4", 6: "<u4", 7: "<f4", 8: "<f8"}
_CODES = {np.dtype(v).str: k for k, v in _DTYPES.items()}
POINT_DTYPE = np.dtype({
    "names": ["x", "y", "z", "intensity", "ring", "t"],
    "formats": ["<f4", "<f4", "<f4", "u1", "<u2", "<f8"],
    "offsets": [0, 4, 8, 12, 14, 16],
    "itemsize": 24,
})
TIME_FIELDS = ("t", "timestamp", "time")


class PointCloudError(SmdtError, ValueError):
    """A PointCloud2 that cannot be read as a LiDAR frame; `field` names what is wrong."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        super().__init__(f"PointCloud2.{field}: {reason}")


def lidar_frame_id(rsu_id: str) -> str:
    """The TF frame of an RSU's LiDAR, e.g. rsu-3 -> rsu_3_lidar."""
    return rsu_id.replace("-", "_").replace(".", "_") + "_lidar"


def cloud_msg(frame: LidarFrame, frame_id: str) -> Any:
    """A LiDAR frame as PointCloud2 (header stamp = the frame's stamp)."""
    points = np.zeros(len(frame), POINT_DTYPE)
    for name in POINT_DTYPE.names or ():
        points[name] = getattr(frame, name)
    fields = [
        new("sensor_msgs/msg/PointField", name=name, offset=offset, datatype=_CODES[dtype.str],
            count=1)
        for name, (dtype, offset, *_) in (POINT_DTYPE.fields or {}).items()
    ]
    return new(POINT_CLOUD2, header=header(frame.stamp, frame_id), height=1, width=len(frame),
               fields=fields, is_bigendian=False, point_step=POINT_DTYPE.itemsize,
               row_step=POINT_DTYPE.itemsize * len(frame), data=points.view(np.uint8),
               is_dense=True)


def frame_of_cloud(msg: Any) -> PointFrame:
    """A PointCloud2 as the detector's PointFrame (sensor frame; NaN points are dropped by
    the detector's own check). Raises PointCloudError naming the field at fault."""
    if msg.is_bigendian:
        raise PointCloudError("is_bigendian", "big-endian clouds are not supported")
    n = int(msg.width) * int(msg.height)
    step = int(msg.point_step)
    data = np.asarray(msg.data, dtype=np.uint8)
    if step <= 0 or data.size < n * step:
        raise PointCloudError("data", f"{data.size} bytes for {n} points of {step} bytes")
    names, formats, offsets = [], [], []
    for f in msg.fields:
        if f.datatype not in _DTYPES or f.count != 1:
            continue  # a field the detector does not use, e.g. a packed colour
        if f.offset + np.dtype(_DTYPES[f.datatype]).itemsize > step:
            raise PointCloudError(f"fields.{f.name}", f"offset {f.offset} beyond point_step {step}")
        names.append(f.name)
        formats.append(_DTYPES[f.datatype])
        offsets.append(f.offset)
    for required in ("x", "y", "z", "ring"):
        if required not in names:
            raise PointCloudError("fields",
                                  f"no {required!r} field (has {', '.join(names) or 'none'})")
    dtype = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": step})
    points = data[: n * step].view(dtype)
    stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
    t_name = next((name for name in TIME_FIELDS if name in names), None)
    t = points[t_name].astype(np.float64) if t_name else np.full(n, stamp)
    intensity = (np.clip(points["intensity"], 0, 255).astype(np.uint8) if "intensity" in names
                 else np.zeros(n, np.uint8))
    ring = points["ring"]
    if ring.size and (int(ring.min()) < 0 or int(ring.max()) > 65535):
        raise PointCloudError("ring", "values outside 0..65535")
    return PointFrame(points["x"].astype(np.float64), points["y"].astype(np.float64),
                      points["z"].astype(np.float64), intensity, ring.astype(np.uint16), t, stamp)


def static_transform(pose: SensorPose, child_frame_id: str, stamp: float) -> Any:
    """TFMessage with the transform map -> the LiDAR (for /tf_static)."""
    qx, qy, qz, qw = Rotation.from_matrix(pose.rotation).as_quat()
    vector = new("geometry_msgs/msg/Vector3", x=pose.x, y=pose.y, z=pose.z)
    rotation = new("geometry_msgs/msg/Quaternion", x=qx, y=qy, z=qz, w=qw)
    stamped = new("geometry_msgs/msg/TransformStamped", header=header(stamp, "map"),
                  child_frame_id=child_frame_id,
                  transform=new("geometry_msgs/msg/Transform", translation=vector,
                                rotation=rotation))
    return new(TF_MESSAGE, transforms=[stamped])
