"""LidarStream trusts its first DIFOP: a later one with other angles or another rpm (a forged
DIFOP, issue 13) is counted and logged, never applied; an angle CSV wins over every DIFOP."""

from __future__ import annotations

import logging

import numpy as np

from smdt.drivers.robosense import Calibration, LidarStream
from smdt.drivers.robosense.models import RS80, ReturnMode
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar

SCENE = Scene(boxes=(Box(8.0, 1.0, -1.0, 4.4, 1.8, 1.6, 0.3, "car"),), ground_z=-1.8)


def forged(fake: FakeLidar) -> bytes:
    """The same unit's DIFOP with 1200 rpm, dual return and every beam tilted up by 2°."""
    angles = Calibration(fake.angles.vert_deg + 2.0, fake.angles.horiz_deg + 0.5)
    return FakeLidar(fake.unit, SCENE, calibration=angles, rpm=1200,
                     return_mode=ReturnMode.DUAL).difop()  # fmt: skip


def points(stream: LidarStream, packets: np.ndarray) -> np.ndarray:
    frames = stream.feed_msop(packets) + stream.flush()
    return np.concatenate([f.xyz() for f in frames])


def test_a_forged_difop_changes_neither_calibration_nor_rpm(caplog) -> None:
    fake = FakeLidar(RS80, SCENE)
    packets = fake.revolution(0)
    honest = LidarStream(RS80)
    honest.feed_difop(fake.difop())
    expected = points(honest, packets)

    stream = LidarStream(RS80)
    stream.feed_difop(fake.difop())
    locked = stream.calibration
    with caplog.at_level(logging.WARNING, logger="smdt.drivers.robosense.stream"):
        info = stream.feed_difop(forged(fake))
        stream.feed_difop(forged(fake))
    assert info is not None
    assert info.rpm == 1200  # decoded and reported ...
    assert stream.rpm == 600  # ... but not applied
    assert stream.return_mode is ReturnMode.STRONGEST
    assert stream.calibration is locked
    assert stream.counters.difop_rpm_changed == 2
    assert stream.counters.difop_calibration_changed == 2
    assert "not applied" in caplog.text
    assert len(caplog.records) == 2  # one line per kind a minute, not one per packet
    np.testing.assert_array_equal(points(stream, packets), expected)
    stream.feed_difop(fake.difop())  # the honest unit again: nothing to count
    assert stream.counters.difop_rpm_changed == 2


def test_the_first_difop_sets_rpm_and_the_first_valid_one_the_angles() -> None:
    fake = FakeLidar(RS80, SCENE, rpm=1200)
    no_angles = bytearray(fake.difop())
    no_angles[RS80.difop_vert_offset] = 0xFF  # table marked invalid
    stream = LidarStream(RS80)
    stream.feed_difop(bytes(no_angles))
    assert stream.rpm == 1200
    assert not stream.calibrated
    stream.feed_difop(fake.difop())
    assert stream.calibration is not None
    assert stream.calibration.same_angles(fake.angles)
    assert stream.counters.difop_calibration_changed == 0


def test_an_angle_csv_wins_over_every_difop() -> None:
    fake = FakeLidar(RS80, SCENE)
    csv = Calibration(fake.angles.vert_deg, fake.angles.horiz_deg, source="unit.csv")
    stream = LidarStream(RS80, calibration=csv)
    stream.feed_difop(forged(fake))
    assert stream.calibration is csv
    assert stream.counters.difop_calibration_changed == 0  # a CSV differs from DIFOP by design
    stream.feed_difop(fake.difop())
    assert stream.calibration is csv
    assert stream.counters.difop_rpm_changed == 1  # the first DIFOP said 1200, this one 600
