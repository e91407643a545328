"""The point-cloud stand-in itself: what a pole-mounted LiDAR would return."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.point_cloud import GROUND, SceneObject, ruby_like_elevations, scan
from smdt.fakes.lidar.traffic_scene import intersection


def test_the_beam_pattern_is_an_80_beam_ruby_like_fan() -> None:
    e = ruby_like_elevations()
    assert e.shape == (80,)
    assert e[0] == pytest.approx(-25.0)
    assert e[-1] == pytest.approx(15.0)
    gaps = np.diff(e)
    assert np.all(gaps > 0)
    assert gaps.min() < 0.2
    assert gaps.max() > 1.0


def test_points_lie_on_the_road_and_on_the_box_faces_seen() -> None:
    pose = SensorPose(0.0, 0.0, 4.5)
    box = SceneObject(int(Label.CAR), 20.0, 0.0, 0.0, 4.0, 2.0, 1.5)
    cast = scan([box], pose, 0.0, range_noise=0.0)
    f = cast.frame
    x, y, z = pose.columns_to_map(f.x, f.y, f.z)
    road = cast.hit == GROUND
    np.testing.assert_allclose(z[road], 0.0, atol=1e-9)
    on = cast.hit == 0
    assert cast.points_on[0] == on.sum() > 100
    # every hit is on the near face (x = 18) or the roof (z = 1.5), none behind
    near_face = np.isclose(x[on], 18.0, atol=1e-6)
    roof = np.isclose(z[on], 1.5, atol=1e-6)
    assert np.all(near_face | roof)
    assert np.all(np.abs(y[on]) <= 1.0 + 1e-6)
    # the road behind the box is in its shadow
    assert not np.any(road & (x > 22.0) & (np.abs(y) < 0.8) & (x < 30.0))


def test_rings_times_and_ranges_follow_the_sensor() -> None:
    pose = SensorPose(5.0, 5.0, 4.5, yaw_deg=30.0)
    cast = scan([], pose, 100.0, max_range=60.0)
    f = cast.frame
    assert f.ring.max() < 80
    assert np.all((f.t >= 100.0) & (f.t < 100.1))
    r = np.sqrt(f.x**2 + f.y**2 + f.z**2)
    assert r.max() <= 60.0 + 0.1
    az = np.degrees(np.arctan2(-f.y, f.x)) % 360  # clockwise, as RoboSense counts
    np.testing.assert_allclose(f.t - 100.0, az / 360 * 0.1, atol=1e-3)
    low = f.ring == 0
    assert np.degrees(np.arctan2(f.z[low], np.hypot(f.x[low], f.y[low]))) == pytest.approx(-25.0)


def test_moving_boxes_are_where_the_beam_found_them() -> None:
    pose = SensorPose(0.0, 0.0, 4.5)
    # On the sensor's left: azimuth 270 clockwise, swept at three quarters of the period.
    car = SceneObject(int(Label.CAR), 0.0, 20.0, 0.0, 4.5, 1.8, 1.5, vx=10.0)
    cast = scan([car], pose, 0.0)
    assert cast.objects[0].t0 == pytest.approx(0.075, abs=1e-3)
    assert cast.objects[0].x == pytest.approx(0.75, abs=0.01)


def test_the_intersection_is_busy() -> None:
    scene = intersection(seed=0)
    labels = [o.label for o in scene.users]
    assert labels.count(Label.CAR) >= 20
    assert labels.count(Label.PEDESTRIAN) >= 15
    assert labels.count(Label.BICYCLE) >= 3
    cast = scan(scene.objects(), scene.pose, 0.0, dropout=0.03)
    assert 100_000 < len(cast.frame) < 144_000
    assert math.isclose(scene.pose.z, 4.5)
