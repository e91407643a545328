"""The DIFOP diagnosis block: hand-built bytes, the fake unit's, and the stream's trust rule."""

from __future__ import annotations

import pytest

from smdt.drivers.robosense import decode_difop
from smdt.drivers.robosense.diagnosis import (
    Diagnosis,
    encode_diagnosis,
    encode_register,
    register_c,
)
from smdt.drivers.robosense.models import RS32, RS80
from smdt.drivers.robosense.stream import LidarStream
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar


def test_hand_built_block() -> None:
    unit = FakeLidar(RS32, Scene())
    pkt = bytearray(unit.difop())
    block = bytearray(40)
    block[9:11] = b"\x00\x01"          # cksum_st 1: compensation abnormal
    block[15] = 0b101                   # PPS and UTC locked, GPRMC not
    block[16:18] = (0x0268).to_bytes(2, "big")  # 0x268 >> 3 = 77 steps = 4.8125 °C
    block[18:20] = (0x8268).to_bytes(2, "big")  # sign bit: -4.8125 °C
    block[20:22] = (0x0320 | 0x7).to_bytes(2, "big")  # 100 steps = 6.25 °C, bits 2-0 ignored
    block[22:24] = (0x0320).to_bytes(2, "big")
    block[31:33] = bytes([0x0E, 0x10])  # 3600 / 6 = 600 rpm
    pkt[342:382] = block
    diag = decode_difop(bytes(pkt), RS32).diagnosis
    assert diag.bottom_c == (4.8125, -4.8125)
    assert diag.top_c == (6.25, 6.25)
    assert diag.bottom_board_c == 0.0
    assert diag.motor_rpm == 600.0
    assert (diag.pps_lock, diag.gprmc_lock, diag.utc_lock) == (True, False, True)
    assert diag.compensation_ok is False


@pytest.mark.parametrize("celsius", [-40.0, -0.0625, 0.0, 23.5, 85.25, 255.9375])
def test_register_round_trip(celsius: float) -> None:
    assert register_c(encode_register(celsius)) == celsius


def test_register_refuses_what_does_not_fit() -> None:
    with pytest.raises(ValueError, match="does not fit"):
        encode_register(256.0)


@pytest.mark.parametrize("model", [RS32, RS80])
def test_fake_unit_reports_its_state(model) -> None:
    state = Diagnosis(bottom_c=(38.5, 39.0), top_c=(44.0, 44.5), motor_rpm=1200.0,
                      pps_lock=True, gprmc_lock=True, utc_lock=True, compensation_ok=True)
    unit = FakeLidar(model, Scene(), rpm=1200, diagnosis=state)
    info = decode_difop(unit.difop(), model)
    assert info.diagnosis == state
    assert info.calibration is not None  # the block does not overlap the angle tables


def test_stream_takes_status_only_from_the_locked_unit() -> None:
    unit = FakeLidar(RS32, Scene(), temperature_c=30.0)
    stream = LidarStream(RS32)
    assert stream.diagnosis is None
    stream.feed_difop(unit.difop())
    assert stream.diagnosis is not None
    assert stream.diagnosis.bottom_board_c == 30.0

    warmer = FakeLidar(RS32, Scene(), temperature_c=35.0)
    stream.feed_difop(warmer.difop())  # same unit, later: its state is taken
    assert stream.diagnosis.bottom_board_c == 35.0

    forged = bytearray(FakeLidar(RS32, Scene(), rpm=1200).difop())
    encode_diagnosis(forged, Diagnosis(bottom_c=(99.0, 99.0), top_c=(99.0, 99.0),
                                       motor_rpm=1200.0, pps_lock=True, gprmc_lock=True,
                                       utc_lock=True, compensation_ok=True))
    stream.feed_difop(bytes(forged))  # rpm differs from the locked one: rejected, not applied
    assert stream.counters.difop_rpm_changed == 1
    assert stream.diagnosis.bottom_board_c == 35.0

    other = bytearray(warmer.difop())
    other[292:298] = bytes.fromhex("DEADBEEF0001")  # another unit's serial
    encode_diagnosis(other, Diagnosis(bottom_c=(99.0, 99.0), top_c=(99.0, 99.0),
                                      motor_rpm=600.0, pps_lock=False, gprmc_lock=False,
                                      utc_lock=False, compensation_ok=True))
    stream.feed_difop(bytes(other))
    assert stream.diagnosis.bottom_board_c == 35.0
