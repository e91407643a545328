"""MSOP packets built byte by byte from the facts sheet, with points worked out by hand."""

from __future__ import annotations

import calendar
import math

import numpy as np
import pytest

from smdt.drivers.robosense import Calibration, MsopDecoder
from smdt.drivers.robosense.errors import (
    BadBlockFlagError,
    BadFieldError,
    BadMagicError,
    LidarError,
    WrongLengthError,
)
from smdt.drivers.robosense.models import RS32, RS80, ReturnMode

RX32 = 0.03997
RX80 = 0.03615


def rs32_packet() -> bytearray:
    """RS32, 2024-05-06 07:08:09.123456 UTC; blocks at 30.00°, 30.20°, ... ; two channels set."""
    pkt = bytearray(1248)
    pkt[0:8] = bytes.fromhex("55AA050A5AA550A0")
    pkt[20:26] = bytes([24, 5, 6, 7, 8, 9])  # year-2000, month, day, hour, minute, second
    pkt[26:28] = (123).to_bytes(2, "big")  # ms
    pkt[28:30] = (456).to_bytes(2, "big")  # us
    for b in range(12):
        base = 42 + 100 * b
        pkt[base : base + 2] = b"\xff\xee"
        pkt[base + 2 : base + 4] = (3000 + 20 * b).to_bytes(2, "big")
    pkt[46:49] = bytes.fromhex("03E864")  # block 0, channel 0: 1000 * 5 mm = 5.000 m, intensity 100
    pkt[142 + 4 + 3 : 142 + 4 + 6] = bytes.fromhex("07D0C8")  # block 1, channel 1: 10.000 m, 200
    pkt[1242:1246] = (77).to_bytes(4, "big")
    pkt[1246:1248] = b"\x00\xff"
    return pkt


def rs32_calibration() -> Calibration:
    vert = np.linspace(-20.0, 14.0, 32)
    vert[0], vert[1] = 10.0, -5.0
    horiz = np.zeros(32)
    horiz[1] = 1.5
    return Calibration(vert, horiz)


def test_rs32_channel_0_is_five_metres_at_thirty_degrees() -> None:
    batch = MsopDecoder(RS32, rs32_calibration()).decode(rs32_packet())
    assert len(batch) == 2  # every other channel reads 0 m, below the 0.4 m minimum
    # h = 30.00° (channel 0 fires at 0 µs), v = 10°, horizontal offset 0:
    # x = 5 cos10 cos30 + RX cos30, y = -5 cos10 sin30 - RX sin30, z = 5 sin10
    c10, s10, c30, s30 = 0.98480775, 0.17364818, 0.8660254, 0.5
    assert batch.x[0] == pytest.approx(5 * c10 * c30 + RX32 * c30, abs=2e-4)  # 4.298953
    assert batch.y[0] == pytest.approx(-5 * c10 * s30 - RX32 * s30, abs=2e-4)  # -2.482004
    assert batch.z[0] == pytest.approx(5 * s10, abs=1e-5)  # 0.868241
    assert batch.x[0] == pytest.approx(4.298953, abs=2e-4)
    assert batch.intensity[0] == 100
    stamp = calendar.timegm((2024, 5, 6, 7, 8, 9)) + 0.123456
    assert batch.t[0] == pytest.approx(stamp, abs=1e-7)


def test_rs32_interpolates_azimuth_by_firing_time() -> None:
    batch = MsopDecoder(RS32, rs32_calibration()).decode(rs32_packet())
    # Block 1 at 30.20°, next block 30.40°: diff 20; channel 1 fires 2.88 µs into the 55.52 µs
    # block, so h = 3020 + 20 * 2.88 / 55.52 = 3021.037 (0.01°); plus its 1.5° offset.
    h = math.radians(30.21037)
    hf = math.radians(30.21037 + 1.5)
    v = math.radians(-5.0)
    # 0.01° trig tables: at 10 m the angle rounding moves a point by at most 0.9 mm
    x = 10 * math.cos(v) * math.cos(hf) + RX32 * math.cos(h)
    y = -10 * math.cos(v) * math.sin(hf) - RX32 * math.sin(h)
    assert batch.x[1] == pytest.approx(x, abs=1e-3)
    assert batch.y[1] == pytest.approx(y, abs=1e-3)
    assert batch.z[1] == pytest.approx(10 * math.sin(v), abs=1e-4)
    stamp = calendar.timegm((2024, 5, 6, 7, 8, 9)) + 0.123456
    assert batch.t[1] == pytest.approx(stamp + 55.52e-6 + 2.88e-6, abs=1e-7)
    assert batch.intensity[1] == 200


def test_rings_rank_vertical_angles() -> None:
    calib = rs32_calibration()
    batch = MsopDecoder(RS32, calib).decode(rs32_packet())
    # channel 0 at +10° is above 22 of the linspace angles (and -5°), channel 1 at -5°
    assert batch.ring[0] == int(np.sum(calib.vert_deg < 10.0))
    assert batch.ring[1] == int(np.sum(calib.vert_deg < -5.0))
    assert sorted(calib.ring.tolist()) == list(range(32))


