"""The in-process fake source: same pipeline, frames with the scene's objects where they are."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.drivers.robosense import LidarSourceError, ReturnMode, open_source
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.source import FakeLidarSource

SCENE = Scene(boxes=(Box(6.0, 0.0, -3.7, 4.4, 1.8, 1.6, 0.0, "car", vx=5.0),), ground_z=-4.5)


def test_fake_source_by_dotted_name_yields_frames_with_truth() -> None:
    source = open_source(
        "smdt.fakes.lidar.source:FakeLidarSource", "RS80", scene=SCENE, t0=1_800_000_000.0,
        speed=None, revolutions=3, fake_options={"return_mode": ReturnMode.DUAL},
    )  # fmt: skip
    assert isinstance(source, FakeLidarSource)
    with source:
        frames = [source.recv(timeout=10.0) for _ in range(3)]
        assert source.finished.wait(10.0)
    assert all(f is not None for f in frames)
    frame = frames[1]
    assert frame is not None
    assert frame.complete
    assert frame.stamp == pytest.approx(1_800_000_000.1, abs=1e-3)
    car = source.ground_truth(frame.stamp)[0]
    assert car.x == pytest.approx(6.0 + 5.0 * 0.1, abs=0.01)
    on_car = np.abs(frame.z - (-4.5)) > 0.05
    assert on_car.sum() > 100
    assert np.abs(frame.y[on_car]).max() < 1.0  # the car is the only thing above the ground
    assert source.counters["difop"] == 1
    assert source.counters["uncalibrated"] == 0


def test_unknown_dotted_source_is_a_lidar_error() -> None:
    with pytest.raises(LidarSourceError, match="cannot load LiDAR source"):
        open_source("smdt.fakes.no_such_module:Source", "RS32")
