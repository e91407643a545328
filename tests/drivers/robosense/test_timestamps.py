"""The RS32 calendar timestamp's zone is a choice (UTC, the host's local zone as rs_driver's
`mktime` reads it, or an IANA zone), checked on hand-built header bytes and on the fake unit."""

from __future__ import annotations

import time
from collections.abc import Iterator
from datetime import datetime, timezone

import numpy as np
import pytest

from smdt.drivers.robosense import LidarStream
from smdt.drivers.robosense.layout import PacketView
from smdt.drivers.robosense.models import PACKET_LEN, RS32
from smdt.drivers.robosense.timestamps import calendar_zone, packet_times
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar

UTC = timezone.utc


def calendar_packet(*fields: int, ms: int = 250, us: int = 125) -> np.ndarray:
    """An RS32 packet whose bytes 20-29 are year-2000, month, day, h, m, s, ms, us."""
    packet = np.zeros((1, PACKET_LEN), dtype=np.uint8)
    packet[0, 20:26] = fields
    packet[0, 26:30] = list(ms.to_bytes(2, "big") + us.to_bytes(2, "big"))
    return packet


def stamp(packet: np.ndarray, tz: str) -> float:
    return float(packet_times(PacketView(packet, RS32), RS32, calendar_zone(tz))[0])


@pytest.fixture
def host_in_tokyo(monkeypatch) -> Iterator[None]:
    monkeypatch.setenv("TZ", "Asia/Tokyo")
    time.tzset()
    yield
    monkeypatch.undo()
    time.tzset()


def test_hand_built_calendar_in_each_time_base(host_in_tokyo) -> None:
    packet = calendar_packet(26, 12, 22, 9, 0, 0)  # 2026-12-22 09:00:00.250125
    utc = datetime(2026, 12, 22, 9, 0, 0, tzinfo=UTC).timestamp() + 0.250125
    assert stamp(packet, "UTC") == pytest.approx(utc, abs=1e-6)
    assert stamp(packet, "Asia/Tokyo") == pytest.approx(utc - 9 * 3600, abs=1e-6)
    assert stamp(packet, "local") == pytest.approx(utc - 9 * 3600, abs=1e-6)  # the host's zone
    assert stamp(packet, "America/New_York") == pytest.approx(utc + 5 * 3600, abs=1e-6)


def test_daylight_saving_change_inside_one_batch() -> None:
    """Berlin, 2026-03-29: 01:59:59 CET is followed by 03:00:00 CEST, one second later."""
    batch = np.concatenate([calendar_packet(26, 3, 29, 1, 59, 59, ms=0, us=0),
                            calendar_packet(26, 3, 29, 3, 0, 0, ms=0, us=0)])  # fmt: skip
    times = packet_times(PacketView(batch, RS32), RS32, calendar_zone("Europe/Berlin"))
    assert times[1] - times[0] == pytest.approx(1.0)
    assert times[0] == datetime(2026, 3, 29, 0, 59, 59, tzinfo=UTC).timestamp()


@pytest.mark.parametrize("tz", ["UTC", "Asia/Tokyo"])
def test_a_unit_on_local_time_decodes_with_the_matching_choice(tz: str) -> None:
    fake = FakeLidar(RS32, Scene(ground_z=-1.8), calendar_tz="Asia/Tokyo")
    packets = np.concatenate([fake.revolution(0), fake.revolution(1)])
    stream = LidarStream(RS32, calendar_tz=tz)
    stream.feed_difop(fake.difop())
    frame = next(f for f in stream.feed_msop(packets) if f.complete)
    shift = 0.0 if tz == "Asia/Tokyo" else 9 * 3600  # read as UTC: 9 h in the future
    assert frame.stamp == pytest.approx(fake.t0 + shift, abs=1e-3)  # the first turn
    assert stream.counters.out_of_order == 0


def test_unknown_zone_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown time zone 'Mars/Olympus'"):
        LidarStream(RS32, calendar_tz="Mars/Olympus")