def test_distance_filter_is_configurable_and_inclusive() -> None:
    pkt = rs32_packet()
    assert len(MsopDecoder(RS32, rs32_calibration(), max_range=5.0).decode(pkt)) == 1
    assert len(MsopDecoder(RS32, rs32_calibration(), min_range=5.001).decode(pkt)) == 1
    assert len(MsopDecoder(RS32, rs32_calibration(), min_range=10.001).decode(pkt)) == 0
    with pytest.raises(ValueError, match="not inside"):
        MsopDecoder(RS32, rs32_calibration(), max_range=300.0)


def test_rs32_dual_return_pairs_share_azimuth_and_time() -> None:
    pkt = rs32_packet()
    for b in range(12):  # pairs (0,1), (2,3), ... at 30.00°, 30.20°, ...
        base = 42 + 100 * b
        pkt[base + 2 : base + 4] = (3000 + 20 * (b // 2)).to_bytes(2, "big")
    pkt[142 + 4 : 142 + 7] = bytes.fromhex("0FA032")  # block 1 (second return), channel 0: 20 m
    batch = MsopDecoder(RS32, rs32_calibration(), return_mode=ReturnMode.DUAL).decode(pkt)
    first, second = 0, int(np.flatnonzero(batch.block == 1)[0])
    assert batch.t[second] == pytest.approx(batch.t[first], abs=1e-9)
    az_first = math.atan2(-batch.y[first], batch.x[first])
    az_second = math.atan2(-batch.y[second], batch.x[second])
    assert az_second == pytest.approx(az_first, abs=1e-3)
    assert math.hypot(batch.x[second], batch.y[second], batch.z[second]) == pytest.approx(
        20.0, abs=0.05
    )


def rs80_packet() -> bytearray:
    pkt = bytearray(1248)
    pkt[0:4] = bytes.fromhex("55AA055A")
    pkt[10:16] = (1_717_000_000).to_bytes(6, "big")
    pkt[16:20] = (250_000).to_bytes(4, "big")
    for b in range(4):
        base = 80 + 244 * b
        pkt[base] = 0xFE
        pkt[base + 2 : base + 4] = (4500 + 20 * b).to_bytes(2, "big")
    pkt[84:87] = bytes.fromhex("03E85A")  # block 0, channel 0: 5.000 m
    return pkt


def test_rs80_channel_0_and_utc_timestamp() -> None:
    vert = np.linspace(-25.0, 15.0, 80)
    vert[0] = 0.0
    batch = MsopDecoder(RS80, Calibration(vert, np.zeros(80))).decode(rs80_packet())
    assert len(batch) == 1
    # h = 45°, v = 0: x = (5 + RX) cos45, y = -(5 + RX) sin45, z = 0
    assert batch.x[0] == pytest.approx((5 + RX80) * math.sqrt(0.5), abs=2e-4)
    assert batch.y[0] == pytest.approx(-(5 + RX80) * math.sqrt(0.5), abs=2e-4)
    assert batch.z[0] == pytest.approx(0.0, abs=1e-6)
    assert batch.t[0] == pytest.approx(1_717_000_000.25, abs=1e-7)
    assert batch.intensity[0] == 0x5A


@pytest.mark.parametrize(
    ("mutate", "error"),
    [
        (lambda p: p.__setitem__(0, 0x56), BadMagicError),
        (lambda p: p.__setitem__(42 + 100 * 5, 0xFE), BadBlockFlagError),
        (lambda p: p.__setitem__(slice(44, 46), (36000).to_bytes(2, "big")), BadFieldError),
        (lambda p: p.__setitem__(21, 13), BadFieldError),  # month 13
        (lambda p: p.__setitem__(slice(26, 28), (1000).to_bytes(2, "big")), BadFieldError),
    ],
)
def test_rs32_bad_packets_raise_their_error(mutate, error) -> None:
    pkt = rs32_packet()
    mutate(pkt)
    with pytest.raises(error) as info:
        MsopDecoder(RS32, rs32_calibration()).decode(pkt)
    assert isinstance(info.value, LidarError)
    assert "MSOP packet 0" in str(info.value)


def test_calendar_checks_days_of_the_month() -> None:
    pkt = rs32_packet()
    pkt[21], pkt[22] = 2, 30  # 30 February
    with pytest.raises(BadFieldError, match="timestamp"):
        MsopDecoder(RS32, rs32_calibration()).decode(pkt)
    pkt[20], pkt[22] = 24, 29  # 29 February 2024 exists
    assert len(MsopDecoder(RS32, rs32_calibration()).decode(pkt)) == 2


def test_wrong_length_names_the_packet() -> None:
    decoder = MsopDecoder(RS32, rs32_calibration())
    with pytest.raises(WrongLengthError, match="MSOP packet 1: 1247 bytes"):
        decoder.decode([bytes(rs32_packet()), bytes(rs32_packet())[:-1]])
    pkt = rs80_packet()
    pkt[80 + 244 * 3] = 0xFF
    with pytest.raises(BadBlockFlagError):
        MsopDecoder(RS80, Calibration(np.zeros(80) + 1, np.zeros(80))).decode(pkt)
