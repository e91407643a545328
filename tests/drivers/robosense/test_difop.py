"""DIFOP decoding (rpm, return mode, serial, angle tables) and the per-unit angle CSV."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.drivers.robosense import BadMagicError, CalibrationError, WrongLengthError, decode_difop
from smdt.drivers.robosense.calibration import (
    format_angle_csv,
    load_angle_csv,
    parse_angle_csv,
    write_angle_csv,
)
from smdt.drivers.robosense.models import RS32, RS80, LidarModel, ReturnMode
from smdt.fakes.lidar.calibration import default_angle_csv, default_calibration
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar


def hand_difop(model: LidarModel, vert: list[tuple[int, int]], horiz_offset: int) -> bytearray:
    pkt = bytearray(1248)
    pkt[0:8] = bytes.fromhex("A5FF005A11115555")
    pkt[8:10] = (0).to_bytes(2, "big")  # 0 means 600 rpm
    pkt[292:298] = bytes.fromhex("0102030405AB")
    pkt[300] = 0x00 if model is RS32 else 0x03
    for i in range(model.channels):
        sign, value = vert[i % len(vert)]
        pkt[468 + 3 * i : 471 + 3 * i] = bytes([sign]) + value.to_bytes(2, "big")
        pkt[horiz_offset + 3 * i : horiz_offset + 3 * i + 3] = bytes([0, 0, 5 * (i % 3)])
    return pkt


def test_rs32_hand_built_difop() -> None:
    # sign 0 = positive, any other value = negative; RS32 unit is 0.001°
    pkt = hand_difop(RS32, [(0x00, 15000), (0x01, 25000), (0x02, 333)], 564)
    info = decode_difop(bytes(pkt), RS32)
    assert info.rpm == 600
    assert info.return_mode is ReturnMode.DUAL
    assert info.serial == "0102030405AB"
    assert info.vert_deg is not None
    assert info.vert_deg[:3].tolist() == pytest.approx([15.0, -25.0, -0.333])
    assert info.horiz_deg is not None
    assert info.horiz_deg[:3].tolist() == pytest.approx([0.0, 0.005, 0.010])
    calib = info.calibration
    assert calib is not None
    assert calib.ring[1] == 0  # -25° is the lowest beam


def test_rs80_units_are_hundredths_and_horizontal_table_at_852() -> None:
    pkt = hand_difop(RS80, [(0x00, 1500), (0x01, 2500)], 852)
    info = decode_difop(bytes(pkt), RS80)
    assert info.return_mode is ReturnMode.DUAL
    assert info.vert_deg is not None
    assert info.horiz_deg is not None
    assert info.vert_deg[:2].tolist() == pytest.approx([15.0, -25.0])
    assert info.horiz_deg[:3].tolist() == pytest.approx([0.0, 0.05, 0.10])
    assert info.vert_deg.size == 80


def test_invalid_tables_are_none_with_a_reason() -> None:
    pkt = hand_difop(RS32, [(0x00, 1000)], 564)
    pkt[468 + 3 * 7] = 0xFF
    info = decode_difop(bytes(pkt), RS32)
    assert info.vert_deg is None
    assert "channel 7" in (info.vert_problem or "")
    assert info.horiz_deg is not None
    assert info.calibration is None
    pkt = hand_difop(RS32, [(0x00, 1000)], 564)
    pkt[564 + 3 * 2 : 564 + 3 * 2 + 3] = bytes([0, 0xFF, 0xFF])  # 65.535° is fine ...
    pkt[468 + 3 * 3 : 468 + 3 * 3 + 3] = bytes([1, 0xFF, 0xFF])  # ... -65.535° too
    assert decode_difop(bytes(pkt), RS32).calibration is not None
    pkt = hand_difop(RS80, [(0x00, 100)], 852)
    pkt[852 : 852 + 3] = bytes([0, 0x46, 0x50])  # 180.00° is outside -90..179.99
    info = decode_difop(bytes(pkt), RS80)
    assert info.horiz_deg is None
    assert "outside" in (info.horiz_problem or "")


def test_all_zero_vertical_table_is_invalid() -> None:
    pkt = hand_difop(RS32, [(0x00, 0)], 564)
    assert decode_difop(bytes(pkt), RS32).vert_deg is None


def test_bad_difop_bytes_raise() -> None:
    pkt = hand_difop(RS32, [(0, 1000)], 564)
    with pytest.raises(WrongLengthError, match="DIFOP packet: 1247 bytes"):
        decode_difop(bytes(pkt[:-1]), RS32)
    pkt[3] = 0
    with pytest.raises(BadMagicError):
        decode_difop(bytes(pkt), RS32)


@pytest.mark.parametrize("model", [RS32, RS80])
@pytest.mark.parametrize("mode", [ReturnMode.STRONGEST, ReturnMode.LAST, ReturnMode.DUAL])
def test_fake_difop_round_trips(model: LidarModel, mode: ReturnMode) -> None:
    fake = FakeLidar(model, Scene(), rpm=1200, return_mode=mode)
    info = decode_difop(fake.difop(), model)
    assert info.rpm == 1200
    assert info.return_mode is mode
    assert info.serial == fake.serial.hex().upper()
    calib = info.calibration
    assert calib is not None
    np.testing.assert_allclose(calib.vert_deg, fake.angles.vert_deg, atol=1e-9)
    np.testing.assert_allclose(calib.horiz_deg, fake.angles.horiz_deg, atol=1e-9)


@pytest.mark.parametrize("model", [RS32, RS80])
def test_default_calibration_looks_like_the_unit(model: LidarModel, tmp_path) -> None:
    calib = default_calibration(model)
    assert calib.vert_deg.min() == pytest.approx(-25.0)
    assert calib.vert_deg.max() == pytest.approx(15.0)
    steps = np.diff(np.sort(calib.vert_deg))
    assert steps.max() > 5 * steps.min()  # denser near the horizon than at the edges
    assert not np.array_equal(calib.ring, np.arange(model.channels))  # channels interleaved
    shipped = default_angle_csv(model)
    np.testing.assert_allclose(shipped.vert_deg, calib.vert_deg, atol=5e-4)
    np.testing.assert_allclose(shipped.horiz_deg, calib.horiz_deg, atol=5e-4)
    path = tmp_path / "unit.csv"
    write_angle_csv(path, calib)
    again = load_angle_csv(path, model)
    assert again.same_angles(parse_angle_csv(format_angle_csv(calib)))


def test_angle_csv_errors_name_file_and_line(tmp_path) -> None:
    path = tmp_path / "angles.csv"
    path.write_text("# vert,horiz\n-25.0,0.1\n\n-15.0 0.2\n")
    with pytest.raises(CalibrationError, match=r"angles.csv:4: expected 'vert_deg,horiz_deg'"):
        load_angle_csv(path)
    path.write_text("-25.0,abc\n")
    with pytest.raises(CalibrationError, match=r"angles.csv:1: not a number"):
        load_angle_csv(path)
    path.write_text("-25.0,0\n" * 31)
    with pytest.raises(CalibrationError, match="31 channels, RS32 has 32"):
        load_angle_csv(path, RS32)
    path.write_text("-95.0,0\n" * 32)
    with pytest.raises(CalibrationError, match="vertical angle of channel 0"):
        load_angle_csv(path, RS32)
    with pytest.raises(CalibrationError, match="cannot read angle file"):
        load_angle_csv(tmp_path / "missing.csv")
    path.write_text("\n# only comments\n")
    with pytest.raises(CalibrationError, match="no angle lines"):
        load_angle_csv(path)
