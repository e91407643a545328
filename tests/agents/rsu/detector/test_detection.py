"""Detection of cars, cyclists and pedestrians in clouds cast from a pole."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.detector import DetectorConfig, detect
from smdt.agents.rsu.detector.frame import validate_frame
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.point_cloud import SceneObject, scan

POSES = [
    SensorPose(500.0, -200.0, 4.5),
    SensorPose(500.0, -200.0, 5.0, yaw_deg=-60.0, pitch_deg=4.0, roll_deg=-1.5),
]


def _around(pose: SensorPose, rng_m: float, bearing_deg: float) -> tuple[float, float]:
    b = math.radians(bearing_deg)
    return pose.x + rng_m * math.cos(b), pose.y + rng_m * math.sin(b)


def _scene(pose: SensorPose) -> list[SceneObject]:
    objs = []
    cars = [(10, 0, 0), (18, 40, 25), (26, 80, 50), (34, 130, 75), (42, 175, 100), (50, 220, 140)]
    for r, bearing, yaw in cars:
        x, y = _around(pose, r, bearing)
        objs.append(SceneObject(int(Label.CAR), x, y, math.radians(yaw), 4.5, 1.8, 1.5))
    for r, bearing in ((8, 20), (20, 100), (35, 250), (48, 300)):
        x, y = _around(pose, r, bearing)
        objs.append(SceneObject(int(Label.PEDESTRIAN), x, y, 0.3, 0.5, 0.45, 1.75))
    for r, bearing, yaw in ((15, 155, 30), (30, 330, -60)):
        x, y = _around(pose, r, bearing)
        objs.append(SceneObject(int(Label.BICYCLE), x, y, math.radians(yaw), 1.8, 0.6, 1.7))
    return objs


@pytest.mark.parametrize("pose", POSES, ids=["level", "tilted"])
def test_every_object_is_found_where_it_is(pose: SensorPose) -> None:
    objects = _scene(pose)
    cast = scan(objects, pose, 50.0, range_noise=0.03, dropout=0.03, seed=7)
    frame, _ = validate_frame(cast.frame)
    det, plane, counts = detect(frame, pose, DetectorConfig())
    assert plane.fitted
    assert counts.ground > counts.objects  # the road went to the ground
    assert len(det) == len(objects)  # nothing split, nothing merged, no road clusters
    for truth in cast.objects:
        k = int(np.argmin(np.hypot(det.x - truth.x, det.y - truth.y)))
        err = math.hypot(det.x[k] - truth.x, det.y[k] - truth.y)
        assert det.label[k] == truth.label, (truth, det.select([k]))
        if truth.label == Label.CAR:
            assert err < 0.3
            d_yaw = (det.yaw[k] - truth.yaw + math.pi / 2) % math.pi - math.pi / 2
            assert abs(math.degrees(d_yaw)) < 3.0
            assert det.length[k] == pytest.approx(4.5, abs=0.6)
            assert det.width[k] == pytest.approx(1.8, abs=0.3)
        else:
            assert err < 0.3
        # the top may fall between two rings: short by up to one ring's spacing
        assert truth.height - 0.35 < det.height[k] < truth.height + 0.05
        assert det.z[k] == pytest.approx(det.height[k] / 2, abs=0.05)
        assert 0.5 < det.probability[k] < 1.0


def test_a_box_carries_the_instant_its_points_were_swept() -> None:
    pose = POSES[0]
    # RoboSense azimuths run clockwise from +x: the right (-y) a quarter into the sweep,
    # the left (+y) three quarters.
    right = SceneObject(int(Label.CAR), pose.x, pose.y - 20, 0.0, 4.5, 1.8, 1.5)
    left = SceneObject(int(Label.CAR), pose.x, pose.y + 20, 0.0, 4.5, 1.8, 1.5)
    cast = scan([right, left], pose, 7.0, period=0.1)
    det, _, _ = detect(validate_frame(cast.frame)[0], pose, DetectorConfig())
    seen = det.t[np.argsort(det.y)] - 7.0
    np.testing.assert_allclose(seen, [0.025, 0.075], atol=0.004)


def test_an_empty_road_gives_no_boxes() -> None:
    pose = POSES[1]
    cast = scan([], pose, 1.0, seed=3)
    det, plane, counts = detect(validate_frame(cast.frame)[0], pose, DetectorConfig())
    assert plane.fitted
    assert len(det) == 0
    assert counts.objects == 0


def test_a_region_of_interest_crops_the_map_frame() -> None:
    pose = POSES[0]
    objects = _scene(pose)
    cast = scan(objects, pose, 0.0, seed=1)
    roi = (pose.x - 30.0, pose.x + 30.0, pose.y - 30.0, pose.y + 30.0)
    det, _, _ = detect(validate_frame(cast.frame)[0], pose, DetectorConfig(roi=roi))
    inside = [o for o in objects if abs(o.x - pose.x) < 28 and abs(o.y - pose.y) < 28]
    assert len(det) == len(inside)
    assert np.all(np.abs(det.x - pose.x) <= 30)
    assert np.all(np.abs(det.y - pose.y) <= 30)
