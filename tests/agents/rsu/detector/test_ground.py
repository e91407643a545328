"""Ground removal on point clouds cast from a pole."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.ground import GroundPlane, fit_ground
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.point_cloud import GROUND, SceneObject, scan

CAR = int(Label.CAR)


def _map_points(pose: SensorPose, objects: list[SceneObject], ground_z: float = 0.0):
    cast = scan(objects, pose, 0.0, ground_z=ground_z)
    f = cast.frame
    return pose.columns_to_map(f.x, f.y, f.z), cast.hit


@pytest.mark.parametrize(("pitch", "roll"), [(0.0, 0.0), (6.0, -2.0), (-3.0, 4.0)])
def test_the_road_is_found_whatever_the_tilt(pitch: float, roll: float) -> None:
    pose = SensorPose(0.0, 0.0, 4.5, 20.0, pitch, roll)
    (x, y, z), hit = _map_points(pose, [SceneObject(CAR, 15, 3, 0.4, 4.5, 1.8, 1.5)])
    plane = fit_ground(x, y, z)
    assert plane.fitted
    assert plane.tilt_deg < 0.1
    assert plane.offset == pytest.approx(0.0, abs=0.03)
    h = plane.height(x, y, z)
    assert np.all(np.abs(h[hit == GROUND]) < 0.1)
    assert np.median(h[hit == 0]) > 0.5


def test_a_wrong_mounting_height_is_absorbed() -> None:
    # The deployment says 4.5 m; the sensor is really at 5.3 m above this road.
    true_pose = SensorPose(0.0, 0.0, 5.3)
    cast = scan([SceneObject(CAR, 12, -4, 1.0, 4.4, 1.8, 1.5)], true_pose, 0.0)
    said = SensorPose(0.0, 0.0, 4.5)
    f = cast.frame
    plane = fit_ground(*said.columns_to_map(f.x, f.y, f.z))
    assert plane.fitted
    assert plane.offset == pytest.approx(-0.8, abs=0.03)


def test_walls_outnumbering_the_road_do_not_win() -> None:
    # A street canyon: two long walls close to the sensor take most returns.
    walls = [SceneObject(int(Label.UNKNOWN), 0, y, 0.0, 200.0, 1.0, 15.0) for y in (-6.0, 6.0)]
    pose = SensorPose(0.0, 0.0, 4.5)
    (x, y, z), hit = _map_points(pose, walls)
    assert np.mean(hit == GROUND) < 0.5
    plane = fit_ground(x, y, z)
    assert plane.tilt_deg < 0.2
    assert plane.offset == pytest.approx(0.0, abs=0.03)


def test_too_little_ground_falls_back_to_the_prior() -> None:
    prior = GroundPlane.horizontal(-0.3)
    x = y = z = np.zeros(10)
    plane = fit_ground(x, y, z, prior=prior)
    assert not plane.fitted
    assert plane.offset == -0.3
