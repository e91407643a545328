"""Sensor <-> map transforms of the RSU pose."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smdt.agents.rsu.detector.pose import SensorPose

angles = st.floats(-179.0, 179.0)
tilts = st.floats(-30.0, 30.0)


def test_yaw_turns_sensor_forward_into_map_axes() -> None:
    pose = SensorPose(100.0, 200.0, 4.5, yaw_deg=90.0)
    np.testing.assert_allclose(pose.points_to_map(np.array([[10.0, 0.0, -4.5]])),
                               [[100.0, 210.0, 0.0]], atol=1e-9)  # fmt: skip


def test_positive_pitch_tilts_the_forward_axis_down() -> None:
    pose = SensorPose(0.0, 0.0, 5.0, pitch_deg=10.0)
    forward = pose.points_to_map(np.array([[10.0, 0.0, 0.0]]))[0]
    assert forward[2] == pytest.approx(5.0 - 10.0 * math.sin(math.radians(10.0)))


@settings(max_examples=60, deadline=None)
@given(yaw=angles, pitch=tilts, roll=tilts)
def test_points_round_trip(yaw: float, pitch: float, roll: float) -> None:
    pose = SensorPose(351234.5, 4012345.25, 12.0, yaw, pitch, roll)
    pts = np.random.default_rng(1).uniform(-80, 80, (50, 3))
    np.testing.assert_allclose(pose.points_to_sensor(pose.points_to_map(pts)), pts, atol=1e-6)


@settings(max_examples=60, deadline=None)
@given(yaw=angles, pitch=tilts, roll=tilts)
def test_objects_round_trip(yaw: float, pitch: float, roll: float) -> None:
    pose = SensorPose(10.0, -5.0, 4.5, yaw, pitch, roll)
    rng = np.random.default_rng(2)
    pos = rng.uniform(-50, 50, (20, 3))
    heading = rng.uniform(-math.pi, math.pi, 20)
    vel = rng.uniform(-15, 15, (20, 2))
    back = pose.objects_to_sensor(*pose.objects_to_map(pos, heading, vel))
    np.testing.assert_allclose(back[0], pos, atol=1e-6)
    np.testing.assert_allclose(np.cos(back[1] - heading), 1.0, atol=1e-9)
    np.testing.assert_allclose(back[2], vel, atol=1e-6)


def test_objects_take_the_pose_yaw() -> None:
    pose = SensorPose(0.0, 0.0, 4.0, yaw_deg=30.0)
    pos, yaw, vel = pose.objects_to_map(
        np.array([[10.0, 0.0, -3.0]]), np.array([0.0]), np.array([[2.0, 0.0]])
    )
    assert yaw[0] == pytest.approx(math.radians(30.0))
    np.testing.assert_allclose(vel[0], [2 * math.cos(math.radians(30)), 1.0], atol=1e-9)
    np.testing.assert_allclose(pos[0], [10 * math.cos(math.radians(30)), 5.0, 1.0], atol=1e-9)


@pytest.mark.parametrize("field", ["x", "pitch_deg"])
def test_a_bad_pose_is_refused(field: str) -> None:
    values = {"x": 0.0, "y": 0.0, "z": 4.0, "pitch_deg": 0.0}
    values[field] = float("nan")
    with pytest.raises(ValueError, match=field):
        SensorPose(**values)
