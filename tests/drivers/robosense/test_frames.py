"""The detector on frames decoded by the RoboSense driver from the fake unit's packets."""

from __future__ import annotations

import math

import numpy as np

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.detector import Detector
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.drivers.robosense import MODELS, LidarStream
from smdt.fakes.lidar.scene import SCENE_EPOCH, Box, Scene
from smdt.fakes.lidar.unit import FakeLidar

HEIGHT = 4.5


def test_packets_to_tracked_objects() -> None:
    ground = -HEIGHT
    boxes = (
        Box(-15.0, -3.5, ground + 0.8, 4.6, 1.9, 1.6, 0.0, "car", 8.0, 0.0),
        Box(20.0, 6.0, ground + 0.75, 4.4, 1.8, 1.5, 0.6, "car"),
        Box(-6.0, 12.0, ground + 0.875, 0.6, 0.5, 1.75, 0.0, "pedestrian", 0.0, 1.2),
    )
    model = MODELS["RS80"]
    fake = FakeLidar(model, Scene(boxes=boxes, ground_z=ground))
    packets = np.concatenate([fake.revolution(r) for r in range(7)])
    frames = [f for f in LidarStream(model, calibration=fake.angles).feed_msop(packets)
              if f.complete]  # fmt: skip
    assert len(frames) >= 5
    detector = Detector(SensorPose(0.0, 0.0, HEIGHT))
    for frame in frames:
        result = detector.process(frame)
    dt = frames[-1].stamp - SCENE_EPOCH
    labels = {"car": Label.CAR, "pedestrian": Label.PEDESTRIAN}
    for box in boxes:
        x, y = box.x + box.vx * dt, box.y + box.vy * dt
        (obj,) = [o for o in result.objects if math.hypot(o.x - x, o.y - y) < 0.5]
        assert obj.label == labels[box.label]
        assert math.hypot(obj.vx - box.vx, obj.vy - box.vy) < 0.5
        assert abs(obj.z - obj.height / 2) < 0.1  # the road is the map's z = 0
